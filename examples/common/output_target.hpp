// SPDX-License-Identifier: MIT
#pragma once
// Where an output file goes, checked before a program does any work, so that a run of hours
// never ends in "cannot write": the path must name a file in an existing directory where files
// can be created, and if the file exists it must be a regular, writable file. Anything else
// (a directory, a symbolic link, a FIFO, a device node, a socket) is refused, never replaced:
// renaming over /dev/null would remove it for the whole system, and opening a FIFO would block.

#include <sys/types.h>

#include <cstddef>
#include <optional>
#include <string>

#include "flag_table.hpp"

namespace swarmbot::programs {

struct OutputTarget {
    std::string directory;  // "." when the path has no '/'
    std::string name;       // the last component
};

// Splits `path` into directory and name, or returns why it names no file (empty, ends in '/',
// "." or "..", longer than PATH_MAX).
std::optional<std::string> split_output_target(const std::string& path, OutputTarget& out);

// What a file of this st_mode is, as errors say it: "a directory", "a FIFO", ...
const char* file_kind(mode_t mode);

// The longest file name the directory `dirfd` takes (pathconf's NAME_MAX).
std::size_t max_name_bytes(int dirfd);

// Why `path` cannot take an output written by AtomicOutput, as a phrase for an error message
// ("'x' is a FIFO, not a regular file"; names shown with quoted()), or nullopt when it can. The
// name's length is checked against the directory's limit and a probe temporary is created (as
// the output's will be) and removed; nothing else is written.
std::optional<std::string> output_target_problem(const std::string& path);

// The flag-table row value of an output file: output_target_problem's check, "a writable path of
// a new or regular file".
Accepts path_to_write();

}  // namespace swarmbot::programs

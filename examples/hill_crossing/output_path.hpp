#pragma once
// Checking, before any trial runs, that an output file can be written (hill_crossing's --json,
// --csv, --svg, --replay and merge output; fault_sweep's --json).

#include <optional>
#include <string>

namespace swarmbot::hill_crossing {

// Why `path` cannot take an output file written by write_file_atomically(), as a phrase for an
// error message ("'x' is a directory"; names shown with printable_argument), or nullopt when it
// can. The output goes to a temporary file in the same directory renamed into place, so what
// must work is creating a file there: this creates and removes a probe file named
// `probe_prefix` + random characters, and writes nothing else.
std::optional<std::string> output_path_problem(const std::string& path, const std::string& probe_prefix);

}  // namespace swarmbot::hill_crossing

// SPDX-License-Identifier: MIT
#pragma once
// hill_crossing's output: one-line errors on stderr, the tables on stdout, the files asked for.

#include <string>
#include <utility>
#include <vector>

namespace swarmbot::hill_crossing {

inline constexpr int exit_ok = 0;
inline constexpr int exit_failure = 1;    // an output could not be written, a trial was invalid
inline constexpr int exit_bad_input = 2;  // bad command line or input file

void error_line(const std::string& message);
// Prints `text` on stdout (main checks at exit that stdout took everything).
void print_stdout(const std::string& text);

// (flag, (path, content)): each file is written complete or not at all.
using OutputFile = std::pair<const char*, std::pair<std::string, std::string>>;
// Write every output; false if any failed (each failure has its error line).
bool write_outputs(const std::vector<OutputFile>& outputs);

}  // namespace swarmbot::hill_crossing

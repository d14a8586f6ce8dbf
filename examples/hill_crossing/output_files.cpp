// SPDX-License-Identifier: MIT
#include "output_files.hpp"

#include <cstdio>

#include "atomic_output.hpp"

namespace swarmbot::hill_crossing {

void error_line(const std::string& message) { std::fprintf(stderr, "hill_crossing: %s\n", message.c_str()); }

void print_stdout(const std::string& text) { std::fputs(text.c_str(), stdout); }

bool write_outputs(const std::vector<OutputFile>& outputs) {
    bool ok = true;
    for (const auto& [flag, file] : outputs) {
        if (auto e = programs::write_file_atomically(file.first, file.second)) {
            error_line(std::string(flag) + ": " + *e);
            ok = false;
        }
    }
    return ok;
}

}  // namespace swarmbot::hill_crossing

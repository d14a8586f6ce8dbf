// SPDX-License-Identifier: MIT
#pragma once
// sbot_monitor's command line, checked before any socket is opened: a bad value, or an interface
// that does not exist, exits 2 with one line naming the argument.

#include <optional>
#include <string>
#include <vector>

#include "flag_table.hpp"

namespace sbot_monitor {

struct Options {
    std::vector<std::string> interfaces;  // robot k's bus is the k-th
    double duration_s = 0.0;              // 0: until SIGINT/SIGTERM
};

using ParseResult = swarmbot::programs::ParseResult<Options>;  // options, or help (exit 0), or error (exit 2)

ParseResult parse_options(int argc, const char* const* argv);

// The flag table (its rows check each value; --help is its help()).
const swarmbot::programs::Table& options_table();

}  // namespace sbot_monitor

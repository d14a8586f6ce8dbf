// SPDX-License-Identifier: MIT
#pragma once
// bench_controller's command line, checked before any tick runs (programs::Table).

#include <cstdint>
#include <optional>
#include <string>

#include "flag_table.hpp"

namespace bench_controller {

struct Options {
    std::string strategy = "basic";
    std::string controller = "refined";
    std::uint64_t ticks = 1000000;
    bool require_zero = false;
};

using ParseResult = swarmbot::programs::ParseResult<Options>;  // options, or help (exit 0), or error (exit 2)

ParseResult parse_options(int argc, const char* const* argv);

// The flag table (its rows check each value; --help is its help()).
const swarmbot::programs::Table& options_table();

}  // namespace bench_controller

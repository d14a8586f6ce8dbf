// SPDX-License-Identifier: MIT
#pragma once
// bench_can's command line (programs::Table).

#include <cstdint>

#include "flag_table.hpp"

namespace bench_can {

struct Options {
    std::uint64_t ticks = 100000;
};

using ParseResult = swarmbot::programs::ParseResult<Options>;  // options, or help (exit 0), or error (exit 2)

ParseResult parse_options(int argc, const char* const* argv);

// The flag table (its rows check each value; --help is its help()).
const swarmbot::programs::Table& options_table();

}  // namespace bench_can

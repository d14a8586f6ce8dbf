// SPDX-License-Identifier: MIT
#pragma once
// bench_hsm's command line (programs::Table).

#include <cstdint>
#include <string>

#include "flag_table.hpp"

namespace bench_hsm {

struct Options {
    std::uint64_t updates = 10'000'000;
    std::uint64_t repeat = 3;
    std::string only;  // "switch", "hsm", or "" for both and their ratio
};

using ParseResult = swarmbot::programs::ParseResult<Options>;  // options, or help (exit 0), or error (exit 2)

ParseResult parse_options(int argc, const char* const* argv);

// The flag table (its rows check each value; --help is its help()).
const swarmbot::programs::Table& options_table();

}  // namespace bench_hsm

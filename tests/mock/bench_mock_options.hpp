// SPDX-License-Identifier: MIT
#pragma once
// bench_mock's command line, checked before any world is built (programs::Table).

#include <cstddef>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "flag_table.hpp"

namespace bench_mock {

struct Options {
    std::uint64_t robot_steps = 300000, seed = 1;
    std::vector<std::size_t> sizes{3, 30, 300, 3000};
    std::optional<int> cpu;  // --cpu: pin to this logical CPU
    bool print_hash = false;
    bool previous_tick = false;  // --sensing previous_tick: the two-phase tick
    std::vector<std::size_t> threads{1};  // --threads: thread counts, each size run at each
    bool construction = false;  // --construction: time World::create only
    std::optional<std::size_t> min_part;  // --min-part: World::set_threads' fewest items per thread
};

using ParseResult = swarmbot::programs::ParseResult<Options>;  // options, or help (exit 0), or error (exit 2)

ParseResult parse_options(int argc, const char* const* argv);

// The flag table (its rows check each value; --help is its help()).
const swarmbot::programs::Table& options_table();

}  // namespace bench_mock

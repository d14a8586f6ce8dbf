// SPDX-License-Identifier: MIT
#pragma once
// sbot_board_emulator's command line: parsed and validated before any CAN interface is opened
// (bad input: exit status 2 and one line naming the argument).

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "flag_table.hpp"
#include "swarmbot/experiment/scenario.hpp"
#include "swarmbot/hal/socketcan/authentication.hpp"

namespace swarmbot::board_emulator {

struct Options {
    std::vector<std::string> interfaces;  // one per robot, robot k on interfaces[k]
    bool lockstep = false;
    experiment::Scenario scenario{};      // robots = interfaces.size()
    std::uint64_t seed = 1;
    std::optional<experiment::StrategyId> strategy;  // only labels the record
    std::optional<std::string> json;
    int lockstep_timeout_ms = 10000;
    bool allow_invalid = false;                 // exit 0 on an invalid trial too
    std::vector<socketcan::MacKey> keys;        // --key-files: robot k's key; empty: no authentication
};

using ParseResult = swarmbot::programs::ParseResult<Options>;  // options, or help (exit 0), or error (exit 2)

ParseResult parse_options(int argc, const char* const* argv);

// The flag table (its rows check each value; --help is its help()).
const programs::Table& options_table();

}  // namespace swarmbot::board_emulator

// SPDX-License-Identifier: MIT
#pragma once
// sbot_firmware's command line, parsed and checked before the CAN interface is opened: a bad
// value exits 2 with one line naming the argument (programs::Table: integers read whole, "-1" or
// 2^64 refused, not wrapped; an interface name longer than the kernel's 15 characters refused,
// as it would be cut and open another interface).

#include <cstdint>
#include <optional>
#include <string>

#include "flag_table.hpp"
#include "swarmbot/hal/socketcan/authentication.hpp"

namespace sbot_firmware {

struct Options {
    std::string can;
    std::string strategy;
    std::uint64_t seed = 1;  // as sbot_board_emulator and hill_crossing
    std::uint64_t robot = 0;
    bool lockstep = false;
    std::uint64_t ticks = 0;  // 0: until a signal
    int lockstep_timeout_ms = 200;
    std::optional<swarmbot::socketcan::MacKey> key;  // --key-file: authentication on
};

using ParseResult = swarmbot::programs::ParseResult<Options>;  // options, or help (exit 0), or error (exit 2)

ParseResult parse_options(int argc, const char* const* argv);

// The flag table (its rows check each value; --help is its help()).
const swarmbot::programs::Table& options_table();

}  // namespace sbot_firmware

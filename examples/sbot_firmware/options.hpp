// SPDX-License-Identifier: MIT
#pragma once
// sbot_firmware's command line, parsed and checked before the CAN interface is opened: a bad
// value exits 2 with one line naming the argument. Integers are taken as text and read whole
// (no sign, no overflow: "-1" or 2^64 are refused, not wrapped); an interface name longer than
// the kernel's 15 characters is refused (it would be cut and open another interface). Header-only:
// the ARM cross build compiles main.cpp alone.

#include <charconv>
#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <system_error>

#include <CLI/CLI.hpp>
#include <net/if.h>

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

struct ParseResult {
    std::optional<Options> options;  // on success
    std::string help;                // --help: print it, exit 0
    std::string error;               // otherwise: print it, exit 2
};

// A decimal integer in [min, max], the whole text ('+' allowed, no other sign).
inline std::optional<std::uint64_t> whole_unsigned(std::string_view s, std::uint64_t min, std::uint64_t max) {
    if (!s.empty() && s.front() == '+') s.remove_prefix(1);
    if (s.empty() || s.front() < '0' || s.front() > '9') return std::nullopt;
    std::uint64_t v = 0;
    const auto [end, ec] = std::from_chars(s.data(), s.data() + s.size(), v, 10);
    if (ec != std::errc{} || end != s.data() + s.size() || v < min || v > max) return std::nullopt;
    return v;
}

inline ParseResult fail(std::string message) {
    ParseResult r;
    r.error = std::move(message);
    return r;
}

inline ParseResult parse_options(int argc, char** argv) {
    CLI::App app{"sbot_firmware: the s-bot's controller on its CAN bus (SocketCanHAL + Controller<Strategy>). Exit status 0 "
                 "after SIGINT/SIGTERM or --ticks, 1 when the interface cannot be opened, 2 on bad arguments.",
                 "sbot_firmware"};
    std::string seed, robot, ticks, timeout, key_file;
    Options o;
    app.add_option("--can", o.can, "CAN interface (e.g. can0, vcan0; at most 15 characters)")->required();
    app.add_option("--strategy", o.strategy, "independent | basic | preemptive | coordination")->required();
    CLI::Option* o_seed = app.add_option("--seed", seed, "trial seed (the RNG is seeded as robot K of a hill_crossing trial with this seed); default 1");
    CLI::Option* o_robot = app.add_option("--robot", robot, "robot index K in the trial, in [0, 999]; default 0");
    app.add_flag("--lockstep", o.lockstep, "pace the loop by the board emulator's ticks instead of a 10 Hz clock");
    CLI::Option* o_ticks = app.add_option("--ticks", ticks, "stop after this many ticks (0: run until SIGINT/SIGTERM)");
    CLI::Option* o_timeout = app.add_option("--lockstep-timeout-ms", timeout, "lockstep: longest wait for a tick before pausing, in [1, 10000]; default 200");
    CLI::Option* o_key = app.add_option("--key-file", key_file, "authenticate the bus with this robot's key (32 hexadecimal digits in the file)");
    for (CLI::Option* opt : {o_seed, o_robot, o_ticks, o_timeout, o_key}) opt->expected(1);
    try {
        app.parse(argc, argv);
    } catch (const CLI::CallForHelp&) {
        ParseResult r;
        r.help = app.help();
        return r;
    } catch (const CLI::ParseError& e) {
        return fail(e.what());
    }
    if (o.can.empty() || o.can.size() >= IFNAMSIZ || o.can.find_first_of(" /\t,") != std::string::npos)
        return fail("--can: '" + o.can + "' is not valid; expected an interface name of 1 to " + std::to_string(IFNAMSIZ - 1) + " characters");
    if (o.strategy != "independent" && o.strategy != "basic" && o.strategy != "preemptive" && o.strategy != "coordination")
        return fail("--strategy: '" + o.strategy + "' is not valid; expected one of independent, basic, preemptive, coordination");
    struct Integer {
        CLI::Option* opt;
        const char* flag;
        const std::string& text;
        std::uint64_t min, max;
        std::uint64_t* out;
    };
    std::uint64_t timeout_value = static_cast<std::uint64_t>(o.lockstep_timeout_ms);
    const Integer integers[] = {{o_seed, "--seed", seed, 0, UINT64_MAX, &o.seed},
                                {o_robot, "--robot", robot, 0, 999, &o.robot},
                                {o_ticks, "--ticks", ticks, 0, UINT64_MAX, &o.ticks},
                                {o_timeout, "--lockstep-timeout-ms", timeout, 1, 10000, &timeout_value}};
    for (const Integer& i : integers) {
        if (i.opt->count() == 0) continue;
        const auto v = whole_unsigned(i.text, i.min, i.max);
        if (!v)
            return fail(std::string(i.flag) + ": '" + i.text + "' is not valid; expected an integer in [" + std::to_string(i.min) + ", " +
                        std::to_string(i.max) + "]");
        *i.out = *v;
    }
    o.lockstep_timeout_ms = static_cast<int>(timeout_value);
    if (o_key->count() > 0) {
        swarmbot::socketcan::MacKey k;
        if (const char* why = swarmbot::socketcan::read_key_file(key_file.c_str(), k)) return fail("--key-file: '" + key_file + "' " + why);
        o.key = k;
    }
    ParseResult r;
    r.options = std::move(o);
    return r;
}

}  // namespace sbot_firmware

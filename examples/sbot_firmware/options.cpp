// SPDX-License-Identifier: MIT
// sbot_firmware's flag table (programs::Table checks each value) and the key file it reads.
#include "options.hpp"

#include "can_rows.hpp"
#include "flag_table.hpp"
#include "printable.hpp"

namespace sbot_firmware {

namespace {

namespace programs = swarmbot::programs;

bool any_text(std::string_view) { return true; }

programs::Table make_table() {
    programs::Table t;
    t.program = "sbot_firmware";
    t.summary = "sbot_firmware: the s-bot's controller on its CAN bus (SocketCanHAL + Controller<Strategy>).";
    t.footer = "Exit status 0 after SIGINT/SIGTERM or --ticks, 1 when the interface cannot be opened, 2 on bad arguments.";
    t.flags = {
        programs::can_interface_row("CAN interface (e.g. can0, vcan0)"),
        {"--strategy", "NAME", "the strategy the controller runs",
         programs::one_of({"independent", "basic", "preemptive", "coordination"}), false, true},
        {"--seed", "S", "trial seed (the RNG is seeded as robot K of a hill_crossing trial with this seed); default 1",
         programs::integer_in(0, UINT64_MAX)},
        {"--robot", "K", "robot index K in the trial; default 0", programs::integer_in(0, 999)},
        {"--lockstep", "", "pace the loop by the board emulator's ticks instead of a 10 Hz clock", programs::no_value("no value")},
        {"--ticks", "N", "stop after this many ticks (0: run until SIGINT/SIGTERM); default 0", programs::integer_in(0, UINT64_MAX)},
        {"--lockstep-timeout-ms", "MS", "lockstep: longest wait for a tick before pausing; default 200", programs::integer_in(1, 10000)},
        {"--key-file", "FILE", "authenticate the bus with this robot's key",
         programs::matching("a file of 32 hexadecimal digits", any_text)},
    };
    return t;
}

}  // namespace

const programs::Table& options_table() {
    static const programs::Table t = make_table();
    return t;
}

ParseResult parse_options(int argc, const char* const* argv) {
    return programs::parse_into<Options>(options_table(), argc, argv, [](const programs::Values& v, Options& o) -> std::optional<std::string> {
        o.can = v.text("--can");
        o.strategy = v.text("--strategy");
        o.seed = v.integer("--seed", o.seed);
        o.robot = v.integer("--robot", o.robot);
        o.lockstep = v.given("--lockstep");
        o.ticks = v.integer("--ticks", o.ticks);
        o.lockstep_timeout_ms = static_cast<int>(v.integer("--lockstep-timeout-ms", static_cast<std::uint64_t>(o.lockstep_timeout_ms)));
        if (v.given("--key-file")) {
            const std::string& file = v.text("--key-file");
            swarmbot::socketcan::MacKey k;
            if (const char* why = swarmbot::socketcan::read_key_file(file.c_str(), k)) return "--key-file: " + programs::quoted(file) + " " + why;
            o.key = k;
        }
        return std::nullopt;
    });
}

}  // namespace sbot_firmware

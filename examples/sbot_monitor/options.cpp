// SPDX-License-Identifier: MIT
// sbot_monitor's flag table (programs::Table checks each value) and its one rule beyond the
// rows: every --can interface must exist.
#include "options.hpp"

#include <net/if.h>

#include "can_rows.hpp"
#include "comma_list.hpp"
#include "flag_table.hpp"
#include "printable.hpp"

namespace sbot_monitor {

namespace {

namespace programs = swarmbot::programs;

// Digits and a point only (no exponent, no sign but '+'), in (0, 86400].
bool duration_accepted(std::string_view s) {
    const auto x = programs::finite_number(s);
    return x && s.find_first_not_of("0123456789.+") == std::string_view::npos && *x > 0.0 && *x <= 86400.0;
}

}  // namespace

const swarmbot::programs::Table& options_table() {
    static const swarmbot::programs::Table table = [] {
        programs::Table t;
        t.program = "sbot_monitor";
        t.summary =
            "sbot_monitor: a live table of the s-bots on their CAN buses (one bus per robot, as the protocol has it):\n"
            "per robot its host's state, the controller's active state (full path) and strategy from HOST_STATUS,\n"
            "the LEDs it commands, the boards' health, stale devices, malformed frames and the bus load. It only\n"
            "listens. On a terminal the table is redrawn every second; otherwise it is printed once, at the end.";
        t.footer = "Exit status 0, 1 when a bus cannot be opened, 2 on bad arguments (an interface that does not exist).";
        t.flags = {
            programs::can_interfaces_row("CAN interfaces, robot k's bus k-th (e.g. can0, or vcan0,vcan1,vcan2)"),
            {"--duration", "SECONDS", "stop after this many seconds (default: run until SIGINT/SIGTERM)",
             programs::matching("a decimal number of seconds in (0, 86400]", duration_accepted)},
        };
        return t;
    }();
    return table;
}


ParseResult parse_options(int argc, const char* const* argv) {
    return programs::parse_into<Options>(options_table(), argc, argv, [](const programs::Values& v, Options& o) -> std::optional<std::string> {
        for (const std::string& name : programs::comma_items(v.text("--can"))) {
            if (::if_nametoindex(name.c_str()) == 0) return "--can: interface " + programs::quoted(name) + " does not exist";
            o.interfaces.push_back(name);
        }
        o.duration_s = v.number("--duration", 0.0);
        return std::nullopt;
    });
}

}  // namespace sbot_monitor

// SPDX-License-Identifier: MIT
#include "options.hpp"

#include <net/if.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>

#include <CLI/CLI.hpp>

#include "comma_list.hpp"
#include "printable.hpp"

namespace sbot_monitor {

namespace {

ParseResult fail(std::string message) {
    ParseResult r;
    r.error = std::move(message);
    return r;
}

// A decimal number of seconds in (0, 86400], the whole text.
std::optional<double> seconds(const std::string& text) {
    if (text.empty() || text.find_first_not_of("0123456789.+") != std::string::npos) return std::nullopt;
    char* end = nullptr;
    const double v = std::strtod(text.c_str(), &end);
    if (end != text.c_str() + text.size() || !std::isfinite(v) || v <= 0.0 || v > 86400.0) return std::nullopt;
    return v;
}

// The interfaces of a comma-separated --can value, or the error line.
std::string split_interfaces(const std::string& can, std::vector<std::string>& out) {
    for (const std::string& name : swarmbot::programs::comma_items(can)) {
        if (name.empty() || name.size() >= IFNAMSIZ || name.find_first_of(" /\t") != std::string::npos)
            return "--can: " + swarmbot::programs::quoted(can) + " is not valid; expected interface names (1 to " +
                   std::to_string(IFNAMSIZ - 1) + " characters) separated by commas";
        if (std::find(out.begin(), out.end(), name) != out.end())
            return "--can: interface " + swarmbot::programs::quoted(name) + " given twice";
        if (::if_nametoindex(name.c_str()) == 0) return "--can: interface " + swarmbot::programs::quoted(name) + " does not exist";
        out.push_back(name);
    }
    return "";
}

}  // namespace

ParseResult parse_options(int argc, char** argv) {
    CLI::App app{"sbot_monitor: a live table of the s-bots on their CAN buses (one bus per robot, as the protocol has it):\n"
                 "per robot its host's state, the controller's active state (full path) and strategy from HOST_STATUS,\n"
                 "the LEDs it commands, the boards' health, stale devices, malformed frames and the bus load. It only\n"
                 "listens. On a terminal the table is redrawn every second; otherwise it is printed once, at the end.\n"
                 "Exit status 0, 1 when a bus cannot be opened, 2 on bad arguments (an interface that does not exist).",
                 "sbot_monitor"};
    std::string can, duration;
    app.add_option("--can", can, "CAN interfaces, comma-separated, robot k's bus k-th (e.g. can0, or vcan0,vcan1,vcan2)")->required();
    CLI::Option* o_duration = app.add_option("--duration", duration, "stop after this many seconds, in (0, 86400] (default: run until SIGINT/SIGTERM)");
    o_duration->expected(1);
    try {
        app.parse(argc, argv);
    } catch (const CLI::CallForHelp&) {
        ParseResult r;
        r.help = app.help();
        return r;
    } catch (const CLI::ParseError& e) {
        return fail(e.what());
    }
    Options o;
    if (const std::string why = split_interfaces(can, o.interfaces); !why.empty()) return fail(why);
    if (o_duration->count() > 0) {
        const auto s = seconds(duration);
        if (!s) return fail("--duration: '" + duration + "' is not valid; expected seconds in (0, 86400]");
        o.duration_s = *s;
    }
    ParseResult r;
    r.options = std::move(o);
    return r;
}

}  // namespace sbot_monitor

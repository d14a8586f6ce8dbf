// SPDX-License-Identifier: MIT
// sbot_board_emulator's flag table (programs::Table checks each value, with the experiment's
// world rows) and its rules between flags: one interface per robot, one key file per interface,
// a scenario the mock accepts.
#include "options.hpp"

#include "can_rows.hpp"
#include "comma_list.hpp"
#include "flag_table.hpp"
#include "output_target.hpp"
#include "printable.hpp"
#include "scenario_rows.hpp"

namespace swarmbot::board_emulator {

namespace {

namespace ex = swarmbot::experiment;
namespace rows = programs::scenario_rows;

bool any_text(std::string_view) { return true; }

programs::Table make_table();

}  // namespace

const programs::Table& options_table() {
    static const programs::Table t = make_table();
    return t;
}

namespace {

programs::Table make_table() {
    programs::Table t;
    t.program = "sbot_board_emulator";
    t.summary = "sbot_board_emulator: plays the boards of N s-bots over CAN (one interface each) from one mock world,\n"
                "built as hill_crossing builds a trial's world. With --lockstep the world advances one tick only when\n"
                "every robot's commands for that tick have arrived (robots served in index order, as hill_crossing\n"
                "ticks its controllers), so that N sbot_firmware --lockstep processes reproduce\n"
                "hill_crossing --trials 1 --seed S exactly. Without it, the boards run on a 10 Hz monotonic clock\n"
                "and the world applies the last commands received.";
    t.footer = "Ends when the trial ends (success, topple or time limit); exit status 0, 1 on a CAN or lockstep failure,\n"
               "2 on bad arguments, 3 when the trial is invalid (a second sender, answers for other ticks, drops,\n"
               "invalid or forged frames, safe stops, a restarted firmware; the record says which) unless --allow-invalid.";
    t.flags = {
        programs::can_interfaces_row("CAN interfaces, robot k on the k-th (e.g. vcan0,vcan1,vcan2)"),
        {"--lockstep", "", "deterministic: a tick advances when every robot's commands for it arrived", programs::no_value("no value")},
        rows::robots("number of s-bots; default (and it must be) the number of interfaces"),
        rows::strategy("labels the JSON record only (the strategy runs in the firmware)"),
        rows::hill_slope("hill slope; default 0 (flat)"),
        rows::hill_angle("ridge orientation; 0 = met straight on; default 0"),
        rows::seed("trial seed (world and, in the firmware, controllers); default 1"),
        rows::time_limit("simulated time limit; default 600"),
        rows::noise("sensor noise level; default 0"),
        {"--json", "FILE", "write {\"trials\": [record]} (hill_crossing's record fields) to FILE", programs::path_to_write()},
        {"--lockstep-timeout-ms", "MS", "lockstep: longest wait for a robot; default 10000", programs::integer_in(1, 600000)},
        {"--allow-invalid", "", "exit 0 on an invalid trial too (the record still says it is invalid)", programs::no_value("no value")},
        {"--key-files", "FILE,FILE,...", "authenticate each bus: robot k's key file k-th",
         programs::matching("key files (32 hex digits each), comma-separated, one per interface", any_text)},
    };
    return t;
}

const programs::Table& table() { return options_table(); }

// --key-files: one readable key per interface.
std::optional<std::string> read_keys(const std::string& list, Options& o) {
    const std::vector<std::string> files = programs::comma_items(list);
    if (files.size() != o.interfaces.size())
        return table().error("--key-files", std::to_string(files.size()) + " files for " + std::to_string(o.interfaces.size()) +
                                                 " interfaces");
    for (const std::string& file : files) {
        socketcan::MacKey k;
        if (const char* why = socketcan::read_key_file(file.c_str(), k)) return "--key-files: " + programs::quoted(file) + " " + why;
        o.keys.push_back(k);
    }
    return std::nullopt;
}

// The rules between the flags: one interface per robot, the key files, a valid world.
std::optional<std::string> read_options(const programs::Values& v, Options& o) {
    o.lockstep = v.given("--lockstep");
    o.allow_invalid = v.given("--allow-invalid");
    o.interfaces = programs::comma_items(v.text("--can"));
    if (o.interfaces.size() > ex::max_robots) return "--can: more interfaces than the experiment's 1000 robots";
    o.scenario.robots = o.interfaces.size();
    programs::apply_scenario_rows(v, o.scenario);
    if (o.scenario.robots != o.interfaces.size())
        return table().error("--robots", v.text("--robots") + " robots but --can names " + std::to_string(o.interfaces.size()) +
                                             " interfaces (one CAN interface per robot)");
    o.seed = v.integer("--seed", o.seed);
    if (v.given("--strategy")) o.strategy = ex::parse_strategy(v.text("--strategy"));
    o.lockstep_timeout_ms = static_cast<int>(v.integer("--lockstep-timeout-ms", static_cast<std::uint64_t>(o.lockstep_timeout_ms)));
    if (v.given("--json")) o.json = v.text("--json");
    if (v.given("--key-files")) {
        if (auto e = read_keys(v.text("--key-files"), o)) return e;
    }
    return ex::check_scenario_world(o.scenario, o.seed);
}

}  // namespace

ParseResult parse_options(int argc, const char* const* argv) {
    return programs::parse_into<Options>(options_table(), argc, argv, read_options);
}

}  // namespace swarmbot::board_emulator

// SPDX-License-Identifier: MIT
// CLI11 splits the arguments; every value is taken as text and checked with the experiment's
// scenario checks (swarmbot/experiment/scenario_flags.hpp), as hill_crossing checks its own.
#include "options.hpp"

#include <CLI/CLI.hpp>
#include <net/if.h>

#include <algorithm>
#include <filesystem>
#include <string_view>

#include "comma_list.hpp"
#include "swarmbot/experiment/scenario_flags.hpp"

namespace swarmbot::board_emulator {

namespace {

namespace ex = swarmbot::experiment;

ParseResult fail(std::string message) {
    ParseResult r;
    r.error = std::move(message);
    return r;
}

const char* const known_flags[] = {"--can", "--lockstep", "--robots", "--strategy", "--hill-slope", "--hill-angle", "--seed",
                                   "--time-limit", "--noise", "--json", "--lockstep-timeout-ms", "--allow-invalid", "--key-files", "--help"};

// The flag a CLI11 error is about (the longest known flag its message names), or "".
std::string flag_in(const std::string& message) {
    std::string best;
    for (const char* f : known_flags) {
        const std::string_view flag(f);
        const auto at = message.find(flag);
        if (at == std::string::npos) continue;
        const auto after = at + flag.size();
        const bool whole = after == message.size() || !(std::isalnum(static_cast<unsigned char>(message[after])) || message[after] == '-');
        if (whole && flag.size() > best.size()) best = std::string(flag);
    }
    return best;
}

}  // namespace

ParseResult parse_options(int argc, char** argv) {
    CLI::App app{"sbot_board_emulator: plays the boards of N s-bots over CAN (one interface each) from one mock world,\n"
                 "built as hill_crossing builds a trial's world. With --lockstep the world advances one tick only when\n"
                 "every robot's commands for that tick have arrived (robots served in index order, as hill_crossing\n"
                 "ticks its controllers), so that N sbot_firmware --lockstep processes reproduce\n"
                 "hill_crossing --trials 1 --seed S exactly. Without it, the boards run on a 10 Hz monotonic clock\n"
                 "and the world applies the last commands received. Ends when the trial ends (success, topple or\n"
                 "time limit); exit status 0, 1 on a CAN or lockstep failure, 2 on bad arguments, 3 when the trial\n"
                 "is invalid (a second sender, answers for other ticks, drops, invalid or forged frames, safe stops,\n"
                 "a restarted firmware; the record says which) unless --allow-invalid.",
                 "sbot_board_emulator"};
    std::string can, robots, strategy, slope, angle, seed, time_limit, noise, json, timeout, key_files;
    bool lockstep = false, allow_invalid = false;
    app.add_option("--can", can, "CAN interfaces, comma-separated, robot k on the k-th (e.g. vcan0,vcan1,vcan2)")->required();
    app.add_flag("--lockstep", lockstep, "deterministic: a tick advances when every robot's commands for it arrived");
    CLI::Option* o_robots = app.add_option("--robots", robots, "number of s-bots; default (and it must be) the number of interfaces");
    CLI::Option* o_strategy = app.add_option("--strategy", strategy, "labels the JSON record only (the strategy runs in the firmware)");
    CLI::Option* o_slope = app.add_option("--hill-slope", slope, "hill slope, degrees in [0, 60); default 0 (flat)");
    CLI::Option* o_angle = app.add_option("--hill-angle", angle, "ridge orientation, degrees; 0 = met straight on; default 0");
    CLI::Option* o_seed = app.add_option("--seed", seed, "trial seed (world and, in the firmware, controllers); default 1");
    CLI::Option* o_time = app.add_option("--time-limit", time_limit, "simulated time limit, seconds in (0, 86400]; default 600");
    CLI::Option* o_noise = app.add_option("--noise", noise, "sensor noise level in [0, 1]; default 0");
    CLI::Option* o_json = app.add_option("--json", json, "write {\"trials\": [record]} (hill_crossing's record fields) to FILE");
    CLI::Option* o_timeout = app.add_option("--lockstep-timeout-ms", timeout, "lockstep: longest wait for a robot; default 10000");
    app.add_flag("--allow-invalid", allow_invalid, "exit 0 on an invalid trial too (the record still says it is invalid)");
    CLI::Option* o_keys = app.add_option("--key-files", key_files, "authenticate each bus: robot k's key file (32 hex digits) k-th, comma-separated");
    for (CLI::Option* o : {o_robots, o_strategy, o_slope, o_angle, o_seed, o_time, o_noise, o_json, o_timeout, o_keys}) o->expected(1);
    app.get_formatter()->column_width(34);

    try {
        app.parse(argc, argv);
    } catch (const CLI::CallForHelp&) {
        ParseResult r;
        r.help = app.help();
        return r;
    } catch (const CLI::ParseError& e) {
        const std::string what = e.what();
        if (dynamic_cast<const CLI::ExtrasError*>(&e) != nullptr) {
            std::string first = what.substr(what.find(": ") == std::string::npos ? 0 : what.find(": ") + 2);
            first = first.substr(0, first.find(' '));
            return fail(first + ": unexpected argument; see sbot_board_emulator --help");
        }
        const std::string flag = flag_in(what);
        if (flag.empty()) return fail(what + "; see sbot_board_emulator --help");
        if (dynamic_cast<const CLI::RequiredError*>(&e) != nullptr) return fail(flag + ": required");
        if (what.find("At Most") != std::string::npos) return fail(flag + ": given more than once");
        return fail(flag + ": missing value; see sbot_board_emulator --help");
    }

    Options o;
    o.lockstep = lockstep;
    o.allow_invalid = allow_invalid;
    // --can: names, one robot each, none twice.
    for (const std::string& name : swarmbot::programs::comma_items(can)) {
        if (name.empty() || name.size() >= IFNAMSIZ || name.find_first_of(" /\t") != std::string::npos)
            return fail("--can: '" + can + "' is not valid; expected interface names (1 to " + std::to_string(IFNAMSIZ - 1) +
                        " characters) separated by commas");
        if (std::find(o.interfaces.begin(), o.interfaces.end(), name) != o.interfaces.end())
            return fail("--can: interface '" + name + "' given twice; expected one interface per robot");
        o.interfaces.push_back(name);
    }
    if (o.interfaces.size() > ex::max_robots) return fail("--can: more interfaces than the experiment's 1000 robots");
    o.scenario.robots = o.interfaces.size();
    const std::pair<CLI::Option*, std::pair<const char*, std::string*>> scenario_flags[] = {
        {o_slope, {"--hill-slope", &slope}}, {o_angle, {"--hill-angle", &angle}}, {o_robots, {"--robots", &robots}},
        {o_time, {"--time-limit", &time_limit}}, {o_noise, {"--noise", &noise}}};
    for (const auto& [opt, fv] : scenario_flags) {
        if (opt->count() == 0) continue;
        if (auto e = ex::apply_scenario_flag(o.scenario, fv.first, *fv.second)) return fail(*e);
    }
    if (o.scenario.robots != o.interfaces.size())
        return fail("--robots: " + robots + " robots but --can names " + std::to_string(o.interfaces.size()) +
                    " interfaces; expected one CAN interface per robot");
    if (o_seed->count() > 0) {
        if (auto e = ex::parse_seed_flag(seed, o.seed)) return fail(*e);
    }
    if (o_strategy->count() > 0) {
        o.strategy = ex::parse_strategy(strategy);
        if (!o.strategy) return fail("--strategy: '" + strategy + "' is not valid; expected one of independent, basic, preemptive, coordination");
    }
    if (o_timeout->count() > 0) {
        const auto n = ex::parse_flag_integer(timeout, 600000);
        if (!n || *n < 1) return fail("--lockstep-timeout-ms: '" + timeout + "' is not valid; expected an integer in [1, 600000]");
        o.lockstep_timeout_ms = static_cast<int>(*n);
    }
    if (o_json->count() > 0) {
        namespace fs = std::filesystem;
        std::error_code ec;
        const fs::path p(json);
        fs::path dir = p.parent_path();
        if (dir.empty()) dir = ".";
        if (json.empty() || fs::is_directory(p, ec) || !fs::is_directory(dir, ec))
            return fail("--json: '" + json + "' is not valid; expected a file path in an existing directory");
        o.json = json;
    }
    if (o_keys->count() > 0) {
        const std::vector<std::string> files = swarmbot::programs::comma_items(key_files);
        if (files.size() != o.interfaces.size())
            return fail("--key-files: " + std::to_string(files.size()) + " files for " + std::to_string(o.interfaces.size()) +
                        " interfaces; expected one key file per robot");
        for (const std::string& file : files) {
            socketcan::MacKey k;
            if (const char* why = socketcan::read_key_file(file.c_str(), k)) return fail("--key-files: '" + file + "' " + why);
            o.keys.push_back(k);
        }
    }
    if (auto e = ex::check_scenario_world(o.scenario, o.seed)) return fail(*e);
    ParseResult r;
    r.options = std::move(o);
    return r;
}

}  // namespace swarmbot::board_emulator

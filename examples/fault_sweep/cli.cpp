// SPDX-License-Identifier: MIT
// CLI11 splits the arguments into flags and values; every value is taken as text and checked
// with the experiment's flag parsers, so that each error names its flag and what it accepts.
#include "cli.hpp"

#include <CLI/CLI.hpp>

#include <limits>
#include <string_view>
#include <thread>

#include "output_target.hpp"
#include "printable.hpp"
#include "swarmbot/experiment/scenario_flags.hpp"

namespace swarmbot::fault_sweep {

namespace {

constexpr std::size_t max_trials = 100000;
constexpr std::size_t max_soak_trials = 10000000;
constexpr std::size_t max_jobs = 1024;

struct Accepts {
    const char* flag;
    const char* what;
};
constexpr Accepts accepted[] = {
    {"--trials", "an integer in [1, 100000]"},
    {"--robots", "an integer in [1, 15] (what the start zone holds)"},
    {"--seed", "an integer in [0, 18446744073709551615]"},
    {"--jobs", "an integer in [1, 1024]"},
    {"--strategy", "basic, coordination or all (both)"},
    {"--json", "a writable path of a new or regular file"},
    {"--soak", "an integer in [1, 10000000]"},
    {"--yes", "no value: run even beyond the budget of 1e8 robot-seconds (see docs/outputs.md)"},
};

const char* accepts(std::string_view flag) {
    for (const Accepts& a : accepted)
        if (flag == a.flag) return a.what;
    return "see fault_sweep --help";
}

CliResult fail(std::string_view flag, const std::string& problem) {
    return CliResult{std::nullopt, std::string(flag) + ": " + problem + "; expected " + accepts(flag)};
}
CliResult bad_value(std::string_view flag, const std::string& value) { return fail(flag, programs::quoted(value) + " is not valid"); }

bool is_known_flag(const std::string& a) {
    if (a == "-h" || a == "--help") return true;
    for (const Accepts& x : accepted)
        if (a == x.flag || a.rfind(std::string(x.flag) + "=", 0) == 0) return true;
    return false;
}

// Checked now rather than after the trials (programs::output_target_problem).
std::optional<std::string> check_output_path(const std::string& path) {
    if (auto problem = programs::output_target_problem(path))
        return "--json: " + *problem + "; expected " + accepts("--json");
    return std::nullopt;
}

CliResult from_parse_error(const CLI::ParseError& e, const std::vector<std::string>& args) {
    const std::string what = e.what();
    if (dynamic_cast<const CLI::ExtrasError*>(&e) != nullptr) {
        // The first argument that is neither a known flag nor the value of one.
        for (std::size_t i = 0; i < args.size(); ++i) {
            if (is_known_flag(args[i])) {
                if (args[i].find('=') == std::string::npos && args[i] != "-h" && args[i] != "--help" && args[i] != "--yes") ++i;
                continue;
            }
            if (!args[i].empty() && args[i][0] == '-')
                return CliResult{std::nullopt, args[i] + ": unknown option; see fault_sweep --help"};
            return CliResult{std::nullopt, programs::quoted(args[i]) + ": unexpected argument; fault_sweep takes no positional "
                                                           "arguments; see fault_sweep --help"};
        }
    }
    for (const Accepts& a : accepted) {
        if (what.find(a.flag) == std::string::npos) continue;
        if (what.find("At Most") != std::string::npos || what.find("at most") != std::string::npos)
            return fail(a.flag, "given more than once");
        return fail(a.flag, "missing value");
    }
    return CliResult{std::nullopt, what + "; see fault_sweep --help"};
}

std::size_t default_jobs() {
    const unsigned n = std::thread::hardware_concurrency();
    return n == 0 ? 1 : n;
}

const char* footer() {
    return "Sweep (default): the steep oblique scenario (30 deg hill met at 60 deg, 3 s-bots or --robots) for basic and\n"
           "coordination under each fault cell: none; camera misses 10 / 30 %; accelerometer noise 2 / 5 deg;\n"
           "proximity noise 5 / 10 %; gripper failures 20 %; camera 10 % + accelerometer 2 deg (the goal:\n"
           "coordination >= 80 %); camera 30 % + accelerometer 5 deg; one s-bot that never moves. Trial i of\n"
           "every cell uses seed S + i. Prints success, toppled and timeout rates per strategy and cell.\n"
           "\n"
           "Soak (--soak N): N trials of random scenarios (strategy, 1-8 s-bots, slope, angle, noise, faults)\n"
           "counting how each ended.\n"
           "\n"
           "Both check, in every trial and tick, that no pose, sensor snapshot, percept or command is NaN or\n"
           "infinite, that every s-bot's state is a valid state of its strategy, and that every trial ends\n"
           "(success, toppled or timeout).\n"
           "Exit status: 0 all invariants held; 1 an invariant was violated (or an internal error);\n"
           "2 bad command line (or a run beyond the budget without --yes); 3 the --json file or standard output\n"
           "could not be written.\n"
           "\n"
           "--json is written to a temporary file as the trials end and renamed into place only when complete;\n"
           "an existing --json that is not a regular file (a device, a FIFO, a symbolic link) is refused. A run\n"
           "that may take more than 1e8 robot-seconds of simulated time (trials x s-bots x 600 s; 8 s-bots a\n"
           "soak trial at most) needs --yes, or an answer on the terminal.";
}

struct Values {
    std::string trials, robots, seed, jobs, strategy, json, soak;
    bool yes = false;
};

}  // namespace

CliResult parse_cli(const std::vector<std::string>& args) {
    // A flag whose value is missing ("--trials --seed 3", "--trials=", or "--trials" last):
    // CLI11 would take the next flag as the value, so catch it first.
    for (std::size_t i = 0; i < args.size(); ++i) {
        for (const Accepts& x : accepted) {
            if (std::string_view(x.flag) == "--yes") continue;  // takes no value
            if (args[i] == std::string(x.flag) + "=") return fail(x.flag, "missing value");  // "--trials="
            if (args[i] != x.flag) continue;
            if (i + 1 == args.size() || is_known_flag(args[i + 1])) return fail(x.flag, "missing value");
        }
    }

    Values v;
    CLI::App app{"fault_sweep: hill crossing under injected sensor and actuator faults, on the mock.", "fault_sweep"};
    app.footer(footer());
    app.option_defaults()->multi_option_policy(CLI::MultiOptionPolicy::Throw);
    auto text = [&](const char* flag, std::string& target, const char* type, const char* help) {
        return app.add_option(flag, target, std::string(help) + " (" + accepts(flag) + ")")->type_name(type);
    };
    CLI::Option* o_trials = text("--trials", v.trials, "N", "trials per strategy and cell; default 200");
    CLI::Option* o_robots = text("--robots", v.robots, "N", "s-bots per trial; default 3");
    CLI::Option* o_seed = text("--seed", v.seed, "S", "base seed: trial i uses S + i; default 1");
    CLI::Option* o_jobs = text("--jobs", v.jobs, "N", "trials run in parallel; default the number of cores");
    CLI::Option* o_strategy = text("--strategy", v.strategy, "NAME", "strategies to sweep; default all");
    CLI::Option* o_json = text("--json", v.json, "FILE", "write config, cells, summary, invariants and trials as JSON");
    CLI::Option* o_soak = text("--soak", v.soak, "N", "run N random trials instead of the sweep (10000 for the soak)");
    app.add_flag("--yes", v.yes, "run even if the run may take beyond the budget (see below)");

    std::vector<std::string> storage{"fault_sweep"};
    storage.insert(storage.end(), args.begin(), args.end());
    std::vector<char*> argv;
    for (std::string& s : storage) argv.push_back(s.data());
    try {
        app.parse(static_cast<int>(argv.size()), argv.data());
    } catch (const CLI::CallForHelp&) {
        Cli c;
        c.mode = Mode::help;
        c.help = app.help();
        return CliResult{c, {}};
    } catch (const CLI::ParseError& e) {
        return from_parse_error(e, args);
    }

    Cli c;
    c.yes = v.yes;
    if (o_soak->count() > 0) {
        if (o_trials->count() > 0) return fail("--trials", "not accepted with --soak (--soak N gives the number of trials)");
        if (o_strategy->count() > 0) return fail("--strategy", "not accepted with --soak (it draws the strategy)");
        if (o_robots->count() > 0) return fail("--robots", "not accepted with --soak (it draws the group size)");
        const auto n = ex::parse_flag_integer(v.soak, max_soak_trials);
        if (!n || *n < 1) return bad_value("--soak", v.soak);
        c.mode = Mode::soak;
        c.soak.trials = static_cast<std::size_t>(*n);
    }
    if (o_trials->count() > 0) {
        const auto n = ex::parse_flag_integer(v.trials, max_trials);
        if (!n || *n < 1) return bad_value("--trials", v.trials);
        c.sweep.trials_per_cell = static_cast<std::size_t>(*n);
    }
    if (o_robots->count() > 0) {
        const auto n = ex::parse_flag_integer(v.robots, ex::max_robots);
        if (!n || *n < 1) return bad_value("--robots", v.robots);
        c.sweep.robots = static_cast<std::size_t>(*n);
        if (auto e = ex::check_scenario_world(steep_oblique(c.sweep.robots), 1)) return CliResult{std::nullopt, *e};
    }
    if (o_seed->count() > 0) {
        std::uint64_t seed = 0;
        if (auto e = ex::parse_seed_flag(v.seed, seed)) return CliResult{std::nullopt, *e};
        c.sweep.seed = c.soak.seed = seed;
    }
    c.jobs = default_jobs();
    if (o_jobs->count() > 0) {
        const auto n = ex::parse_flag_integer(v.jobs, max_jobs);
        if (!n || *n < 1) return bad_value("--jobs", v.jobs);
        c.jobs = static_cast<std::size_t>(*n);
    }
    c.soak.jobs = c.jobs;
    if (o_strategy->count() > 0) {
        if (v.strategy == "basic") {
            c.sweep.strategies = {ex::StrategyId::basic};
        } else if (v.strategy == "coordination") {
            c.sweep.strategies = {ex::StrategyId::coordination};
        } else if (v.strategy != "all") {
            return bad_value("--strategy", v.strategy);
        }
    }
    if (o_json->count() > 0) {
        if (auto e = check_output_path(v.json)) return CliResult{std::nullopt, *e};
        c.json = v.json;
    }
    return CliResult{c, {}};
}

}  // namespace swarmbot::fault_sweep

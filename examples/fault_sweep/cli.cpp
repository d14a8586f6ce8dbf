// SPDX-License-Identifier: MIT
// fault_sweep's command line: its flag table (programs::Table checks each value and words every
// error) and the rules between its flags.
#include "cli.hpp"

#include "flag_table.hpp"
#include "output_target.hpp"
#include "ordered_runs.hpp"
#include "scenario_rows.hpp"

namespace swarmbot::fault_sweep {

namespace {

using programs::Flag;
namespace rows = programs::scenario_rows;

constexpr std::size_t max_trials = 100000;
constexpr std::size_t max_soak_trials = 10000000;
constexpr std::size_t max_jobs = 1024;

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

programs::Table make_table();

}  // namespace

const programs::Table& cli_table() {
    static const programs::Table t = make_table();
    return t;
}

namespace {

programs::Table make_table() {
    programs::Table t;
    t.program = "fault_sweep";
    t.summary = "fault_sweep: hill crossing under injected sensor and actuator faults, on the mock.";
    t.footer = footer();
    t.flags = {
        {"--trials", "N", "trials per strategy and cell; default 200", programs::integer_in(1, max_trials)},
        rows::robots("s-bots per trial; default 3", ex::max_robots, "an integer in [1, 15] (what the start zone holds)"),
        rows::seed("base seed: trial i uses S + i; default 1"),
        {"--jobs", "N", "trials run in parallel; default the number of cores", programs::integer_in(1, max_jobs)},
        {"--strategy", "NAME", "strategies to sweep; default all",
         programs::one_of({"basic", "coordination", "all"}, "basic, coordination or all (both)")},
        {"--json", "FILE", "write config, cells, summary, invariants and trials as JSON", programs::path_to_write()},
        {"--soak", "N", "run N random trials instead of the sweep (10000 for the soak)", programs::integer_in(1, max_soak_trials)},
        {"--yes", "", "run even if the run may take beyond the budget (see below)",
         programs::no_value("no value: run even beyond the budget of 1e8 robot-seconds (see docs/outputs.md)")},
    };
    return t;
}

const programs::Table& table() { return cli_table(); }

CliResult fail(std::string_view flag, std::string_view problem) { return CliResult{std::nullopt, table().error(flag, problem)}; }

}  // namespace

CliResult parse_cli(const std::vector<std::string>& args) {
    const programs::Parsed parsed = programs::parse(table(), args);
    if (!parsed.ok()) return CliResult{std::nullopt, parsed.error};
    const programs::Values& v = *parsed.values;
    Cli c;
    if (v.help) {
        c.mode = Mode::help;
        c.help = table().help();
        return CliResult{c, {}};
    }
    c.yes = v.given("--yes");
    if (v.given("--soak")) {
        if (v.given("--trials")) return fail("--trials", "not accepted with --soak (--soak N gives the number of trials)");
        if (v.given("--strategy")) return fail("--strategy", "not accepted with --soak (it draws the strategy)");
        if (v.given("--robots")) return fail("--robots", "not accepted with --soak (it draws the group size)");
        c.mode = Mode::soak;
        c.soak.trials = static_cast<std::size_t>(v.integer("--soak", 1));
    }
    c.sweep.trials_per_cell = static_cast<std::size_t>(v.integer("--trials", c.sweep.trials_per_cell));
    c.sweep.robots = static_cast<std::size_t>(v.integer("--robots", c.sweep.robots));
    if (v.given("--robots")) {
        if (auto e = ex::check_scenario_world(steep_oblique(c.sweep.robots), 1)) return CliResult{std::nullopt, *e};
    }
    c.sweep.seed = c.soak.seed = v.integer("--seed", c.sweep.seed);
    c.soak.jobs = c.jobs = static_cast<std::size_t>(v.integer("--jobs", programs::default_jobs()));
    const std::string& strategy = v.text("--strategy");
    if (strategy == "basic") c.sweep.strategies = {ex::StrategyId::basic};
    if (strategy == "coordination") c.sweep.strategies = {ex::StrategyId::coordination};
    if (v.given("--json")) c.json = v.text("--json");
    return CliResult{c, {}};
}

CliResult parse_cli(int argc, const char* const* argv) { return parse_cli(programs::arguments(argc, argv)); }

}  // namespace swarmbot::fault_sweep

// SPDX-License-Identifier: MIT
// A hill-crossing program of a user's own: it runs the library's basic strategy and the two
// strategies of user_strategies.hpp by name, on the experiment's scenarios (docs/extending.md).
//
//   user_hill_crossing --strategy basic-without-anti-phototaxis --hill-slope 30 --trials 20

#include <cstdio>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>

#include "swarmbot/experiment/trial.hpp"
#include "swarmbot/experiment/wilson_interval.hpp"
#include "user_strategies.hpp"

namespace ex = swarmbot::experiment;

namespace {

struct Options {
    std::string strategy = "basic";
    double hill_slope = 30.0;
    double hill_angle = 0.0;
    std::size_t robots = 3;
    std::size_t trials = 20;
    std::uint64_t seed = 1;
};

// Trials seed, seed + 1, ...: how many succeeded, how many swarm-bots formed.
template <class Strategy>
void run(const Options& o) {
    std::size_t successes = 0, assembled = 0;
    for (std::size_t t = 0; t < o.trials; ++t) {
        ex::TrialSpec spec;
        spec.scenario.hill_slope_deg = o.hill_slope;
        spec.scenario.hill_angle_deg = o.hill_angle;
        spec.scenario.robots = o.robots;
        spec.seed = o.seed + t;
        const ex::TrialRecord r = ex::run_trial<Strategy>(spec);
        successes += r.success ? 1 : 0;
        assembled += r.assembled ? 1 : 0;
    }
    const ex::Interval ci = ex::wilson_interval(successes, o.trials);
    std::printf("%s: %zu of %zu trials successful (Wilson 95%%: %.1f-%.1f%%), %zu formed a swarm-bot\n", Strategy::name,
                successes, o.trials, 100.0 * ci.low, 100.0 * ci.high, assembled);
}

}  // namespace

int main(int argc, char** argv) {
    Options o;
    CLI::App app{"Hill crossing with a user's strategies"};
    std::vector<std::string> names(user::Strategies::names.begin(), user::Strategies::names.end());
    app.add_option("--strategy", o.strategy, "strategy to run")->check(CLI::IsMember(names));
    app.add_option("--hill-slope", o.hill_slope, "hill slope, degrees")->check(CLI::Range(0.0, 80.0));
    app.add_option("--hill-angle", o.hill_angle, "hill orientation, degrees")->check(CLI::Range(0.0, 80.0));
    app.add_option("--robots", o.robots, "s-bots per trial")->check(CLI::Range(1, 15));
    app.add_option("--trials", o.trials, "trials")->check(CLI::Range(1, 100000));
    app.add_option("--seed", o.seed, "first trial's seed");
    try {
        app.parse(argc, argv);
    } catch (const CLI::CallForHelp& e) {
        return app.exit(e);
    } catch (const CLI::ParseError& e) {
        std::fprintf(stderr, "user_hill_crossing: %s\n", e.what());
        return 2;
    }
    user::Strategies::with(o.strategy, [&]<class S>() { run<S>(o); });
    return 0;
}

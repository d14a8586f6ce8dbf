// SPDX-License-Identifier: MIT
// bench_model_parameter: what one of the mock's unmeasured physical parameters does to the
// hill-crossing experiment. The README's tables "The gripper takes time" (gripper_jaw_speed)
// and "A swarm-bot drives slower" (connected_drive_efficiency) are its output.
//
//   bench_model_parameter --parameter NAME [--values LIST] [--flat-trials N] [--hill-trials N]
//                         [--seed S] [--jobs N]
//
// For each value: preemptive against independent on flat ground (medians of the successful
// trials, and how much slower preemptive is), and the success of basic, preemptive and
// coordination on the 30 deg hill met straight on and at angle 60. Trial i has seed S + i, as in
// hill_crossing (default S = 1, the default matrix's seeds), so the default value's figures are
// hill_crossing's; another S gives seeds the matrix does not use.
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <optional>
#include <string>
#include <thread>
#include <vector>

#include "swarmbot/experiment/experiment.hpp"
#include "bench_model_parameter_options.hpp"

namespace {

namespace ex = swarmbot::experiment;
namespace mock = swarmbot::mock;

using bench_model_parameter::Parameter;

struct Cell {
    ex::StrategyId strategy;
    ex::Scenario scenario;
    std::size_t trials;
};

ex::CellSummary run_cell(const Cell& cell, const Parameter& p, double value, std::uint64_t seed, std::size_t jobs) {
    const auto specs = ex::build_trials({cell.strategy}, {cell.scenario}, cell.trials, seed);
    const ex::WorldAdjustment set = [&p, value](mock::WorldParams& w) { w.sbot.*p.field = value; };
    const auto records = ex::run_trials_with(specs, jobs, [&](const ex::TrialSpec& spec, std::size_t) {
        return ex::run_trial(spec, nullptr, swarmbot::Parameters{}, nullptr, set);
    });
    return ex::summarise_cell(cell.strategy, cell.scenario, records);
}

}  // namespace

int main(int argc, char** argv) {
    const bench_model_parameter::ParseResult p = bench_model_parameter::parse_options(argc, argv);
    if (const auto status = swarmbot::programs::exit_before_work("bench_model_parameter", p)) return *status;
    const auto& [parameter, values, flat_trials, hill_trials, seed, jobs] = *p.options;

    const ex::Scenario flat{0.0, 0.0, 3, ex::default_time_limit_s, 0.0};
    const ex::Scenario straight{30.0, 0.0, 3, ex::default_time_limit_s, 0.0};
    const ex::Scenario oblique{30.0, 60.0, 3, ex::default_time_limit_s, 0.0};
    for (const double v : values) {
        const ex::CellSummary pre = run_cell({ex::StrategyId::preemptive, flat, flat_trials}, *parameter, v, seed, jobs);
        const ex::CellSummary ind = run_cell({ex::StrategyId::independent, flat, flat_trials}, *parameter, v, seed, jobs);
        std::printf("%s=%g flat(%zu): preemptive_median_s=%.2f independent_median_s=%.2f slower=%.1f%%", parameter->name, v,
                    flat_trials, pre.median_time_s.value_or(NAN), ind.median_time_s.value_or(NAN),
                    100.0 * (pre.median_time_s.value_or(NAN) / ind.median_time_s.value_or(NAN) - 1.0));
        std::printf(" hill30(%zu):", hill_trials);
        for (const ex::StrategyId s : {ex::StrategyId::basic, ex::StrategyId::preemptive, ex::StrategyId::coordination}) {
            const ex::CellSummary a0 = run_cell({s, straight, hill_trials}, *parameter, v, seed, jobs);
            const ex::CellSummary a60 = run_cell({s, oblique, hill_trials}, *parameter, v, seed, jobs);
            std::printf(" %s=%.1f/%.1f%%", ex::strategy_name(s), 100.0 * a0.success_rate, 100.0 * a60.success_rate);
        }
        std::printf("\n");
        std::fflush(stdout);
    }
    return 0;
}

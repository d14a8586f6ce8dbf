// SPDX-License-Identifier: MIT
#include "checked_run.hpp"

#include <chrono>

#include "ordered_runs.hpp"

namespace swarmbot::fault_sweep {

namespace {
double seconds_since(std::chrono::steady_clock::time_point t0) {
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}
}  // namespace

InvariantCounts CheckedRun::total() const {
    InvariantCounts sum;
    for (const InvariantCounts& c : invariants) sum.add(c);
    return sum;
}

void run_checked_in_order(std::size_t count, const std::function<ex::TrialSpec(std::size_t)>& spec, std::size_t jobs,
                          RefusedWorlds refused, const std::function<bool(std::size_t, CheckedTrial&&)>& sink) {
    programs::run_in_order<CheckedTrial>(
        count, jobs,
        [&spec, refused](std::size_t i) {
            const auto t0 = std::chrono::steady_clock::now();
            const ex::TrialSpec s = spec(i);
            InvariantChecker checker(s, refused);
            CheckedTrial t;
            t.record = ex::run_trial(s, nullptr, Parameters{}, &checker);
            t.invariants = checker.finish(t.record);
            t.wall_s = seconds_since(t0);
            return t;
        },
        sink);
}

CheckedRun run_checked(const std::vector<ex::TrialSpec>& specs, std::size_t jobs, RefusedWorlds refused,
                       const std::function<void(std::size_t, std::size_t)>& progress) {
    CheckedRun run;
    const auto start = std::chrono::steady_clock::now();
    run_checked_in_order(
        specs.size(), [&specs](std::size_t i) { return specs[i]; }, jobs, refused,
        [&](std::size_t i, CheckedTrial&& t) {
            run.records.push_back(t.record);
            run.invariants.push_back(std::move(t.invariants));
            run.trial_wall_s.push_back(t.wall_s);
            if (progress) progress(i + 1, specs.size());
            return true;
        });
    run.wall_s = seconds_since(start);
    return run;
}

}  // namespace swarmbot::fault_sweep

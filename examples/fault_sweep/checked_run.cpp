#include "checked_run.hpp"

#include <chrono>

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

CheckedRun run_checked(const std::vector<ex::TrialSpec>& specs, std::size_t jobs, RefusedWorlds refused,
                       const std::function<void(std::size_t, std::size_t)>& progress) {
    CheckedRun run;
    run.invariants.resize(specs.size());
    run.trial_wall_s.resize(specs.size());
    const auto start = std::chrono::steady_clock::now();
    // Each index is written by the one worker that runs it, so no locking is needed.
    run.records = ex::run_trials_with(
        specs, jobs,
        [&run, refused](const ex::TrialSpec& spec, std::size_t i) {
            const auto t0 = std::chrono::steady_clock::now();
            InvariantChecker checker(spec, refused);
            const ex::TrialRecord rec = ex::run_trial(spec, nullptr, Parameters{}, &checker);
            run.invariants[i] = checker.finish(rec);
            run.trial_wall_s[i] = seconds_since(t0);
            return rec;
        },
        progress);
    run.wall_s = seconds_since(start);
    return run;
}

}  // namespace swarmbot::fault_sweep

#pragma once
// Trials run in parallel (the experiment's runner), each watched by its own InvariantChecker:
// what both the sweep and the soak run.

#include <cstddef>
#include <functional>
#include <vector>

#include "invariants.hpp"

namespace swarmbot::fault_sweep {

struct CheckedRun {
    std::vector<ex::TrialRecord> records;      // in the order of the specs
    std::vector<InvariantCounts> invariants;   // per trial, same order
    std::vector<double> trial_wall_s;          // per trial: wall time (varies run to run; not in any record)
    double wall_s = 0.0;                       // the whole run
    InvariantCounts total() const;
};

// `progress(done, total)` as for ex::run_trials (thread-safe; may be empty).
CheckedRun run_checked(const std::vector<ex::TrialSpec>& specs, std::size_t jobs, RefusedWorlds refused,
                       const std::function<void(std::size_t, std::size_t)>& progress = {});

}  // namespace swarmbot::fault_sweep

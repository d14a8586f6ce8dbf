// SPDX-License-Identifier: MIT
#pragma once
// Trials run in parallel, each watched by its own InvariantChecker: what both the sweep and the
// soak run. They are handed over in order as they end (programs::run_in_order), so a run
// streams its records instead of holding them.

#include <cstddef>
#include <functional>
#include <vector>

#include "invariants.hpp"

namespace swarmbot::fault_sweep {

// One trial as it ended, with its invariant counts.
struct CheckedTrial {
    ex::TrialRecord record;
    InvariantCounts invariants;
    double wall_s = 0.0;  // wall time (varies run to run; not in any record)
};

// Runs spec(0) ... spec(count - 1) on `jobs` threads and hands each to sink(i, trial) in index
// order on the calling thread; memory does not grow with `count`. sink returns false to stop
// the run early.
void run_checked_in_order(std::size_t count, const std::function<ex::TrialSpec(std::size_t)>& spec, std::size_t jobs,
                          RefusedWorlds refused, const std::function<bool(std::size_t, CheckedTrial&&)>& sink);

// Every trial held, for tests and small runs.
struct CheckedRun {
    std::vector<ex::TrialRecord> records;      // in the order of the specs
    std::vector<InvariantCounts> invariants;   // per trial, same order
    std::vector<double> trial_wall_s;          // per trial: wall time
    double wall_s = 0.0;                       // the whole run
    InvariantCounts total() const;
};

// `progress(done, total)` is called on the calling thread after each trial; it may be empty.
CheckedRun run_checked(const std::vector<ex::TrialSpec>& specs, std::size_t jobs, RefusedWorlds refused,
                       const std::function<void(std::size_t, std::size_t)>& progress = {});

}  // namespace swarmbot::fault_sweep

// SPDX-License-Identifier: MIT
#pragma once
// The soak: many trials of random scenarios, to show that no scenario the experiment accepts
// makes a trial crash, hang or produce a NaN, and to count each way a trial ends.
//
// Trial k of a soak with seed S draws its scenario from its own generator (seeded from S and k)
// and runs with trial seed S + k, so a soak is reproducible and any single trial can be rerun.
// Draws: strategy uniform over the four; 1-8 s-bots; flat ground with probability 1/5, else a
// slope uniform in (0, 60) deg; hill angle uniform in [-85, 85] deg; noise level uniform in
// [0, 1]; and, each with probability 1/4, an explicit fault at a level uniform up to the
// sweep's highest (camera misses 30 %, accelerometer 5 deg, proximity 10 %, gripper 20 %);
// with probability 1/8 one random s-bot frozen. Default time limit (600 s).
// A drawn scenario whose world the mock refuses to build ends as "invalid" before any tick: it
// is counted and listed (RefusedWorlds::counted), not taken for a crash.

#include <array>
#include <optional>
#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include "checked_run.hpp"
#include "report_json.hpp"

namespace swarmbot::fault_sweep {

inline constexpr std::size_t default_soak_trials = 10000;

struct SoakConfig {
    std::size_t trials = default_soak_trials;
    std::uint64_t seed = 1;
    std::size_t jobs = 1;  // reported only: results do not depend on it
};

ex::TrialSpec soak_trial(std::uint64_t seed, std::size_t k);
std::vector<ex::TrialSpec> soak_trials(const SoakConfig& cfg);

// How trials ended: success, or the failure reason.
struct OutcomeCounts {
    std::size_t trials = 0, success = 0, toppled = 0, timeout = 0, invalid = 0;
    void add(const ex::TrialRecord& r);
};

// The soak's counts, fed its trials in order as they end (nothing per trial is held but the
// slowest trial and the first refused worlds, which the table shows).
struct SoakTally {
    OutcomeCounts all{};
    std::array<OutcomeCounts, 4> by_strategy{};  // indexed by StrategyId
    std::uint64_t ticks = 0;
    double max_trial_wall_s = 0.0;
    std::optional<ex::TrialRecord> slowest;       // the trial that took max_trial_wall_s
    std::vector<ex::TrialRecord> first_refused;   // up to 5 worlds the mock refused
    InvariantCounts invariants{};
    void add(const CheckedTrial& t);
};

// `wall_s`: the whole run's wall time.
std::string soak_table(const SoakConfig& cfg, const SoakTally& tally, double wall_s);
// The soak's --json document is {"config", "trials", "outcomes", "by_strategy", "timing",
// "invariants"}: soak_head() gives its config, soak_tail() the members after the trials.
json soak_head(const SoakConfig& cfg);
json soak_tail(const SoakConfig& cfg, const SoakTally& tally, double wall_s);

}  // namespace swarmbot::fault_sweep

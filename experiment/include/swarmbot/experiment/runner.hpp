// SPDX-License-Identifier: MIT
#pragma once
// Trial lists, shards and parallel execution. Trial i of a cell (strategy x scenario) in a run
// with seed S has trial seed S + i, so every strategy meets the same starting configurations
// and results do not depend on --jobs or --shard.

#include <atomic>
#include <cstddef>
#include <functional>
#include <thread>
#include <vector>

#include "swarmbot/experiment/trial.hpp"

namespace swarmbot::experiment {

// Controllers outermost, then strategies, then scenarios.
inline std::vector<TrialSpec> build_trials(const std::vector<ControllerSpec>& controllers, const std::vector<StrategyId>& strategies,
                                           const std::vector<Scenario>& scenarios, std::size_t trials_per_cell,
                                           std::uint64_t seed) {
    std::vector<TrialSpec> out;
    out.reserve(controllers.size() * strategies.size() * scenarios.size() * trials_per_cell);
    for (const ControllerSpec& ctl : controllers) {
        for (StrategyId s : strategies) {
            for (const Scenario& sc : scenarios) {
                for (std::size_t i = 0; i < trials_per_cell; ++i) out.push_back(TrialSpec{s, sc, seed + i, ctl});
            }
        }
    }
    return out;
}
// The refined controller's trials.
inline std::vector<TrialSpec> build_trials(const std::vector<StrategyId>& strategies, const std::vector<Scenario>& scenarios,
                                           std::size_t trials_per_cell, std::uint64_t seed) {
    return build_trials({ControllerSpec{}}, strategies, scenarios, trials_per_cell, seed);
}

// Shard k (1-based) of n: every n-th trial starting at k - 1, so shards are disjoint, cover
// the list, and each mixes strategies and scenarios (balanced work).
inline std::vector<TrialSpec> shard(const std::vector<TrialSpec>& all, std::size_t k, std::size_t n) {
    std::vector<TrialSpec> out;
    for (std::size_t i = k - 1; i < all.size(); i += n) out.push_back(all[i]);
    return out;
}

// Run every trial on `jobs` threads with `run(spec, index)` (which must be thread-safe for
// distinct indices, e.g. run_trial with a per-index observer); records come back in the order
// of `specs`. `progress(done, total)` is called from the calling thread's loop and worker
// threads alike (it must be thread-safe) after each trial; it may be empty.
inline std::vector<TrialRecord> run_trials_with(const std::vector<TrialSpec>& specs, std::size_t jobs,
                                                const std::function<TrialRecord(const TrialSpec&, std::size_t)>& run,
                                                const std::function<void(std::size_t, std::size_t)>& progress = {}) {
    std::vector<TrialRecord> records(specs.size());
    std::atomic<std::size_t> next{0}, done{0};
    auto worker = [&] {
        for (std::size_t i = next++; i < specs.size(); i = next++) {
            records[i] = run(specs[i], i);
            const std::size_t d = ++done;
            if (progress) progress(d, specs.size());
        }
    };
    if (jobs < 1) jobs = 1;
    std::vector<std::thread> threads;
    for (std::size_t j = 1; j < jobs && j < specs.size(); ++j) threads.emplace_back(worker);
    worker();
    for (auto& t : threads) t.join();
    return records;
}

// run_trials_with run_trial: the experiment's trials as they are.
inline std::vector<TrialRecord> run_trials(const std::vector<TrialSpec>& specs, std::size_t jobs,
                                           const std::function<void(std::size_t, std::size_t)>& progress = {}) {
    return run_trials_with(
        specs, jobs, [](const TrialSpec& spec, std::size_t) { return run_trial(spec); }, progress);
}

}  // namespace swarmbot::experiment

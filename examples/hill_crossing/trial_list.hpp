// SPDX-License-Identifier: MIT
#pragma once
// A run's trials by index, computed rather than listed: RunConfig::trials() builds the whole
// list, which for --trials 1000000 over 16 cells is 16 million specs held for nothing.

#include <cstddef>

#include "run_config.hpp"
#include "run_budget.hpp"

namespace swarmbot::hill_crossing {

class TrialList {
public:
    explicit TrialList(const RunConfig& config);
    // How many trials this process runs (its shard's).
    std::size_t size() const { return size_; }
    // The j-th of them: RunConfig::trials()[j], without the list.
    ex::TrialSpec spec(std::size_t j) const;
    // The position of the j-th in the unsharded list (RunConfig::all_trials()).
    std::size_t position(std::size_t j) const { return config_.shard_k - 1 + j * config_.shard_n; }
    // Trials, and s-bots x time limit summed over them, for the budget.
    programs::RunSize run_size() const;

private:
    RunConfig config_;
    std::size_t total_ = 0, size_ = 0;
};

}  // namespace swarmbot::hill_crossing

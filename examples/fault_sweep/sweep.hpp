// SPDX-License-Identifier: MIT
#pragma once
// The fault sweep: strategies x fault cells x trials on the steep oblique scenario, and its
// summary rows. Trial i of every cell uses seed S + i, so every strategy and every fault meets
// the same starting configurations (paired comparisons) and results do not depend on --jobs.

#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include "cells.hpp"
#include "checked_run.hpp"
#include "summary_tally.hpp"
#include "swarmbot/experiment/wilson_interval.hpp"

namespace swarmbot::fault_sweep {

// 200, not the minimum of 50: at 50 trials the 95% interval of a cell near 80% spans
// about 22 points (65-87% for 39 of 50), so the default run could not tell the 80% goal met or
// missed; at 200 it spans about 11. The whole default sweep (4,400 trials) takes about 8 s on 2
// cores.
inline constexpr std::size_t default_trials_per_cell = 200;

struct SweepConfig {
    std::vector<ex::StrategyId> strategies{ex::StrategyId::basic, ex::StrategyId::coordination};
    std::size_t trials_per_cell = default_trials_per_cell;
    std::uint64_t seed = 1;
    std::size_t robots = 3;  // s-bots per trial (--robots)
};

// The cells' scenarios for `robots` s-bots, in order.
std::vector<ex::Scenario> scenarios_of(const std::vector<FaultCell>& cells, std::size_t robots);

// In the order strategy, cell, trial index: the list, its length, and its i-th trial computed
// without it (`scenarios` being the cells' cell_scenario()).
std::vector<ex::TrialSpec> sweep_trials(const SweepConfig& cfg, const std::vector<FaultCell>& cells);
std::size_t sweep_trial_count(const SweepConfig& cfg, const std::vector<FaultCell>& cells);
ex::TrialSpec sweep_trial(const SweepConfig& cfg, const std::vector<ex::Scenario>& scenarios, std::size_t i);

using ex::Interval;
using ex::wilson_interval;

struct CellRow {
    ex::StrategyId strategy = ex::StrategyId::basic;
    std::string cell;
    bool goal = false;
    ex::CellSummary summary{};
    Interval success_ci{};
    double timeout_rate = 0.0;
    double change_vs_baseline = 0.0;  // success rate minus that of the same strategy's "none" cell
    std::uint64_t invariant_violations = 0;
};

// The rows of a sweep, fed its trials in the order of sweep_trials as they end: one row per
// strategy and cell, in that order, from counts (nothing per trial is held).
class SweepTally {
public:
    SweepTally(const SweepConfig& cfg, const std::vector<FaultCell>& cells);
    // Trial i of sweep_trials.
    void add(std::size_t i, const CheckedTrial& t);
    std::vector<CellRow> rows() const;
    const InvariantCounts& total() const { return total_; }

private:
    struct Row {
        hill_crossing::SummaryTally summary;
        std::size_t timeouts = 0;
        std::uint64_t violations = 0;
    };
    SweepConfig cfg_;
    std::vector<FaultCell> cells_;
    std::vector<Row> rows_;  // strategy-major, as sweep_trials
    InvariantCounts total_{};
};

// The goal row (coordination, goal cell), if the sweep ran coordination.
const CellRow* goal_row(const std::vector<CellRow>& rows);

}  // namespace swarmbot::fault_sweep

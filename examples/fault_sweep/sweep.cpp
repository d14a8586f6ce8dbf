// SPDX-License-Identifier: MIT
#include "sweep.hpp"

#include <algorithm>
#include <cmath>

namespace swarmbot::fault_sweep {

std::vector<ex::Scenario> scenarios_of(const std::vector<FaultCell>& cells, std::size_t robots) {
    std::vector<ex::Scenario> scenarios;
    for (const FaultCell& c : cells) scenarios.push_back(cell_scenario(c, robots));
    return scenarios;
}

std::vector<ex::TrialSpec> sweep_trials(const SweepConfig& cfg, const std::vector<FaultCell>& cells) {
    return ex::build_trials(cfg.strategies, scenarios_of(cells, cfg.robots), cfg.trials_per_cell, cfg.seed);
}

std::size_t sweep_trial_count(const SweepConfig& cfg, const std::vector<FaultCell>& cells) {
    return cfg.strategies.size() * cells.size() * cfg.trials_per_cell;
}

ex::TrialSpec sweep_trial(const SweepConfig& cfg, const std::vector<ex::Scenario>& scenarios, std::size_t i) {
    const std::size_t cell = i / cfg.trials_per_cell;
    return ex::TrialSpec{cfg.strategies[cell / scenarios.size()], scenarios[cell % scenarios.size()],
                         cfg.seed + static_cast<std::uint64_t>(i % cfg.trials_per_cell)};
}

SweepTally::SweepTally(const SweepConfig& cfg, const std::vector<FaultCell>& cells)
    : cfg_(cfg), cells_(cells), rows_(cfg.strategies.size() * cells.size()) {}

void SweepTally::add(std::size_t i, const CheckedTrial& t) {
    Row& row = rows_[i / cfg_.trials_per_cell];
    row.summary.add(t.record);
    row.timeouts += t.record.failure == ex::Failure::timeout ? 1 : 0;
    row.violations += t.invariants.violations();
    total_.add(t.invariants);
}

std::vector<CellRow> SweepTally::rows() const {
    std::vector<CellRow> out;
    double baseline = 0.0;
    for (std::size_t k = 0; k < rows_.size(); ++k) {
        const FaultCell& cell = cells_[k % cells_.size()];
        CellRow row;
        row.strategy = cfg_.strategies[k / cells_.size()];
        row.cell = cell.name;
        row.goal = cell.goal;
        const std::vector<ex::CellSummary> s = rows_[k].summary.cells();
        if (s.empty()) {  // a run stopped before this row's first trial
            row.summary.strategy = row.strategy;
            row.summary.scenario = cell_scenario(cell, cfg_.robots);
        } else {
            row.summary = s.front();
        }
        row.success_ci = wilson_interval(row.summary.successes, row.summary.trials);
        row.invariant_violations = rows_[k].violations;
        if (row.summary.trials > 0)
            row.timeout_rate = static_cast<double>(rows_[k].timeouts) / static_cast<double>(row.summary.trials);
        if (k % cells_.size() == 0) baseline = row.summary.success_rate;  // first cell: "none"
        row.change_vs_baseline = row.summary.success_rate - baseline;
        out.push_back(row);
    }
    return out;
}

const CellRow* goal_row(const std::vector<CellRow>& rows) {
    for (const CellRow& r : rows)
        if (r.goal && r.strategy == goal_strategy) return &r;
    return nullptr;
}

}  // namespace swarmbot::fault_sweep

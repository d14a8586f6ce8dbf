#include "sweep.hpp"

#include <algorithm>
#include <cmath>

namespace swarmbot::fault_sweep {

std::vector<ex::TrialSpec> sweep_trials(const SweepConfig& cfg, const std::vector<FaultCell>& cells) {
    std::vector<ex::Scenario> scenarios;
    for (const FaultCell& c : cells) scenarios.push_back(cell_scenario(c));
    return ex::build_trials(cfg.strategies, scenarios, cfg.trials_per_cell, cfg.seed);
}

Interval wilson_interval(std::size_t successes, std::size_t trials) {
    if (trials == 0) return {0.0, 1.0};
    constexpr double z = 1.959963984540054;
    const double n = static_cast<double>(trials);
    const double p = static_cast<double>(successes) / n;
    const double denom = 1.0 + z * z / n;
    const double centre = (p + z * z / (2.0 * n)) / denom;
    const double half = z * std::sqrt(p * (1.0 - p) / n + z * z / (4.0 * n * n)) / denom;
    // The bounds are exactly 0 and 1 at 0 and n successes; rounding would leave a few ulps.
    return {successes == 0 ? 0.0 : std::max(0.0, centre - half), successes == trials ? 1.0 : std::min(1.0, centre + half)};
}

std::vector<CellRow> sweep_rows(const SweepConfig& cfg, const std::vector<FaultCell>& cells, const CheckedRun& run) {
    std::vector<CellRow> rows;
    for (ex::StrategyId s : cfg.strategies) {
        double baseline = 0.0;
        for (const FaultCell& cell : cells) {
            const ex::Scenario sc = cell_scenario(cell);
            CellRow row;
            row.strategy = s;
            row.cell = cell.name;
            row.goal = cell.goal;
            row.summary = ex::summarise_cell(s, sc, run.records);
            row.success_ci = wilson_interval(row.summary.successes, row.summary.trials);
            std::size_t timeouts = 0;
            for (std::size_t i = 0; i < run.records.size(); ++i) {
                const ex::TrialRecord& r = run.records[i];
                if (r.strategy != s || !(r.scenario == sc)) continue;
                timeouts += r.failure == ex::Failure::timeout ? 1 : 0;
                row.invariant_violations += run.invariants[i].violations();
            }
            if (row.summary.trials > 0)
                row.timeout_rate = static_cast<double>(timeouts) / static_cast<double>(row.summary.trials);
            if (rows.empty() || rows.back().strategy != s) baseline = row.summary.success_rate;  // first cell: "none"
            row.change_vs_baseline = row.summary.success_rate - baseline;
            rows.push_back(row);
        }
    }
    return rows;
}

const CellRow* goal_row(const std::vector<CellRow>& rows) {
    for (const CellRow& r : rows)
        if (r.goal && r.strategy == goal_strategy) return &r;
    return nullptr;
}

}  // namespace swarmbot::fault_sweep

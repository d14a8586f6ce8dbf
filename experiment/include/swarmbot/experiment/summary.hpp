// SPDX-License-Identifier: MIT
#pragma once
// Aggregation of trial records into the study's comparison table.

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <optional>
#include <vector>

#include "swarmbot/experiment/trial.hpp"

namespace swarmbot::experiment {

struct CellSummary {
    Family controller = Family::refined;
    Refinements refinements = Refinements::all();  // those that ran
    StrategyId strategy = StrategyId::basic;
    Scenario scenario{};
    std::size_t trials = 0;
    std::size_t successes = 0;
    double success_rate = 0.0;
    std::optional<double> median_time_s;  // of successful trials
    std::optional<double> q1_time_s, q3_time_s;
    double toppled_rate = 0.0;    // trials that ended with an s-bot toppled
    double assembly_rate = 0.0;   // trials in which a swarm-bot formed
    double mean_retreat_cycles = 0.0;
};

// Quantile q of sorted values by linear interpolation between order statistics.
inline double quantile(const std::vector<double>& sorted, double q) {
    if (sorted.empty()) return 0.0;
    const double pos = q * static_cast<double>(sorted.size() - 1);
    const auto lo = static_cast<std::size_t>(std::floor(pos));
    const std::size_t hi = std::min(lo + 1, sorted.size() - 1);
    return sorted[lo] + (pos - static_cast<double>(lo)) * (sorted[hi] - sorted[lo]);
}

// A record belongs to a cell: same controller family and refinements, strategy and scenario.
inline bool in_cell(const TrialRecord& r, Family f, Refinements on, StrategyId s, const Scenario& sc) {
    return r.controller == f && r.refinements == on && r.strategy == s && r.scenario == sc;
}

inline CellSummary summarise_cell(Family f, Refinements on, StrategyId s, const Scenario& sc,
                                  const std::vector<TrialRecord>& records) {
    CellSummary c;
    c.controller = f;
    c.refinements = on;
    c.strategy = s;
    c.scenario = sc;
    std::vector<double> times;
    std::size_t toppled = 0, assembled = 0;
    double cycles = 0;
    for (const TrialRecord& r : records) {
        if (!in_cell(r, f, on, s, sc)) continue;
        ++c.trials;
        if (r.success) {
            ++c.successes;
            times.push_back(*r.completion_time_s);
        }
        toppled += r.failure == Failure::toppled;
        assembled += r.assembled;
        cycles += r.retreat_cycles;
    }
    if (c.trials == 0) return c;
    const double n = static_cast<double>(c.trials);
    c.success_rate = static_cast<double>(c.successes) / n;
    c.toppled_rate = static_cast<double>(toppled) / n;
    c.assembly_rate = static_cast<double>(assembled) / n;
    c.mean_retreat_cycles = cycles / n;
    if (!times.empty()) {
        std::sort(times.begin(), times.end());
        c.median_time_s = quantile(times, 0.5);
        c.q1_time_s = quantile(times, 0.25);
        c.q3_time_s = quantile(times, 0.75);
    }
    return c;
}

// The cell of controller `ctl` (its refinements as they run for s).
inline CellSummary summarise_cell(const ControllerSpec& ctl, StrategyId s, const Scenario& sc,
                                  const std::vector<TrialRecord>& records) {
    return summarise_cell(ctl.family, ctl.effective(s), s, sc, records);
}
// The refined controller's cell, every refinement on.
inline CellSummary summarise_cell(StrategyId s, const Scenario& sc, const std::vector<TrialRecord>& records) {
    return summarise_cell(ControllerSpec{}, s, sc, records);
}

// One summary per (controller, strategy, scenario) cell, in order of first appearance.
inline std::vector<CellSummary> summarise(const std::vector<TrialRecord>& records) {
    std::vector<CellSummary> out;
    for (const TrialRecord& r : records) {
        const bool known = std::any_of(out.begin(), out.end(), [&](const CellSummary& c) {
            return in_cell(r, c.controller, c.refinements, c.strategy, c.scenario);
        });
        if (!known) out.push_back(summarise_cell(r.controller, r.refinements, r.strategy, r.scenario, records));
    }
    return out;
}

}  // namespace swarmbot::experiment

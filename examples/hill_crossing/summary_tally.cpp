// SPDX-License-Identifier: MIT
#include "summary_tally.hpp"

#include <cmath>

namespace swarmbot::hill_crossing {

namespace {

// The k-th smallest (from 0) of the values counted in `times`.
double order_statistic(const std::map<double, std::size_t>& times, std::size_t k) {
    for (const auto& [t, n] : times) {
        if (k < n) return t;
        k -= n;
    }
    return 0.0;
}

// ex::quantile over the sorted values `times` counts, with the same arithmetic.
double quantile_of(const std::map<double, std::size_t>& times, std::size_t count, double q) {
    const double pos = q * static_cast<double>(count - 1);
    const auto lo = static_cast<std::size_t>(std::floor(pos));
    const std::size_t hi = lo + 1 < count ? lo + 1 : count - 1;
    const double a = order_statistic(times, lo), b = order_statistic(times, hi);
    return a + (pos - static_cast<double>(lo)) * (b - a);
}

}  // namespace

void SummaryTally::add(const ex::TrialRecord& r) {
    ++trials_;
    auto same = [&](const Cell& c) {
        return c.controller == r.controller && c.refinements == r.refinements && c.strategy == r.strategy &&
               c.scenario == r.scenario;
    };
    if (cells_.empty() || !same(cells_[last_])) {
        last_ = 0;
        while (last_ < cells_.size() && !same(cells_[last_])) ++last_;
        if (last_ == cells_.size()) {
            cells_.emplace_back();
            cells_.back().controller = r.controller;
            cells_.back().refinements = r.refinements;
            cells_.back().strategy = r.strategy;
            cells_.back().scenario = r.scenario;
        }
    }
    Cell& c = cells_[last_];
    ++c.trials;
    if (r.success) {
        ++c.successes;
        ++c.times[*r.completion_time_s];
    }
    c.toppled += r.failure == ex::Failure::toppled;
    c.assembled += r.assembled;
    c.cycles += r.retreat_cycles;
}

ex::CellSummary SummaryTally::summary_of(const Cell& c) {
    ex::CellSummary s;
    s.controller = c.controller;
    s.refinements = c.refinements;
    s.strategy = c.strategy;
    s.scenario = c.scenario;
    s.trials = c.trials;
    s.successes = c.successes;
    const double n = static_cast<double>(c.trials);
    s.success_rate = static_cast<double>(c.successes) / n;
    s.toppled_rate = static_cast<double>(c.toppled) / n;
    s.assembly_rate = static_cast<double>(c.assembled) / n;
    s.mean_retreat_cycles = c.cycles / n;
    if (c.successes > 0) {
        s.median_time_s = quantile_of(c.times, c.successes, 0.5);
        s.q1_time_s = quantile_of(c.times, c.successes, 0.25);
        s.q3_time_s = quantile_of(c.times, c.successes, 0.75);
    }
    return s;
}

std::vector<ex::CellSummary> SummaryTally::cells() const {
    std::vector<ex::CellSummary> out;
    out.reserve(cells_.size());
    for (const Cell& c : cells_) out.push_back(summary_of(c));
    return out;
}

}  // namespace swarmbot::hill_crossing

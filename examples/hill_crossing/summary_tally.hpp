// SPDX-License-Identifier: MIT
#pragma once
// ex::summarise fed one record at a time, for runs and merges that stream their trials: the
// same cells with the same figures, bit for bit, without holding the records. A cell keeps its
// counts and its distinct completion times with how often each occurred; times are whole
// ticks within the time limit, so that map is bounded by the limit, not by the trials.

#include <cstddef>
#include <map>
#include <vector>

#include "run_config.hpp"
#include "swarmbot/experiment/summary.hpp"

namespace swarmbot::hill_crossing {

class SummaryTally {
public:
    void add(const ex::TrialRecord& r);
    // ex::summarise(records added, in the order added).
    std::vector<ex::CellSummary> cells() const;
    std::size_t trials() const { return trials_; }

private:
    struct Cell {
        Family controller = Family::refined;
        Refinements refinements = Refinements::all();
        ex::StrategyId strategy = ex::StrategyId::basic;
        ex::Scenario scenario{};
        std::size_t trials = 0, successes = 0, toppled = 0, assembled = 0;
        double cycles = 0.0;
        std::map<double, std::size_t> times;  // completion time of the successes -> how many
    };
    static ex::CellSummary summary_of(const Cell& c);

    std::vector<Cell> cells_;  // in order of first appearance
    std::size_t last_ = 0;     // the cell of the previous record: runs come cell by cell
    std::size_t trials_ = 0;
};

}  // namespace swarmbot::hill_crossing

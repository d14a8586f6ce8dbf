// SPDX-License-Identifier: MIT
#include "summary_table.hpp"
#include "printable.hpp"

#include <cstdio>

#include "text_table.hpp"

namespace swarmbot::hill_crossing {

namespace {

std::string percent(double rate) { return programs::formatted("%.0f%%", 100.0 * rate); }

// The success rate's 95% Wilson interval, in percent to 0.1.
std::string interval(const ex::CellSummary& c) {
    const ex::Interval ci = ex::wilson_interval(c.successes, c.trials);
    char buf[32];
    std::snprintf(buf, sizeof buf, "[%.1f, %.1f]", 100.0 * ci.low, 100.0 * ci.high);
    return buf;
}

std::string times(const ex::CellSummary& c) {
    if (!c.median_time_s) return "-";
    char buf[64];
    std::snprintf(buf, sizeof buf, "%.1f [%.1f, %.1f]", *c.median_time_s, *c.q1_time_s, *c.q3_time_s);
    return buf;
}

}  // namespace

std::string summary_table(const std::vector<ex::CellSummary>& cells) {
    const TableRow head = {"controller", "strategy", "scenario", "trials", "success", "95% CI", "median [IQR] time (s)",
                           "toppled", "assembled", "retreat cycles"};
    std::vector<TableRow> rows;
    for (const ex::CellSummary& c : cells) {
        std::string cycles = "-";
        if (c.strategy == ex::StrategyId::coordination) {
            char buf[16];
            std::snprintf(buf, sizeof buf, "%.1f", c.mean_retreat_cycles);
            cycles = buf;
        }
        rows.push_back({controller_label(c.controller, c.refinements, c.strategy), ex::strategy_name(c.strategy),
                        scenario_label(c.scenario), std::to_string(c.trials), percent(c.success_rate), interval(c), times(c),
                        percent(c.toppled_rate), percent(c.assembly_rate), cycles});
    }
    return text_table(head, rows);
}

}  // namespace swarmbot::hill_crossing

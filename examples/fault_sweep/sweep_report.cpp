// SPDX-License-Identifier: MIT
#include "sweep_report.hpp"

#include <cstdio>

#include "printable.hpp"
#include "swarmbot/experiment/json_record.hpp"

namespace swarmbot::fault_sweep {

namespace {

using programs::formatted;

std::string percent(double rate) { return formatted("%5.1f%%", 100.0 * rate); }

json optional_number(const std::optional<double>& v) { return v ? json(*v) : json(nullptr); }

}  // namespace

std::string sweep_table(const SweepConfig& cfg, const std::vector<CellRow>& rows, const InvariantCounts& total) {
    const ex::Scenario sc = steep_oblique();
    std::string out = formatted("fault_sweep: %g deg hill met at %g deg, %zu s-bots, %zu trials per cell, seed %llu\n",
                                sc.hill_slope_deg, sc.hill_angle_deg, sc.robots, cfg.trials_per_cell,
                                static_cast<unsigned long long>(cfg.seed));
    out += formatted("%-13s %-24s %7s %13s %8s %8s %8s %9s %10s\n", "strategy", "cell", "success", "95% CI", "vs none",
                     "toppled", "timeout", "median s", "invariant");
    for (const CellRow& r : rows) {
        const std::string ci = formatted("[%3.0f%%, %3.0f%%]", 100.0 * r.success_ci.low, 100.0 * r.success_ci.high);
        const std::string median = r.summary.median_time_s ? formatted("%9.1f", *r.summary.median_time_s) : "        -";
        out += formatted("%-13s %-24s %7s %13s %+7.1f%% %8s %8s %9s %10s\n", ex::strategy_name(r.strategy),
                         r.cell.c_str(), percent(r.summary.success_rate).c_str(), ci.c_str(),
                         100.0 * r.change_vs_baseline, percent(r.summary.toppled_rate).c_str(),
                         percent(r.timeout_rate).c_str(), median.c_str(),
                         r.invariant_violations == 0 ? "ok" : formatted("%llu BAD", static_cast<unsigned long long>(
                                                                                 r.invariant_violations))
                                                              .c_str());
    }
    if (const CellRow* g = goal_row(rows)) {
        const bool met = g->summary.success_rate >= goal_success_rate;
        out += formatted("goal: %s >= %.0f%% success with %s: measured %.1f%% (95%% CI %.0f-%.0f%%): %s\n",
                         ex::strategy_name(g->strategy), 100.0 * goal_success_rate, g->cell.c_str(),
                         100.0 * g->summary.success_rate, 100.0 * g->success_ci.low, 100.0 * g->success_ci.high,
                         met ? "met" : "NOT met");
    } else {
        out += "goal: not evaluated (coordination was not run)\n";
    }
    out += formatted("invariants: %llu robot-ticks of %llu trials checked, %llu violations",
                     static_cast<unsigned long long>(total.robot_ticks), static_cast<unsigned long long>(total.trials),
                     static_cast<unsigned long long>(total.violations()));
    out += total.violations() == 0 ? std::string("\n") : "; first: " + total.first_violation + "\n";
    return out;
}

json sweep_head(const SweepConfig& cfg, const std::vector<FaultCell>& cells) {
    json strategies = json::array();
    for (ex::StrategyId s : cfg.strategies) strategies.push_back(ex::strategy_name(s));
    json doc;
    doc["config"] = json{{"program", "fault_sweep"},
                         {"scenario", ex::scenario_to_json(steep_oblique())},
                         {"strategies", strategies},
                         {"trials_per_cell", cfg.trials_per_cell},
                         {"seed", cfg.seed}};
    json jcells = json::array();
    for (const FaultCell& c : cells) jcells.push_back(json{{"name", c.name}, {"goal", c.goal}, {"faults", faults_json(c.faults)}});
    doc["cells"] = jcells;
    return doc;
}

json sweep_trial_json(const CheckedTrial& t, const FaultCell& cell) {
    json j = trial_json(t.record, t.invariants);
    j["cell"] = cell.name;
    return j;
}

json sweep_tail(const std::vector<CellRow>& rows, const InvariantCounts& total) {
    json doc;
    json summary = json::array();
    for (const CellRow& r : rows) {
        summary.push_back(json{{"strategy", ex::strategy_name(r.strategy)},
                               {"cell", r.cell},
                               {"trials", r.summary.trials},
                               {"successes", r.summary.successes},
                               {"success_rate", r.summary.success_rate},
                               {"success_ci95", json::array({r.success_ci.low, r.success_ci.high})},
                               {"success_change_vs_none", r.change_vs_baseline},
                               {"toppled_rate", r.summary.toppled_rate},
                               {"timeout_rate", r.timeout_rate},
                               {"assembly_rate", r.summary.assembly_rate},
                               {"median_time_s", optional_number(r.summary.median_time_s)},
                               {"q1_time_s", optional_number(r.summary.q1_time_s)},
                               {"q3_time_s", optional_number(r.summary.q3_time_s)},
                               {"invariant_violations", r.invariant_violations}});
    }
    doc["summary"] = summary;
    if (const CellRow* g = goal_row(rows)) {
        doc["goal"] = json{{"strategy", ex::strategy_name(g->strategy)},
                           {"cell", g->cell},
                           {"required_success_rate", goal_success_rate},
                           {"success_rate", g->summary.success_rate},
                           {"met", g->summary.success_rate >= goal_success_rate}};
    } else {
        doc["goal"] = nullptr;
    }
    doc["invariants"] = invariants_json(total);
    return doc;
}

}  // namespace swarmbot::fault_sweep

// SPDX-License-Identifier: MIT
#include "ablate.hpp"

#include <algorithm>
#include <cstdio>

#include "output_files.hpp"
#include "run_budget.hpp"
#include "progress.hpp"
#include "text_table.hpp"

namespace swarmbot::hill_crossing {

namespace {

// The arms of one cell: [refined, study, then per refinement: refined without it, study with it].
struct CellPlan {
    ex::StrategyId strategy;
    ex::Scenario scenario;
    std::vector<Refinement> refinements;  // those measured in this cell
    std::size_t first_trial;               // index of its first record
};

std::vector<ex::ControllerSpec> arms_of(const CellPlan& p) {
    std::vector<ex::ControllerSpec> arms{ex::ControllerSpec::refined(), ex::ControllerSpec::study()};
    for (Refinement r : p.refinements) {
        arms.push_back(ex::ControllerSpec::refined(Refinements::all().without(r)));
        arms.push_back(ex::ControllerSpec::refined(Refinements::of(r)));
    }
    return arms;
}

ArmResult arm_result(const std::vector<ex::TrialRecord>& records, std::size_t first, std::size_t n) {
    ArmResult a;
    std::vector<double> times;
    for (std::size_t i = first; i < first + n; ++i) {
        ++a.trials;
        if (records[i].success) {
            ++a.successes;
            times.push_back(*records[i].completion_time_s);
        }
    }
    if (!times.empty()) {
        std::sort(times.begin(), times.end());
        a.median_time_s = ex::quantile(times, 0.5);
    }
    return a;
}

// with: the arm that has the refinement; without: the one that has not.
Comparison compare(const std::vector<ex::TrialRecord>& records, std::size_t with, std::size_t without, std::size_t n,
                   bool base_has_it) {
    Comparison c;
    c.base = arm_result(records, base_has_it ? with : without, n);
    c.changed = arm_result(records, base_has_it ? without : with, n);
    for (std::size_t i = 0; i < n; ++i) {
        const bool a = records[with + i].success, b = records[without + i].success;
        c.won += a && !b;
        c.lost += !a && b;
    }
    return c;
}

std::string percent(const ArmResult& a) {
    char buf[16];
    std::snprintf(buf, sizeof buf, "%.1f%%", a.trials == 0 ? 0.0 : 100.0 * static_cast<double>(a.successes) / static_cast<double>(a.trials));
    return buf;
}

// The median time the refinement changes (with minus without), "-" when either has none.
std::optional<double> median_change(const Comparison& c, bool base_has_it) {
    const ArmResult& with = base_has_it ? c.base : c.changed;
    const ArmResult& without = base_has_it ? c.changed : c.base;
    if (!with.median_time_s || !without.median_time_s) return std::nullopt;
    return *with.median_time_s - *without.median_time_s;
}

std::string signed_seconds(const std::optional<double>& v) {
    if (!v) return "-";
    char buf[24];
    std::snprintf(buf, sizeof buf, "%+.1f s", *v);
    return buf;
}

json arm_json(const ArmResult& a) {
    return json{{"trials", a.trials}, {"successes", a.successes},
                {"median_time_s", a.median_time_s ? json(*a.median_time_s) : json(nullptr)}};
}

json comparison_json(const Comparison& c, bool base_has_it, const char* base, const char* changed) {
    const auto change = median_change(c, base_has_it);
    return json{{base, arm_json(c.base)}, {changed, arm_json(c.changed)}, {"won", c.won}, {"lost", c.lost},
                {"median_change_s", change ? json(*change) : json(nullptr)}};
}

}  // namespace

std::vector<AblationRow> run_ablation(const Cli& cli) {
    const RunConfig& cfg = cli.config;
    std::vector<CellPlan> plans;
    std::vector<ex::TrialSpec> specs;
    for (ex::StrategyId s : cfg.strategies) {
        for (const ex::Scenario& sc : cfg.scenarios) {
            CellPlan p{s, sc, {}, specs.size()};
            for (const RefinementInfo& info : refinement_table) {
                if (cli.ablated.has(info.id) && ex::applicable_refinements(s).has(info.id)) p.refinements.push_back(info.id);
            }
            if (p.refinements.empty()) continue;
            for (const ex::ControllerSpec& arm : arms_of(p)) {
                for (std::size_t i = 0; i < cfg.trials_per_cell; ++i) specs.push_back(ex::TrialSpec{s, sc, cfg.seed + i, arm});
            }
            plans.push_back(p);
        }
    }
    programs::ProgressBar bar(programs::ProgressBar::stderr_is_terminal());
    const std::vector<ex::TrialRecord> records = ex::run_trials_with(
        specs, cli.jobs, [&](const ex::TrialSpec& spec, std::size_t) { return ex::run_trial(spec, nullptr, cfg.settings); },
        [&bar](std::size_t done, std::size_t total) { bar.update(done, total); });
    bar.finish();

    const std::size_t n = cfg.trials_per_cell;
    std::vector<AblationRow> rows;
    for (const CellPlan& p : plans) {
        const std::size_t refined = p.first_trial, study = p.first_trial + n;
        for (std::size_t k = 0; k < p.refinements.size(); ++k) {
            const std::size_t without = p.first_trial + (2 + 2 * k) * n, with_only = without + n;
            AblationRow row{p.refinements[k], p.strategy, p.scenario, {}, {}};
            row.refined = compare(records, refined, without, n, true);
            row.study = compare(records, with_only, study, n, false);
            rows.push_back(row);
        }
    }
    return rows;
}

std::string ablation_table(const std::vector<AblationRow>& rows) {
    const TableRow head = {"refinement", "strategy", "scenario", "refined", "without", "won/lost", "median", "study",
                           "with it", "won/lost", "median"};
    std::vector<TableRow> out;
    for (const AblationRow& r : rows) {
        out.push_back({refinement_name(r.refinement), ex::strategy_name(r.strategy), scenario_label(r.scenario),
                       percent(r.refined.base), percent(r.refined.changed),
                       std::to_string(r.refined.won) + "/" + std::to_string(r.refined.lost),
                       signed_seconds(median_change(r.refined, true)), percent(r.study.base), percent(r.study.changed),
                       std::to_string(r.study.won) + "/" + std::to_string(r.study.lost),
                       signed_seconds(median_change(r.study, false))});
    }
    return text_table(head, out) +
           "refined / without: the refined controller, and without the refinement; study / with it: the study's\n"
           "controller, and with only the refinement. won/lost: paired trials (same seed) that succeed only with\n"
           "the refinement / only without it. median: the median completion time with it minus without it.\n";
}

json ablation_document(const Cli& cli, const std::vector<AblationRow>& rows) {
    json config = config_to_json(cli.config);
    config["program"] = "hill_crossing ablate";
    config.erase("controllers");
    json list = json::array();
    for (const AblationRow& r : rows) {
        json j = {{"refinement", refinement_name(r.refinement)}, {"strategy", ex::strategy_name(r.strategy)}};
        j.update(ex::scenario_to_json(r.scenario));
        j["refined"] = comparison_json(r.refined, true, "refined", "without");
        j["study"] = comparison_json(r.study, false, "study", "with");
        list.push_back(std::move(j));
    }
    return json{{"config", config}, {"rows", list}};
}

namespace {
// An ablation's size for the budget: per cell, two baselines and two arms per refinement.
programs::RunSize ablation_size(const Cli& cli) {
    programs::RunSize size;
    const RunConfig& cfg = cli.config;
    for (ex::StrategyId s : cfg.strategies) {
        const std::size_t measured = (cli.ablated & ex::applicable_refinements(s)).size();
        if (measured == 0) continue;
        for (const ex::Scenario& sc : cfg.scenarios) {
            const double trials = static_cast<double>((2 + 2 * measured) * cfg.trials_per_cell);
            size.trials += static_cast<std::uint64_t>(trials);
            size.robot_seconds += trials * static_cast<double>(sc.robots) * sc.time_limit_s;
        }
    }
    return size;
}
}  // namespace

int ablate_command(const Cli& cli) {
    if (auto e = programs::confirm_budget(ablation_size(cli), cli.jobs, cli.yes, "hill_crossing")) {
        error_line(*e);
        return exit_bad_input;
    }
    const std::vector<AblationRow> rows = run_ablation(cli);
    print_stdout(ablation_table(rows));
    if (!cli.outputs.json) return exit_ok;
    return write_outputs({{"--json", {*cli.outputs.json, ablation_document(cli, rows).dump(1) + "\n"}}}) ? exit_ok
                                                                                                         : exit_failure;
}

}  // namespace swarmbot::hill_crossing

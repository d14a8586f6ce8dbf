// SPDX-License-Identifier: MIT
#include "sweep.hpp"
#include "printable.hpp"

#include <cstdio>

#include "json_io.hpp"
#include "output_files.hpp"
#include "progress.hpp"
#include "run_budget.hpp"
#include "trial_list.hpp"
#include "swarmbot/experiment/parameter_settings.hpp"
#include "text_table.hpp"

namespace swarmbot::hill_crossing {

namespace {

std::string percent(double rate) { return programs::formatted("%.1f%%", 100.0 * rate); }

std::string seconds(const std::optional<double>& v) {
    if (!v) return "-";
    char buf[24];
    std::snprintf(buf, sizeof buf, "%.1f", *v);
    return buf;
}

}  // namespace

int sweep_command(const Cli& cli) {
    programs::RunSize size = TrialList(cli.config).run_size();
    size.trials *= cli.sweep_values.size();
    size.robot_seconds *= static_cast<double>(cli.sweep_values.size());
    if (auto e = programs::confirm_budget(size, cli.jobs, cli.yes, "hill_crossing")) {
        error_line(*e);
        return exit_bad_input;
    }
    const ex::SettingRef ref = ex::find_setting(cli.sweep_parameter);
    std::vector<TableRow> rows;
    json values = json::array();
    for (const std::string& value : cli.sweep_values) {
        RunConfig cfg = cli.config;
        ex::set_parameter(cfg.settings, ref, value);  // checked by parse_cli
        programs::ProgressBar bar(programs::ProgressBar::stderr_is_terminal());
        const std::vector<ex::TrialRecord> records = ex::run_trials_with(
            cfg.all_trials(), cli.jobs,
            [&](const ex::TrialSpec& spec, std::size_t) { return ex::run_trial(spec, nullptr, cfg.settings); },
            [&bar](std::size_t done, std::size_t total) { bar.update(done, total); });
        bar.finish();
        const std::vector<ex::CellSummary> cells = ex::summarise(records);
        for (const ex::CellSummary& c : cells) {
            rows.push_back({value, controller_label(c.controller, c.refinements, c.strategy), ex::strategy_name(c.strategy),
                            scenario_label(c.scenario), std::to_string(c.trials), percent(c.success_rate),
                            seconds(c.median_time_s), percent(c.toppled_rate)});
        }
        values.push_back(json{{"value", ref.get(cfg.settings)}, {"summary", summary_to_json(cells)}});
    }
    const TableRow head = {std::string(ref.name()) + (std::string(ref.unit()).empty() ? "" : " (" + std::string(ref.unit()) + ")"),
                           "controller", "strategy", "scenario", "trials", "success", "median time (s)", "toppled"};
    print_stdout(text_table(head, rows));
    if (!cli.outputs.json) return exit_ok;
    json config = config_to_json(cli.config);
    config["program"] = "hill_crossing sweep";
    config["sweep"] = ref.name();
    return write_outputs({{"--json", {*cli.outputs.json, json{{"config", config}, {"values", values}}.dump(1) + "\n"}}})
               ? exit_ok
               : exit_failure;
}

}  // namespace swarmbot::hill_crossing

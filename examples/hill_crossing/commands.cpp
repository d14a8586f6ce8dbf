// SPDX-License-Identifier: MIT
#include "commands.hpp"

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "atomic_output.hpp"
#include "csv.hpp"
#include "fsm_print.hpp"
#include "json_io.hpp"
#include "lists.hpp"
#include "merge.hpp"
#include "ordered_runs.hpp"
#include "printable.hpp"
#include "progress.hpp"
#include "replay_html.hpp"
#include "run_budget.hpp"
#include "summary_table.hpp"
#include "summary_tally.hpp"
#include "svg_report.hpp"
#include "trial_list.hpp"

namespace swarmbot::hill_crossing {

namespace {

using programs::AtomicOutput;

// An output written as the trials end (--json, --csv): its temporary exists from the start.
struct Streamed {
    const char* flag;
    std::unique_ptr<AtomicOutput> file;  // null when not asked for
    explicit operator bool() const { return file != nullptr; }
};

std::optional<std::string> open_streamed(Streamed& s, const char* flag, const std::optional<std::string>& path) {
    s.flag = flag;
    if (!path) return std::nullopt;
    s.file = std::make_unique<AtomicOutput>(*path);
    if (auto e = s.file->open()) return std::string(flag) + ": " + *e;
    return std::nullopt;
}

// The error of an output whose writing failed (and so was abandoned), or nullopt.
std::optional<std::string> write_failure(const Streamed& s) {
    if (!s || !s.file->failed()) return std::nullopt;
    return std::string(s.flag) + ": " + s.file->commit().value_or("write failed");
}

bool commit(const char* flag, AtomicOutput& out) {
    if (auto e = out.commit()) {
        error_line(std::string(flag) + ": " + *e);
        return false;
    }
    return true;
}

bool write_whole(const char* flag, const std::string& path, const std::string& content) {
    return write_outputs({{flag, {path, content}}});
}

// What the run keeps while its trials stream by.
struct RunState {
    Streamed json_out, csv_out;
    std::optional<RunDocumentWriter> writer;
    SummaryTally tally;
    std::vector<ex::TrialRecord> held;  // only for --svg, which draws every trial
    std::optional<std::string> stopped;  // why the run ended early
};

// Takes one record, in the run's order; false stops the run.
bool take(RunState& st, const Cli& cli, ex::TrialRecord&& r) {
    if (r.failure == ex::Failure::invalid) {
        st.stopped = std::string("trial ") + ex::strategy_name(r.strategy) + " seed " + std::to_string(r.seed) +
                     " is invalid: " + (r.error != nullptr ? r.error : "?");
        return false;
    }
    st.tally.add(r);
    if (st.writer) st.writer->trial(trial_to_json(r));
    if (st.csv_out) st.csv_out.file->write(csv_row(r));
    for (const Streamed* s : {&st.json_out, &st.csv_out}) {
        if ((st.stopped = write_failure(*s))) return false;
    }
    if (cli.outputs.svg) st.held.push_back(r);
    return true;
}

}  // namespace

int run_command(const Cli& cli) {
    const RunConfig& cfg = cli.config;
    const TrialList list(cfg);
    if (cli.outputs.replay && list.size() == 0) {
        error_line("--replay: shard " + std::to_string(cfg.shard_k) + "/" + std::to_string(cfg.shard_n) +
                   " holds no trial to replay; expected a shard with at least one trial");
        return exit_bad_input;
    }
    programs::RunSize size = list.run_size();
    if (cli.outputs.svg) size.held_bytes = static_cast<double>(list.size()) * sizeof(ex::TrialRecord);
    if (auto e = programs::confirm_budget(size, cli.jobs, cli.yes, "hill_crossing")) {
        error_line(*e);
        return exit_bad_input;
    }

    RunState st;
    for (auto e : {open_streamed(st.json_out, "--json", cli.outputs.json), open_streamed(st.csv_out, "--csv", cli.outputs.csv)}) {
        if (e) {
            error_line(*e);
            return exit_failure;
        }
    }
    if (st.json_out) {
        st.writer.emplace([&st](std::string_view text) { st.json_out.file->write(text); });
        st.writer->begin(config_to_json(cfg));
    }
    if (st.csv_out) st.csv_out.file->write(csv_header());

    programs::ProgressBar bar(programs::ProgressBar::stderr_is_terminal());
    programs::run_in_order<ex::TrialRecord>(
        list.size(), cli.jobs, [&list, &cfg](std::size_t j) { return ex::run_trial(list.spec(j), nullptr, cfg.settings); },
        [&](std::size_t j, ex::TrialRecord&& r) {
            bar.update(j + 1, list.size());
            return take(st, cli, std::move(r));
        });
    bar.finish();
    if (st.stopped) {
        error_line(*st.stopped);
        return exit_failure;  // the streamed outputs' temporaries are removed, their targets untouched
    }

    const std::vector<ex::CellSummary> cells = st.tally.cells();
    if (cfg.sharded())
        std::printf("shard %zu/%zu: %zu of %zu trials\n", cfg.shard_k, cfg.shard_n, list.size(),
                    cfg.controllers.size() * cfg.strategies.size() * cfg.scenarios.size() * cfg.trials_per_cell);
    std::fputs(summary_table(cells).c_str(), stdout);

    bool ok = true;
    if (st.json_out) {
        st.writer->end(summary_to_json(cells));
        ok = commit("--json", *st.json_out.file) && ok;
    }
    if (st.csv_out) ok = commit("--csv", *st.csv_out.file) && ok;
    if (cli.outputs.svg) ok = write_whole("--svg", *cli.outputs.svg, svg_report(cfg, st.held)) && ok;
    if (cli.outputs.replay) {
        // Run the first trial again, recording it: trials are deterministic, so it is the same run.
        const ex::TrialSpec first = list.spec(0);
        ex::ReplayLog log;
        const ex::TrialRecord again = ex::run_trial(first, &log, cfg.settings);
        ok = write_whole("--replay", *cli.outputs.replay, replay_html(first, again, log)) && ok;
    }
    return ok ? exit_ok : exit_failure;
}

int merge_command(const Cli& cli) {
    std::vector<std::unique_ptr<std::filebuf>> files;
    std::vector<MergeInput> inputs;
    for (const std::string& name : cli.merge_inputs) {
        auto file = std::make_unique<std::filebuf>();
        errno = 0;
        if (file->open(name, std::ios::in | std::ios::binary) == nullptr) {
            error_line("merge: cannot read " + programs::quoted(name) + " (" +
                       (errno != 0 ? std::strerror(errno) : "cannot open") + "); expected --json files of one run");
            return exit_bad_input;
        }
        inputs.push_back(MergeInput{name, file.get()});
        files.push_back(std::move(file));
    }
    AtomicOutput out(cli.merge_output);
    if (auto e = out.open()) {
        error_line("--json: " + *e);
        return exit_failure;
    }
    const MergeResult m = merge_streams(inputs, [&out](std::string_view text) { out.write(text); });
    if (!m.ok) {
        error_line(m.error);
        return exit_bad_input;  // the output's temporary is removed, its target untouched
    }
    if (m.trials_present < m.trials_expected)
        std::fprintf(stderr, "hill_crossing: merge: %zu of the run's %zu trials present (shards missing?)\n",
                     m.trials_present, m.trials_expected);
    std::fputs(summary_table(m.summary).c_str(), stdout);
    return commit("--json", out) ? exit_ok : exit_failure;
}

int print_fsm_command(const Cli& cli) {
    print_stdout(fsm_diagram(cli.fsm_family, cli.fsm_strategy, cli.fsm_format));
    return exit_ok;  // main checks that stdout took it
}

int list_command(const Cli& cli) {
    print_stdout(cli.mode == Mode::list_refinements ? refinement_listing(cli.list_format) : parameter_listing(cli.list_format));
    return exit_ok;  // main checks that stdout took it
}

}  // namespace swarmbot::hill_crossing

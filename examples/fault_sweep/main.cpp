// SPDX-License-Identifier: MIT
// fault_sweep: hill crossing under injected faults (the sweep) and random scenarios (the soak),
// with invariants checked in every trial. A thin shell over the experiment library and the
// pieces in this folder. Trials stream as they end: into the tallies, and with --json into the
// output's temporary file, so memory does not grow with the number of trials.
#include <chrono>
#include <cstdio>
#include <exception>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "atomic_output.hpp"
#include "cli.hpp"
#include "json_io.hpp"
#include "progress.hpp"
#include "run_budget.hpp"
#include "soak.hpp"
#include "standard_output.hpp"
#include "sweep_report.hpp"
#include "temporary_file.hpp"

namespace {

using namespace swarmbot::fault_sweep;
using swarmbot::hill_crossing::JsonObjectWriter;

void error_line(const std::string& message) { std::fprintf(stderr, "fault_sweep: %s\n", message.c_str()); }

// --json, written as the run goes: head members, then the trials, then the tail members.
class JsonOutput {
public:
    // nullopt on success (or when no --json was asked for), else the error.
    std::optional<std::string> open(const std::optional<std::string>& path, const json& head) {
        if (!path) return std::nullopt;
        file_ = std::make_unique<swarmbot::programs::AtomicOutput>(*path);
        if (auto e = file_->open()) return "--json: " + *e;
        writer_.emplace([this](std::string_view t) { file_->write(t); });
        for (const auto& [key, value] : head.items()) writer_->member(key, value);
        writer_->begin_array("trials");
        return std::nullopt;
    }
    // False once writing failed (the run then stops).
    bool trial(const json& t) {
        if (!file_) return true;
        writer_->element(t);
        return !file_->failed();
    }
    // nullopt on success, else the error; the target is then untouched.
    std::optional<std::string> finish(const json& tail) {
        if (!file_) return std::nullopt;
        writer_->end_array();
        for (const auto& [key, value] : tail.items()) writer_->member(key, value);
        writer_->end();
        if (auto e = file_->commit()) return "--json: " + *e;
        return std::nullopt;
    }
    bool enabled() const { return file_ != nullptr; }

private:
    std::unique_ptr<swarmbot::programs::AtomicOutput> file_;
    std::optional<JsonObjectWriter> writer_;
};

// The budget check, the --json output opened: 0 to go on, else the exit status.
int prepare(const Cli& cli, const swarmbot::programs::RunSize& size, JsonOutput& out, const json& head) {
    if (auto e = swarmbot::programs::confirm_budget(size, cli.jobs, cli.yes, "fault_sweep")) {
        error_line(*e);
        return exit_bad_input;
    }
    if (auto e = out.open(cli.json, head)) {
        error_line(*e);
        return exit_output_failed;
    }
    return exit_ok;
}

int finish(const std::string& table, const InvariantCounts& total, JsonOutput& out, const json& tail) {
    std::fputs(table.c_str(), stdout);
    int status = exit_ok;
    if (auto e = out.finish(tail)) {
        error_line(*e);
        status = exit_output_failed;
    }
    return total.violations() > 0 ? exit_invariant_violated : status;
}

double seconds_since(std::chrono::steady_clock::time_point t0) {
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

int sweep(const Cli& cli) {
    const std::vector<FaultCell> cells = fault_cells();
    const std::vector<ex::Scenario> scenarios = scenarios_of(cells, cli.sweep.robots);
    const std::size_t count = sweep_trial_count(cli.sweep, cells);
    const ex::Scenario sc = steep_oblique(cli.sweep.robots);
    const swarmbot::programs::RunSize size{count, static_cast<double>(count) * static_cast<double>(sc.robots) * sc.time_limit_s, 0.0};
    JsonOutput out;
    if (const int status = prepare(cli, size, out, sweep_head(cli.sweep, cells))) return status;

    SweepTally tally(cli.sweep, cells);
    bool written = true;
    swarmbot::programs::ProgressBar bar(swarmbot::programs::ProgressBar::stderr_is_terminal());
    run_checked_in_order(
        count, [&](std::size_t i) { return sweep_trial(cli.sweep, scenarios, i); }, cli.jobs, RefusedWorlds::violation,
        [&](std::size_t i, CheckedTrial&& t) {
            bar.update(i + 1, count);
            tally.add(i, t);
            if (out.enabled()) written = out.trial(sweep_trial_json(t, cells[(i / cli.sweep.trials_per_cell) % cells.size()]));
            return written;
        });
    bar.finish();
    if (!written) {
        error_line(out.finish(json::object()).value_or("--json: write failed"));
        return exit_output_failed;
    }
    const std::vector<CellRow> rows = tally.rows();
    return finish(sweep_table(cli.sweep, rows, tally.total()), tally.total(), out, sweep_tail(rows, tally.total()));
}

int soak(const Cli& cli) {
    // At most 8 s-bots a trial (soak.hpp's draws), each at the default time limit.
    const swarmbot::programs::RunSize size{cli.soak.trials, static_cast<double>(cli.soak.trials) * 8.0 * ex::default_time_limit_s, 0.0};
    JsonOutput out;
    if (const int status = prepare(cli, size, out, json{{"config", soak_head(cli.soak)}})) return status;

    SoakTally tally;
    bool written = true;
    const auto start = std::chrono::steady_clock::now();
    swarmbot::programs::ProgressBar bar(swarmbot::programs::ProgressBar::stderr_is_terminal());
    run_checked_in_order(
        cli.soak.trials, [&](std::size_t k) { return soak_trial(cli.soak.seed, k); }, cli.jobs, RefusedWorlds::counted,
        [&](std::size_t k, CheckedTrial&& t) {
            bar.update(k + 1, cli.soak.trials);
            tally.add(t);
            if (out.enabled()) written = out.trial(trial_json(t.record, t.invariants));
            return written;
        });
    bar.finish();
    if (!written) {
        error_line(out.finish(json::object()).value_or("--json: write failed"));
        return exit_output_failed;
    }
    const double wall_s = seconds_since(start);
    return finish(soak_table(cli.soak, tally, wall_s), tally.invariants, out, soak_tail(cli.soak, tally, wall_s));
}

int dispatch(const Cli& cli) {
    switch (cli.mode) {
        case Mode::help: std::fputs(cli.help.c_str(), stdout); return exit_ok;
        case Mode::sweep: return sweep(cli);
        case Mode::soak: return soak(cli);
    }
    return exit_invariant_violated;
}

}  // namespace

int main(int argc, char** argv) {
    // A run stopped by Ctrl-C leaves neither a partial --json nor its temporary behind.
    swarmbot::programs::remove_temporaries_on_signals();
    try {
        const CliResult parsed = parse_cli(argc, argv);
        if (!parsed.ok()) {
            std::fprintf(stderr, "fault_sweep: %s\n", parsed.error.c_str());
            return exit_bad_input;
        }
        return swarmbot::programs::checked_stdout_status("fault_sweep", dispatch(*parsed.cli), exit_output_failed);
    } catch (const std::exception& e) {
        // Never a crash: whatever escapes (e.g. out of memory) ends the program with one line.
        std::fprintf(stderr, "fault_sweep: %s\n", e.what());
    }
    return exit_invariant_violated;
}

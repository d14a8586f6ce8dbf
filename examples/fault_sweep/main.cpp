// fault_sweep: hill crossing under injected faults (the sweep) and random scenarios (the soak),
// with invariants checked in every trial. A thin shell over the experiment library and the
// pieces in this folder.
#include <cstdio>
#include <exception>
#include <string>
#include <vector>

#include "atomic_file.hpp"
#include "cli.hpp"
#include "progress.hpp"
#include "soak.hpp"
#include "sweep_report.hpp"

namespace {

using namespace swarmbot::fault_sweep;

int write_json(const std::optional<std::string>& path, const json& doc) {
    if (!path) return exit_ok;
    if (auto e = swarmbot::hill_crossing::write_file_atomically(*path, doc.dump(1) + "\n")) {
        std::fprintf(stderr, "fault_sweep: --json: %s\n", e->c_str());
        return exit_output_failed;
    }
    return exit_ok;
}

CheckedRun run_with_progress(const std::vector<ex::TrialSpec>& specs, std::size_t jobs, RefusedWorlds refused) {
    swarmbot::hill_crossing::ProgressBar bar(swarmbot::hill_crossing::ProgressBar::stderr_is_terminal());
    CheckedRun run = run_checked(specs, jobs, refused, [&bar](std::size_t done, std::size_t total) { bar.update(done, total); });
    bar.finish();
    return run;
}

int finish(const std::string& table, const InvariantCounts& total, const std::optional<std::string>& path, const json& doc) {
    std::fputs(table.c_str(), stdout);
    std::fflush(stdout);
    const int written = write_json(path, doc);
    if (total.violations() > 0) return exit_invariant_violated;
    return written;
}

int sweep(const Cli& cli) {
    const std::vector<FaultCell> cells = fault_cells();
    const CheckedRun run = run_with_progress(sweep_trials(cli.sweep, cells), cli.jobs, RefusedWorlds::violation);
    const std::vector<CellRow> rows = sweep_rows(cli.sweep, cells, run);
    const InvariantCounts total = run.total();
    return finish(sweep_table(cli.sweep, rows, total), total, cli.json,
                  cli.json ? sweep_document(cli.sweep, cells, rows, run) : json());
}

int soak(const Cli& cli) {
    const CheckedRun run = run_with_progress(soak_trials(cli.soak), cli.jobs, RefusedWorlds::counted);
    const SoakTally tally = soak_tally(run);
    return finish(soak_table(cli.soak, tally, run), run.total(), cli.json,
                  cli.json ? soak_document(cli.soak, tally, run) : json());
}

}  // namespace

int main(int argc, char** argv) {
    try {
        const CliResult parsed = parse_cli(std::vector<std::string>(argv + 1, argv + argc));
        if (!parsed.ok()) {
            std::fprintf(stderr, "fault_sweep: %s\n", parsed.error.c_str());
            return exit_bad_input;
        }
        const Cli& cli = *parsed.cli;
        switch (cli.mode) {
            case Mode::help: std::fputs(cli.help.c_str(), stdout); return exit_ok;
            case Mode::sweep: return sweep(cli);
            case Mode::soak: return soak(cli);
        }
    } catch (const std::exception& e) {
        // Never a crash: whatever escapes (e.g. out of memory) ends the program with one line.
        std::fprintf(stderr, "fault_sweep: %s\n", e.what());
    }
    return exit_invariant_violated;
}

// SPDX-License-Identifier: MIT
// hill_crossing: the study's comparison of the four strategies crossing a hill, on the mock.
// A thin shell: the experiment's logic is swarmbot::experiment; this file only dispatches.
#include <cstdio>
#include <exception>
#include <string>
#include <vector>

#include "ablate.hpp"
#include "cli.hpp"
#include "commands.hpp"
#include "sweep.hpp"
#include "standard_output.hpp"
#include "temporary_file.hpp"

namespace {

int dispatch(const swarmbot::hill_crossing::Cli& cli) {
    using namespace swarmbot::hill_crossing;
    switch (cli.mode) {
        case Mode::help: std::fputs(cli.help.c_str(), stdout); return exit_ok;
        case Mode::print_fsm: return print_fsm_command(cli);
        case Mode::merge: return merge_command(cli);
        case Mode::run: return run_command(cli);
        case Mode::list_refinements:
        case Mode::list_parameters: return list_command(cli);
        case Mode::ablate: return ablate_command(cli);
        case Mode::sweep: return sweep_command(cli);
    }
    return exit_failure;
}

}  // namespace

int main(int argc, char** argv) {
    using namespace swarmbot::hill_crossing;
    // A run stopped by Ctrl-C leaves neither a partial output nor its temporary behind.
    swarmbot::programs::remove_temporaries_on_signals();
    try {
        const CliResult parsed = parse_cli(argc, argv);
        if (!parsed.ok()) {
            std::fprintf(stderr, "hill_crossing: %s\n", parsed.error.message.c_str());
            return exit_bad_input;
        }
        return swarmbot::programs::checked_stdout_status("hill_crossing", dispatch(*parsed.cli), exit_failure);
    } catch (const std::exception& e) {
        // Never a crash: whatever escapes (e.g. out of memory) ends the program with one line.
        std::fprintf(stderr, "hill_crossing: %s\n", e.what());
        return exit_failure;
    }
}

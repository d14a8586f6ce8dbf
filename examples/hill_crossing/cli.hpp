// SPDX-License-Identifier: MIT
#pragma once
// hill_crossing's command line: parsing and validation of every flag, with no trial run, so
// that bad input is rejected (exit status 2, one line naming the flag and what it accepts)
// before any work or any output file.

#include <cstddef>
#include <optional>
#include <string>
#include <vector>

#include "flag_table.hpp"
#include "run_config.hpp"

namespace swarmbot::hill_crossing {

enum class Mode { run, merge, print_fsm, list_refinements, list_parameters, ablate, sweep, help };
enum class FsmFormat { dot, mermaid };
enum class ListFormat { text, markdown };

// Output files of a run; each, when given, has been checked writable.
struct OutputPaths {
    std::optional<std::string> json, csv, svg, replay;
};

struct Cli {
    Mode mode = Mode::run;
    // Mode::run
    RunConfig config;
    std::size_t jobs = 1;
    OutputPaths outputs;
    bool yes = false;  // --yes: run even beyond the budget (programs::confirm_budget)
    // Mode::merge
    std::vector<std::string> merge_inputs;
    std::string merge_output;
    // Mode::print_fsm
    ex::StrategyId fsm_strategy = ex::StrategyId::basic;
    Family fsm_family = Family::refined;
    FsmFormat fsm_format = FsmFormat::dot;
    // Mode::list_refinements, Mode::list_parameters
    ListFormat list_format = ListFormat::text;
    // Mode::sweep: the parameter and its values (config holds the rest of the run)
    std::string sweep_parameter;
    // Mode::ablate: the refinements it measures
    Refinements ablated = Refinements::all();
    std::vector<std::string> sweep_values;
    // Mode::help: the text to print on stdout.
    std::string help;
};

struct CliError {
    std::string message;  // one line, no trailing newline, e.g. "--trials: 'x' is not ...; expected ..."
};

// Either a parsed command line or the error to print (exit status 2).
struct CliResult {
    std::optional<Cli> cli;
    CliError error;
    bool ok() const { return cli.has_value(); }
};

// Parse the arguments after the program name. Checks output paths for writability (by
// creating and removing a probe file next to each) but writes nothing else.
CliResult parse_cli(const std::vector<std::string>& args);

// parse_cli of main's argv (argv[0] the program); for main and the fuzz target.
CliResult parse_cli(int argc, const char* const* argv);

// The flag table (its rows check each value; --help is its help()).
const programs::Table& cli_table();

}  // namespace swarmbot::hill_crossing

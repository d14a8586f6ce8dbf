// SPDX-License-Identifier: MIT
#pragma once
// fault_sweep's command line, parsed and validated before any trial runs: bad input gets one
// line on stderr naming the argument and what it accepts, and exit status 2.

#include <cstddef>
#include <optional>
#include <string>
#include <vector>

#include "flag_table.hpp"
#include "soak.hpp"
#include "sweep.hpp"

namespace swarmbot::fault_sweep {

enum class Mode { sweep, soak, help };

// Exit statuses.
inline constexpr int exit_ok = 0;
inline constexpr int exit_invariant_violated = 1;
inline constexpr int exit_bad_input = 2;
inline constexpr int exit_output_failed = 3;

struct Cli {
    Mode mode = Mode::sweep;
    SweepConfig sweep{};
    SoakConfig soak{};
    std::size_t jobs = 1;
    std::optional<std::string> json;  // checked writable
    bool yes = false;                 // --yes: run even beyond the budget (programs::confirm_budget)
    std::string help;                 // Mode::help: the text for stdout
};

struct CliResult {
    std::optional<Cli> cli;
    std::string error;  // one line, no newline
    bool ok() const { return cli.has_value(); }
};

// The arguments after the program name. Probes the --json path for writability (creating and
// removing a file next to it) but writes nothing else.
CliResult parse_cli(const std::vector<std::string>& args);
// parse_cli of main's argv (argv[0] the program); for main and the fuzz target.
CliResult parse_cli(int argc, const char* const* argv);

// The flag table (its rows check each value; --help is its help()).
const programs::Table& cli_table();

}  // namespace swarmbot::fault_sweep

// SPDX-License-Identifier: MIT
#pragma once
// evolve_self_assembly's command line, parsed and checked before any evolution or evaluation:
// bad input gets one line naming the argument (exit status 2).

#include <cstddef>
#include <optional>
#include <string>

#include "evolution.hpp"
#include "flag_table.hpp"

namespace swarmbot::evolution {

struct EvolveCli {
    EvolutionOptions options;
    bool evaluating = false;            // --evaluate or --held-out: evaluate, do not evolve
    std::optional<std::string> output;  // --output, checked writable
    std::optional<std::string> evaluate;  // --evaluate FILE, a regular file
    std::size_t held_out = 200;
    std::string weights_name;  // self_assembly_weights or linear_self_assembly_weights (--targets)
};

struct EvolveCliResult {
    std::optional<EvolveCli> cli;  // on success (and not help)
    std::string help;              // --help: print it, exit 0
    std::string error;             // otherwise: print it, exit 2
};

EvolveCliResult parse_cli(int argc, const char* const* argv);

// The flag table (its rows check each value; --help is its help()).
const programs::Table& cli_table();

}  // namespace swarmbot::evolution

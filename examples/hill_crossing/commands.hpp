// SPDX-License-Identifier: MIT
#pragma once
// What hill_crossing does, each returning the process's exit status: run trials (and write the
// outputs asked for), merge shard files, print a state machine, list parameters or refinements
// (ablate.hpp and sweep.hpp hold the other two).

#include "cli.hpp"
#include "output_files.hpp"

namespace swarmbot::hill_crossing {

int run_command(const Cli& cli);
int merge_command(const Cli& cli);
int print_fsm_command(const Cli& cli);
int list_command(const Cli& cli);  // --list-refinements, --list-parameters

}  // namespace swarmbot::hill_crossing

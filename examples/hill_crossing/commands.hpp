#pragma once
// The three things hill_crossing does, each returning the process's exit status:
// run trials (and write the outputs asked for), merge shard files, print a state machine.

#include "cli.hpp"

namespace swarmbot::hill_crossing {

inline constexpr int exit_ok = 0;
inline constexpr int exit_failure = 1;    // an output could not be written, a trial was invalid
inline constexpr int exit_bad_input = 2;  // bad command line or input file

int run_command(const Cli& cli);
int merge_command(const Cli& cli);
int print_fsm_command(const Cli& cli);

}  // namespace swarmbot::hill_crossing

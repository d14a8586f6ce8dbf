// SPDX-License-Identifier: MIT
#pragma once
// A run's cost known from its size alone, and the confirmation a run beyond the budget needs
// before it starts: without it, `--robots 15 --trials 1000000 --time-limit 86400` would set off
// a run of years without a word. docs/outputs.md gives the bound and how its figures were
// measured.

#include <cstddef>
#include <cstdint>
#include <optional>
#include <string>

namespace swarmbot::programs {

struct RunSize {
    std::uint64_t trials = 0;
    // The sum over the trials of s-bots x time limit: the simulated time of the run if every
    // trial lasted until its limit (the most it can cost).
    double robot_seconds = 0.0;
    // Memory that grows with the trials (records a program must hold), in bytes.
    double held_bytes = 0.0;
};

// Runs up to this many robot-seconds start without --yes (about an hour of one core's time).
inline constexpr double budget_robot_seconds = 1e8;
// One core's time per robot-second of simulated time, measured on the mock (15 s-bots, the
// costliest per s-bot; docs/outputs.md).
inline constexpr double cpu_seconds_per_robot_second = 4e-5;
// Memory of a run that holds nothing per trial, and per job (docs/outputs.md).
inline constexpr double base_memory_bytes = 8e6;
inline constexpr double memory_per_job_bytes = 2e5;

// "up to 1.3e+12 robot-seconds of simulated time in 1000000 trials: about 1.6 CPU-years
// (9.8 months on 2 jobs) if every trial runs to its time limit, and about 9 MB of memory".
std::string describe_cost(const RunSize& size, std::size_t jobs);

// nullopt when the run may start: within the budget, `yes` given, or, when stdin is a
// terminal, the user answered y to the question (on stderr) that describes the cost. Else the
// one-line error (exit status 2), naming --yes.
std::optional<std::string> confirm_budget(const RunSize& size, std::size_t jobs, bool yes, const char* program);

}  // namespace swarmbot::programs

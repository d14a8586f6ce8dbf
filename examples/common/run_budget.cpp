// SPDX-License-Identifier: MIT
#include "run_budget.hpp"

#include <unistd.h>

#include <cctype>
#include <cstdio>

#include "printable.hpp"

namespace swarmbot::programs {

namespace {

std::string duration(double s) {
    constexpr double minute = 60, hour = 3600, day = 86400, year = 365.25 * day;
    if (s < minute) return formatted("%.0f s", s);
    if (s < hour) return formatted("%.1f min", s / minute);
    if (s < 2 * day) return formatted("%.1f hours", s / hour);
    if (s < 60 * day) return formatted("%.1f days", s / day);
    if (s < year) return formatted("%.1f months", s / (year / 12));
    return formatted("%.3g years", s / year);
}

bool said_yes(const char* line) {
    std::string word;
    for (const char* p = line; *p != '\0'; ++p)
        if (!std::isspace(static_cast<unsigned char>(*p))) word += static_cast<char>(std::tolower(static_cast<unsigned char>(*p)));
    return word == "y" || word == "yes";
}

}  // namespace

std::string describe_cost(const RunSize& size, std::size_t jobs) {
    const double cpu = size.robot_seconds * cpu_seconds_per_robot_second;
    const double wall = cpu / static_cast<double>(jobs < 1 ? 1 : jobs);
    const double memory = base_memory_bytes + memory_per_job_bytes * static_cast<double>(jobs) + size.held_bytes;
    return formatted("up to %.3g robot-seconds of simulated time in %llu trials: ", size.robot_seconds,
                     static_cast<unsigned long long>(size.trials)) +
           "about " + duration(cpu) + " of CPU time (" + duration(wall) + " on " + std::to_string(jobs) +
           (jobs == 1 ? " job" : " jobs") + ") if every trial runs to its time limit, and about " +
           formatted("%.0f MB", memory / 1e6) + " of memory";
}

std::optional<std::string> confirm_budget(const RunSize& size, std::size_t jobs, bool yes, const char* program) {
    if (yes || size.robot_seconds <= budget_robot_seconds) return std::nullopt;
    const std::string cost = describe_cost(size, jobs);
    if (::isatty(STDIN_FILENO) == 1) {
        std::fprintf(stderr, "%s: this run may take %s. Run it? [y/N] ", program, cost.c_str());
        std::fflush(stderr);
        char line[64] = {};
        if (std::fgets(line, sizeof line, stdin) != nullptr && said_yes(line)) return std::nullopt;
        return std::string("--yes: not confirmed; nothing was run");
    }
    return "--yes: this run may take " + cost + ", beyond the " + formatted("%.0g", budget_robot_seconds) +
           " robot-seconds a run takes without confirmation; expected --yes to run it anyway, or fewer trials, "
           "s-bots or seconds";
}

}  // namespace swarmbot::programs

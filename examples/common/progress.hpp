// SPDX-License-Identifier: MIT
#pragma once
// Progress bar with ETA on stderr, drawn only when stderr is a terminal (so logs and pipes
// never see it). update() is thread-safe: the runner calls it from every worker.

#include <chrono>
#include <cstddef>
#include <mutex>

namespace swarmbot::programs {

class ProgressBar {
public:
    // enabled = false draws nothing; use stderr_is_terminal() for the program's choice.
    explicit ProgressBar(bool enabled);
    void update(std::size_t done, std::size_t total);
    // Clear the bar's line (call before printing anything else to stderr/stdout).
    void finish();

    static bool stderr_is_terminal();

private:
    void draw(std::size_t done, std::size_t total);

    bool enabled_;
    bool drawn_ = false;
    std::mutex mutex_;
    std::chrono::steady_clock::time_point start_, last_draw_;
};

}  // namespace swarmbot::programs

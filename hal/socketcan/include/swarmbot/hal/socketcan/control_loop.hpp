// SPDX-License-Identifier: MIT
#pragma once
// What sbot_firmware's and sbot_board_emulator's 10 Hz loops share: SIGINT and SIGTERM set a
// stop flag (the loop then ends cleanly), and the pacing on a monotonic clock.

#include <cerrno>
#include <csignal>
#include <ctime>

namespace swarmbot::socketcan {

// Route SIGINT and SIGTERM to `handler` (which should only set a volatile sig_atomic_t flag).
inline void on_stop_signals(void (*handler)(int)) {
    struct sigaction sa {};
    sa.sa_handler = handler;
    sigemptyset(&sa.sa_mask);
    sigaction(SIGINT, &sa, nullptr);
    sigaction(SIGTERM, &sa, nullptr);
}

// Advance `next` by one period and sleep until then (absolute time, so the loop does not
// drift), returning early when a signal sets `stop`.
inline void sleep_until_next_period(timespec& next, long period_ns, const volatile std::sig_atomic_t& stop) {
    next.tv_nsec += period_ns;
    while (next.tv_nsec >= 1000000000L) {
        next.tv_nsec -= 1000000000L;
        ++next.tv_sec;
    }
    while (::clock_nanosleep(CLOCK_MONOTONIC, TIMER_ABSTIME, &next, nullptr) == EINTR && !stop) {
    }
}

}  // namespace swarmbot::socketcan

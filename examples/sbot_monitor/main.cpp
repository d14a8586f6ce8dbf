// SPDX-License-Identifier: MIT
// sbot_monitor: listens to each robot's CAN bus and shows a table of what it sees (table.hpp):
// the host's state, the controller's active state and strategy (HOST_STATUS), the LEDs it
// commands, the boards' health, stale devices, malformed frames and the bus load. The boards'
// ages are counted in 100 ms cycles, as the robot's host counts them at 10 Hz; the load over
// each second. SIGINT and SIGTERM end it (the table is printed then, as at --duration's end).
#include <poll.h>
#include <unistd.h>

#include <csignal>
#include <cstdio>
#include <ctime>
#include <vector>

#include "bus_watch.hpp"
#include "options.hpp"
#include "standard_output.hpp"
#include "swarmbot/hal/socketcan/control_loop.hpp"
#include "table.hpp"

namespace {

volatile std::sig_atomic_t stop_requested = 0;
extern "C" void on_signal(int) { stop_requested = 1; }

double monotonic_s() {
    timespec ts{};
    ::clock_gettime(CLOCK_MONOTONIC, &ts);
    return static_cast<double>(ts.tv_sec) + static_cast<double>(ts.tv_nsec) * 1e-9;
}

constexpr double cycle_s = 0.1;   // the boards' ages, in the host's ticks
constexpr double window_s = 1.0;  // bus load window and terminal refresh

void redraw(const std::vector<sbot_monitor::BusWatch>& robots, double elapsed) {
    std::printf("\033[H\033[Jsbot_monitor: %zu robot(s), %.0f s\n%s", robots.size(), elapsed, sbot_monitor::table(robots).c_str());
    std::fflush(stdout);
}

// Waits for frames until `until` (monotonic seconds), feeding every robot.
void listen(std::vector<sbot_monitor::BusWatch>& robots, double until) {
    std::vector<pollfd> fds;
    for (const auto& r : robots) fds.push_back(pollfd{r.down ? -1 : r.socket.fd(), POLLIN, 0});
    for (double now = monotonic_s(); now < until && !stop_requested; now = monotonic_s()) {
        const int wait_ms = static_cast<int>((until - now) * 1000.0) + 1;
        if (::poll(fds.data(), fds.size(), wait_ms) <= 0) continue;
        for (std::size_t k = 0; k < robots.size(); ++k) {
            if (fds[k].revents == 0) continue;
            robots[k].drain();
            if (robots[k].down) fds[k].fd = -1;
        }
    }
}

}  // namespace

int main(int argc, char** argv) {
    const sbot_monitor::ParseResult p = sbot_monitor::parse_options(argc, argv);
    if (!p.help.empty()) {
        std::fputs(p.help.c_str(), stdout);
        return swarmbot::programs::checked_stdout_status("sbot_monitor", 0, 1);
    }
    if (!p.options) {
        std::fprintf(stderr, "sbot_monitor: %s\n", p.error.c_str());
        return 2;
    }
    const sbot_monitor::Options& o = *p.options;
    std::vector<sbot_monitor::BusWatch> robots(o.interfaces.size());
    for (std::size_t k = 0; k < robots.size(); ++k) {
        robots[k].interface = o.interfaces[k];
        const swarmbot::socketcan::CanError e = robots[k].socket.open(o.interfaces[k].c_str());
        if (!e.ok()) {
            std::fprintf(stderr, "sbot_monitor: cannot listen on %s: %s\n", o.interfaces[k].c_str(), swarmbot::socketcan::can_error_name(e.kind));
            return 1;
        }
    }
    swarmbot::socketcan::on_stop_signals(on_signal);
    const bool tty = ::isatty(STDOUT_FILENO) == 1;
    const double start = monotonic_s();
    const double end = o.duration_s > 0.0 ? start + o.duration_s : 0.0;
    double next_cycle = start + cycle_s, window_start = start;
    while (!stop_requested && (end == 0.0 || monotonic_s() < end)) {
        listen(robots, end == 0.0 ? next_cycle : std::min(next_cycle, end));
        const double now = monotonic_s();
        if (now < next_cycle) continue;
        next_cycle += cycle_s;
        for (auto& r : robots) r.boards.advance();
        if (now - window_start >= window_s) {
            for (auto& r : robots) r.end_window(now - window_start);
            window_start = now;
            if (tty) redraw(robots, now - start);
        }
    }
    const double now = monotonic_s();
    if (now - window_start >= 0.5 * window_s || now - start < window_s)  // a short last window: the last whole one stands
        for (auto& r : robots) r.end_window(now - window_start);
    if (tty) redraw(robots, now - start);
    else std::printf("sbot_monitor: %zu robot(s), %.1f s\n%s", robots.size(), now - start, sbot_monitor::table(robots).c_str());
    return swarmbot::programs::checked_stdout_status("sbot_monitor", 0, 1);
}

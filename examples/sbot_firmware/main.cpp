// SPDX-License-Identifier: MIT
// sbot_firmware: the s-bot's main program. SocketCanHAL + Controller<Strategy> in a 10 Hz loop
// on a monotonic clock (or, with --lockstep, paced by the board emulator's ticks). SIGINT and
// SIGTERM end the loop cleanly: the HAL is deactivated, which commands the safe state.
// The controller's RNG is seeded as robot K of a hill_crossing trial with seed S.
//
// --lockstep: the controller ticks only on a whole board tick. While none arrives within
// --lockstep-timeout-ms the controller is paused (never ticked on missing data): HOST_STATUS says
// "waiting" (the boards re-send the tick), and after the stale limit "stalled" with the safe state
// commanded; it resumes when the tick arrives.
#include <csignal>
#include <cstdint>
#include <cstdio>
#include <ctime>
#include <optional>
#include <string>

#include "options.hpp"
#include "swarmbot/controller.hpp"
#include "swarmbot/hal/socketcan/control_loop.hpp"
#include "swarmbot/hal/socketcan/socketcan_hal.hpp"
#include "swarmbot/hal/socketcan/state_report.hpp"
#include "swarmbot/strategies.hpp"

namespace {

using sbot_firmware::Options;

volatile std::sig_atomic_t stop_requested = 0;
extern "C" void on_signal(int) { stop_requested = 1; }

long monotonic_ms() {
    timespec ts{};
    ::clock_gettime(CLOCK_MONOTONIC, &ts);
    return static_cast<long>(ts.tv_sec) * 1000L + ts.tv_nsec / 1000000L;
}

// What the bus brought, at the end.
void print_counters(const swarmbot::socketcan::SocketCanHAL& hal, std::uint64_t pauses) {
    using namespace swarmbot::socketcan;
    const SnapshotAssembler& a = hal.assembler();
    std::string malformed, rejected;
    for (std::size_t k = 0; k < malformed_kind_count; ++k)
        malformed += std::string(k ? ", " : "") + malformed_name(static_cast<Malformed>(k)) + " " + std::to_string(a.malformed().count[k]);
    for (std::size_t k = 0; k < tick_reject_kind_count; ++k)
        rejected += std::string(k ? ", " : "") + tick_reject_name(static_cast<TickReject>(k)) + " " + std::to_string(a.rejected().count[k]);
    std::fprintf(stderr,
                 "sbot_firmware: frames accepted %u; malformed %u (%s); rejected %u (%s); board ticks forged %u, lost %u, "
                 "restarts %u; dropped by the socket %u; answers re-sent %u; pauses %llu\n",
                 a.accepted(), a.malformed().total(), malformed.c_str(), a.rejected().total(), rejected.c_str(), a.ticks().forged,
                 a.ticks().lost, a.ticks().restarts, hal.rx_dropped(), hal.answers_resent(), static_cast<unsigned long long>(pauses));
}

// Lockstep: the boards' next whole tick did not come within the timeout. Tells the boards (waiting,
// then stalled with the safe state) and reports the change once.
struct Pause {
    std::uint64_t timeouts = 0;  // in a row
    std::uint64_t episodes = 0;
    long since_ms = 0;

    void on_timeout(swarmbot::socketcan::SocketCanHAL& hal, const Options& o, std::uint64_t ticks) {
        const std::uint32_t limit = hal.config().assembler.stale_limit_ticks;
        if (timeouts++ == 0) {
            since_ms = monotonic_ms() - o.lockstep_timeout_ms;
            ++episodes;
            std::fprintf(stderr, "sbot_firmware: tick %llu: waiting: no whole board tick after tick %u within %d ms (controller paused; "
                                 "frames dropped by the socket so far: %u)\n",
                         static_cast<unsigned long long>(ticks), static_cast<unsigned>(hal.answered_tick()), o.lockstep_timeout_ms,
                         hal.rx_dropped());
        }
        const bool stalled = timeouts >= limit;
        if (stalled && timeouts == limit)
            std::fprintf(stderr, "sbot_firmware: tick %llu: safe stop: stale_data (no whole board tick for %ld ms: safe state commanded, "
                                 "controller paused)\n",
                         static_cast<unsigned long long>(ticks), monotonic_ms() - since_ms);
        hal.send_pause(stalled);
    }
    void on_tick(std::uint64_t ticks) {
        if (timeouts == 0) return;
        std::fprintf(stderr, "sbot_firmware: tick %llu: resumed after %ld ms paused\n", static_cast<unsigned long long>(ticks),
                     monotonic_ms() - since_ms);
        timeouts = 0;
    }
};

// Reports each change of the active state once, with the HostTick of the first HOST_STATUS that
// carries it (what a bus log shows as ActiveState from that frame on).
template <class Controller>
struct StateLog {
    swarmbot::hsm::StateId last = swarmbot::hsm::no_state;

    void after_tick(const Controller& c, const swarmbot::socketcan::SocketCanHAL& hal, bool lockstep) {
        const swarmbot::hsm::StateId now = c.machine().active();
        if (now == last) return;
        last = now;
        char path[96];
        c.machine().active_path(path, sizeof path);
        const unsigned sent = lockstep ? hal.answered_tick() : static_cast<std::uint16_t>(hal.host_tick() - 1u);
        std::fprintf(stderr, "sbot_firmware: tick %llu: state %s (HostTick %u)\n", static_cast<unsigned long long>(c.ticks()), path, sent);
    }
};

template <class Strategy>
int run(const Options& o) {
    using namespace swarmbot;
    socketcan::SocketCanConfig cfg;
    cfg.lockstep = o.lockstep;
    cfg.lockstep_timeout_ms = o.lockstep_timeout_ms;
    cfg.key = o.key ? &*o.key : nullptr;
    socketcan::SocketCanHAL hal(o.can.c_str(), cfg);
    using Ctl = Controller<Strategy, socketcan::SocketCanHAL>;
    Ctl controller(hal, controller_seed(o.seed, o.robot));
    const socketcan::ControllerReport<Ctl> report(controller);  // HOST_STATUS: active state and strategy
    hal.set_report_source(report.source());
    StateLog<Ctl> state_log;
    const HalStatus started = controller.start();
    if (started.is_fault()) {
        std::fprintf(stderr, "sbot_firmware: cannot start on %s: %s (%s)\n", o.can.c_str(), hal_error_name(started.error),
                     socketcan::can_error_name(hal.last_can_error().kind));
        return 1;
    }
    std::fprintf(stderr, "sbot_firmware: robot %llu, strategy %s, seed %llu, on %s%s%s\n", static_cast<unsigned long long>(o.robot),
                 o.strategy.c_str(), static_cast<unsigned long long>(o.seed), o.can.c_str(), o.lockstep ? " (lockstep)" : "",
                 o.key ? ", authenticated" : "");
    if (o.lockstep) {
        // The first tick waits for the boards: ticking on the silence before the emulator runs
        // would safe-stop the machine and the run would no longer be the in-process one. Until
        // then, announce this host (the emulator starts a trial when every robot did).
        std::fprintf(stderr, "sbot_firmware: waiting for the boards' first tick\n");
        while (!stop_requested && !hal.await_boards(200)) hal.announce();
    }
    timespec next{};
    ::clock_gettime(CLOCK_MONOTONIC, &next);
    HalStatus last = HalStatus::good();
    bool last_safe = false;
    Pause pause;
    while (!stop_requested && (o.ticks == 0 || controller.ticks() < o.ticks)) {
        if (o.lockstep && !hal.await_tick(o.lockstep_timeout_ms)) {
            if (!stop_requested) pause.on_timeout(hal, o, controller.ticks());
            continue;
        }
        pause.on_tick(controller.ticks());
        const HalStatus s = controller.tick();
        state_log.after_tick(controller, hal, o.lockstep);
        // Report changes only: no output in the steady state of the loop.
        if (s.error != last.error || s.health != last.health || controller.safe_stopped() != last_safe) {
            if (s.ok() && !controller.safe_stopped())
                std::fprintf(stderr, "sbot_firmware: tick %llu: running\n", static_cast<unsigned long long>(controller.ticks()));
            else
                std::fprintf(stderr, "sbot_firmware: tick %llu: %s%s (device %s, CAN %s)\n", static_cast<unsigned long long>(controller.ticks()),
                             controller.safe_stopped() ? "safe stop: " : "", hal_error_name(s.error), device_name(s.device),
                             socketcan::can_error_name(hal.last_can_error().kind));
            last = s;
            last_safe = controller.safe_stopped();
        }
        if (!o.lockstep) socketcan::sleep_until_next_period(next, swarmbot::control_period_ns, stop_requested);
    }
    const HalStatus stopped = controller.stop();  // deactivate: the safe state is commanded
    std::fprintf(stderr, "sbot_firmware: stopped after %llu ticks (safe state %s)\n", static_cast<unsigned long long>(controller.ticks()),
                 stopped.ok() ? "commanded" : hal_error_name(stopped.error));
    print_counters(hal, pause.episodes);
    return 0;
}

}  // namespace

int main(int argc, char** argv) {
    const sbot_firmware::ParseResult p = sbot_firmware::parse_options(argc, argv);
    if (const auto status = swarmbot::programs::exit_before_work("sbot_firmware", p)) return *status;
    swarmbot::socketcan::on_stop_signals(on_signal);

    using namespace swarmbot::strategies;
    const Options& o = *p.options;
    if (o.strategy == "independent") return run<Independent>(o);
    if (o.strategy == "basic") return run<Basic>(o);
    if (o.strategy == "preemptive") return run<Preemptive>(o);
    return run<Coordination>(o);
}

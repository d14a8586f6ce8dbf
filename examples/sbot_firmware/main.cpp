// sbot_firmware: the s-bot's main program. SocketCanHAL + Controller<Strategy> in a 10 Hz loop
// on a monotonic clock (or, with --lockstep, paced by the board emulator's ticks). SIGINT and
// SIGTERM end the loop cleanly: the HAL is deactivated, which commands the safe state.
// The controller's RNG is seeded as robot K of a hill_crossing trial with seed S.
#include <csignal>
#include <cstdint>
#include <cstdio>
#include <ctime>
#include <string>

#include <CLI/CLI.hpp>

#include "swarmbot/controller.hpp"
#include "swarmbot/hal/socketcan/control_loop.hpp"
#include "swarmbot/hal/socketcan/socketcan_hal.hpp"
#include "swarmbot/strategies.hpp"

namespace {

volatile std::sig_atomic_t stop_requested = 0;
extern "C" void on_signal(int) { stop_requested = 1; }

struct Options {
    std::string can;
    std::string strategy;
    std::uint64_t seed = 0;
    std::uint64_t robot = 0;
    bool lockstep = false;
    std::uint64_t ticks = 0;  // 0: until a signal
    int lockstep_timeout_ms = 200;
};


template <class Strategy>
int run(const Options& o) {
    using namespace swarmbot;
    socketcan::SocketCanConfig cfg;
    cfg.lockstep = o.lockstep;
    cfg.lockstep_timeout_ms = o.lockstep_timeout_ms;
    socketcan::SocketCanHAL hal(o.can.c_str(), cfg);
    Controller<Strategy, socketcan::SocketCanHAL> controller(hal, controller_seed(o.seed, o.robot));
    const HalStatus started = controller.start();
    if (started.is_fault()) {
        std::fprintf(stderr, "sbot_firmware: cannot start on %s: %s (%s)\n", o.can.c_str(), hal_error_name(started.error),
                     socketcan::can_error_name(hal.last_can_error().kind));
        return 1;
    }
    std::fprintf(stderr, "sbot_firmware: robot %llu, strategy %s, seed %llu, on %s%s\n", static_cast<unsigned long long>(o.robot),
                 o.strategy.c_str(), static_cast<unsigned long long>(o.seed), o.can.c_str(), o.lockstep ? " (lockstep)" : "");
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
    while (!stop_requested && (o.ticks == 0 || controller.ticks() < o.ticks)) {
        const HalStatus s = controller.tick();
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
        if (!o.lockstep) socketcan::sleep_until_next_period(next, 100000000L, stop_requested);
    }
    const HalStatus stopped = controller.stop();  // deactivate: the safe state is commanded
    const auto& m = hal.malformed();
    std::fprintf(stderr, "sbot_firmware: stopped after %llu ticks (safe state %s); malformed frames: %u\n",
                 static_cast<unsigned long long>(controller.ticks()), stopped.ok() ? "commanded" : hal_error_name(stopped.error), m.total());
    return 0;
}

}  // namespace

int main(int argc, char** argv) {
    Options o;
    CLI::App app{"sbot_firmware: the s-bot's controller on its CAN bus (SocketCanHAL + Controller<Strategy>)"};
    app.add_option("--can", o.can, "CAN interface (e.g. can0, vcan0)")->required();
    app.add_option("--strategy", o.strategy, "independent | basic | preemptive | coordination")
        ->required()
        ->check(CLI::IsMember({"independent", "basic", "preemptive", "coordination"}));
    app.add_option("--seed", o.seed, "trial seed (the RNG is seeded as robot K of a hill_crossing trial with this seed)");
    app.add_option("--robot", o.robot, "robot index K in the trial");
    app.add_flag("--lockstep", o.lockstep, "pace the loop by the board emulator's ticks instead of a 10 Hz clock");
    app.add_option("--ticks", o.ticks, "stop after this many ticks (0: run until SIGINT/SIGTERM)");
    app.add_option("--lockstep-timeout-ms", o.lockstep_timeout_ms, "lockstep: longest wait for a tick's frames")->check(CLI::Range(1, 10000));
    try {
        app.parse(argc, argv);
    } catch (const CLI::CallForHelp& e) {
        return app.exit(e);
    } catch (const CLI::ParseError& e) {
        std::fprintf(stderr, "sbot_firmware: %s\n", e.what());
        return 2;
    }
    swarmbot::socketcan::on_stop_signals(on_signal);

    using namespace swarmbot::strategies;
    if (o.strategy == "independent") return run<Independent>(o);
    if (o.strategy == "basic") return run<Basic>(o);
    if (o.strategy == "preemptive") return run<Preemptive>(o);
    return run<Coordination>(o);
}

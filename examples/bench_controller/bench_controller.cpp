// SPDX-License-Identifier: MIT
// bench_controller: cost of one control tick of Controller<Strategy, HAL> over a synthesized
// sensor sequence that walks the strategy through its states, and heap allocations per tick
// (global operator new is replaced in this binary to count them).
#include "options.hpp"

#include <atomic>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <new>
#include <string>
#include <type_traits>

#include "swarmbot/controller.hpp"

namespace {
std::atomic<unsigned long long> allocations{0};
}

void* operator new(std::size_t n) {
    ++allocations;
    if (void* p = std::malloc(n == 0 ? 1 : n)) return p;
    throw std::bad_alloc();
}
void* operator new[](std::size_t n) { return operator new(n); }
void operator delete(void* p) noexcept { std::free(p); }
void operator delete[](void* p) noexcept { std::free(p); }
void operator delete(void* p, std::size_t) noexcept { std::free(p); }
void operator delete[](void* p, std::size_t) noexcept { std::free(p); }

namespace {
using namespace swarmbot;

// bench_controller_observed is this program with an hsm::TransitionLog attached to the machine;
// a separate binary, so that the observed instantiation does not change the inlining of the other.
#ifdef SWARMBOT_BENCH_OBSERVED
using BenchObserver = hsm::TransitionLog<64>;
#else
using BenchObserver = hsm::no_observer;
#endif

// Plays a 60 s cycle of situations that visits every state of every strategy: open ground
// with the light ahead, an obstacle, a steep slope, green s-bots close by (aggregation and
// seeding), red ones close (self-assembly and a grip), quiet (Wait ends), a hill met at an
// angle (connected coordination's retreat and rotation), and the rotation signals.
class SyntheticHal {
public:
    HalStatus configure() { return {}; }
    HalStatus activate() { return {}; }
    HalStatus deactivate() { return {}; }
    HalStatus status() const { return {}; }
    HalStatus write(const ActuatorCommands& c) {
        sink_ += c.left_track_speed + c.right_track_speed + static_cast<float>(c.leds[1]);
        return {};
    }
    HalStatus read(SensorSnapshot& s) {
        s = SensorSnapshot{};
        const unsigned phase = static_cast<unsigned>((tick_ / 10) % 60);  // one phase per second
        const float wobble = 0.3f * std::sin(static_cast<float>(tick_) * 0.05f);
        s.camera.light_bearing = wobble;
        s.turret_angle = 0.1f * wobble;
        if (phase >= 4 && phase < 6) s.proximity[0] = 900;                       // obstacle ahead
        if (phase >= 8 && phase < 10) s.accelerometer = {3.0f, 0.5f, 9.3f};       // steep slope
        if (phase >= 10 && phase < 30) add_blob(s, Colour::green, 0.4f + wobble, 0.07f);  // aggregate, seed
        if (phase >= 22 && phase < 24) add_blob(s, Colour::red, 0.1f, 0.07f);     // self-assemble
        if (phase >= 23 && phase < 24) {
            s.gripper.object_between_jaws = true;
            s.gripper.connected = true;
        }
        if (phase >= 30) add_blob(s, Colour::red, pi - 0.2f, 0.07f);              // a follower behind
        if (phase >= 36 && phase < 40) s.accelerometer = {2.5f, 2.5f, 8.9f};      // a hill met obliquely
        if (phase >= 44 && phase < 48) add_blob(s, Colour::green, 0.3f, 0.07f);   // rotation signal
        if (phase >= 50 && phase < 52) add_blob(s, Colour::blue, 0.1f, 0.07f);    // go
        ++tick_;
        return {};
    }
    float sink() const { return sink_; }

private:
    static void add_blob(SensorSnapshot& s, Colour c, float bearing, float distance) {
        if (s.camera.count < max_blobs) s.camera.blobs[s.camera.count++] = Blob{c, bearing, distance};
    }
    unsigned long long tick_ = 0;
    float sink_ = 0.0f;
};

// Never inlined into main, so that every strategy's loop is compiled alike (the compiler inlined
// some and not others, which moved their counts: docs/performance.md).
template <class S>
[[gnu::noinline]] int run(const char* controller_name, unsigned long long ticks, bool require_zero) {
    SyntheticHal hal;
    Controller<S, SyntheticHal, BenchObserver> controller(hal, 42);
    [[maybe_unused]] BenchObserver observer;
    if constexpr (!std::is_same_v<BenchObserver, hsm::no_observer>) controller.set_observer(&observer);
    controller.start();
    unsigned visited_mask = 0;
    const unsigned long long before = allocations.load();
    const auto t0 = std::chrono::steady_clock::now();
    for (unsigned long long i = 0; i < ticks; ++i) {
        controller.tick();
        visited_mask |= 1u << controller.machine().active();
    }
    const auto t1 = std::chrono::steady_clock::now();
    const unsigned long long allocs = allocations.load() - before;
    const double ns = std::chrono::duration<double, std::nano>(t1 - t0).count() / static_cast<double>(ticks);
    unsigned visited = 0;
    for (unsigned m = visited_mask; m != 0; m &= m - 1) ++visited;
    std::printf("controller=%s strategy=%s ticks=%llu ns_per_tick=%.1f allocations_per_tick=%.6f states_visited=%u sink=%g\n", controller_name, S::name, ticks,
                ns, static_cast<double>(allocs) / static_cast<double>(ticks), visited, static_cast<double>(hal.sink()));
    if (require_zero && allocs != 0) {
        std::fprintf(stderr, "bench_controller: %llu heap allocations in the control loop\n", allocs);
        return 1;
    }
    return 0;
}
}  // namespace

int main(int argc, char** argv) {
    const bench_controller::ParseResult p = bench_controller::parse_options(argc, argv);
    if (const auto status = swarmbot::programs::exit_before_work("bench_controller", p)) return *status;
    const bench_controller::Options& o = *p.options;
    int rc = 2;
    const Family family = o.controller == "study" ? Family::study : Family::refined;
    with_strategy(family, o.strategy.c_str(), [&]<class S>() { rc = run<S>(o.controller.c_str(), o.ticks, o.require_zero); });
    return rc;
}

// SPDX-License-Identifier: MIT
// bench_mock: robot-steps per second of the kinematic mock at constant density.
//
// For each swarm size a square arena is sized for about 4 robots per m^2 and robots are placed
// over the whole arena. Each tick every robot reads its full snapshot (proximity, camera with all
// 8 LEDs lit, accelerometer, gripper), computes a trivial random-walk command and writes it; then
// the world steps. A robot-step is one robot for one 100 ms tick, sensors included.
// Prints one line per size: robots=N robot_steps_per_s=X; with --print-hash also the world's
// trajectory_hash and a checksum of what the robots sensed, so that an optimisation of the mock
// can be checked to leave every trajectory bit-identical (same --robot-steps, same seed).
// Time is the process's CPU time (one thread: the cost on one core, unaffected by other
// processes competing for the machine), measured after a warm-up of a tenth of the ticks.
// CPU time does not hide a physical core that is shared with another tenant's thread (SMT on a
// virtual machine's host): such a core does the same instructions more slowly. --cpu N pins the
// run to one logical CPU so that each CPU of a machine can be measured on its own.

#include <sched.h>

#include <ctime>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <string>
#include <vector>

#include "bench_mock_options.hpp"
#include "swarmbot/hal/mock/mock.hpp"

namespace {

using namespace swarmbot;
using namespace swarmbot::mock;

double cpu_seconds() {
    timespec t{};
    clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &t);
    return static_cast<double>(t.tv_sec) + 1e-9 * static_cast<double>(t.tv_nsec);
}

// Returns robot-steps per second, or a negative value if the world could not be made.
// With `sense`, every blob and proximity reading is folded into sensed_out (off when timing only,
// so the figure measures the same work as without the option).
double run(std::size_t robots, std::uint64_t robot_steps, std::uint64_t seed, bool sense, std::uint64_t& hash_out,
           std::uint64_t& sensed_out) {
    WorldParams p;
    const double side = std::sqrt(static_cast<double>(robots) / 4.0);  // 4 robots per m^2
    p.arena_length = side < 0.8 ? 0.8 : side;
    p.arena_width = p.arena_length;
    p.start_zone = Zone{{0.5 * p.arena_length, 0.5 * p.arena_width}, p.arena_length, p.arena_width};
    p.light = {p.arena_length - 0.05, 0.5 * p.arena_width};
    p.robots = robots;
    p.seed = seed;
    WorldResult r = World::create(p);
    if (!r.ok()) {
        std::fprintf(stderr, "bench_mock: world for %zu robots: %s %s\n", robots, r.error().parameter, r.error().reason);
        return -1.0;
    }
    World w = std::move(r).world();
    for (std::size_t i = 0; i < robots; ++i) {
        w.hal(i).configure();
        w.hal(i).activate();
    }
    Random walk(seed * 7919u + 17u);
    std::vector<ActuatorCommands> cmd(robots);
    for (std::size_t i = 0; i < robots; ++i) cmd[i].leds.fill(static_cast<Colour>(1 + i % 3));
    SensorSnapshot snap;
    const std::uint64_t ticks = robot_steps / robots + 1;
    const std::uint64_t warmup = ticks / 10 + 1;
    double checksum = 0.0;
    std::uint64_t sensed = 0;
    auto tick_all = [&] {
        for (std::size_t i = 0; i < robots; ++i) {
            w.hal(i).read(snap);
            checksum += snap.camera.count + snap.proximity[0];
            for (std::size_t k = 0; sense && k < snap.camera.count; ++k) {
                std::uint32_t b = 0, d = 0;
                std::memcpy(&b, &snap.camera.blobs[k].bearing, sizeof b);
                std::memcpy(&d, &snap.camera.blobs[k].distance, sizeof d);
                sensed = (sensed ^ b ^ (static_cast<std::uint64_t>(d) << 32)) * 0x100000001b3ull;
            }
            if (sense)
                for (std::uint16_t v : snap.proximity) sensed = (sensed ^ v) * 0x100000001b3ull;
            // Random walk: keep going, occasionally pick new track speeds; back off when close.
            if (walk.chance(0.05f) || snap.proximity[0] > 1000) {
                cmd[i].left_track_speed = walk.uniform(-0.15f, 0.15f);
                cmd[i].right_track_speed = walk.uniform(-0.15f, 0.15f);
            }
            w.hal(i).write(cmd[i]);
        }
        w.step();
    };
    for (std::uint64_t t = 0; t < warmup; ++t) tick_all();
    const double t0 = cpu_seconds();
    for (std::uint64_t t = 0; t < ticks; ++t) tick_all();
    const double t1 = cpu_seconds();
    hash_out = w.trajectory_hash();
    sensed_out = sensed ^ static_cast<std::uint64_t>(checksum);
    const double seconds = t1 - t0;
    return static_cast<double>(ticks * robots) / seconds;
}

}  // namespace

int main(int argc, char** argv) {
    const bench_mock::ParseResult p = bench_mock::parse_options(argc, argv);
    if (const auto status = swarmbot::programs::exit_before_work("bench_mock", p)) return *status;
    const auto& [robot_steps, seed, sizes, cpu, print_hash] = *p.options;
    if (cpu) {
        cpu_set_t set;
        CPU_ZERO(&set);
        CPU_SET(*cpu, &set);
        if (sched_setaffinity(0, sizeof set, &set) != 0) {
            std::fprintf(stderr, "bench_mock: --cpu: %d is not a CPU this process may run on (see nproc, taskset -p $$)\n", *cpu);
            return 2;
        }
    }
    for (std::size_t n : sizes) {
        std::uint64_t hash = 0, sensed = 0;
        const double rate = run(n, robot_steps, seed, print_hash, hash, sensed);
        if (rate < 0.0) return 1;
        if (print_hash)
            std::printf("robots=%zu robot_steps_per_s=%.0f trajectory_hash=%016llx sensed=%016llx\n", n, rate,
                        static_cast<unsigned long long>(hash), static_cast<unsigned long long>(sensed));
        else
            std::printf("robots=%zu robot_steps_per_s=%.0f\n", n, rate);
        std::fflush(stdout);
    }
    return 0;
}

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
// --sensing previous_tick runs the two-phase tick (World::each_robot, then World::step) at each
// --threads count and also prints wall-time robot-steps/s and the speed-up over the first count
// and the wall microseconds per robot-step of each phase, sense_us (World::each_robot) and step_us
// (World::step), warm-up included (pinning with --cpu puts every thread on that one CPU: leave it
// out for more than one thread);
// it exits 1 if a thread count changes the trajectory hash or the sensed checksum.
// --construction times World::create instead (CPU time, the least of 3 builds).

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
double wall_seconds() {
    timespec t{};
    clock_gettime(CLOCK_MONOTONIC, &t);
    return static_cast<double>(t.tv_sec) + 1e-9 * static_cast<double>(t.tv_nsec);
}

// The benchmark's world: a square arena at about 4 robots per m^2, robots over all of it.
WorldResult make_world(std::size_t robots, std::uint64_t seed, bool previous_tick) {
    WorldParams p;
    const double side = std::sqrt(static_cast<double>(robots) / 4.0);  // 4 robots per m^2
    p.arena_length = side < 0.8 ? 0.8 : side;
    p.arena_width = p.arena_length;
    p.start_zone = Zone{{0.5 * p.arena_length, 0.5 * p.arena_width}, p.arena_length, p.arena_width};
    p.light = {p.arena_length - 0.05, 0.5 * p.arena_width};
    p.robots = robots;
    p.seed = seed;
    if (previous_tick) p.sim.sensing = SensingModel::previous_tick;
    WorldResult r = World::create(p);
    if (!r.ok()) std::fprintf(stderr, "bench_mock: world for %zu robots: %s %s\n", robots, r.error().parameter, r.error().reason);
    return r;
}

struct RunResult {
    double cpu_rate = -1.0;   // robot-steps per second of process CPU time; negative: no world
    double wall_rate = -1.0;  // robot-steps per second of wall time
    std::uint64_t hash = 0, sensed = 0;
    double sense_us = 0.0, step_us = 0.0;  // two-phase: wall microseconds per robot-step in each phase (warm-up included)
};

// Folds what robot i sensed into `sensed` (FNV-1a steps) and `checksum`.
void fold_sensed(const SensorSnapshot& snap, bool sense, std::uint64_t& sensed, double& checksum) {
    checksum += snap.camera.count + snap.proximity[0];
    for (std::size_t k = 0; sense && k < snap.camera.count; ++k) {
        std::uint32_t b = 0, d = 0;
        std::memcpy(&b, &snap.camera.blobs[k].bearing, sizeof b);
        std::memcpy(&d, &snap.camera.blobs[k].distance, sizeof d);
        sensed = (sensed ^ b ^ (static_cast<std::uint64_t>(d) << 32)) * 0x100000001b3ull;
    }
    if (sense)
        for (std::uint16_t v : snap.proximity) sensed = (sensed ^ v) * 0x100000001b3ull;
}

// Random walk: keep going, occasionally pick new track speeds; back off when close.
void walk_command(const SensorSnapshot& snap, Random& walk, ActuatorCommands& cmd) {
    if (walk.chance(0.05f) || snap.proximity[0] > 1000) {
        cmd.left_track_speed = walk.uniform(-0.15f, 0.15f);
        cmd.right_track_speed = walk.uniform(-0.15f, 0.15f);
    }
}

// Runs `tick` for a tenth of the ticks (warm-up), then times `ticks` of them.
template <class Tick>
RunResult timed(std::size_t robots, std::uint64_t ticks, Tick&& tick) {
    const std::uint64_t warmup = ticks / 10 + 1;
    for (std::uint64_t t = 0; t < warmup; ++t) tick();
    const double c0 = cpu_seconds(), w0 = wall_seconds();
    for (std::uint64_t t = 0; t < ticks; ++t) tick();
    const double c1 = cpu_seconds(), w1 = wall_seconds();
    RunResult r;
    r.cpu_rate = static_cast<double>(ticks * robots) / (c1 - c0);
    r.wall_rate = static_cast<double>(ticks * robots) / (w1 - w0);
    return r;
}

void activate_all(World& w) {
    for (std::size_t i = 0; i < w.robot_count(); ++i) {
        w.hal(i).configure();
        w.hal(i).activate();
    }
}

// sim.sensing same_tick: robots read, decide and write in index order, one random walk for all.
// With `sense`, every blob and proximity reading is folded into sensed (off when timing only,
// so the figure measures the same work as without the option).
RunResult run_same_tick(std::size_t robots, std::uint64_t robot_steps, std::uint64_t seed, bool sense) {
    WorldResult made = make_world(robots, seed, false);
    if (!made.ok()) return {};
    World w = std::move(made).world();
    activate_all(w);
    Random walk(seed * 7919u + 17u);
    std::vector<ActuatorCommands> cmd(robots);
    for (std::size_t i = 0; i < robots; ++i) cmd[i].leds.fill(static_cast<Colour>(1 + i % 3));
    SensorSnapshot snap;
    double checksum = 0.0;
    std::uint64_t sensed = 0;
    RunResult r = timed(robots, robot_steps / robots + 1, [&] {
        for (std::size_t i = 0; i < robots; ++i) {
            w.hal(i).read(snap);
            fold_sensed(snap, sense, sensed, checksum);
            walk_command(snap, walk, cmd[i]);
            w.hal(i).write(cmd[i]);
        }
        w.step();
    });
    r.hash = w.trajectory_hash();
    r.sensed = sensed ^ static_cast<std::uint64_t>(checksum);
    return r;
}

// sim.sensing previous_tick, the two-phase tick: every robot reads, decides and writes through
// World::each_robot (on `threads` threads), each with its own random walk and sensed chain,
// combined in robot order at the end; then the world steps.
RunResult run_two_phase(std::size_t robots, std::uint64_t robot_steps, std::uint64_t seed, std::size_t threads, std::size_t min_part,
                        bool sense) {
    WorldResult made = make_world(robots, seed, true);
    if (!made.ok()) return {};
    World w = std::move(made).world();
    if (HookResult t = w.set_threads(threads, min_part); t.failed()) {
        std::fprintf(stderr, "bench_mock: %s: %s\n", t.error().parameter, t.error().reason);
        return {};
    }
    activate_all(w);
    std::vector<Random> walk(robots);
    std::vector<ActuatorCommands> cmd(robots);
    std::vector<std::uint64_t> sensed(robots, 0);
    std::vector<double> checksum(robots, 0.0);
    for (std::size_t i = 0; i < robots; ++i) {
        walk[i].reseed((seed * 7919u + 17u) ^ (0x9E3779B97F4A7C15ull * (i + 1)));
        cmd[i].leds.fill(static_cast<Colour>(1 + i % 3));
    }
    double sensing = 0.0, stepping = 0.0;
    std::uint64_t ticks_run = 0;
    RunResult r = timed(robots, robot_steps / robots + 1, [&] {
        const double t0 = wall_seconds();
        w.each_robot([&](std::size_t i) {
            thread_local SensorSnapshot snap;
            w.hal(i).read(snap);
            fold_sensed(snap, sense, sensed[i], checksum[i]);
            walk_command(snap, walk[i], cmd[i]);
            w.hal(i).write(cmd[i]);
        });
        const double t1 = wall_seconds();
        w.step();
        sensing += t1 - t0;
        stepping += wall_seconds() - t1;
        ++ticks_run;
    });
    const double per = 1e6 / static_cast<double>(ticks_run * robots);
    r.sense_us = sensing * per;
    r.step_us = stepping * per;
    r.hash = w.trajectory_hash();
    double total = 0.0;
    for (std::size_t i = 0; i < robots; ++i) {
        r.sensed = (r.sensed ^ sensed[i]) * 0x100000001b3ull;
        total += checksum[i];
    }
    r.sensed ^= static_cast<std::uint64_t>(total);
    return r;
}

// Seconds of CPU time World::create takes for `robots` (the least of 3 builds), or negative.
double construction_seconds(std::size_t robots, std::uint64_t seed) {
    double best = -1.0;
    for (int k = 0; k < 3; ++k) {
        const double t0 = cpu_seconds();
        WorldResult made = make_world(robots, seed, false);
        const double t1 = cpu_seconds();
        if (!made.ok()) return -1.0;
        if (best < 0.0 || t1 - t0 < best) best = t1 - t0;
    }
    return best;
}

void print_hashes(bool print_hash, const RunResult& r) {
    if (print_hash)
        std::printf(" trajectory_hash=%016llx sensed=%016llx", static_cast<unsigned long long>(r.hash),
                    static_cast<unsigned long long>(r.sensed));
    std::printf("\n");
}

// One size under previous_tick at every thread count; 1 when a thread count changes the hash.
int run_threads(const bench_mock::Options& o, std::size_t n) {
    RunResult first;
    for (std::size_t k = 0; k < o.threads.size(); ++k) {
        const RunResult r = run_two_phase(n, o.robot_steps, o.seed, o.threads[k], o.min_part.value_or(World::default_min_part), o.print_hash);
        if (r.cpu_rate < 0.0) return 1;
        if (k == 0) first = r;
        std::printf("robots=%zu threads=%zu robot_steps_per_s=%.0f wall_robot_steps_per_s=%.0f speedup=%.2f sense_us=%.3f step_us=%.3f", n,
                    o.threads[k], r.cpu_rate, r.wall_rate, r.wall_rate / first.wall_rate, r.sense_us, r.step_us);
        print_hashes(o.print_hash, r);
        std::fflush(stdout);
        if (r.hash != first.hash || r.sensed != first.sensed) {
            std::fprintf(stderr, "bench_mock: %zu robots: %zu threads changed the results of %zu\n", n, o.threads[k], o.threads[0]);
            return 1;
        }
    }
    return 0;
}

}  // namespace

int main(int argc, char** argv) {
    const bench_mock::ParseResult p = bench_mock::parse_options(argc, argv);
    if (const auto status = swarmbot::programs::exit_before_work("bench_mock", p)) return *status;
    const std::uint64_t robot_steps = p.options->robot_steps, seed = p.options->seed;
    const std::optional<int> cpu = p.options->cpu;
    const bool print_hash = p.options->print_hash;
    if (cpu) {
        cpu_set_t set;
        CPU_ZERO(&set);
        CPU_SET(*cpu, &set);
        if (sched_setaffinity(0, sizeof set, &set) != 0) {
            std::fprintf(stderr, "bench_mock: --cpu: %d is not a CPU this process may run on (see nproc, taskset -p $$)\n", *cpu);
            return 2;
        }
    }
    for (std::size_t n : p.options->sizes) {
        if (p.options->construction) {
            const double seconds = construction_seconds(n, seed);
            if (seconds < 0.0) return 1;
            std::printf("robots=%zu construction_s=%.4f us_per_robot=%.3f\n", n, seconds, 1e6 * seconds / static_cast<double>(n));
        } else if (p.options->previous_tick) {
            if (run_threads(*p.options, n) != 0) return 1;
        } else {
            const RunResult r = run_same_tick(n, robot_steps, seed, print_hash);
            if (r.cpu_rate < 0.0) return 1;
            std::printf("robots=%zu robot_steps_per_s=%.0f", n, r.cpu_rate);
            print_hashes(print_hash, r);
        }
        std::fflush(stdout);
    }
    return 0;
}

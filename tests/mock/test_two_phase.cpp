// SPDX-License-Identifier: MIT
// The two-phase tick (sim.sensing previous_tick): cameras see the LEDs of the previous step,
// sensing writes nothing that sensing reads, and World::set_threads changes no result.
#include <cmath>
#include <cstdint>
#include <string>
#include <vector>

#include "support.hpp"

using namespace mock_test;

namespace {

// Two robots side by side, 20 cm apart, under `model`; robot 0 lights its LEDs red.
World two_robots(SensingModel model) {
    WorldParams p = bare_params(2);
    p.sim.sensing = model;
    World w = make_world(p);
    REQUIRE(w.set_pose(0, 1.0, 1.0, 0.0, 0.0).ok());
    REQUIRE(w.set_pose(1, 1.2, 1.0, 0.0, 0.0).ok());
    ActuatorCommands red;
    red.leds.fill(Colour::red);
    REQUIRE(w.hal(0).write(red).ok());
    return w;
}

// What one run leaves: the trajectory hash and a chain over everything every robot sensed.
struct Outcome {
    std::uint64_t hash = 0, sensed = 0;
    std::size_t swarmbots = 0;
    bool operator==(const Outcome& o) const { return hash == o.hash && sensed == o.sensed; }
};

std::uint64_t fold(std::uint64_t h, std::uint64_t v) { return (h ^ v) * 0x100000001b3ull; }

// Robot i's sensing and command for one tick: a walk towards the light that grips now and then
// (swarm-bots form and move as one), with LEDs that change with what it sees. False when a HAL
// call failed. (No Catch2 assertion here: it runs on the world's threads.)
bool robot_tick(World& w, std::size_t i, Random& rng, std::uint64_t& sensed) {
    SensorSnapshot s;
    if (!w.hal(i).read(s).ok()) return false;
    sensed = fold(sensed, s.camera.count);
    for (std::size_t k = 0; k < s.camera.count; ++k)
        sensed = fold(sensed, static_cast<std::uint64_t>(std::lround(s.camera.blobs[k].bearing * 1e6f)));
    for (std::uint16_t v : s.proximity) sensed = fold(sensed, v);
    sensed = fold(sensed, s.gripper.object_between_jaws ? 1u : 0u);
    ActuatorCommands c;
    const float turn = s.camera.light_bearing * 0.1f;
    c.left_track_speed = 0.1f - turn + rng.uniform(-0.05f, 0.05f);
    c.right_track_speed = 0.1f + turn + rng.uniform(-0.05f, 0.05f);
    c.turret_rotation_speed = rng.uniform(-0.3f, 0.3f);
    c.gripper = s.gripper.object_between_jaws && rng.chance(0.3f) ? GripperCommand::close
                                                                   : (rng.chance(0.01f) ? GripperCommand::open : GripperCommand::hold);
    c.leds.fill(s.camera.count % 3 == 0 ? Colour::red : (s.camera.count % 3 == 1 ? Colour::green : Colour::blue));
    return w.hal(i).write(c).ok();
}

enum class Order { each_robot, forwards, backwards };

// 300 robots at about 4 per m^2 over a hill, `ticks` ticks.
Outcome run(SensingModel model, std::size_t threads, Order order, int ticks = 60) {
    WorldParams p;
    p.robots = 300;
    p.arena_length = p.arena_width = 9.0;
    p.start_zone = Zone{{4.5, 4.5}, 8.6, 8.6};
    p.light = {8.9, 4.5};
    p.hill.slope_deg = 15.0;
    p.hill.position = 2.0;
    p.sim.sensing = model;
    p.seed = 11;
    World w = make_world(p);
    REQUIRE(w.set_threads(threads, 1).ok());  // every loop split: every parallel path runs
    std::vector<Random> rng;
    for (std::size_t i = 0; i < w.robot_count(); ++i) rng.emplace_back(1000 + i);
    std::vector<std::uint64_t> sensed(w.robot_count(), 0);
    std::vector<unsigned char> ok(w.robot_count(), 1);
    for (int t = 0; t < ticks; ++t) {
        if (order == Order::each_robot) {
            w.each_robot([&](std::size_t i) { ok[i] &= robot_tick(w, i, rng[i], sensed[i]) ? 1 : 0; });
        } else {
            for (std::size_t k = 0; k < w.robot_count(); ++k) {
                const std::size_t i = order == Order::forwards ? k : w.robot_count() - 1 - k;
                ok[i] &= robot_tick(w, i, rng[i], sensed[i]) ? 1 : 0;
            }
        }
        w.step();
    }
    for (unsigned char k : ok) REQUIRE(k == 1);
    Outcome o;
    o.hash = w.trajectory_hash();
    for (std::uint64_t s : sensed) o.sensed = fold(o.sensed, s);
    o.swarmbots = w.swarmbot_count();
    return o;
}

}  // namespace

TEST_CASE("previous_tick: a camera sees the LEDs of the previous step", "[mock][two_phase]") {
    World w = two_robots(SensingModel::previous_tick);
    CHECK(read(w, 1).camera.count == 0);  // written this tick: not shown yet
    w.step();
    const SensorSnapshot s = read(w, 1);
    REQUIRE(s.camera.count > 0);
    CHECK(s.camera.blobs[0].colour == Colour::red);
}

TEST_CASE("same_tick: a camera sees LEDs written earlier in the same tick", "[mock][two_phase]") {
    World w = two_robots(SensingModel::same_tick);
    const SensorSnapshot s = read(w, 1);
    REQUIRE(s.camera.count > 0);
    CHECK(s.camera.blobs[0].colour == Colour::red);
}

TEST_CASE("set_threads: more than one thread needs previous_tick, and the count and the part size are bounded", "[mock][two_phase]") {
    World same = make_world(bare_params(4));
    CHECK(same.set_threads(1).ok());
    const HookResult two = same.set_threads(2);
    REQUIRE(two.failed());
    CHECK(std::string(two.error().parameter) == "threads");
    CHECK(same.threads() == 1);
    WorldParams p = bare_params(4);
    p.sim.sensing = SensingModel::previous_tick;
    World prev = make_world(p);
    CHECK(prev.set_threads(0).failed());
    CHECK(prev.set_threads(WorkerPool::max_threads + 1).failed());
    const HookResult no_part = prev.set_threads(2, 0);
    REQUIRE(no_part.failed());
    CHECK(std::string(no_part.error().parameter) == "min_part");
    REQUIRE(prev.set_threads(8).ok());
    CHECK(prev.threads() == 8);
    REQUIRE(prev.set_threads(1).ok());
    CHECK(prev.threads() == 1);
}

TEST_CASE("previous_tick: the same results at 1, 2 and 8 threads and in any read order", "[mock][two_phase][threads]") {
    const Outcome one = run(SensingModel::previous_tick, 1, Order::each_robot);
    CHECK(one.swarmbots < 300);  // grips were made: multi-robot bodies moved in parallel too
    CHECK(run(SensingModel::previous_tick, 2, Order::each_robot) == one);
    CHECK(run(SensingModel::previous_tick, 8, Order::each_robot) == one);
    // Sensing writes nothing that sensing reads: reading robots in either order changes nothing.
    CHECK(run(SensingModel::previous_tick, 1, Order::forwards) == one);
    CHECK(run(SensingModel::previous_tick, 1, Order::backwards) == one);
    // What the check detects: under same_tick the read order changes what cameras see.
    CHECK_FALSE(run(SensingModel::same_tick, 1, Order::backwards) == run(SensingModel::same_tick, 1, Order::forwards));
}

TEST_CASE("sim.sensing: a value outside the model list is refused", "[mock][two_phase][validation]") {
    WorldParams p = bare_params(2);
    p.sim.sensing = static_cast<SensingModel>(7);
    const WorldResult r = World::create(p);
    REQUIRE_FALSE(r.ok());
    CHECK(std::string(r.error().parameter) == "sim.sensing");
}

// SPDX-License-Identifier: MIT
// step(), read() and write() do not allocate on the heap in steady state (on one thread and on two).
#include <atomic>
#include <cstdlib>
#include <new>

#include "support.hpp"

namespace {
std::atomic<long> allocations{0};
}

// Out of line: inlined beside a delete of the same TU, GCC's -Wmismatched-new-delete takes this
// malloc/free pair for a new/free mismatch.
[[gnu::noinline]] void* operator new(std::size_t n) {
    ++allocations;
    if (void* p = std::malloc(n == 0 ? 1 : n)) return p;
    throw std::bad_alloc();
}
[[gnu::noinline]] void operator delete(void* p) noexcept { std::free(p); }
[[gnu::noinline]] void operator delete(void* p, std::size_t) noexcept { std::free(p); }

using namespace mock_test;

TEST_CASE("a steady-state tick allocates nothing", "[mock][allocation]") {
    WorldParams p;
    p.robots = 12;
    p.hill.slope_deg = 25.0;
    World w = make_world(p);
    REQUIRE(w.connect(1, 0, true).ok());
    Random rng(3);
    SensorSnapshot s;
    auto tick = [&] {
        for (std::size_t i = 0; i < w.robot_count(); ++i) {
            w.hal(i).read(s);
            ActuatorCommands c;
            c.left_track_speed = rng.uniform(-0.15f, 0.15f);
            c.right_track_speed = rng.uniform(-0.15f, 0.15f);
            c.turret_rotation_speed = rng.uniform(-1.0f, 1.0f);
            c.gripper = rng.chance(0.1f) ? GripperCommand::close : (rng.chance(0.1f) ? GripperCommand::open : GripperCommand::hold);
            c.leds.fill(Colour::red);
            w.hal(i).write(c);
        }
        w.step();
    };
    for (int t = 0; t < 10; ++t) tick();
    const long before = allocations.load();
    for (int t = 0; t < 200; ++t) tick();
    CHECK(allocations.load() - before == 0);
    CHECK(w.tick() == 210);
}

TEST_CASE("a steady-state two-phase tick on two threads allocates nothing", "[mock][allocation][two_phase]") {
    WorldParams p;
    p.robots = 2000;  // enough for every parallel part of step() to be split (World::cheap)
    p.arena_length = p.arena_width = 23.0;
    p.start_zone = Zone{{11.5, 11.5}, 22.6, 22.6};
    p.light = {22.9, 11.5};
    p.sim.sensing = SensingModel::previous_tick;
    World w = make_world(p);
    REQUIRE(w.set_threads(2).ok());
    auto tick = [&] {
        w.each_robot([&w](std::size_t i) {
            SensorSnapshot s;
            w.hal(i).read(s);
            ActuatorCommands c;
            c.left_track_speed = 0.1f + 0.05f * static_cast<float>(i % 3);
            c.right_track_speed = 0.12f;
            c.gripper = s.gripper.object_between_jaws ? GripperCommand::close : GripperCommand::hold;
            c.leds.fill(Colour::red);
            w.hal(i).write(c);
        });
        w.step();
    };
    for (int t = 0; t < 5; ++t) tick();
    const long before = allocations.load();
    for (int t = 0; t < 20; ++t) tick();
    CHECK(allocations.load() - before == 0);
}

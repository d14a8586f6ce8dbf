// SPDX-License-Identifier: MIT
// step(), read() and write() do not allocate on the heap in steady state.
#include <atomic>
#include <cstdlib>
#include <new>

#include "support.hpp"

namespace {
std::atomic<long> allocations{0};
}

void* operator new(std::size_t n) {
    ++allocations;
    if (void* p = std::malloc(n == 0 ? 1 : n)) return p;
    throw std::bad_alloc();
}
void operator delete(void* p) noexcept { std::free(p); }
void operator delete(void* p, std::size_t) noexcept { std::free(p); }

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

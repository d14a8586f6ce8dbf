// SPDX-License-Identifier: MIT
// Same seed and same commands -> identical trajectories, bit for bit (trajectory_hash).
#include <cstdint>

#include "support.hpp"

// One namespace per test file: helpers stay distinct in a unity build.
namespace mock_test_determinism {

using namespace mock_test;

namespace {
std::uint64_t run(std::uint64_t seed, bool faults, int ticks = 400) {
    WorldParams p;
    p.robots = 10;
    p.seed = seed;
    p.hill.slope_deg = 20.0;
    if (faults) {
        p.faults.camera_miss_probability = 0.2;
        p.faults.proximity_noise = 0.1;
        p.faults.accelerometer_noise_deg = 1.0;
        p.faults.gripper_failure_probability = 0.3;
        p.faults.frozen_robot = 3;
    }
    World w = make_world(p);
    Random commands(1234);  // the same command stream for every run
    std::uint64_t sensed = 0;
    for (int t = 0; t < ticks; ++t) {
        for (std::size_t i = 0; i < w.robot_count(); ++i) {
            const SensorSnapshot s = read(w, i);
            sensed = sensed * 31 + s.camera.count + s.proximity[i % 15] + static_cast<std::uint64_t>(s.accelerometer.x() * 1000.0f);
            ActuatorCommands c;
            // Head roughly for the light, with some noise, and try to grip now and then.
            const float turn = s.camera.light_bearing * 0.05f;
            c.left_track_speed = 0.1f - turn + commands.uniform(-0.05f, 0.05f);
            c.right_track_speed = 0.1f + turn + commands.uniform(-0.05f, 0.05f);
            c.turret_rotation_speed = commands.uniform(-0.5f, 0.5f);
            c.gripper = commands.chance(0.05f) ? GripperCommand::close
                                               : (commands.chance(0.02f) ? GripperCommand::open : GripperCommand::hold);
            c.leds.fill(static_cast<Colour>(1 + (i + static_cast<std::size_t>(t) / 50) % 3));
            REQUIRE(w.hal(i).write(c).ok());
        }
        w.step();
    }
    return w.trajectory_hash() ^ (sensed * 0x9E3779B97F4A7C15ull);
}
}  // namespace

TEST_CASE("same seed and commands give the same trajectory hash", "[mock][determinism]") {
    CHECK(run(42, false) == run(42, false));
    CHECK(run(42, false) != run(43, false));
}

TEST_CASE("faults are seeded too: same seed, same run", "[mock][determinism][faults]") {
    CHECK(run(7, true) == run(7, true));
    CHECK(run(7, true) != run(7, false));
}

TEST_CASE("the hash covers every tick", "[mock][determinism]") {
    CHECK(run(42, false, 10) != run(42, false, 11));
}

}  // namespace mock_test_determinism

// SPDX-License-Identifier: MIT
#pragma once
// Helpers shared by the mock's tests.

#include <catch2/catch.hpp>

#include <cmath>
#include <cstddef>

#include "swarmbot/hal/mock/mock.hpp"

namespace mock_test {

using namespace swarmbot;
using namespace swarmbot::mock;

// A world with no hill, `robots` robots parked on the lattice (no start-zone constraint), all
// HALs configured and active.
inline WorldParams bare_params(std::size_t robots) {
    WorldParams p;
    p.robots = robots;
    p.place_robots = false;
    return p;
}

inline World make_world(const WorldParams& p) {
    WorldResult r = World::create(p);
    if (!r.ok()) FAIL("World::create failed: " << r.error().parameter << ": " << r.error().reason);
    World w = std::move(r).world();
    for (std::size_t i = 0; i < w.robot_count(); ++i) {
        REQUIRE(w.hal(i).configure().ok());
        REQUIRE(w.hal(i).activate().ok());
    }
    return w;
}

inline void drive(World& w, std::size_t i, double left, double right, double turret = 0.0,
                  GripperCommand g = GripperCommand::hold) {
    ActuatorCommands c;
    c.left_track_speed = static_cast<float>(left);
    c.right_track_speed = static_cast<float>(right);
    c.turret_rotation_speed = static_cast<float>(turret);
    c.gripper = g;
    REQUIRE(w.hal(i).write(c).ok());
}

inline SensorSnapshot read(World& w, std::size_t i) {
    SensorSnapshot s;
    REQUIRE(w.hal(i).read(s).ok());
    return s;
}

inline double dist(const RobotView& a, const RobotView& b) { return std::hypot(a.x - b.x, a.y - b.y); }

}  // namespace mock_test

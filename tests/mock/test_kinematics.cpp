// SPDX-License-Identifier: MIT
// Tracks, turret rotation and the uphill rule of a lone s-bot.
#include <cmath>

#include "support.hpp"

// One namespace per test file: helpers stay distinct in a unity build.
namespace mock_test_kinematics {

using namespace mock_test;

TEST_CASE("equal track speeds drive straight along the tracks' heading", "[mock][kinematics]") {
    World w = make_world(bare_params(1));
    REQUIRE(w.set_pose(0, 1.0, 1.0, 0.3, 0.5).ok());  // tracks head 0.8 rad
    for (int t = 0; t < 10; ++t) {
        drive(w, 0, 0.1, 0.1);
        w.step();
    }
    const RobotView r = w.robot(0);
    CHECK(r.x == Approx(1.0 + 0.1 * std::cos(0.8)).margin(1e-9));
    CHECK(r.y == Approx(1.0 + 0.1 * std::sin(0.8)).margin(1e-9));
    CHECK(r.heading == Approx(0.3));
    CHECK(w.time() == Approx(1.0));
    const SensorSnapshot s = read(w, 0);
    CHECK(s.left_track_speed == Approx(0.1f));
    CHECK(s.turret_angle == Approx(0.5f));
}

TEST_CASE("track speeds saturate at the documented maximum", "[mock][kinematics]") {
    WorldParams p = bare_params(1);
    World w = make_world(p);
    REQUIRE(w.set_pose(0, 0.5, 1.0, 0.0, 0.0).ok());
    for (int t = 0; t < 10; ++t) {
        drive(w, 0, 5.0, 5.0);
        w.step();
    }
    CHECK(w.robot(0).x == Approx(0.5 + p.sbot.max_track_speed * 1.0));
}

TEST_CASE("opposite track speeds turn in place at (r - l) / separation", "[mock][kinematics]") {
    WorldParams p = bare_params(1);
    World w = make_world(p);
    REQUIRE(w.set_pose(0, 1.0, 1.0, 0.0, 0.0).ok());
    drive(w, 0, -0.04, 0.04);
    w.step();
    CHECK(w.robot(0).heading == Approx(0.08 / p.sbot.track_separation * control_period));
    CHECK(w.robot(0).x == Approx(1.0).margin(1e-12));
    CHECK(w.robot(0).y == Approx(1.0).margin(1e-12));
}

TEST_CASE("a lone robot's turret turns over tracks that keep their world heading", "[mock][kinematics]") {
    World w = make_world(bare_params(1));
    REQUIRE(w.set_pose(0, 1.0, 1.0, 0.0, 0.0).ok());
    for (int t = 0; t < 5; ++t) {
        drive(w, 0, 0.0, 0.0, 0.5);
        w.step();
    }
    const RobotView r = w.robot(0);
    CHECK(r.track_angle == Approx(0.25));
    CHECK(r.heading == Approx(-0.25));
    CHECK(r.track_heading == Approx(0.0).margin(1e-12));
    CHECK(read(w, 0).turret_angle == Approx(0.25f));
}

TEST_CASE("uphill travel is slowed by the documented rule, downhill is not", "[mock][kinematics]") {
    WorldParams p = bare_params(1);
    p.hill.slope_deg = 10.0;
    p.hill.height = 0.3;  // long slope: the robot stays on it
    p.hill.plateau_width = 0.2;
    World w = make_world(p);
    const double c = p.start_zone.centre.x + p.hill.position;  // ridge line
    const double on_slope = c - 0.1 - 0.8;                      // middle of the rising slope
    REQUIRE(w.set_pose(0, on_slope, 1.0, 0.0, 0.0).ok());
    drive(w, 0, 0.1, 0.1);
    w.step();
    const double sin_pitch = std::sin(deg_to_rad(10.0));
    const double factor = 1.0 - sin_pitch / std::sin(deg_to_rad(p.sbot.stall_angle_deg));
    CHECK(w.robot(0).x - on_slope == Approx(0.1 * control_period * factor).epsilon(1e-6));
    CHECK(read(w, 0).left_track_speed == Approx(0.1 * factor).epsilon(1e-5));
    // Backwards is downhill here: full speed.
    REQUIRE(w.set_pose(0, on_slope, 1.0, 0.0, 0.0).ok());
    drive(w, 0, -0.1, -0.1);
    w.step();
    CHECK(on_slope - w.robot(0).x == Approx(0.01).epsilon(1e-6));
}

TEST_CASE("a frozen robot does not move whatever it is told", "[mock][kinematics][faults]") {
    WorldParams p = bare_params(2);
    p.faults.frozen_robot = 1;
    World w = make_world(p);
    REQUIRE(w.set_pose(1, 1.0, 1.0, 0.0, 0.0).ok());
    for (int t = 0; t < 10; ++t) {
        drive(w, 1, 0.1, 0.05, 0.3);
        w.step();
    }
    CHECK(w.robot(1).x == 1.0);
    CHECK(w.robot(1).heading == 0.0);
    CHECK(w.robot(1).frozen);
    CHECK(read(w, 1).left_track_speed == 0.0f);
}

}  // namespace mock_test_kinematics

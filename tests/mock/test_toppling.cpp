// SPDX-License-Identifier: MIT
// Toppling: the four required behaviours on real hill crossings, and what toppling does.
#include <cmath>

#include "support.hpp"

// One namespace per test file: helpers stay distinct in a unity build.
namespace mock_test_toppling {

using namespace mock_test;

namespace {
WorldParams hill_world(double slope_deg, std::size_t robots, double hill_angle_deg = 0.0) {
    WorldParams p = bare_params(robots);
    p.hill.slope_deg = slope_deg;
    p.hill.angle_deg = hill_angle_deg;
    return p;
}

// x beyond which the hill (met straight on) is behind a robot.
double hill_end(const WorldParams& p) {
    const double run = p.hill.height / std::tan(deg_to_rad(p.hill.slope_deg));
    return p.start_zone.centre.x + p.hill.position + 0.5 * p.hill.plateau_width + run + p.sbot.radius;
}

struct Outcome {
    bool toppled = false;
    bool crossed = false;
    double max_inclination = 0.0;
};

// Drive every robot's tracks towards +x until the rearmost robot is past the hill, something
// topples, or time runs out.
Outcome drive_across(World& w, double speed, double end_x) {
    Outcome o;
    for (int t = 0; t < 600; ++t) {
        for (std::size_t i = 0; i < w.robot_count(); ++i) drive(w, i, speed, speed);
        w.step();
        o.max_inclination = std::max(o.max_inclination, w.topple_check(0).inclination);
        if (w.toppled_count() > 0) {
            o.toppled = true;
            return o;
        }
        double rear = 1e9;
        for (std::size_t i = 0; i < w.robot_count(); ++i) rear = std::min(rear, w.robot(i).x);
        if (rear > end_x) {
            o.crossed = true;
            return o;
        }
    }
    return o;
}

// A line of 3 whose axis is phi from +x (the slope direction of a hill met straight on),
// grippers pointing along the axis, tracks pointing towards +x (the light).
World line_of_three(const WorldParams& p, double phi_deg) {
    World w = make_world(p);
    const double phi = deg_to_rad(phi_deg);
    REQUIRE(w.set_pose(0, 0.75, 1.0, phi, -phi).ok());
    REQUIRE(w.set_pose(1, 0.2, 0.2, phi, -phi).ok());
    REQUIRE(w.connect(1, 0, true).ok());
    REQUIRE(w.set_pose(2, 0.2, 1.8, phi, -phi).ok());
    REQUIRE(w.connect(2, 1, true).ok());
    REQUIRE(w.robot(0).swarmbot_size == 3);
    return w;
}
}  // namespace

TEST_CASE("the lone tipping angle leaves room for a danger threshold above 10 deg", "[mock][toppling]") {
    const double a = rad_to_deg(lone_tipping_angle(SbotParams{}));
    CHECK(a > 13.0);
    CHECK(a < 30.0);
}

TEST_CASE("a lone s-bot crosses a 10 deg hill", "[mock][toppling]") {
    const WorldParams p = hill_world(10.0, 1);
    World w = make_world(p);
    REQUIRE(w.set_pose(0, 0.4, 1.0, 0.0, 0.0).ok());
    const Outcome o = drive_across(w, 0.15, hill_end(p));
    CHECK(o.crossed);
    CHECK_FALSE(o.toppled);
    CHECK(rad_to_deg(o.max_inclination) == Approx(10.0).margin(0.01));
}

TEST_CASE("a lone s-bot topples on a 30 deg hill and stops for good", "[mock][toppling]") {
    const WorldParams p = hill_world(30.0, 1);
    World w = make_world(p);
    REQUIRE(w.set_pose(0, 0.4, 1.0, 0.0, 0.0).ok());
    const Outcome o = drive_across(w, 0.15, hill_end(p));
    REQUIRE(o.toppled);
    const RobotView r = w.robot(0);
    CHECK(r.toppled);
    CHECK(r.topple_tick == w.tick());
    CHECK(r.topple_tick > 0);
    // It is on the rising slope, short of the plateau.
    CHECK(r.x < p.start_zone.centre.x + p.hill.position - 0.5 * p.hill.plateau_width);
    for (int t = 0; t < 20; ++t) {
        drive(w, 0, 0.15, -0.15, 1.0, GripperCommand::close);
        w.step();
    }
    CHECK(w.robot(0).x == r.x);
    CHECK(w.robot(0).heading == r.heading);
    CHECK(w.robot(0).topple_tick == r.topple_tick);
    CHECK_FALSE(w.robot(0).gripper_closed);
    // Lying on its side it no longer reads gravity along its z axis.
    CHECK(std::abs(read(w, 0).accelerometer.z()) < 1e-3f);
}

TEST_CASE("a line of 3 within 20 deg of the slope direction crosses a 30 deg hill", "[mock][toppling]") {
    const WorldParams p = hill_world(30.0, 3);
    for (double phi : {0.0, 10.0, 20.0, -20.0, 180.0}) {
        INFO("axis " << phi << " deg from the slope direction");
        World w = line_of_three(p, phi);
        const Outcome o = drive_across(w, 0.12, hill_end(p));
        CHECK(o.crossed);
        CHECK_FALSE(o.toppled);
        CHECK(w.robot(2).swarmbot_size == 3);
    }
}

TEST_CASE("a line of 3 more than 60 deg from the slope direction topples on a 30 deg hill", "[mock][toppling]") {
    const WorldParams p = hill_world(30.0, 3);
    for (double phi : {61.0, 70.0, 90.0, -75.0, 120.0}) {
        INFO("axis " << phi << " deg from the slope direction");
        World w = line_of_three(p, phi);
        const Outcome o = drive_across(w, 0.12, hill_end(p));
        CHECK(o.toppled);
        for (std::size_t i = 0; i < 3; ++i) {
            CHECK(w.robot(i).toppled);  // the swarm-bot topples as one
            CHECK(w.robot(i).topple_tick == w.robot(0).topple_tick);
        }
    }
}

TEST_CASE("what counts is the angle to the slope direction, not to the arena", "[mock][toppling]") {
    // Ridge rotated by 40 deg: a line along +x is 40 deg off the slope direction, one at 40 deg
    // is aligned with it.
    WorldParams p = hill_world(30.0, 3, 40.0);
    World aligned = line_of_three(p, 40.0);
    const Outcome a = drive_across(aligned, 0.12, 2.7);
    CHECK_FALSE(a.toppled);
    World across = line_of_three(p, 40.0 + 80.0);
    const Outcome b = drive_across(across, 0.12, 2.7);
    CHECK(b.toppled);
}

TEST_CASE("a swarm-bot lying across the crest is judged by the ground under each member", "[mock][toppling]") {
    WorldParams p = hill_world(30.0, 4);
    p.hill.plateau_width = 0.0;  // a sharp ridge, so a line of 3 can lie on both slopes
    World w = make_world(p);
    const double c = p.start_zone.centre.x + p.hill.position;
    // Members at c + 0.12 (falling slope), c (on the crest) and c - 0.12 (rising slope).
    REQUIRE(w.set_pose(0, c + 0.12, 1.0, 0.0, 0.0).ok());
    REQUIRE(w.set_pose(1, 0.3, 0.3, 0.0, 0.0).ok());
    REQUIRE(w.connect(1, 0, true).ok());
    REQUIRE(w.set_pose(2, 0.3, 1.7, 0.0, 0.0).ok());
    REQUIRE(w.connect(2, 1, true).ok());
    CHECK(w.robot(2).x == Approx(c - 0.12));
    const ToppleCheck t = w.topple_check(0);
    CHECK(t.inclination < deg_to_rad(0.5));
    CHECK_FALSE(t.topples);
    w.step();
    CHECK(w.toppled_count() == 0);
    // A lone robot on either of those slopes topples.
    REQUIRE(w.set_pose(3, c + 0.12, 1.5, 0.0, 0.0).ok());
    CHECK(w.topple_check(3).topples);
    w.step();
    CHECK(w.robot(3).toppled);
    CHECK_FALSE(w.robot(0).toppled);
}

TEST_CASE("a line along the slope direction is slowed by the slope without being turned", "[mock][toppling][swarmbot]") {
    // Ridge at 60 deg: the line's axis lies along the slope direction while its tracks head +x,
    // 60 deg off it. Only the members on the slope are slowed, and only uphill (along the axis),
    // so the line keeps its heading. (Scaling each climbing member's whole demand along its
    // tracks, the rule before, turned this line by 21 deg on the way up. What remains, under
    // 0.5 deg, comes from the footprint gradient's direction where a footprint straddles the foot.)
    const WorldParams p = hill_world(30.0, 3, 60.0);
    World w = line_of_three(p, 60.0);
    const double heading0 = w.robot(0).heading;
    int climbing_ticks = 0;
    double climbed = 0.0;  // x advance while the lead is on the slope
    double turned = 0.0;   // largest heading change
    for (int t = 0; t < 300 && w.toppled_count() == 0; ++t) {
        const bool on_slope = w.inclination(w.robot(0).x, w.robot(0).y) > deg_to_rad(25.0) &&
                              w.slope_direction(w.robot(0).x, w.robot(0).y) > 0.0;  // rising side
        const double x0 = w.robot(0).x;
        for (std::size_t i = 0; i < 3; ++i) drive(w, i, 0.12, 0.12);
        w.step();
        turned = std::max(turned, std::abs(w.robot(0).heading - heading0));
        if (on_slope) {
            ++climbing_ticks;
            climbed += w.robot(0).x - x0;
        }
    }
    CHECK(w.toppled_count() == 0);
    REQUIRE(climbing_ticks > 10);
    CHECK(climbed < 0.99 * 0.012 * climbing_ticks);  // below the flat-ground 0.012 m per tick
    CHECK(turned < deg_to_rad(1.0));
    CHECK(w.robot(2).x > 2.0);  // crossed
}

}  // namespace mock_test_toppling

// SPDX-License-Identifier: MIT
// Gripping: geometry, readings, connection, release, merging; the force hook.
#include <cmath>

#include "support.hpp"

// One namespace per test file: helpers stay distinct in a unity build.
namespace mock_test_gripper {

using namespace mock_test;

namespace {
// Robot 0 at (1, 1) heading +x; robot 1 in front at ring gap `gap`, `angle_deg` off the axis.
World pair(double gap, double angle_deg = 0.0, std::size_t robots = 2) {
    World w = make_world(bare_params(robots));
    const double d = 0.116 + gap, a = deg_to_rad(angle_deg);
    REQUIRE(w.set_pose(0, 1.0, 1.0, 0.0, 0.0).ok());
    REQUIRE(w.set_pose(1, 1.0 + d * std::cos(a), 1.0 + d * std::sin(a), 2.0, 0.0).ok());
    return w;
}
}  // namespace

TEST_CASE("closing with a ring between the jaws connects the two robots rigidly", "[mock][gripper]") {
    World w = pair(0.01);
    CHECK(read(w, 0).gripper.object_between_jaws);
    CHECK_FALSE(read(w, 1).gripper.object_between_jaws);  // robot 0 is behind robot 1's gripper
    drive(w, 0, 0, 0, 0, GripperCommand::close);
    w.step();
    const SensorSnapshot s = read(w, 0);
    CHECK(s.gripper.connected);
    CHECK(s.gripper.object_between_jaws);
    CHECK(s.gripper.aperture == Approx(0.30f));
    CHECK(w.robot(0).grips == 1);
    CHECK(w.robot(0).swarmbot_size == 2);
    CHECK(w.robot(1).swarmbot_size == 2);
    CHECK(w.robot(0).swarmbot_id == w.robot(1).swarmbot_id);
    CHECK(w.swarmbot_count() == 1);
    // Holding keeps the grip.
    drive(w, 0, 0, 0, 0, GripperCommand::hold);
    w.step();
    CHECK(w.robot(0).connected);
}

TEST_CASE("closing on nothing leaves the gripper closed and empty", "[mock][gripper]") {
    World w = pair(0.05);  // beyond the 3 cm reach
    CHECK_FALSE(read(w, 0).gripper.object_between_jaws);
    drive(w, 0, 0, 0, 0, GripperCommand::close);
    w.step();
    SensorSnapshot s = read(w, 0);
    CHECK_FALSE(s.gripper.connected);
    CHECK(s.gripper.aperture == 0.0f);
    CHECK(w.robot(0).gripper_closed);
    // A closed gripper does not grip later, even with a ring between the jaws: open first.
    REQUIRE(w.set_pose(1, 1.0 + 0.126, 1.0, 2.0, 0.0).ok());
    w.step();
    CHECK_FALSE(w.robot(0).connected);
    drive(w, 0, 0, 0, 0, GripperCommand::open);
    w.step();
    CHECK(w.robot(0).aperture == 1.0);
    drive(w, 0, 0, 0, 0, GripperCommand::close);
    w.step();
    CHECK(w.robot(0).connected);
}

TEST_CASE("a ring off the gripper axis beyond the tolerance is not between the jaws", "[mock][gripper]") {
    World inside = pair(0.01, 15.0);
    CHECK(read(inside, 0).gripper.object_between_jaws);
    World outside = pair(0.01, 25.0);
    CHECK_FALSE(read(outside, 0).gripper.object_between_jaws);
    drive(outside, 0, 0, 0, 0, GripperCommand::close);
    outside.step();
    CHECK_FALSE(outside.robot(0).connected);
}

TEST_CASE("opening releases only this gripper's grip", "[mock][gripper]") {
    World w = make_world(bare_params(3));
    REQUIRE(w.set_pose(0, 1.0, 1.0, 0.0, 0.0).ok());
    REQUIRE(w.set_pose(1, 1.3, 1.0, 0.0, 0.0).ok());
    REQUIRE(w.set_pose(2, 1.6, 1.0, 0.0, 0.0).ok());
    REQUIRE(w.connect(1, 2, true).ok());
    REQUIRE(w.connect(0, 1, true).ok());
    CHECK(w.robot(0).swarmbot_size == 3);  // chains merge into one swarm-bot
    drive(w, 1, 0, 0, 0, GripperCommand::open);
    w.step();
    CHECK(w.robot(0).connected);
    CHECK_FALSE(w.robot(1).connected);
    CHECK(w.robot(0).swarmbot_size == 2);
    CHECK(w.robot(2).swarmbot_size == 1);
    CHECK(w.swarmbot_count() == 2);
}

TEST_CASE("gripping a member of a swarm-bot merges the swarm-bots", "[mock][gripper]") {
    World w = make_world(bare_params(4));
    REQUIRE(w.set_pose(0, 0.6, 1.0, 0.0, 0.0).ok());
    REQUIRE(w.set_pose(1, 1.0, 1.0, 0.0, 0.0).ok());
    REQUIRE(w.set_pose(2, 1.6, 1.0, pi_d / 2.0, 0.0).ok());
    REQUIRE(w.set_pose(3, 1.6, 0.5, pi_d / 2.0, 0.0).ok());
    REQUIRE(w.connect(0, 1, true).ok());
    REQUIRE(w.connect(3, 2, true).ok());
    CHECK(w.swarmbot_count() == 2);
    // Bring robot 1 (released from robot 0 so that it may be placed) to robot 2's ring, re-attach
    // robot 0 behind it, then let robot 1 close on robot 2: the two swarm-bots become one.
    CHECK(w.connect(1, 2).failed());  // robot 2 is 0.6 m away: not between the jaws
    CHECK(w.set_pose(1, 1.4, 1.0, 0.0, 0.0).failed());  // members cannot be placed
    REQUIRE(w.release(0).ok());
    REQUIRE(w.set_pose(1, 1.6 - 0.126, 1.0 + (w.robot(2).y - 1.0), 0.0, 0.0).ok());
    REQUIRE(w.connect(0, 1, true).ok());
    drive(w, 1, 0, 0, 0, GripperCommand::close);
    w.step();
    CHECK(w.robot(1).grips == 2);
    CHECK(w.swarmbot_count() == 1);
    CHECK(w.robot(3).swarmbot_size == 4);
    CHECK(w.robot(3).swarmbot_id == 0);
}

TEST_CASE("the force hook places the gripper in gripping position", "[mock][gripper]") {
    WorldParams p = bare_params(2);
    World w = make_world(p);
    REQUIRE(w.set_pose(0, 0.5, 0.5, 0.7, 0.0).ok());
    REQUIRE(w.set_pose(1, 1.5, 1.0, 0.0, 0.0).ok());
    CHECK(w.connect(0, 1).failed());  // too far without force
    REQUIRE(w.connect(0, 1, true).ok());
    const RobotView a = w.robot(0), b = w.robot(1);
    CHECK(dist(a, b) == Approx(2.0 * p.sbot.radius + p.sbot.grip_gap));
    CHECK(std::atan2(b.y - a.y, b.x - a.x) == Approx(0.7));
    CHECK(a.connected);
    CHECK(w.connect(0, 1).failed());  // already gripping
    CHECK(w.connect(1, 1).failed());  // itself
}

TEST_CASE("gripper failures make a close fail, seeded", "[mock][gripper][faults]") {
    WorldParams p = bare_params(2);
    p.faults.gripper_failure_probability = 1.0;
    World w = make_world(p);
    REQUIRE(w.set_pose(0, 1.0, 1.0, 0.0, 0.0).ok());
    REQUIRE(w.set_pose(1, 1.126, 1.0, 0.0, 0.0).ok());
    drive(w, 0, 0, 0, 0, GripperCommand::close);
    w.step();
    CHECK_FALSE(w.robot(0).connected);
    CHECK(w.robot(0).aperture == 0.0);
}

TEST_CASE("a robot cannot grip the robot that grips it", "[mock][gripper]") {
    // Robots 0 and 1 face each other, each ring between the other's jaws.
    World w = make_world(bare_params(2));
    REQUIRE(w.set_pose(0, 1.0, 1.0, 0.0, 0.0).ok());
    REQUIRE(w.set_pose(1, 1.126, 1.0, pi_d, 0.0).ok());
    CHECK(read(w, 0).gripper.object_between_jaws);
    CHECK(read(w, 1).gripper.object_between_jaws);
    drive(w, 1, 0, 0, 0, GripperCommand::close);
    w.step();
    REQUIRE(w.robot(1).grips == 0);
    // Robot 1's gripper holds robot 0's ring where robot 0's jaws would have to close on robot
    // 1's ring: robot 0's close grips nothing.
    drive(w, 0, 0, 0, 0, GripperCommand::close);
    w.step();
    CHECK(w.robot(0).gripper_closed);
    CHECK_FALSE(w.robot(0).connected);
    CHECK(w.robot(0).grips == -1);
    CHECK(w.robot(0).aperture == 0.0);
    CHECK(w.robot(1).grips == 0);
    CHECK(w.robot(0).swarmbot_size == 2);
    // Both closing in the same step: the first in index order grips, the other closes empty.
    World both = make_world(bare_params(2));
    REQUIRE(both.set_pose(0, 1.0, 1.0, 0.0, 0.0).ok());
    REQUIRE(both.set_pose(1, 1.126, 1.0, pi_d, 0.0).ok());
    drive(both, 0, 0, 0, 0, GripperCommand::close);
    drive(both, 1, 0, 0, 0, GripperCommand::close);
    both.step();
    CHECK(both.robot(0).grips == 1);
    CHECK(both.robot(1).grips == -1);
    CHECK(both.robot(1).gripper_closed);
    CHECK(both.robot(1).aperture == 0.0);
}

TEST_CASE("the connect hook refuses a mutual grip, with or without force", "[mock][gripper]") {
    World w = make_world(bare_params(2));
    REQUIRE(w.set_pose(0, 1.0, 1.0, 0.0, 0.0).ok());
    REQUIRE(w.set_pose(1, 1.126, 1.0, pi_d, 0.0).ok());
    REQUIRE(w.connect(1, 0).ok());
    CHECK(w.connect(0, 1).failed());
    CHECK(w.connect(0, 1, true).failed());
    CHECK_FALSE(w.robot(0).connected);
    CHECK(w.robot(0).x == 1.0);  // a refused forced connection moves nothing
    CHECK(w.robot(0).y == 1.0);
}

namespace {
// A pair (robot 1's ring 1 cm in front of robot 0's jaws) whose jaws move at `jaw_speed`.
World slow_pair(double jaw_speed, double gap = 0.01) {
    WorldParams p = bare_params(2);
    p.sbot.gripper_jaw_speed = jaw_speed;
    World w = make_world(p);
    REQUIRE(w.set_pose(0, 1.0, 1.0, 0.0, 0.0).ok());
    REQUIRE(w.set_pose(1, 1.0 + 0.116 + gap, 1.0, 2.0, 0.0).ok());
    return w;
}
void step_n(World& w, int n) {
    for (int k = 0; k < n; ++k) w.step();
}
// Steps until robot 0's gripper connects (or `limit` steps); the steps taken.
int steps_to_grip(World& w, int limit) {
    int n = 0;
    while (n < limit && !w.robot(0).connected) {
        w.step();
        ++n;
    }
    return n;
}
}  // namespace

TEST_CASE("the default jaws close on a ring within one step", "[mock][gripper]") {
    World w = slow_pair(WorldParams{}.sbot.gripper_jaw_speed);
    drive(w, 0, 0, 0, 0, GripperCommand::close);
    w.step();
    CHECK(w.robot(0).connected);
}

TEST_CASE("slow jaws take (open - gripped) / speed to reach a ring, and a close goes on under hold", "[mock][gripper]") {
    World w = slow_pair(0.7);  // 0.7 rad from open to the ring: 1 s, 10 steps
    drive(w, 0, 0, 0, 0, GripperCommand::close);
    w.step();
    CHECK_FALSE(w.robot(0).connected);
    CHECK(w.robot(0).aperture == Approx(0.93));
    CHECK(read(w, 0).gripper.aperture == Approx(0.93f));  // the reading follows the jaws
    drive(w, 0, 0, 0, 0, GripperCommand::hold);  // no new order: the close goes on
    CHECK(steps_to_grip(w, 30) == 9);
    CHECK(w.robot(0).aperture == Approx(0.30));
    CHECK(w.robot(0).swarmbot_size == 2);
    w.step();
    CHECK(w.robot(0).aperture == Approx(0.30));  // it stays on the ring
}

TEST_CASE("slow jaws closing on nothing end empty after open / speed", "[mock][gripper]") {
    World w = slow_pair(0.7, 0.05);  // beyond the reach
    drive(w, 0, 0, 0, 0, GripperCommand::close);
    int n = 0;
    while (n < 40 && !w.robot(0).gripper_closed) {
        w.step();
        ++n;
    }
    CHECK(n == 15);  // 1 rad at 0.07 rad per step
    CHECK(w.robot(0).aperture == 0.0);
    CHECK_FALSE(w.robot(0).connected);
}

TEST_CASE("slow jaws grip a ring only if it is between them when they reach its width", "[mock][gripper]") {
    // Out of reach when the close starts, in reach from the fifth step on: gripped at the tenth.
    World late = slow_pair(0.7, 0.05);
    drive(late, 0, 0, 0, 0, GripperCommand::close);
    step_n(late, 4);
    REQUIRE(late.set_pose(1, 1.0 + 0.126, 1.0, 2.0, 0.0).ok());
    CHECK(steps_to_grip(late, 30) == 6);
    // In reach when the close starts, gone before the jaws reach its width: closes empty.
    World gone = slow_pair(0.7);
    drive(gone, 0, 0, 0, 0, GripperCommand::close);
    step_n(gone, 4);
    REQUIRE(gone.set_pose(1, 1.5, 1.0, 2.0, 0.0).ok());
    CHECK(steps_to_grip(gone, 30) == 30);
    CHECK(gone.robot(0).aperture == 0.0);
    // In reach only after the jaws passed its width: not gripped.
    World passed = slow_pair(0.7, 0.05);
    drive(passed, 0, 0, 0, 0, GripperCommand::close);
    step_n(passed, 12);
    REQUIRE(passed.set_pose(1, 1.0 + 0.126, 1.0, 2.0, 0.0).ok());
    CHECK(steps_to_grip(passed, 30) == 30);
}

TEST_CASE("slow jaws: open lets go at once and the jaws then take time to open, and a close may start part-way", "[mock][gripper]") {
    World w = slow_pair(0.7);
    drive(w, 0, 0, 0, 0, GripperCommand::close);
    REQUIRE(steps_to_grip(w, 30) == 10);
    drive(w, 0, 0, 0, 0, GripperCommand::open);
    w.step();
    CHECK_FALSE(w.robot(0).connected);  // released in the first step
    CHECK(w.robot(0).swarmbot_size == 1);
    CHECK(w.robot(0).aperture == Approx(0.37));
    drive(w, 0, 0, 0, 0, GripperCommand::hold);
    step_n(w, 2);
    CHECK(w.robot(0).aperture == Approx(0.51));  // the open goes on under hold
    // Closing again from 0.51 rad reaches the ring's width in 3 steps.
    drive(w, 0, 0, 0, 0, GripperCommand::close);
    CHECK(steps_to_grip(w, 30) == 3);
}

}  // namespace mock_test_gripper

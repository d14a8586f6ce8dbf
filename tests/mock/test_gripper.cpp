// Gripping: geometry, readings, connection, release, merging; the force hook.
#include <cmath>

#include "support.hpp"

using namespace mock_test;

namespace {
// Robot 0 at (1, 1) heading +x; robot 1 in front at ring gap `gap`, `angle_deg` off the axis.
World pair(double gap, double angle_deg = 0.0, std::size_t robots = 2) {
    World w = make_world(bare_params(robots));
    const double d = 0.116 + gap, a = deg_to_rad(angle_deg);
    REQUIRE_FALSE(w.set_pose(0, 1.0, 1.0, 0.0, 0.0).has_value());
    REQUIRE_FALSE(w.set_pose(1, 1.0 + d * std::cos(a), 1.0 + d * std::sin(a), 2.0, 0.0).has_value());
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
    REQUIRE_FALSE(w.set_pose(1, 1.0 + 0.126, 1.0, 2.0, 0.0).has_value());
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
    REQUIRE_FALSE(w.set_pose(0, 1.0, 1.0, 0.0, 0.0).has_value());
    REQUIRE_FALSE(w.set_pose(1, 1.3, 1.0, 0.0, 0.0).has_value());
    REQUIRE_FALSE(w.set_pose(2, 1.6, 1.0, 0.0, 0.0).has_value());
    REQUIRE_FALSE(w.connect(1, 2, true).has_value());
    REQUIRE_FALSE(w.connect(0, 1, true).has_value());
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
    REQUIRE_FALSE(w.set_pose(0, 0.6, 1.0, 0.0, 0.0).has_value());
    REQUIRE_FALSE(w.set_pose(1, 1.0, 1.0, 0.0, 0.0).has_value());
    REQUIRE_FALSE(w.set_pose(2, 1.6, 1.0, pi_d / 2.0, 0.0).has_value());
    REQUIRE_FALSE(w.set_pose(3, 1.6, 0.5, pi_d / 2.0, 0.0).has_value());
    REQUIRE_FALSE(w.connect(0, 1, true).has_value());
    REQUIRE_FALSE(w.connect(3, 2, true).has_value());
    CHECK(w.swarmbot_count() == 2);
    // Bring robot 1 (released from robot 0 so that it may be placed) to robot 2's ring, re-attach
    // robot 0 behind it, then let robot 1 close on robot 2: the two swarm-bots become one.
    CHECK(w.connect(1, 2).has_value());  // robot 2 is 0.6 m away: not between the jaws
    CHECK(w.set_pose(1, 1.4, 1.0, 0.0, 0.0).has_value());  // members cannot be placed
    REQUIRE_FALSE(w.release(0).has_value());
    REQUIRE_FALSE(w.set_pose(1, 1.6 - 0.126, 1.0 + (w.robot(2).y - 1.0), 0.0, 0.0).has_value());
    REQUIRE_FALSE(w.connect(0, 1, true).has_value());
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
    REQUIRE_FALSE(w.set_pose(0, 0.5, 0.5, 0.7, 0.0).has_value());
    REQUIRE_FALSE(w.set_pose(1, 1.5, 1.0, 0.0, 0.0).has_value());
    CHECK(w.connect(0, 1).has_value());  // too far without force
    REQUIRE_FALSE(w.connect(0, 1, true).has_value());
    const RobotView a = w.robot(0), b = w.robot(1);
    CHECK(dist(a, b) == Approx(2.0 * p.sbot.radius + p.sbot.grip_gap));
    CHECK(std::atan2(b.y - a.y, b.x - a.x) == Approx(0.7));
    CHECK(a.connected);
    CHECK(w.connect(0, 1).has_value());  // already gripping
    CHECK(w.connect(1, 1).has_value());  // itself
}

TEST_CASE("gripper failures make a close fail, seeded", "[mock][gripper][faults]") {
    WorldParams p = bare_params(2);
    p.faults.gripper_failure_probability = 1.0;
    World w = make_world(p);
    REQUIRE_FALSE(w.set_pose(0, 1.0, 1.0, 0.0, 0.0).has_value());
    REQUIRE_FALSE(w.set_pose(1, 1.126, 1.0, 0.0, 0.0).has_value());
    drive(w, 0, 0, 0, 0, GripperCommand::close);
    w.step();
    CHECK_FALSE(w.robot(0).connected);
    CHECK(w.robot(0).aperture == 0.0);
}

TEST_CASE("a robot cannot grip the robot that grips it", "[mock][gripper]") {
    // Robots 0 and 1 face each other, each ring between the other's jaws.
    World w = make_world(bare_params(2));
    REQUIRE_FALSE(w.set_pose(0, 1.0, 1.0, 0.0, 0.0).has_value());
    REQUIRE_FALSE(w.set_pose(1, 1.126, 1.0, pi_d, 0.0).has_value());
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
    REQUIRE_FALSE(both.set_pose(0, 1.0, 1.0, 0.0, 0.0).has_value());
    REQUIRE_FALSE(both.set_pose(1, 1.126, 1.0, pi_d, 0.0).has_value());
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
    REQUIRE_FALSE(w.set_pose(0, 1.0, 1.0, 0.0, 0.0).has_value());
    REQUIRE_FALSE(w.set_pose(1, 1.126, 1.0, pi_d, 0.0).has_value());
    REQUIRE_FALSE(w.connect(1, 0).has_value());
    CHECK(w.connect(0, 1).has_value());
    CHECK(w.connect(0, 1, true).has_value());
    CHECK_FALSE(w.robot(0).connected);
    CHECK(w.robot(0).x == 1.0);  // a refused forced connection moves nothing
    CHECK(w.robot(0).y == 1.0);
}

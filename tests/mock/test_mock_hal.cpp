// SPDX-License-Identifier: MIT
// MockHAL: the SBotHAL lifecycle and what read()/write() exchange with the world.
#include <cmath>
#include <limits>

#include "support.hpp"

// One namespace per test file: helpers stay distinct in a unity build.
namespace mock_test_mock_hal {

using namespace mock_test;

static_assert(swarmbot::SBotHAL<swarmbot::mock::MockHAL>);

TEST_CASE("lifecycle: read and write need configure then activate", "[mock][hal]") {
    WorldResult r = World::create(bare_params(1));
    REQUIRE(r.ok());
    World& w = r.world();
    MockHAL& hal = w.hal(0);
    SensorSnapshot s;
    CHECK(hal.read(s).error == HalError::not_configured);
    CHECK(hal.activate().error == HalError::not_configured);
    CHECK(hal.write(ActuatorCommands{}).is_fault());
    CHECK(hal.status().is_fault());
    REQUIRE(hal.configure().ok());
    CHECK(hal.read(s).error == HalError::not_active);
    CHECK(hal.deactivate().error == HalError::not_active);
    REQUIRE(hal.activate().ok());
    CHECK(hal.read(s).ok());
    CHECK(hal.status().ok());
    CHECK(hal.configure().is_fault());  // not while active
    REQUIRE(hal.deactivate().ok());
    CHECK(hal.write(ActuatorCommands{}).error == HalError::not_active);
}

TEST_CASE("activate and deactivate command the safe state, gripper unchanged", "[mock][hal]") {
    World w = make_world(bare_params(2));
    REQUIRE(w.set_pose(0, 1.0, 1.0, 0.0, 0.0).ok());
    REQUIRE(w.set_pose(1, 1.125, 1.0, 0.0, 0.0).ok());
    ActuatorCommands c;
    c.left_track_speed = c.right_track_speed = 0.1f;
    c.leds.fill(Colour::red);
    c.gripper = GripperCommand::close;
    REQUIRE(w.hal(0).write(c).ok());
    w.step();
    REQUIRE(w.robot(0).connected);
    CHECK(w.robot(0).leds[3] == Colour::red);
    REQUIRE(w.hal(0).deactivate().ok());
    const double x = w.robot(0).x;
    w.step();
    CHECK(w.robot(0).x == x);              // tracks stopped
    CHECK(w.robot(0).leds[3] == Colour::off);
    CHECK(w.robot(0).connected);           // gripper unchanged
}

TEST_CASE("a command with a non-finite speed is refused and stops the robot", "[mock][hal]") {
    World w = make_world(bare_params(1));
    REQUIRE(w.set_pose(0, 1.0, 1.0, 0.0, 0.0).ok());
    drive(w, 0, 0.1, 0.1);
    ActuatorCommands bad;
    bad.left_track_speed = std::numeric_limits<float>::quiet_NaN();
    const HalStatus st = w.hal(0).write(bad);
    CHECK(st.is_fault());
    CHECK(st.error == HalError::device_error);
    CHECK(st.device == Device::traction);
    bad.left_track_speed = 0.0f;
    bad.turret_rotation_speed = std::numeric_limits<float>::infinity();
    CHECK(w.hal(0).write(bad).device == Device::turret);
    w.step();
    CHECK(w.robot(0).x == 1.0);
}

TEST_CASE("the world survives being moved: HALs still see it", "[mock][hal]") {
    World a = make_world(bare_params(2));
    REQUIRE(a.set_pose(1, 1.2, 1.0, 0.0, 0.0).ok());
    REQUIRE(a.set_pose(0, 1.0, 1.0, 0.0, 0.0).ok());
    World b = std::move(a);
    drive(b, 0, 0.1, 0.1);
    b.step();
    CHECK(b.robot(0).x > 1.0);
    CHECK(read(b, 0).proximity[0] > 0);
}

TEST_CASE("in_target_zone and all_in_target_zone follow the light", "[mock][hal]") {
    WorldParams p = bare_params(2);
    World w = make_world(p);
    CHECK_FALSE(w.all_in_target_zone());
    REQUIRE(w.set_pose(0, p.light.x - 0.2, p.light.y, 0.0, 0.0).ok());
    CHECK(w.robot(0).in_target_zone);
    CHECK_FALSE(w.all_in_target_zone());
    REQUIRE(w.set_pose(1, p.light.x - 0.1, p.light.y + 0.2, 0.0, 0.0).ok());
    CHECK(w.all_in_target_zone());
    CHECK(w.in_target_zone_count() == 2);
}

}  // namespace mock_test_mock_hal

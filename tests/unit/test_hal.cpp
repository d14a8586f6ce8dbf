// SPDX-License-Identifier: MIT
#include <catch2/catch.hpp>

#include "swarmbot/hal.hpp"

// One namespace per test file: helpers stay distinct in a unity build.
namespace unit_test_hal {

namespace {
// A minimal HAL written outside the library: proves the concept is implementable by users.
class StubHal {
public:
    swarmbot::HalStatus configure() { configured_ = true; return {}; }
    swarmbot::HalStatus activate() {
        if (!configured_) return swarmbot::HalStatus::failed(swarmbot::HalError::not_configured);
        active_ = true;
        last_ = swarmbot::ActuatorCommands::safe();
        return {};
    }
    swarmbot::HalStatus deactivate() { active_ = false; last_ = swarmbot::ActuatorCommands::safe(); return {}; }
    swarmbot::HalStatus read(swarmbot::SensorSnapshot& s) {
        if (!active_) return swarmbot::HalStatus::failed(swarmbot::HalError::not_active);
        s = swarmbot::SensorSnapshot{};
        return {};
    }
    swarmbot::HalStatus write(const swarmbot::ActuatorCommands& c) {
        if (!active_) return swarmbot::HalStatus::failed(swarmbot::HalError::not_active);
        last_ = c;
        return {};
    }
    swarmbot::HalStatus status() const { return {}; }
    swarmbot::ActuatorCommands last_{};

private:
    bool configured_ = false;
    bool active_ = false;
};
struct NotAHal {
    int read();
};
}  // namespace

static_assert(swarmbot::SBotHAL<StubHal>);
static_assert(!swarmbot::SBotHAL<NotAHal>);

TEST_CASE("a stub HAL written outside the library follows the lifecycle") {
    StubHal hal;
    swarmbot::SensorSnapshot s;
    CHECK(hal.activate().error == swarmbot::HalError::not_configured);
    CHECK(hal.configure().ok());
    CHECK(hal.read(s).error == swarmbot::HalError::not_active);
    CHECK(hal.activate().ok());
    CHECK(hal.read(s).ok());
    swarmbot::ActuatorCommands c;
    c.left_track_speed = 0.1f;
    CHECK(hal.write(c).ok());
    CHECK(hal.last_.left_track_speed == 0.1f);
    CHECK(hal.deactivate().ok());
    CHECK(hal.last_.left_track_speed == 0.0f);
}

TEST_CASE("the safe command stops tracks and turret, holds the gripper, and turns LEDs off") {
    constexpr auto safe = swarmbot::ActuatorCommands::safe();
    STATIC_REQUIRE(safe.left_track_speed == 0.0f);
    STATIC_REQUIRE(safe.right_track_speed == 0.0f);
    STATIC_REQUIRE(safe.turret_rotation_speed == 0.0f);
    STATIC_REQUIRE(safe.gripper == swarmbot::GripperCommand::hold);
    for (auto led : safe.leds) CHECK(led == swarmbot::Colour::off);
}

TEST_CASE("sensor and LED geometry: 15 sensors 24 degrees apart, 8 LEDs 45 degrees apart") {
    CHECK(swarmbot::proximity_sensor_bearing(1) == Approx(24.0 * swarmbot::pi / 180.0));
    CHECK(swarmbot::proximity_sensor_bearing(14) == Approx(336.0 * swarmbot::pi / 180.0));
    CHECK(swarmbot::led_bearing(2) == Approx(swarmbot::pi / 2));
    swarmbot::SensorSnapshot s;
    s.age[static_cast<std::size_t>(swarmbot::Device::camera)] = 0.3f;
    CHECK(s.age_of(swarmbot::Device::camera) == 0.3f);
    CHECK(std::string(swarmbot::device_name(swarmbot::Device::imu)) == "imu");
}

}  // namespace unit_test_hal

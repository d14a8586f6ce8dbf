// SPDX-License-Identifier: MIT
// SocketCanHAL without a CAN interface: the concept, the lifecycle, and a clear error when the
// interface does not exist (the HIL tests exercise it on a real kernel CAN stack).
#include <catch2/catch.hpp>

#include "swarmbot/hal/socketcan/socketcan_hal.hpp"

// One namespace per test file: helpers stay distinct in a unity build.
namespace socketcan_test_socketcan_hal {

using namespace swarmbot;
using namespace swarmbot::socketcan;

static_assert(SBotHAL<SocketCanHAL>);

TEST_CASE("calls out of lifecycle order are errors, not crashes", "[socketcan_hal]") {
    SocketCanHAL hal("swbnone0");
    SensorSnapshot s;
    CHECK(hal.read(s).error == HalError::not_configured);
    CHECK(hal.write(ActuatorCommands{}).error == HalError::not_configured);
    CHECK(hal.activate().error == HalError::not_configured);
    CHECK(hal.status().is_fault());
}

TEST_CASE("configuring on a missing interface reports interface_down", "[socketcan_hal]") {
    SocketCanHAL hal("swbnone0");
    const HalStatus st = hal.configure();
    CHECK(st.is_fault());
    CHECK(st.error == HalError::interface_down);
    CHECK(hal.last_can_error().kind == CanErrorKind::interface_down);
    SensorSnapshot s;
    CHECK(hal.read(s).error == HalError::not_configured);
}

TEST_CASE("an over-long interface name is refused", "[socketcan_hal]") {
    CanSocket sock;
    CHECK(sock.open("an-interface-name-longer-than-ifnamsiz").kind == CanErrorKind::interface_down);
    CHECK_FALSE(sock.is_open());
    Frame f;
    CHECK(sock.receive(f, 0).kind == RxKind::failure);
    CHECK(sock.send(f).kind == CanErrorKind::interface_down);
}

}  // namespace socketcan_test_socketcan_hal

// SPDX-License-Identifier: MIT
// Motor behaviours that keep state across ticks: a connected s-bot's track steering.
#include <catch2/catch.hpp>

#include <cmath>

#include "swarmbot/behaviours.hpp"

// One namespace per test file: helpers stay distinct in a unity build.
namespace unit_test_behaviours {

using namespace swarmbot;
using behaviours::TrackSteering;

namespace {
struct Steering {
    Parameters prm{};
    Percepts p{};
    TrackSteering tracks{};
    ActuatorCommands cmd{};
    std::uint64_t tick = 100;
    int hold_ticks() const { return static_cast<int>(std::lround(prm.connected_start_hold / prm.control_period)); }
    // One tick steering towards `bearing`; the tracks are taken as already pointing there.
    float drive(float bearing, float speed = 0.1f) {
        p.turret_angle = bearing;
        cmd = ActuatorCommands{};
        tracks.steer(cmd, p, prm, tick++, bearing, speed);
        return cmd.left_track_speed;
    }
};
}  // namespace

TEST_CASE("TrackSteering: a new motion turns the tracks for the start hold before any member drives") {
    Steering s;
    REQUIRE(s.hold_ticks() == 21);  // half a turn at the maximum turret speed: pi / 1.5 rad/s
    for (int k = 0; k < s.hold_ticks(); ++k) CHECK(s.drive(0.5f) == 0.0f);
    CHECK(s.drive(0.5f) == Approx(0.1f));
    // Going on in the same direction (small changes of the goal, as the light's bearing
    // drifts) does not stop it again.
    for (int k = 0; k < 50; ++k) CHECK(s.drive(0.5f + 0.01f * static_cast<float>(k)) > 0.0f);
}

TEST_CASE("TrackSteering: a jump of the goal (another direction) starts a new hold") {
    Steering s;
    for (int k = 0; k <= s.hold_ticks(); ++k) s.drive(0.0f);
    REQUIRE(s.drive(0.0f) > 0.0f);
    CHECK(s.drive(s.prm.connected_new_motion_jump * 0.9f) > 0.0f);  // within the jump: continuing
    CHECK(s.drive(pi / 2) == 0.0f);                                  // rotate the other way: hold
    for (int k = 1; k < s.hold_ticks(); ++k) CHECK(s.drive(pi / 2) == 0.0f);
    CHECK(s.drive(pi / 2) > 0.0f);
}

TEST_CASE("TrackSteering: a tick without steering (another behaviour ran) makes the next motion a new one") {
    Steering s;
    for (int k = 0; k <= s.hold_ticks(); ++k) s.drive(0.0f);
    REQUIRE(s.drive(0.0f) > 0.0f);
    ++s.tick;  // e.g. Wait, or light not visible: the s-bot stood still
    CHECK(s.drive(0.0f) == 0.0f);
}

TEST_CASE("TrackSteering: while holding the tracks still turn towards the goal") {
    Steering s;
    s.p.turret_angle = 0.0f;
    s.tracks.steer(s.cmd, s.p, s.prm, 0, pi / 2, 0.1f);
    CHECK(s.cmd.turret_rotation_speed == Approx(s.prm.max_turret_speed));
    CHECK(s.cmd.left_track_speed == 0.0f);
    CHECK(s.cmd.right_track_speed == 0.0f);
}

}  // namespace unit_test_behaviours

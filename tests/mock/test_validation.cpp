// SPDX-License-Identifier: MIT
// Bad world parameters are rejected with the parameter's name and a reason; nothing is clamped.
#include <cmath>
#include <cstring>
#include <limits>
#include <string>

#include "support.hpp"

// One namespace per test file: helpers stay distinct in a unity build.
namespace mock_test_validation {

using namespace mock_test;

namespace {
std::string rejected(const WorldParams& p) {
    auto e = validate(p);
    if (!e) return "";
    WorldResult r = World::create(p);
    REQUIRE_FALSE(r.ok());
    CHECK(std::strcmp(r.error().parameter, e->parameter) == 0);
    CHECK(std::strlen(e->reason) > 0);
    return e->parameter;
}
constexpr double not_a_number = std::numeric_limits<double>::quiet_NaN();
constexpr double infinite = std::numeric_limits<double>::infinity();
}  // namespace

TEST_CASE("default parameters are valid and kept as given", "[mock][validation]") {
    WorldParams p;
    CHECK_FALSE(validate(p).has_value());
    World w = make_world(p);
    CHECK(w.params().arena_length == p.arena_length);
    CHECK(w.params().hill.slope_deg == p.hill.slope_deg);
    CHECK(w.robot_count() == p.robots);
}

TEST_CASE("invalid sizes, angles, NaN and out-of-range values are rejected by name", "[mock][validation]") {
    auto with = [](auto change) {
        WorldParams p;
        change(p);
        return rejected(p);
    };
    CHECK(with([](WorldParams& p) { p.arena_length = 0.0; }) == "arena_length");
    CHECK(with([](WorldParams& p) { p.arena_length = -3.0; }) == "arena_length");
    CHECK(with([](WorldParams& p) { p.arena_width = not_a_number; }) == "arena_width");
    CHECK(with([](WorldParams& p) { p.arena_width = infinite; }) == "arena_width");
    CHECK(with([](WorldParams& p) { p.arena_length = 5000.0; }) == "arena_length");
    CHECK(with([](WorldParams& p) { p.hill.slope_deg = 90.0; }) == "hill.slope_deg");
    CHECK(with([](WorldParams& p) { p.hill.slope_deg = 95.0; }) == "hill.slope_deg");
    CHECK(with([](WorldParams& p) { p.hill.slope_deg = -1.0; }) == "hill.slope_deg");
    CHECK(with([](WorldParams& p) { p.hill.slope_deg = not_a_number; }) == "hill.slope_deg");
    CHECK(with([](WorldParams& p) { p.hill.angle_deg = not_a_number; }) == "hill.angle_deg");
    CHECK(with([](WorldParams& p) { p.hill.slope_deg = 20.0; p.hill.height = 0.0; }) == "hill.height");
    CHECK(with([](WorldParams& p) { p.hill.height = -0.1; }) == "hill.height");
    CHECK(with([](WorldParams& p) { p.hill.plateau_width = -0.1; }) == "hill.plateau_width");
    CHECK(with([](WorldParams& p) { p.hill.position = infinite; }) == "hill.position");
    CHECK(with([](WorldParams& p) { p.light = {4.0, 1.0}; }) == "light");
    CHECK(with([](WorldParams& p) { p.light = {1.0, -0.5}; }) == "light");
    CHECK(with([](WorldParams& p) { p.light.x = not_a_number; }) == "light.x");
    CHECK(with([](WorldParams& p) { p.light = {p.start_zone.centre.x, p.start_zone.centre.y}; }) == "light");
    CHECK(with([](WorldParams& p) { p.target_zone_radius = 0.0; }) == "target_zone_radius");
    CHECK(with([](WorldParams& p) { p.start_zone.length = 0.0; }) == "start_zone.length");
    CHECK(with([](WorldParams& p) { p.start_zone.width = -1.0; }) == "start_zone.width");
    CHECK(with([](WorldParams& p) { p.start_zone.centre.x = 0.1; }) == "start_zone");
    CHECK(with([](WorldParams& p) { p.sbot.radius = 0.0; }) == "sbot.radius");
    CHECK(with([](WorldParams& p) { p.sbot.radius = 1e-6; }) == "sbot.radius");
    CHECK(with([](WorldParams& p) { p.sbot.max_track_speed = not_a_number; }) == "sbot.max_track_speed");
    CHECK(with([](WorldParams& p) { p.sbot.com_height = -0.2; }) == "sbot.com_height");
    CHECK(with([](WorldParams& p) { p.sbot.support_radius = 1e-309; }) == "sbot.support_radius");
    CHECK(with([](WorldParams& p) { p.sbot.track_separation = 0.5; }) == "sbot.track_separation");
    CHECK(with([](WorldParams& p) { p.sbot.track_separation = std::numeric_limits<double>::denorm_min(); }) ==
          "sbot.track_separation");
    CHECK(with([](WorldParams& p) { p.sbot.gripper_tolerance_deg = 90.0; }) == "sbot.gripper_tolerance_deg");
    CHECK(with([](WorldParams& p) { p.sbot.grip_gap = 0.1; }) == "sbot.grip_gap");
    CHECK(with([](WorldParams& p) { p.sbot.aperture_open = 1e300; }) == "sbot.aperture_open");
    CHECK(with([](WorldParams& p) { p.sbot.aperture_closed = -0.1; }) == "sbot.aperture_closed");
    CHECK(with([](WorldParams& p) { p.sbot.aperture_gripped = not_a_number; }) == "sbot.aperture_gripped");
    CHECK(with([](WorldParams& p) { p.sbot.gripper_jaw_speed = 0.0; }) == "sbot.gripper_jaw_speed");
    CHECK(with([](WorldParams& p) { p.sbot.gripper_jaw_speed = not_a_number; }) == "sbot.gripper_jaw_speed");
    CHECK(with([](WorldParams& p) { p.sbot.connected_drive_efficiency = 0.0; }) == "sbot.connected_drive_efficiency");
    CHECK(with([](WorldParams& p) { p.sbot.connected_drive_efficiency = 1.01; }) == "sbot.connected_drive_efficiency");
    CHECK(with([](WorldParams& p) { p.sbot.connected_drive_efficiency = not_a_number; }) ==
          "sbot.connected_drive_efficiency");
    CHECK(with([](WorldParams& p) { p.sbot.connected_drive_efficiency = 1.0; }).empty());
    CHECK(with([](WorldParams& p) { p.sim.substeps = 0; }) == "sim.substeps");
    CHECK(with([](WorldParams& p) { p.faults.camera_miss_probability = 1.5; }) == "faults.camera_miss_probability");
    CHECK(with([](WorldParams& p) { p.faults.gripper_failure_probability = -0.1; }) == "faults.gripper_failure_probability");
    CHECK(with([](WorldParams& p) { p.faults.proximity_noise = not_a_number; }) == "faults.proximity_noise");
    CHECK(with([](WorldParams& p) { p.faults.accelerometer_noise_deg = -1.0; }) == "faults.accelerometer_noise_deg");
    CHECK(with([](WorldParams& p) { p.faults.frozen_robot = 4; }) == "faults.frozen_robot");
    CHECK(with([](WorldParams& p) { p.faults.frozen_robot = -2; }) == "faults.frozen_robot");
}

TEST_CASE("more robots than fit in the start zone are rejected, not squeezed", "[mock][validation]") {
    WorldParams p;
    const std::size_t fit = placement_slots(p.start_zone.length, p.start_zone.width, placement_pitch(p));
    CHECK(fit >= 8);  // the default start zone has room for the experiment's swarms
    p.robots = fit;
    CHECK_FALSE(validate(p).has_value());
    p.robots = fit + 1;
    CHECK(rejected(p) == "robots");
    // Without start-zone placement the whole arena counts.
    p.place_robots = false;
    CHECK_FALSE(validate(p).has_value());
    p.robots = 100000;
    CHECK(rejected(p) == "robots");
}

TEST_CASE("a big world for 3000 robots at 4 per m^2 is constructible", "[mock][validation]") {
    WorldParams p;
    p.arena_length = p.arena_width = std::sqrt(3000.0 / 4.0);
    p.start_zone = Zone{{0.5 * p.arena_length, 0.5 * p.arena_width}, p.arena_length, p.arena_width};
    p.light = {p.arena_length - 0.05, 0.5 * p.arena_width};
    p.robots = 3000;
    WorldResult r = World::create(p);
    REQUIRE(r.ok());
    CHECK(r.world().robot_count() == 3000);
}

}  // namespace mock_test_validation

// SPDX-License-Identifier: MIT
// The arena layout of a trial keeps the hill's slopes off the start zone and the target zone for
// every accepted hill angle, and leaves the default matrix's straight-on worlds as they were.
#include <catch2/catch.hpp>

#include <cmath>
#include <limits>

#include "swarmbot/experiment/scenario.hpp"
#include "swarmbot/experiment/trial.hpp"

using namespace swarmbot;
using namespace swarmbot::experiment;

namespace {
// Largest inclination under any robot's ring (centre and 16 points on its rim).
double worst_start_inclination(const mock::World& w) {
    double worst = 0.0;
    const double r = w.params().sbot.radius;
    for (std::size_t i = 0; i < w.robot_count(); ++i) {
        const mock::RobotView v = w.robot(i);
        worst = std::max(worst, w.inclination(v.x, v.y));
        for (int k = 0; k < 16; ++k) {
            const double a = k * 2.0 * pi_d / 16;
            worst = std::max(worst, w.inclination(v.x + r * std::cos(a), v.y + r * std::sin(a)));
        }
    }
    return worst;
}
}  // namespace

TEST_CASE("scenario: no s-bot starts on a slope and the light stands on flat ground, at any accepted angle") {
    for (double slope : {5.0, 10.0, 30.0, 45.0}) {
        for (double angle : {0.0, 30.0, 45.0, 60.0, 70.0, 80.0, 85.0, -60.0, 100.0, 180.0, 300.0}) {
            INFO("slope " << slope << " angle " << angle);
            REQUIRE(hill_angle_accepted(angle));
            for (std::uint64_t seed = 1; seed <= 5; ++seed) {
                auto created = mock::World::create(world_params(Scenario{slope, angle, 8, 600, 0}, seed));
                REQUIRE(created.ok());
                const mock::World& w = created.world();
                CHECK(worst_start_inclination(w) == 0.0);
                const mock::Point light = w.params().light;
                const double zone = w.params().target_zone_radius;
                for (int k = 0; k < 16; ++k) {
                    const double a = k * 2.0 * pi_d / 16;
                    CHECK(w.inclination(light.x + zone * std::cos(a), light.y + zone * std::sin(a)) == 0.0);
                }
            }
        }
    }
}

TEST_CASE("scenario: the default 3 m arena is kept on flat ground and for hills met straight on") {
    const mock::WorldParams defaults;
    for (double slope : {0.0, 10.0, 30.0}) {
        const mock::WorldParams w = world_params(Scenario{slope, 0.0, 3, 600, 0}, 1);
        CHECK(w.arena_length == defaults.arena_length);
        CHECK(w.light.x == defaults.light.x);
        CHECK(w.hill.position == defaults.hill.position);
    }
    // Oblique: the hill moves away from the start zone only as far as needed.
    const mock::WorldParams oblique = world_params(Scenario{30.0, 60.0, 3, 600, 0}, 1);
    CHECK(oblique.hill.position > defaults.hill.position);
    CHECK(oblique.arena_length > defaults.arena_length);
    CHECK(oblique.arena_length < 2.0 * defaults.arena_length);
}

TEST_CASE("scenario: ridges within 5 deg of parallel to the axis, and non-finite angles, are refused") {
    for (double angle : {86.0, 90.0, -90.0, 94.0, 270.0, 361.0, -400.0, std::nan(""), std::numeric_limits<double>::infinity()}) {
        INFO("angle " << angle);
        CHECK_FALSE(hill_angle_accepted(angle));
    }
    CHECK(folded_hill_angle_deg(120.0) == Approx(60.0));
    CHECK(folded_hill_angle_deg(-60.0) == Approx(60.0));
    CHECK(folded_hill_angle_deg(240.0) == Approx(60.0));
}

TEST_CASE("scenario: without explicit faults the noise level maps onto the mock's faults exactly as before") {
    // The mapping Scenario::noise documents, written out: results of runs without explicit
    // faults must not move by a bit.
    for (double noise : {0.0, 0.1, 0.25, 0.3, 0.7, 1.0}) {
        INFO("noise " << noise);
        Scenario sc{30.0, 60.0, 3, 600, noise};
        const mock::FaultParams f = world_params(sc, 1).faults;
        CHECK(f.camera_miss_probability == 0.1 * noise);
        CHECK(f.accelerometer_noise_deg == 2.0 * noise);
        CHECK(f.proximity_noise == 0.05 * noise);
        CHECK(f.gripper_failure_probability == 0.0);
        CHECK(f.frozen_robot == -1);
    }
}

TEST_CASE("scenario: explicit faults reach the world alone, and combine with noise as independent errors") {
    Scenario sc{30.0, 60.0, 3, 600, 0.0};
    sc.faults.camera_miss_probability = 0.3;
    sc.faults.accelerometer_noise_deg = 5.0;
    sc.faults.proximity_noise = 0.1;
    sc.faults.gripper_failure_probability = 0.2;
    sc.faults.frozen_robot = 2;
    mock::FaultParams f = world_params(sc, 1).faults;
    CHECK(f.camera_miss_probability == 0.3);
    CHECK(f.accelerometer_noise_deg == 5.0);
    CHECK(f.proximity_noise == 0.1);
    CHECK(f.gripper_failure_probability == 0.2);
    CHECK(f.frozen_robot == 2);
    REQUIRE(mock::World::create(world_params(sc, 1)).ok());

    sc.noise = 1.0;  // misses 10 %, accelerometer 2 deg, proximity 5 % on top
    f = world_params(sc, 1).faults;
    CHECK(f.camera_miss_probability == Approx(1.0 - 0.9 * 0.7));
    CHECK(f.accelerometer_noise_deg == Approx(std::sqrt(4.0 + 25.0)));
    CHECK(f.proximity_noise == Approx(std::sqrt(0.05 * 0.05 + 0.01)));
    CHECK(f.gripper_failure_probability == 0.2);
    CHECK(f.frozen_robot == 2);

    sc.faults.camera_miss_probability = 1.0;  // certain misses stay certain, never above 1
    CHECK(world_params(sc, 1).faults.camera_miss_probability == 1.0);
    // Non-finite faults are not clamped into range: the mock refuses them.
    sc.faults.camera_miss_probability = std::nan("");
    CHECK_FALSE(mock::World::create(world_params(sc, 1)).ok());
}

TEST_CASE("scenario: scenarios that differ only in their faults are different cells") {
    Scenario a{30.0, 60.0, 3, 600, 0.0};
    Scenario b = a;
    CHECK(a == b);
    b.faults.frozen_robot = 0;
    CHECK_FALSE(a == b);
    b = a;
    b.faults.gripper_failure_probability = 0.2;
    CHECK_FALSE(a == b);
}

TEST_CASE("trial: times are the tick count in tenths of a second, correctly rounded (2.3 s, not 2.3000000000000003)") {
    const TrialRecord r = run_trial(TrialSpec{StrategyId::preemptive, Scenario{}, 2});
    REQUIRE(r.success);
    REQUIRE(r.completion_time_s);
    REQUIRE(r.time_to_assemble_s);
    CHECK(*r.completion_time_s == static_cast<double>(r.ticks) / 10.0);
    const double assembled_ticks = std::round(*r.time_to_assemble_s * 10.0);
    CHECK(*r.time_to_assemble_s == assembled_ticks / 10.0);
}

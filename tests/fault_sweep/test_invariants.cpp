// SPDX-License-Identifier: MIT
// The invariant checker catches what it is there to catch: a NaN or an infinity injected into a
// pose, a snapshot, the percepts or a command, a state id that is not a leaf of the machine, and
// a trial record that did not end in success, topple or timeout. And it stays quiet on clean
// data, so a sweep's "0 violations" means something.
#include <catch2/catch.hpp>

#include <cmath>
#include <limits>
#include <string>

#include "invariants.hpp"

// One namespace per test file: helpers stay distinct in a unity build.
namespace fault_sweep_test_invariants {

using namespace swarmbot;
using namespace swarmbot::fault_sweep;

namespace {

constexpr float fnan = std::numeric_limits<float>::quiet_NaN();
constexpr float finf = std::numeric_limits<float>::infinity();

// A world of the sweep's scenario, for observe() (which reads poses from it).
mock::World sweep_world() {
    ex::Scenario sc;
    sc.hill_slope_deg = 30.0;
    sc.hill_angle_deg = 60.0;
    auto created = mock::World::create(ex::world_params(sc, 1));
    REQUIRE(created.ok());
    return std::move(created.world());
}

struct TickData {
    SensorSnapshot snapshot{};
    Percepts percepts{};
    ActuatorCommands command{};
    ex::RobotTick tick(std::size_t robot = 0, hsm::StateId state = 0, bool leaf = true) const {
        return ex::RobotTick{robot, snapshot, percepts, command, state, 7, leaf, false, false};
    }
};

bool mentions(const std::optional<std::string>& e, const std::string& what) {
    return e.has_value() && e->find(what) != std::string::npos;
}

}  // namespace

TEST_CASE("invariants: clean data passes every check") {
    CHECK_FALSE(check_pose(mock::RobotView{}));
    CHECK_FALSE(check_snapshot(SensorSnapshot{}));
    CHECK_FALSE(check_percepts(Percepts{}));
    CHECK_FALSE(check_command(ActuatorCommands{}));
    TickData d;
    CHECK_FALSE(check_state(d.tick()));
}

TEST_CASE("invariants: a NaN or an infinity in a pose is caught, naming the field") {
    mock::RobotView v;
    v.x = std::nan("");
    CHECK(mentions(check_pose(v), "x is NaN"));
    v = {};
    v.heading = std::numeric_limits<double>::infinity();
    CHECK(mentions(check_pose(v), "heading is infinite"));
    v = {};
    v.aperture = -std::numeric_limits<double>::infinity();
    CHECK(mentions(check_pose(v), "aperture"));
}

TEST_CASE("invariants: a NaN anywhere in the snapshot is caught, blobs only within their count") {
    SensorSnapshot s;
    s.accelerometer.y() = fnan;
    CHECK(mentions(check_snapshot(s), "accelerometer.y"));
    s = {};
    s.camera.blobs[3].bearing = fnan;
    CHECK_FALSE(check_snapshot(s));  // blob 3 is not one of the 0 valid blobs
    s.camera.count = 4;
    CHECK(mentions(check_snapshot(s), "camera.blobs[3].bearing"));
    s = {};
    s.age[static_cast<std::size_t>(Device::imu)] = finf;
    CHECK(mentions(check_snapshot(s), "imu"));
    s = {};
    s.camera.count = static_cast<std::uint8_t>(max_blobs + 1);
    CHECK(mentions(check_snapshot(s), "capacity"));
}

TEST_CASE("invariants: a NaN in any percept is caught") {
    Percepts p;
    p.green.distance = fnan;
    CHECK(mentions(check_percepts(p), "green.distance"));
    p = {};
    p.inclination = fnan;
    CHECK(mentions(check_percepts(p), "inclination"));
    p = {};
    p.proximity[14] = finf;
    CHECK(mentions(check_percepts(p), "proximity[14]"));
    p = {};
    p.uphill_bearing = -finf;
    CHECK(mentions(check_percepts(p), "uphill_bearing"));
}

TEST_CASE("invariants: a NaN in a command is caught") {
    ActuatorCommands c;
    c.turret_rotation_speed = fnan;
    CHECK(mentions(check_command(c), "turret_rotation_speed"));
}

TEST_CASE("invariants: an s-bot whose state is not a leaf of its machine is in an undefined state") {
    TickData d;
    CHECK(mentions(check_state(d.tick(0, hsm::no_state, false)), "not started"));
    CHECK(mentions(check_state(d.tick(0, 7, false)), "out of range"));
    CHECK(mentions(check_state(d.tick(0, 200, true)), "out of range"));
    CHECK(mentions(check_state(d.tick(0, 2, false)), "not a leaf"));
    ex::RobotTick overflowed = d.tick();
    overflowed.transition_chain_overflowed = true;
    CHECK(mentions(check_state(overflowed), "overflowed"));
}

TEST_CASE("invariants: a trial must end in success, topple or timeout, within its tick limit") {
    ex::TrialRecord r;
    r.failure = ex::Failure::none;
    r.success = true;
    r.completion_time_s = 12.3;
    r.ticks = 123;
    CHECK_FALSE(check_trial_end(r, 6000));
    CHECK(check_trial_end(r, 100));  // beyond the limit
    r.completion_time_s.reset();
    CHECK(check_trial_end(r, 6000));  // success without a time

    ex::TrialRecord t;
    t.failure = ex::Failure::timeout;
    t.ticks = 6000;
    CHECK_FALSE(check_trial_end(t, 6000));
    t.ticks = 5999;
    CHECK(mentions(check_trial_end(t, 6000), "not the limit"));

    ex::TrialRecord top;
    top.failure = ex::Failure::toppled;
    top.ticks = 50;
    CHECK(check_trial_end(top, 6000));  // no s-bot toppled
    top.toppled = 1;
    CHECK_FALSE(check_trial_end(top, 6000));

    ex::TrialRecord bad;
    bad.failure = ex::Failure::invalid;
    bad.error = "robots";
    CHECK(mentions(check_trial_end(bad, 6000), "invalid trial: robots"));
}

TEST_CASE("invariants: the checker counts each violation it observes and remembers the first") {
    mock::World world = sweep_world();
    ex::TrialSpec spec;
    spec.strategy = ex::StrategyId::coordination;
    spec.seed = 42;
    InvariantChecker checker(spec);
    TickData d;
    checker.observe(world, d.tick(0));
    checker.observe(world, d.tick(1));
    CHECK(checker.counts().violations() == 0);
    CHECK(checker.counts().robot_ticks == 2);

    d.percepts.red.bearing = fnan;  // injected NaN percept
    checker.observe(world, d.tick(2));
    d.percepts = {};
    d.command.left_track_speed = finf;
    checker.observe(world, d.tick(1, 9, true));  // and an out-of-range state
    const InvariantCounts& c = checker.counts();
    CHECK(c.nonfinite_percepts == 1);
    CHECK(c.nonfinite_command == 1);
    CHECK(c.undefined_state == 1);
    CHECK(c.violations() == 3);
    CHECK(c.first_violation.find("coordination seed 42") != std::string::npos);
    CHECK(c.first_violation.find("robot 2: percepts red.bearing is NaN") != std::string::npos);

    ex::TrialRecord never_ended;
    never_ended.failure = ex::Failure::invalid;
    const InvariantCounts done = checker.finish(never_ended);
    CHECK(done.unended_trials == 1);
    CHECK(done.trials == 1);
    CHECK(done.violations() == 4);
}

TEST_CASE("invariants: counts add up across trials, keeping the first violation found") {
    InvariantCounts a, b, sum;
    a.trials = 1;
    a.robot_ticks = 10;
    b.trials = 2;
    b.robot_ticks = 5;
    b.nonfinite_pose = 1;
    b.first_violation = "b";
    sum.add(a);
    CHECK(sum.violations() == 0);
    sum.add(b);
    CHECK(sum.trials == 3);
    CHECK(sum.robot_ticks == 15);
    CHECK(sum.violations() == 1);
    CHECK(sum.first_violation == "b");
}

TEST_CASE("invariants: a refused world is a violation in the sweep and a counted failure reason in the soak") {
    ex::TrialSpec spec;
    ex::TrialRecord refused;
    refused.failure = ex::Failure::invalid;
    refused.error = "arena_length";
    InvariantChecker sweep(spec);
    CHECK(sweep.finish(refused).unended_trials == 1);

    InvariantChecker soak(spec, RefusedWorlds::counted);
    const InvariantCounts c = soak.finish(refused);
    CHECK(c.violations() == 0);
    CHECK(c.refused_worlds == 1);

    // Only a world refused before any tick: an invalid record after ticks ran still violates.
    InvariantChecker late(spec, RefusedWorlds::counted);
    TickData d;
    mock::World world = sweep_world();
    late.observe(world, d.tick());
    CHECK(late.finish(refused).unended_trials == 1);
}

}  // namespace fault_sweep_test_invariants

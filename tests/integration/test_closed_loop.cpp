// SPDX-License-Identifier: MIT
// Closed loop on the kinematic mock: 3 s-bots, each strategy, flat ground and the 30 deg hill.
// Every figure below is printed so the test log shows what the model gives.
#include <catch2/catch.hpp>

#include <cstdio>

#include "swarmbot/experiment/experiment.hpp"

using namespace swarmbot::experiment;

namespace {
std::vector<TrialRecord> run_cell(StrategyId s, double slope, double angle, std::size_t trials, std::uint64_t seed = 1) {
    const Scenario sc{slope, angle, 3, default_time_limit_s, 0.0};
    auto records = run_trials(build_trials({s}, {sc}, trials, seed), 2);
    const CellSummary c = summarise_cell(s, sc, records);
    std::printf("closed loop: %-12s slope=%2.0f angle=%2.0f trials=%zu success=%.2f toppled=%.2f assembled=%.2f median_s=%.1f cycles=%.2f\n",
                strategy_name(s), slope, angle, c.trials, c.success_rate, c.toppled_rate, c.assembly_rate,
                c.median_time_s.value_or(-1.0), c.mean_retreat_cycles);
    return records;
}
}  // namespace

TEST_CASE("basic on flat ground: nobody assembles and every s-bot reaches the target zone") {
    for (const TrialRecord& r : run_cell(StrategyId::basic, 0, 0, 10)) {
        CHECK(r.success);
        CHECK_FALSE(r.assembled);
        CHECK(r.toppled == 0);
    }
}

TEST_CASE("basic on a 30 deg hill met straight on: the s-bots aggregate, assemble, and swarm-bots cross") {
    const auto records = run_cell(StrategyId::basic, 30, 0, 10);
    int crossed_as_three = 0;
    for (const TrialRecord& r : records) {
        CHECK(r.assembled);  // nobody crosses alone: they retreat and assemble
        if (r.success && r.swarmbot_size == 3) ++crossed_as_three;
    }
    // Swarm-bots that meet the hill with their axis across the slope topple (the mock's rule);
    // the others cross. Broken assembly or Connected Phototaxis would make this zero.
    CHECK(crossed_as_three >= 2);
}

TEST_CASE("independent execution only on a 30 deg hill: the s-bots topple") {
    for (const TrialRecord& r : run_cell(StrategyId::independent, 30, 0, 10)) {
        CHECK(r.failure == Failure::toppled);
        CHECK_FALSE(r.assembled);
    }
}

TEST_CASE("preemptive self-assembly assembles on flat ground too") {
    for (const TrialRecord& r : run_cell(StrategyId::preemptive, 0, 0, 10)) CHECK(r.assembled);
}

TEST_CASE("connected coordination on 30 deg hills at 0, 45 and 80 deg: assemble, retreat, rotate and cross") {
    for (double angle : {0.0, 45.0, 80.0}) {
        INFO("hill_angle " << angle);
        int crossed_after_retreat = 0, assembled = 0;
        for (const TrialRecord& r : run_cell(StrategyId::coordination, 30, angle, 10)) {
            assembled += r.assembled ? 1 : 0;
            if (r.success && r.retreat_cycles >= 1) ++crossed_after_retreat;
        }
        // At 80 deg an s-bot can topple on the nearby slope while the others are still
        // assembling (Self Assemble and Wait have no toppling check in the seed's controller):
        // one trial of these ten did, before the boards' resolution was modelled.
        CHECK(assembled >= (angle < 60.0 ? 10 : 9));
        CHECK(crossed_after_retreat >= 1);
    }
}

// Trials are cheap (a few ms each), so this comparison uses 200 trials per cell: with 20 the
// difference is within the noise (the default matrix's oblique cell has gone either way).
TEST_CASE("connected coordination beats basic on oblique hills, on the same seeds") {
    double coordination_sum = 0.0, basic_sum = 0.0;
    for (double angle : {45.0, 60.0, 80.0}) {
        auto rate = [&](StrategyId s) {
            std::size_t ok = 0;
            const auto records = run_cell(s, 30, angle, 200);
            for (const TrialRecord& r : records) ok += r.success ? 1 : 0;
            return static_cast<double>(ok) / static_cast<double>(records.size());
        };
        const double c = rate(StrategyId::coordination), b = rate(StrategyId::basic);
        coordination_sum += c;
        basic_sum += b;
        INFO("hill_angle " << angle << ": coordination " << c << ", basic " << b);
        CHECK(c >= b + 0.1);  // clearly above at every oblique angle: ten points or more
        if (angle == 45.0) CHECK(c >= b + 0.2);
    }
    const double c = coordination_sum / 3.0, b = basic_sum / 3.0;
    std::printf("closed loop: oblique hills (45, 60, 80 deg), 200 trials each: coordination %.3f, basic %.3f\n", c, b);
    CHECK(c >= b + 0.15);  // and pooled over the 600 trials
}

TEST_CASE("a trial is a pure function of its spec, whatever the number of jobs") {
    const auto specs = build_trials({StrategyId::basic, StrategyId::coordination}, {{30, 60, 3, 120, 0}}, 3, 7);
    const auto one = run_trials(specs, 1);
    const auto two = run_trials(specs, 2);
    REQUIRE(one.size() == two.size());
    for (std::size_t i = 0; i < one.size(); ++i) {
        CHECK(one[i].trajectory_hash == two[i].trajectory_hash);
        CHECK(one[i].ticks == two[i].ticks);
        CHECK(one[i].success == two[i].success);
    }
    CHECK(one[0].trajectory_hash != one[1].trajectory_hash);  // different seeds, different runs
}

namespace {
// Whether any s-bot is held by two others at the end of a trial (a branched swarm-bot).
class BranchWatch : public TrialObserver {
public:
    bool branched = false;
    void observe(const swarmbot::mock::World& world, const RobotTick& tick) override {
        if (tick.robot + 1 != world.robot_count()) return;  // once per tick
        std::vector<int> holders(world.robot_count(), 0);
        branched = false;
        for (std::size_t i = 0; i < world.robot_count(); ++i) {
            const int g = world.robot(i).grips;
            if (g >= 0 && ++holders[static_cast<std::size_t>(g)] >= 2) branched = true;
        }
    }
};
}  // namespace

// Connected coordination needs a chain with its lead at one end. Without the repairs of
// behaviours::note_grips (the held s-bot asks a second gripper to let go) and Self Assemble's
// no-grip-beside-an-assembled-s-bot rule, 19 of these 200 trials ended branched; with them 8.
TEST_CASE("connected coordination's swarm-bots end linear: few branched at the end of a trial") {
    int branched = 0;
    for (std::uint64_t seed = 1; seed <= 200; ++seed) {
        TrialSpec spec;
        spec.strategy = StrategyId::coordination;
        spec.scenario = Scenario{30, 60, 3, default_time_limit_s, 0.0};
        spec.seed = seed;
        BranchWatch watch;
        (void)run_trial(spec, nullptr, swarmbot::Parameters{}, &watch);
        branched += watch.branched ? 1 : 0;
    }
    std::printf("closed loop: coordination 30 deg, angle 60, 200 trials: %d end branched\n", branched);
    CHECK(branched <= 12);
}

TEST_CASE("connected coordination under 4 and 5 deg of accelerometer noise: hill detection and danger test stand clear of it") {
    // With the fixed 6 deg threshold flat ground read as a hill two ticks running about once in
    // four ticks, and the swarm-bots retreated from hills that were not there: 31.5% success at
    // 5 deg over these 200 trials. With the threshold raised to 2.5 estimated noise deviations
    // (AccelerometerNoise) and the verdict waiting on an uncertain mean: 48% (4 deg: 57%). With
    // the lone s-bots' danger test and Anti Phototaxis's slope reading the mean of the last
    // readings (AccelerometerNoise::topple_risk, on_slope): 71% (4 deg: 86%). With the lead's
    // Rotate turning to within 5 deg (Parameters::rotate_stop_tolerance): 74% (4 deg: 87%); with
    // the chain's retreat read from the gripped s-bot and the lead's wait after Rotate: 76% (88%).
    for (const double noise : {4.0, 5.0}) {
        Scenario sc{30, 60, 3, default_time_limit_s, 0.0};
        sc.faults.accelerometer_noise_deg = noise;
        const auto records = run_trials(build_trials({StrategyId::coordination}, {sc}, 200, 1), 2);
        const CellSummary c = summarise_cell(StrategyId::coordination, sc, records);
        std::printf("closed loop: coordination slope=30 angle=60 accelerometer noise %.0f deg trials=%zu success=%.3f\n",
                    noise, c.trials, c.success_rate);
        CHECK(c.success_rate >= (noise < 4.5 ? 0.78 : 0.62));
    }
}

TEST_CASE("a seed nobody gripped drives alone to the light in Connected Phototaxis, whatever its tracks' heading") {
    using B = swarmbot::strategies::Basic;
    for (const double track_angle : {0.0, 1.0, 2.0, 3.0}) {
        swarmbot::mock::WorldParams wp;
        wp.robots = 1;
        wp.seed = 1;
        auto made = swarmbot::mock::World::create(wp);
        REQUIRE(made.ok());
        swarmbot::mock::World& w = made.world();
        // Turret facing away from the light (+x), tracks turned `track_angle` relative to it.
        REQUIRE(w.set_pose(0, 0.35, 1.0, swarmbot::pi_d, track_angle).ok());
        swarmbot::Controller<B, swarmbot::mock::MockHAL> ctl(w.hal(0), 1);
        REQUIRE(w.hal(0).configure().ok());
        REQUIRE(w.hal(0).activate().ok());
        ctl.start_in<swarmbot::ConnectedPhototaxis<B, swarmbot::BaseRole>>();
        std::uint64_t ticks = 0;
        while (ticks < 600 && !w.robot(0).in_target_zone) {
            ctl.tick();
            w.step();
            ++ticks;
        }
        std::printf("alone in Connected Phototaxis: tracks at %.0f rad, reached the target zone after %.1f s\n", track_angle,
                    0.1 * static_cast<double>(ticks));
        CHECK(w.robot(0).in_target_zone);  // 2.25 m at 0.15 m/s: about 17 s
        CHECK(ctl.machine().is<swarmbot::ConnectedPhototaxis<B, swarmbot::BaseRole>>());
    }
}

namespace {
// Counts the grips a trial's controllers ordered (close commands) and, after the last tick, the
// grips held: on flat ground preemptive never lets go, so the difference is the closes that missed.
class GripCounter : public swarmbot::experiment::TrialObserver {
public:
    int closes = 0;
    int held = 0;
    void observe(const swarmbot::mock::World& world, const swarmbot::experiment::RobotTick& tick) override {
        if (tick.command.gripper == swarmbot::GripperCommand::close) ++closes;
        if (tick.robot + 1 < world.robot_count()) return;
        held = 0;
        for (std::size_t i = 0; i < world.robot_count(); ++i) held += world.robot(i).connected ? 1 : 0;
    }
};
}  // namespace

TEST_CASE("preemptive self-assembly with slow jaws (1 s from open to a ring): the controller waits for them and assembles") {
    // The controller watches the gripper's aperture after a close (Parameters::gripper_empty_aperture)
    // instead of giving the jaws a fixed two ticks, which on these jaws opened every close
    // before it reached the ring, and close it again from part-way: with that logic these
    // trials ratchet the jaws shut in 16 failed grips each before the ring is gripped.
    const WorldAdjustment slow_jaws = [](swarmbot::mock::WorldParams& w) { w.sbot.gripper_jaw_speed = 0.7; };
    int assembled_as_three = 0, reached = 0, failed_grips = 0;
    const int trials = 10;
    for (int t = 0; t < trials; ++t) {
        const TrialSpec spec{StrategyId::preemptive, Scenario{0.0, 0.0, 3, default_time_limit_s, 0.0}, 1u + static_cast<unsigned>(t)};
        GripCounter grips;
        const TrialRecord r = run_trial(spec, nullptr, swarmbot::Parameters{}, &grips, slow_jaws);
        const int failed = grips.closes - grips.held;
        std::printf("slow jaws: preemptive flat seed %llu success=%d swarmbot_size=%zu completion_s=%.1f failed_grips=%d\n",
                    static_cast<unsigned long long>(spec.seed), r.success ? 1 : 0, r.swarmbot_size,
                    r.completion_time_s.value_or(-1.0), failed);
        failed_grips += failed;
        assembled_as_three += r.swarmbot_size == 3 ? 1 : 0;
        reached += r.success ? 1 : 0;
    }
    CHECK(assembled_as_three >= 9);
    CHECK(reached >= 9);
    CHECK(failed_grips <= 2);  // a close is waited for, not repeated
}

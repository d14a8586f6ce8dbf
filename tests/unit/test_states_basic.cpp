// SPDX-License-Identifier: MIT
// The basic self-assembly response strategy's states, from scripted percepts: every sentence
// of the seed's state list (Figures 2 and 3).
#include <catch2/catch.hpp>

#include <cmath>

#include "state_harness.hpp"

// One namespace per test file: helpers stay distinct in a unity build.
namespace unit_test_states_basic {

using namespace swarmbot;
using swarmbot::testing::StateHarness;
using swarmbot::testing::see;
using swarmbot::testing::light_ahead;
using swarmbot::testing::obstacle_at;
using B = strategies::Basic;

TEST_CASE("Independent Phototaxis: blue, heads for the light, turning towards it") {
    StateHarness<B> h;
    h.start();
    REQUIRE(h.in<IndependentPhototaxis<B>>());
    h.percepts = light_ahead(0.0f);
    h.step();
    CHECK(h.all_leds(Colour::blue));
    CHECK(h.command.left_track_speed == Approx(h.params.max_track_speed));
    CHECK(h.command.right_track_speed == Approx(h.params.max_track_speed));
    h.percepts = light_ahead(deg_to_rad(30.0f));  // light to the left: right track faster
    h.step();
    CHECK(h.command.right_track_speed > h.command.left_track_speed);
    CHECK(h.command.left_track_speed > 0.0f);
    h.percepts = light_ahead(deg_to_rad(-150.0f));  // behind on the right: turn on the spot clockwise
    h.step();
    CHECK(h.command.left_track_speed > 0.0f);
    CHECK(h.command.right_track_speed < 0.0f);
    CHECK(h.in<IndependentPhototaxis<B>>());
}

TEST_CASE("Independent Phototaxis: maximum speed falls linearly with inclination") {
    StateHarness<B> h;
    h.start();
    auto speed_at = [&](float deg) {
        h.percepts = light_ahead(0.0f);
        h.percepts.inclination = deg_to_rad(deg);
        h.step();
        return h.command.left_track_speed;
    };
    const float s0 = speed_at(0.0f), s5 = speed_at(5.0f), s10 = speed_at(10.0f);
    CHECK(s5 < s0);
    CHECK(s10 < s5);
    CHECK((s0 - s5) == Approx(s5 - s10).epsilon(1e-3));  // linear
    CHECK(s10 == Approx(h.params.max_track_speed * (1.0f - 10.0f * h.params.speed_reduction_per_degree)));
    CHECK(h.in<IndependentPhototaxis<B>>());
}

TEST_CASE("Independent Phototaxis: danger of toppling, red or green -> Anti Phototaxis") {
    for (int why = 0; why < 3; ++why) {
        StateHarness<B> h;
        h.start();
        h.percepts = light_ahead();
        if (why == 0) {
            h.percepts.inclination = h.params.topple_danger_inclination + 0.01f;
            h.percepts.topple_danger = true;
        }
        if (why == 1) see(h.percepts.red, 1.0f, 0.3f);
        if (why == 2) see(h.percepts.green, -2.0f, 0.45f);
        h.step();
        CHECK(h.in<AntiPhototaxis<B>>());
    }
}

TEST_CASE("Independent Phototaxis: proximity over the threshold -> Avoid Obstacle -> back when clear") {
    StateHarness<B> h;
    h.start();
    h.percepts = light_ahead();
    obstacle_at(h.percepts, 0);  // straight ahead
    h.step();
    REQUIRE(h.in<AvoidObstacle<B>>());
    h.step();
    CHECK(h.all_leds(Colour::blue));
    // Obstacle ahead: it turns away (the tracks counter-rotate).
    CHECK(h.command.left_track_speed * h.command.right_track_speed < 0.0f);
    h.percepts = light_ahead();
    obstacle_at(h.percepts, 4);  // on the left (96 deg): it drives off to the right, away
    h.step();
    CHECK(h.command.left_track_speed > h.command.right_track_speed);
    h.percepts = light_ahead();
    h.step();
    CHECK(h.in<IndependentPhototaxis<B>>());
}

TEST_CASE("Avoid Obstacle: slower on a slope, danger of toppling -> Anti Phototaxis (our additions)") {
    StateHarness<B> h;
    h.start();
    h.percepts = light_ahead();
    obstacle_at(h.percepts, 7);  // behind-left (168 deg): it drives ahead, away
    h.step();
    REQUIRE(h.in<AvoidObstacle<B>>());
    h.step();
    const float flat_speed = h.command.left_track_speed + h.command.right_track_speed;
    REQUIRE(flat_speed > 0.0f);
    h.percepts.inclination = deg_to_rad(8.0f);
    h.step();
    CHECK(h.command.left_track_speed + h.command.right_track_speed < 0.7f * flat_speed);  // 8 deg: 0.6 of max
    h.percepts.topple_danger = true;
    h.step();
    CHECK(h.in<AntiPhototaxis<B>>());
}

TEST_CASE("Independent execution only: Anti Phototaxis is never entered") {
    using I = strategies::Independent;
    static_assert(!strategy_machine<I>::contains<AntiPhototaxis<I>>);
    StateHarness<I> h;
    h.start();
    h.percepts = light_ahead();
    h.percepts.topple_danger = true;
    see(h.percepts.red, 0.0f, 0.05f);
    see(h.percepts.green, 0.0f, 0.05f);
    h.step(50);
    CHECK(h.in<IndependentPhototaxis<I>>());
    CHECK(h.command.left_track_speed > 0.0f);
}

TEST_CASE("Anti Phototaxis: green, retreats from the light at reduced speed for the set time, then Aggregate") {
    StateHarness<B> h;
    h.start_in<AntiPhototaxis<B>>();
    h.percepts = light_ahead(pi);  // light behind: away is straight ahead
    const int ticks = static_cast<int>(std::lround(h.params.anti_phototaxis_duration / h.params.control_period));
    h.step();
    CHECK(h.all_leds(Colour::green));
    const float expected = h.params.max_track_speed * h.params.anti_phototaxis_speed_fraction;
    CHECK(h.command.left_track_speed == Approx(expected));
    CHECK(h.command.right_track_speed == Approx(expected));
    h.step(ticks - 1);  // `ticks` ticks of retreat in all
    CHECK(h.in<AntiPhototaxis<B>>());
    h.step();
    CHECK(h.in<Aggregate<B>>());
}

TEST_CASE("Anti Phototaxis: pauses (does not avoid) while an obstacle is in its path") {
    StateHarness<B> h;
    h.start_in<AntiPhototaxis<B>>();
    h.percepts = light_ahead(pi);
    obstacle_at(h.percepts, 0);
    h.step();
    CHECK(h.machine.state<AntiPhototaxis<B>>().paused);
    CHECK(h.command.left_track_speed == 0.0f);
    CHECK(h.command.right_track_speed == 0.0f);
    CHECK(h.in<AntiPhototaxis<B>>());  // no Avoid Obstacle
    h.percepts = light_ahead(pi);
    obstacle_at(h.percepts, 7);  // behind (168 deg): not in its path
    h.step();
    CHECK_FALSE(h.machine.state<AntiPhototaxis<B>>().paused);
    CHECK(h.command.left_track_speed > 0.0f);
}

TEST_CASE("Anti Phototaxis on a slope: turns on the spot to face downhill, then retreats straight down") {
    StateHarness<B> h;
    h.start_in<AntiPhototaxis<B>>();
    h.percepts = light_ahead(0.0f);
    h.percepts.hill_detected = true;
    h.percepts.inclination = deg_to_rad(12.0f);
    h.percepts.uphill_bearing = deg_to_rad(60.0f);  // an oblique slope: downhill is at -120 deg
    h.percepts.turret_angle = deg_to_rad(-150.0f);  // 30 deg off downhill (and 30 deg off "away from the light")
    h.step();
    CHECK(h.command.left_track_speed == Approx(-h.command.right_track_speed));  // turning on the spot
    h.percepts.turret_angle = deg_to_rad(-125.0f);
    h.step();
    CHECK(h.command.left_track_speed > 0.0f);
    CHECK(h.command.right_track_speed > 0.0f);
}

TEST_CASE("Aggregate: green, and red close -> Self Assemble (red has precedence over green)") {
    StateHarness<B> h;
    h.start_in<Aggregate<B>>();
    h.percepts = light_ahead();
    see(h.percepts.green, 0.0f, 0.05f);
    see(h.percepts.red, 0.5f, 0.07f);
    h.step();
    CHECK(h.in<SelfAssemble<B>>());
}

TEST_CASE("Aggregate: red far -> approach red, even with green close") {
    StateHarness<B> h;
    h.start_in<Aggregate<B>>();
    h.percepts = light_ahead();
    see(h.percepts.red, deg_to_rad(40.0f), 0.3f);
    see(h.percepts.green, 0.0f, 0.05f);
    for (int i = 0; i < 200; ++i) {
        h.step();
        REQUIRE(h.in<Aggregate<B>>());  // never seeds while red is seen
    }
    CHECK(h.all_leds(Colour::green));
    CHECK(h.command.right_track_speed > h.command.left_track_speed);  // turns left, towards red
    CHECK(h.command.left_track_speed > 0.0f);
}

TEST_CASE("Aggregate: green far -> approach green, nothing seen -> random walk") {
    StateHarness<B> h;
    h.start_in<Aggregate<B>>();
    h.percepts = light_ahead();
    see(h.percepts.green, deg_to_rad(-30.0f), 0.3f);
    h.step();
    CHECK(h.command.left_track_speed > h.command.right_track_speed);  // turns right, towards green
    CHECK(h.in<Aggregate<B>>());
    h.percepts = light_ahead();
    float min_diff = 1, max_diff = -1;
    for (int i = 0; i < 299; ++i) {
        h.step();
        const float d = h.command.right_track_speed - h.command.left_track_speed;
        min_diff = std::min(min_diff, d);
        max_diff = std::max(max_diff, d);
        REQUIRE(h.command.left_track_speed + h.command.right_track_speed > 0.0f);  // keeps moving
    }
    CHECK(min_diff < -0.01f);  // it turned both ways
    CHECK(max_diff > 0.01f);
    CHECK(h.in<Aggregate<B>>());
    // lonely_seed: having seen neither red nor green for lonely_aggregate_time (300 ticks), it seeds.
    h.step();
    CHECK(h.in<AssemblySeed<B>>());
}

TEST_CASE("Aggregate: green close and no red -> Assembly Seed with probability 0.04 per tick") {
    StateHarness<B> h;
    h.percepts = light_ahead();
    see(h.percepts.green, 0.0f, 0.05f);
    const int n = 100000;
    int seeds = 0;
    h.start_in<Aggregate<B>>();
    for (int i = 0; i < n; ++i) {
        h.step();
        if (h.in<AssemblySeed<B>>()) {
            ++seeds;
            h.start_in<Aggregate<B>>();
        }
    }
    const double p = h.params.seed_probability;
    const double sd = std::sqrt(n * p * (1 - p));
    CHECK(std::abs(seeds - n * p) < 3 * sd);
}

TEST_CASE("Assembly Seed: red and stationary, and with no red for 3 s -> Wait, remembering it seeded") {
    StateHarness<B> h;
    h.start_in<AssemblySeed<B>>();
    h.percepts = light_ahead();
    see(h.percepts.green, 0.0f, 0.05f);
    const int ticks = static_cast<int>(std::lround(h.params.seed_timeout / h.params.control_period));
    h.step(ticks);
    CHECK(h.all_leds(Colour::red));
    CHECK(h.command.left_track_speed == 0.0f);
    CHECK(h.command.right_track_speed == 0.0f);
    CHECK(h.in<AssemblySeed<B>>());
    CHECK_FALSE(h.memory.assembly.seeded);
    h.step();
    CHECK(h.in<Wait<B>>());
    CHECK(h.memory.assembly.seeded);
}

TEST_CASE("Assembly Seed: two nearby seeds see each other's red within 3 s and both revert to Aggregate") {
    StateHarness<B> a, b;
    a.start_in<AssemblySeed<B>>();
    b.start_in<AssemblySeed<B>>();
    for (int i = 0; i < 5 && (a.in<AssemblySeed<B>>() || b.in<AssemblySeed<B>>()); ++i) {
        // Each sees the other's LEDs from the previous tick.
        a.percepts = light_ahead();
        b.percepts = light_ahead();
        if (b.all_leds(Colour::red)) see(a.percepts.red, 0.0f, 0.075f);
        if (a.all_leds(Colour::red)) see(b.percepts.red, pi, 0.075f);
        if (i == 0) {  // on the first tick neither has lit its LEDs yet
            see(a.percepts.red, 0.0f, 0.075f);
            see(b.percepts.red, pi, 0.075f);
        }
        a.step();
        b.step();
    }
    CHECK(a.in<Aggregate<B>>());
    CHECK(b.in<Aggregate<B>>());
    CHECK_FALSE(a.memory.assembly.seeded);
    CHECK_FALSE(b.memory.assembly.seeded);
}

TEST_CASE("Assembly Seed: red appearing after the competing-seed window is an assembled s-bot") {
    StateHarness<B> h;
    h.start_in<AssemblySeed<B>>();
    h.percepts = light_ahead();
    see(h.percepts.green, 0.3f, 0.07f);
    const int window = static_cast<int>(std::lround(h.params.competing_seed_window / h.params.control_period));
    h.step(window);
    see(h.percepts.red, 0.3f, 0.07f);  // the neighbour gripped this seed and turned red
    h.percepts.attached_count = 1;      // its red touches this seed's ring
    h.step(5);
    CHECK(h.in<AssemblySeed<B>>());
    CHECK(h.all_leds(Colour::red));
}

TEST_CASE("Assembly Seed: within 3 s, red that does not touch a seed nobody grips is another swarm-bot: -> Aggregate") {
    StateHarness<B> h;
    h.start_in<AssemblySeed<B>>();
    h.percepts = light_ahead();
    h.step(20);                        // 2 s, past the competing-seed window
    see(h.percepts.red, 0.3f, 0.25f);  // an assembled s-bot of another swarm-bot
    h.step();
    CHECK(h.in<Aggregate<B>>());
    // The same red once an s-bot has gripped this seed: its own swarm-bot's.
    StateHarness<B> gripped;
    gripped.start_in<AssemblySeed<B>>();
    gripped.percepts = light_ahead();
    gripped.step(20);
    gripped.memory.assembly.invitation.gripped_by_another = true;
    see(gripped.percepts.red, 0.3f, 0.25f);
    gripped.step();
    CHECK(gripped.in<AssemblySeed<B>>());
}

TEST_CASE("Assembly Seed: red seen only after the timeout does not revert (it is an assembling s-bot's)") {
    StateHarness<B> h;
    h.start_in<AssemblySeed<B>>();
    h.percepts = light_ahead();
    see(h.percepts.green, 0.0f, 0.05f);
    h.step(static_cast<int>(std::lround(h.params.seed_timeout / h.params.control_period)));
    see(h.percepts.red, 0.0f, 0.06f);
    h.step();
    CHECK(h.in<Wait<B>>());
}

namespace {
// A network that drives straight ahead and always wants to grip (test weights, not evolved).
constexpr PerceptronWeights forward_and_grip{0, 0, 0, 0, 1.0f, 0, 0, 0, 0, 1.0f, 0, 0, 0, 0, 5.0f};
// Self Assemble with `weights`, a red LED 6 cm ahead and something between the jaws: the
// grasping requirements are met.
void start_in_reach_of_red(StateHarness<B>& h, const PerceptronWeights& weights = forward_and_grip) {
    h.start_in<SelfAssemble<B>>();
    h.machine.state<SelfAssemble<B>>().weights = &weights;
    h.percepts = light_ahead();
    see(h.percepts.red, 0.0f, 0.06f);
    h.percepts.front_colour = Colour::red;
    h.percepts.front_distance = 0.06f;
    h.percepts.gripper.object_between_jaws = true;
}
}

TEST_CASE("Self Assemble: the perceptron's o1, o2 drive the tracks") {
    StateHarness<B> h;
    h.start_in<SelfAssemble<B>>();
    h.machine.state<SelfAssemble<B>>().weights = &forward_and_grip;
    h.percepts = light_ahead();
    see(h.percepts.red, 0.0f, 0.07f);
    h.step();
    const float expected = std::tanh(1.0f) * h.params.max_track_speed * h.params.self_assemble_speed_fraction;
    CHECK(h.command.left_track_speed == Approx(expected));
    CHECK(h.command.right_track_speed == Approx(expected));
    CHECK(h.all_leds(Colour::green));
    CHECK(h.command.gripper != GripperCommand::close);  // requirements not met: nothing between the jaws
}

TEST_CASE("Self Assemble: o3 > 0.5 and grasping requirements met -> close, connected -> Wait") {
    StateHarness<B> h;
    start_in_reach_of_red(h);
    h.step();
    CHECK(h.command.gripper == GripperCommand::close);
    h.percepts.gripper.connected = true;
    h.percepts.gripper.aperture = 0.3f;
    h.step();
    CHECK(h.in<Wait<B>>());
}

TEST_CASE("Self Assemble, our addition: pressed forward against something without a grip, it backs off and turns") {
    StateHarness<B> h;
    h.start_in<SelfAssemble<B>>();
    h.machine.state<SelfAssemble<B>>().weights = &forward_and_grip;  // drives straight ahead
    h.percepts = light_ahead();
    obstacle_at(h.percepts, 0);  // pressed against something; nothing between the jaws: no grip
    const int stuck = ticks_of(h.params.self_assemble_stuck_time, h.params);
    const int back = ticks_of(h.params.self_assemble_back_off_time, h.params);
    const int turn = ticks_of(h.params.self_assemble_turn_time, h.params);
    REQUIRE(stuck > 2);
    SECTION("after the stuck time: back off, turn on the spot, then the perceptron again") {
        h.step(stuck);
        CHECK(h.command.left_track_speed > 0.0f);  // the perceptron, up to the tick that sets it off
        for (int i = 0; i < back; ++i) {
            h.step();
            REQUIRE(h.command.left_track_speed < 0.0f);
            REQUIRE(h.command.right_track_speed == h.command.left_track_speed);
        }
        for (int i = 0; i < turn; ++i) {
            h.step();
            REQUIRE(h.command.left_track_speed != 0.0f);
            REQUIRE(h.command.right_track_speed == -h.command.left_track_speed);
        }
        h.step();
        CHECK(h.command.left_track_speed > 0.0f);
        CHECK(h.command.right_track_speed == h.command.left_track_speed);
        CHECK(h.in<SelfAssemble<B>>());
    }
    SECTION("contact lost for a tick: the time starts again") {
        h.step(stuck - 1);
        h.percepts.obstacle = false;
        h.percepts.proximity_over[0] = false;
        h.step();
        obstacle_at(h.percepts, 0);
        for (int i = 0; i < stuck; ++i) {
            h.step();
            REQUIRE(h.command.left_track_speed > 0.0f);
        }
        h.step();
        CHECK(h.command.left_track_speed < 0.0f);
    }
}

TEST_CASE("Self Assemble: in danger of toppling it drives downhill and does not grip (our addition)") {
    StateHarness<B> h;
    start_in_reach_of_red(h);
    h.percepts.inclination = deg_to_rad(12.0f);
    h.percepts.topple_danger = true;
    h.percepts.uphill_bearing = pi;  // uphill behind: downhill is straight ahead
    h.step();
    CHECK(h.command.gripper != GripperCommand::close);
    CHECK(h.command.left_track_speed > 0.0f);
    CHECK(h.command.right_track_speed == Approx(h.command.left_track_speed));
    CHECK(h.all_leds(Colour::green));
    CHECK(h.in<SelfAssemble<B>>());
    h.percepts.uphill_bearing = 0.0f;  // uphill ahead: it turns round on the spot
    h.step();
    CHECK(h.command.left_track_speed == Approx(-h.command.right_track_speed));
    CHECK(h.command.left_track_speed != 0.0f);
    h.percepts.topple_danger = false;  // out of danger: assembles again
    h.step();
    CHECK(h.command.gripper == GripperCommand::close);
}

namespace {
// Self Assemble with a red s-bot between the open jaws: the first step closes them.
SelfAssemble<B>& close_on_red(StateHarness<B>& h) {
    h.start_in<SelfAssemble<B>>();
    auto& sa = h.machine.state<SelfAssemble<B>>();
    sa.weights = &forward_and_grip;
    h.percepts = light_ahead();
    see(h.percepts.red, 0.0f, 0.06f);
    h.percepts.front_colour = Colour::red;
    h.percepts.front_distance = 0.06f;
    h.percepts.gripper.object_between_jaws = true;
    h.step();
    REQUIRE(h.command.gripper == GripperCommand::close);
    return sa;
}
}  // namespace

TEST_CASE("Self Assemble: a failed grip opens the gripper and keeps trying") {
    StateHarness<B> h;
    auto& sa = close_on_red(h);
    h.percepts.gripper.aperture = 0.5f;  // the jaws are closing: it stands and waits
    h.step();
    CHECK(h.command.gripper == GripperCommand::hold);
    CHECK(h.command.left_track_speed == 0.0f);
    CHECK(sa.failed_grips == 0);
    h.percepts.gripper.aperture = 0.0f;  // closed on nothing: open and go on
    h.step();
    CHECK(h.command.gripper == GripperCommand::open);
    CHECK(sa.failed_grips == 1);
    CHECK(h.in<SelfAssemble<B>>());
    h.percepts.gripper.aperture = 0.5f;  // still opening: no close yet
    h.step();
    CHECK(h.command.gripper != GripperCommand::close);
    h.percepts.gripper.aperture = 1.0f;  // open again
    h.step();
    CHECK(h.command.gripper == GripperCommand::close);  // tries again
}

TEST_CASE("Self Assemble: slow jaws that grip -> Wait, and a close that never ends is given up after gripper_close_timeout") {
    StateHarness<B> h;
    auto& sa = close_on_red(h);
    // The jaws take 1 s to reach the ring: 10 ticks of waiting, then connected.
    for (int i = 0; i < 10; ++i) {
        h.percepts.gripper.aperture = 1.0f - 0.07f * static_cast<float>(i + 1);
        h.step();
        REQUIRE(h.in<SelfAssemble<B>>());
        CHECK(h.command.gripper != GripperCommand::open);
    }
    h.percepts.gripper.connected = true;
    h.step();
    CHECK(h.in<Wait<B>>());
    CHECK(sa.failed_grips == 0);

    // A gripper stuck half-way: opened after the timeout, not before.
    StateHarness<B> s;
    auto& stuck = close_on_red(s);
    s.percepts.gripper.aperture = 0.6f;
    const int timeout = static_cast<int>(std::lround(s.params.gripper_close_timeout / s.params.control_period));
    s.step(timeout - 1);
    CHECK(stuck.failed_grips == 0);
    CHECK(s.command.gripper != GripperCommand::open);
    s.step();
    CHECK(s.command.gripper == GripperCommand::open);
    CHECK(stuck.failed_grips == 1);
}

TEST_CASE("Self Assemble: no grip for self_assemble_give_up_time -> Wait, as a seed (our addition)") {
    StateHarness<B> h;
    h.start_in<SelfAssemble<B>>();
    h.machine.state<SelfAssemble<B>>().weights = &forward_and_grip;
    h.percepts = light_ahead();
    see(h.percepts.red, 0.0f, 0.12f);  // red in front but out of reach: it never grips
    const int give_up = static_cast<int>(std::lround(h.params.self_assemble_give_up_time / h.params.control_period));
    h.step(give_up);  // ticks 0 .. give_up - 1: still trying
    REQUIRE(h.in<SelfAssemble<B>>());
    CHECK(h.command.left_track_speed > 0.0f);
    CHECK_FALSE(h.memory.assembly.seeded);
    h.step();
    CHECK(h.in<Wait<B>>());
    CHECK(h.memory.assembly.seeded);  // the lead, should connected coordination follow
    h.step();
    CHECK(h.all_leds(Colour::red));  // invites grips, stationary
    CHECK(h.command.left_track_speed == 0.0f);
}

TEST_CASE("Self Assemble: a grip just before the give-up still counts") {
    StateHarness<B> h;
    h.percepts = light_ahead();
    h.start_in<SelfAssemble<B>>();
    h.machine.state<SelfAssemble<B>>().weights = &forward_and_grip;
    see(h.percepts.red, 0.0f, 0.12f);
    const int give_up = static_cast<int>(std::lround(h.params.self_assemble_give_up_time / h.params.control_period));
    h.step(give_up - 1);
    h.percepts.front_colour = Colour::red;
    h.percepts.front_distance = 0.06f;
    h.percepts.gripper.object_between_jaws = true;
    h.step();
    REQUIRE(h.command.gripper == GripperCommand::close);
    h.percepts.gripper.connected = true;
    h.step();  // past the give-up time, but closing: the grip decides
    CHECK(h.in<Wait<B>>());
    CHECK_FALSE(h.memory.assembly.seeded);
}

TEST_CASE("Self Assemble: a green s-bot between the jaws (nearer than the red one) is not gripped") {
    StateHarness<B> h;
    h.start_in<SelfAssemble<B>>();
    h.machine.state<SelfAssemble<B>>().weights = &forward_and_grip;
    h.percepts = light_ahead();
    see(h.percepts.red, 0.0f, 0.085f);
    see(h.percepts.green, 0.05f, 0.06f);
    h.percepts.front_colour = Colour::green;
    h.percepts.front_distance = 0.06f;
    h.percepts.gripper.object_between_jaws = true;
    h.step(5);
    CHECK(h.command.gripper != GripperCommand::close);
    CHECK(h.in<SelfAssemble<B>>());
}

TEST_CASE("Self Assemble: a zero network with o3 = 0.5 never closes the gripper") {
    constexpr PerceptronWeights zero{};
    StateHarness<B> h;
    start_in_reach_of_red(h, zero);
    h.step(10);
    CHECK(h.command.gripper != GripperCommand::close);
}

TEST_CASE("Wait: red and stationary while any green is seen, -> Connected Phototaxis when none is") {
    StateHarness<B> h;
    h.start_in<Wait<B>>();
    h.percepts = light_ahead();
    see(h.percepts.green, 2.0f, 0.45f);
    for (int i = 0; i < 100; ++i) {
        h.step();
        REQUIRE(h.in<Wait<B>>());
    }
    CHECK(h.all_leds(Colour::red));
    CHECK(h.command.left_track_speed == 0.0f);
    CHECK(h.command.turret_rotation_speed == 0.0f);
    h.percepts = light_ahead();
    see(h.percepts.red, 0.0f, 0.06f);  // red does not hold it
    h.step();
    CHECK(h.in<ConnectedPhototaxis<B, BaseRole>>());
}

TEST_CASE("Wait, our addition: a seed nobody joined that sees red goes back to Aggregate") {
    StateHarness<B> h;
    h.memory.assembly.seeded = true;  // its Assembly Seed timeout expired
    h.start_in<Wait<B>>();
    h.percepts = light_ahead();
    see(h.percepts.green, 2.0f, 0.45f);  // an s-bot still assembling: Wait holds
    see(h.percepts.red, 1.0f, 0.30f);    // another seed, or an s-bot assembled to one
    const int alone = h.params.alone_confirm_ticks;
    SECTION("alone for a second: Aggregate, no longer the seed") {
        h.step(alone - 1);
        CHECK(h.in<Wait<B>>());
        h.step();
        CHECK(h.in<Aggregate<B>>());
        CHECK_FALSE(h.memory.assembly.seeded);
    }
    SECTION("an s-bot that grips it touches its ring: it stays") {
        h.percepts.attached_count = 1;
        h.percepts.attached_bearings[0] = 0.5f;
        h.step(3 * alone);
        CHECK(h.in<Wait<B>>());
    }
    SECTION("touched once within the second: it waits a second from then") {
        h.step(alone - 2);
        h.percepts.attached_count = 1;
        h.step();
        h.percepts.attached_count = 0;
        h.step(alone - 1);
        CHECK(h.in<Wait<B>>());
        h.step();
        CHECK(h.in<Aggregate<B>>());
    }
    SECTION("it gave up Self Assemble: it stays") {
        h.memory.assembly.gave_up_assembly = true;
        h.step(3 * alone);
        CHECK(h.in<Wait<B>>());
    }
    SECTION("an s-bot that assembled (not the seed): it stays") {
        h.memory.assembly.seeded = false;
        h.step(3 * alone);
        CHECK(h.in<Wait<B>>());
    }
    SECTION("no red seen: it stays") {
        h.percepts.red = ColourPercept{};
        h.step(3 * alone);
        CHECK(h.in<Wait<B>>());
    }
}

TEST_CASE("Connected Phototaxis: red, turret fixed, tracks rotate towards the light, then drive") {
    StateHarness<B> h;
    h.start_in<ConnectedPhototaxis<B, BaseRole>>();
    h.percepts = light_ahead(deg_to_rad(90.0f));
    h.percepts.turret_angle = 0.0f;
    h.percepts.gripper.connected = true;  // part of a swarm-bot
    h.step();
    CHECK(h.all_leds(Colour::red));
    CHECK(h.command.turret_rotation_speed > 0.0f);  // tracks turn anti-clockwise towards 90 deg
    CHECK(h.command.left_track_speed == 0.0f);      // not aligned yet: does not drive
    CHECK(h.command.gripper == GripperCommand::hold);
    h.percepts.turret_angle = deg_to_rad(88.0f);
    // Aligned, but the other members of the swarm-bot may still be turning their tracks: it
    // drives only once the start hold has passed (behaviours::TrackSteering).
    const int hold = static_cast<int>(std::lround(h.params.connected_start_hold / h.params.control_period));
    h.step(hold - 1);
    CHECK(h.command.left_track_speed == 0.0f);
    CHECK(h.command.turret_rotation_speed > 0.0f);
    h.step();
    CHECK(h.command.left_track_speed > 0.0f);
    CHECK(h.command.left_track_speed == h.command.right_track_speed);  // straight along the tracks
    CHECK(h.in<ConnectedPhototaxis<B, BaseRole>>());
}

TEST_CASE("Connected Phototaxis alone (a seed nobody gripped): steers as a lone s-bot") {
    StateHarness<B> h;
    h.start_in<ConnectedPhototaxis<B, BaseRole>>();
    h.percepts = light_ahead(deg_to_rad(120.0f));
    h.percepts.turret_angle = deg_to_rad(30.0f);
    // No red LED on its ring, but not yet for alone_confirm_ticks ticks: a member of a swarm-bot
    // whose camera missed its neighbours' LEDs for a moment steers its tracks as before.
    h.step(h.params.alone_confirm_ticks - 1);
    CHECK(h.command.turret_rotation_speed > 0.0f);
    CHECK(h.command.left_track_speed == 0.0f);
    h.step();
    CHECK(h.all_leds(Colour::red));
    // Alone: its turret is not fixed, so it turns on its tracks towards the light (turning the
    // tracks under a free turret would only turn the turret) and brings its tracks back under
    // the turret.
    CHECK(h.command.right_track_speed > 0.0f);
    CHECK(h.command.left_track_speed == Approx(-h.command.right_track_speed));
    CHECK(h.command.turret_rotation_speed < 0.0f);
    h.percepts = light_ahead(deg_to_rad(5.0f));  // turned; tracks under the turret again
    h.step();
    CHECK(h.command.left_track_speed > 0.0f);  // no start hold: nobody else to wait for
    CHECK(h.command.right_track_speed > h.command.left_track_speed);
    SECTION("a red LED touching its ring: part of a swarm-bot again at once") {
        h.percepts.attached_count = 1;
        h.percepts.light_bearing = deg_to_rad(90.0f);
        h.step();
        CHECK(h.command.turret_rotation_speed > 0.0f);
        CHECK(h.command.left_track_speed == 0.0f);
        h.percepts.attached_count = 0;  // and it takes the confirmation again to be alone
        h.step(h.params.alone_confirm_ticks - 1);
        CHECK(h.command.left_track_speed == 0.0f);
    }
    SECTION("an s-bot gripped it while it invited grips (linear): part of a swarm-bot") {
        h.memory.assembly.invitation.gripped_by_another = true;
        h.percepts.neighbours_seen = true;  // the gripper's LEDs
        h.percepts.light_bearing = deg_to_rad(90.0f);
        h.step();
        CHECK(h.command.turret_rotation_speed > 0.0f);
        CHECK(h.command.left_track_speed == 0.0f);
        // ... until its connected steering has stood unaligned with the same error for three
        // confirmations after the first tick: turning its tracks turned only its turret.
        h.step(3 * h.params.alone_confirm_ticks - 1);
        CHECK(h.command.left_track_speed == 0.0f);
        h.step();
        CHECK(h.command.right_track_speed != 0.0f);  // turns on its tracks, as a lone s-bot
        CHECK(h.command.left_track_speed == Approx(-h.command.right_track_speed));
    }
}

TEST_CASE("Preemptive self-assembly starts in Aggregate and basic in Independent Phototaxis") {
    StateHarness<strategies::Preemptive> p;
    p.start();
    CHECK(p.in<Aggregate<strategies::Preemptive>>());
    StateHarness<B> b;
    b.start();
    CHECK(b.in<IndependentPhototaxis<B>>());
}

TEST_CASE("Independent Phototaxis, basic: one reading beyond the danger threshold is danger, whatever the noise") {
    // Only connected coordination's controller estimates the accelerometer's noise; basic's
    // states read this tick's percept even if its memory held a noisy history.
    StateHarness<B> h;
    h.start();
    h.percepts = light_ahead();
    for (int t = 0; t < 500; ++t) {
        Percepts p;
        p.inclination = deg_to_rad(5.0f);
        p.uphill_bearing = t % 2 == 0 ? 0.0f : pi;
        h.memory.accelerometer_noise.observe(p, h.params);
    }
    h.percepts.inclination = deg_to_rad(12.0f);
    h.percepts.topple_danger = true;
    h.step();
    CHECK(h.in<AntiPhototaxis<B>>());
}

}  // namespace unit_test_states_basic

// SPDX-License-Identifier: MIT
// The study family runs the seed's rules where ours differ; each case quotes the rule and checks
// the refined family with every refinement on against it too.
#include <catch2/catch.hpp>

#include "state_harness.hpp"

// One namespace per test file: helpers stay distinct in a unity build.
namespace unit_test_study_states {

using namespace swarmbot;
using swarmbot::testing::light_ahead;
using swarmbot::testing::obstacle_at;
using swarmbot::testing::see;
using swarmbot::testing::StateHarness;

namespace {
void tilted(Percepts& p, float deg, float uphill = 0.0f) {
    const Parameters prm;
    p.inclination = deg_to_rad(deg);
    p.uphill_bearing = uphill;
    p.hill_detected = p.inclination > prm.hill_detection_inclination;
    p.topple_danger = p.inclination > prm.topple_danger_inclination;
}
template <class S>
float forward_speed(const StateHarness<S>& h) {
    return 0.5f * (h.command.left_track_speed + h.command.right_track_speed);
}
}  // namespace

TEST_CASE("study Independent: 'each s-bot moves ... at a constant speed irrespective of the type of terrain'") {
    StateHarness<strategies::study::Independent> study;
    StateHarness<strategies::Independent> refined;
    StateHarness<strategies::study::Basic> basic;  // Figure 2: 'reduce maximum track speed as a linear function of inclination'
    study.start();
    refined.start();
    basic.start();
    study.percepts = refined.percepts = basic.percepts = light_ahead();
    for (auto* p : {&study.percepts, &refined.percepts, &basic.percepts}) tilted(*p, 8.0f);
    study.step();
    refined.step();
    basic.step();
    CHECK(forward_speed(study) == Approx(study.params.max_track_speed));
    CHECK(forward_speed(refined) < 0.7f * refined.params.max_track_speed);  // independent_slows
    CHECK(forward_speed(basic) == Approx(forward_speed(refined)));
}

TEST_CASE("study Avoid Obstacle: moves away at full speed, and only the lack of obstacles ends it") {
    using B = strategies::study::Basic;
    StateHarness<B> h;
    h.start_in<AvoidObstacle<B>>();
    h.percepts = light_ahead();
    obstacle_at(h.percepts, 0);
    tilted(h.percepts, 12.0f);  // danger of toppling: the seed checks it in Independent Phototaxis only
    h.step();
    CHECK(h.in<AvoidObstacle<B>>());
    StateHarness<strategies::Basic> r;
    r.start_in<AvoidObstacle<strategies::Basic>>();
    r.percepts = h.percepts;
    r.step();
    CHECK(r.in<AntiPhototaxis<strategies::Basic>>());  // avoid_retreats
}

TEST_CASE("study Assembly Seed: 'If a red object is detected within 3 s of state initiation, control is passed to Aggregate'") {
    using B = strategies::study::Basic;
    StateHarness<B> study;
    StateHarness<strategies::Basic> refined;
    study.start_in<AssemblySeed<B>>();
    refined.start_in<AssemblySeed<strategies::Basic>>();
    study.step(20);  // 2 s, nothing seen
    refined.step(20);
    see(study.percepts.red, 0.0f, 0.2f);
    study.percepts.attached_count = 1;  // red touching the seed: an s-bot that gripped it
    refined.percepts = study.percepts;
    study.step();
    refined.step();
    CHECK(study.in<Aggregate<B>>());
    CHECK(refined.in<AssemblySeed<strategies::Basic>>());  // competing_seed_window: 0.3 s only for touching red
    StateHarness<B> later;
    later.start_in<AssemblySeed<B>>();
    later.step(31);  // ticks 0..30: the 3 s pass on the 31st
    CHECK(later.in<Wait<B>>());
    CHECK(later.memory.assembly.seeded);
}

TEST_CASE("study Wait: red LEDs all round, and no green seen -> Connected Phototaxis at once") {
    using B = strategies::study::Coordination;
    StateHarness<B> h;
    h.start_in<Wait<B>>();
    h.percepts = light_ahead();
    h.percepts.gripper.connected = true;  // the s-bot it holds is dark: the seed's Wait does not look
    h.step();
    CHECK(h.in<FollowerResponsivePhototaxis<B>>());
    StateHarness<B> seed;
    seed.memory.assembly.seeded = true;
    seed.start_in<Wait<B>>();
    seed.percepts = light_ahead();
    see(seed.percepts.green, 1.0f, 0.4f);
    seed.step();
    CHECK(seed.in<Wait<B>>());
    CHECK(seed.all_leds(Colour::red));
}

TEST_CASE("study lead Responsive Phototaxis: a hill detected on one tick is judged at once, any green perceived -> Anti Phototaxis") {
    using B = strategies::study::Coordination;
    StateHarness<B> h;
    h.start_in<LeadResponsivePhototaxis<B>>();
    h.percepts = light_ahead();
    h.percepts.neighbours_seen = true;
    h.percepts.neighbour_bearing = pi;  // followers behind: the axis along the light
    tilted(h.percepts, 7.0f, 0.0f);     // uphill towards the light: perpendicular, appropriate
    h.step();
    CHECK(h.in<ConnectedPhototaxis<B, LeadRole>>());
    StateHarness<B> g;
    g.start_in<LeadResponsivePhototaxis<B>>();
    g.percepts = light_ahead();
    see(g.percepts.green, 1.0f, 0.45f);  // far off, and red near: still 'perceives green'
    see(g.percepts.red, pi, 0.07f);
    g.step();
    CHECK(g.in<LeadAntiPhototaxis<B>>());
}

TEST_CASE("study follower: hill or green -> Anti Phototaxis before blue, blue -> Connected Phototaxis, one only-red advances") {
    using B = strategies::study::Coordination;
    StateHarness<B> h;
    h.start_in<FollowerResponsivePhototaxis<B>>();
    h.percepts = light_ahead();
    see(h.percepts.blue, 0.5f, 0.1f);
    tilted(h.percepts, 7.0f);
    h.step();
    CHECK(h.in<FollowerAntiPhototaxis<B>>());
    StateHarness<B> b;
    b.start_in<FollowerResponsivePhototaxis<B>>();
    b.percepts = light_ahead();
    see(b.percepts.blue, 0.5f, 0.45f);  // far: the seed says 'perceives blue'
    b.step();
    CHECK(b.in<ConnectedPhototaxis<B, FollowerRole>>());
    StateHarness<B> r;
    r.start_in<FollowerRotate<B>>();
    r.percepts = light_ahead();
    see(r.percepts.red, 0.3f, 0.07f);
    r.percepts.red.gripped_seen = r.percepts.red.gripped_left = true;
    r.step();
    CHECK(r.in<FollowerResponsivePhototaxis<B>>());
}

TEST_CASE("study lead Rotate: appropriate within the 20 deg tolerance ends it") {
    using B = strategies::study::Coordination;
    StateHarness<B> h;
    h.start_in<LeadRotate<B>>();
    h.percepts = light_ahead();
    h.percepts.neighbours_seen = true;
    h.memory.lead.hill_relative_to_light = 0.0f;                   // uphill towards the light
    h.percepts.neighbour_bearing = pi + deg_to_rad(15.0f);    // axis 15 deg off the slope
    h.step();
    CHECK(h.in<LeadResponsivePhototaxis<B>>());
    StateHarness<strategies::Coordination> r;
    r.start_in<LeadRotate<strategies::Coordination>>();
    r.percepts = h.percepts;
    r.step();
    CHECK(r.in<LeadRotate<strategies::Coordination>>());  // rotate_past_tolerance: 5 deg
}

TEST_CASE("study Self Assemble: no way out but a grip, and the perceptron drives even in danger of toppling") {
    using B = strategies::study::Basic;
    StateHarness<B> h;
    h.start_in<SelfAssemble<B>>();
    h.percepts = light_ahead();
    see(h.percepts.red, 0.3f, 0.3f);
    tilted(h.percepts, 14.0f, 0.0f);
    h.step(1300);  // past the refined family's 120 s give-up
    CHECK(h.in<SelfAssemble<B>>());
    const PerceptronOutput out = evaluate(self_assembly_weights, perceptron_input(h.percepts));
    const float speed = h.params.max_track_speed * h.params.self_assemble_speed_fraction;
    CHECK(h.command.left_track_speed == Approx(behaviours::clamp_speed(out.o1 * speed, h.params)));
    CHECK(h.command.right_track_speed == Approx(behaviours::clamp_speed(out.o2 * speed, h.params)));
    StateHarness<strategies::Basic> r;
    r.start_in<SelfAssemble<strategies::Basic>>();
    r.percepts = h.percepts;
    r.step();
    // self_assemble_downhill: turns on the spot to face downhill (uphill is ahead).
    CHECK(r.command.left_track_speed == Approx(-r.command.right_track_speed));
    CHECK(r.command.left_track_speed != Approx(h.command.left_track_speed));
}

}  // namespace unit_test_study_states

// SPDX-License-Identifier: MIT
// Connected coordination's lead and follower extensions (Figure 9), from scripted percepts.
#include <catch2/catch.hpp>

#include <cmath>

#include "state_harness.hpp"

// One namespace per test file: helpers stay distinct in a unity build.
namespace unit_test_states_coordination {

using namespace swarmbot;
using swarmbot::testing::StateHarness;
using swarmbot::testing::see;
using swarmbot::testing::light_ahead;
using C = strategies::Coordination;
using LeadResponsive = LeadResponsivePhototaxis<C>;
using FollowerResponsive = FollowerResponsivePhototaxis<C>;

namespace {
// A follower's gripped neighbour seen in front: LEDs of `left` colour at +20 deg, `right` at -20 deg.
void gripped_shows(Percepts& p, Colour left, Colour right) {
    auto mark = [&](Colour c, bool is_left) {
        ColourPercept& cp = c == Colour::red ? p.red : c == Colour::green ? p.green : p.blue;
        see(cp, is_left ? 0.35f : -0.35f, 0.07f);
        cp.gripped_seen = true;
        (is_left ? cp.gripped_left : cp.gripped_right) = true;
        (is_left ? cp.front_left : cp.front_right) = true;
    };
    mark(left, true);
    mark(right, false);
}
void on_hill(Percepts& p, float uphill_bearing, float deg = 30.0f) {
    p.inclination = deg_to_rad(deg);
    p.uphill_bearing = uphill_bearing;
    p.hill_detected = true;
    p.topple_danger = true;
}
// A gripping s-bot's red gripper LED on this s-bot's ring, at `bearing` (another one if called again).
void gripped_at(Percepts& p, float bearing) {
    p.attached_bearings[p.attached_count++] = bearing;
}
void grip_signals_end(Percepts& p) {
    p.attached_count = 0;
}
void follower_at(Percepts& p, float bearing) {
    p.neighbours_seen = true;
    p.neighbour_bearing = bearing;
    see(p.red, bearing, 0.07f);
}
}  // namespace

TEST_CASE("Wait: the s-bot that seeded continues as the lead, any other as a follower") {
    StateHarness<C> lead, follower;
    lead.memory.assembly.seeded = true;
    lead.start_in<Wait<C>>();
    follower.start_in<Wait<C>>();
    lead.percepts = follower.percepts = light_ahead();
    follower.percepts.gripper.connected = true;
    follower.percepts.red.gripped_seen = true;  // the s-bot it grips shows red: it has left Wait
    // Linear morphology: Wait lasts the grip-signal ticks at least.
    lead.step(lead.params.grip_signal_ticks);
    follower.step(follower.params.grip_signal_ticks);
    CHECK(lead.in<Wait<C>>());
    CHECK(follower.in<Wait<C>>());
    lead.step();
    follower.step();
    CHECK(lead.in<LeadResponsive>());
    CHECK(lead.in<LeadSbot<C>>());
    CHECK(follower.in<FollowerResponsive>());
    CHECK(follower.in<FollowerSbot<C>>());
    static_assert(!strategy_machine<C>::contains<ConnectedPhototaxis<C, BaseRole>>);
}

TEST_CASE("Wait, linear morphology: a seed that noted a grip is not alone, whatever touches it now") {
    StateHarness<C> h;
    h.memory.assembly.seeded = true;
    h.start_in<Wait<C>>();
    h.percepts = light_ahead();
    see(h.percepts.green, 2.0f, 0.45f);
    see(h.percepts.red, 1.0f, 0.30f);  // the rear invitation of the s-bot that grips it
    SECTION("gripped: the follower's grip signal went dark, it still stays") {
        h.memory.assembly.invitation.gripped_by_another = true;
        h.step(3 * h.params.alone_confirm_ticks);
        CHECK(h.in<Wait<C>>());
    }
    SECTION("nobody gripped it: Aggregate, and it is no longer the lead") {
        h.step(h.params.alone_confirm_ticks);
        CHECK(h.in<Aggregate<C>>());
        CHECK_FALSE(h.memory.assembly.seeded);
    }
}

TEST_CASE("Lead Responsive Phototaxis: red, collective phototaxis with the tracks towards the light") {
    StateHarness<C> h;
    h.start_in<LeadResponsive>();
    h.memory.assembly.invitation.gripped_by_another = true;  // a follower gripped it in Wait
    h.percepts = light_ahead(0.5f);
    follower_at(h.percepts, pi);
    h.step();
    CHECK(h.all_leds(Colour::red));
    CHECK(h.command.turret_rotation_speed > 0.0f);
    CHECK(h.in<LeadResponsive>());
}

TEST_CASE("Lead Responsive Phototaxis: hill met with the axis perpendicular to the ridge -> Connected Phototaxis (blue)") {
    StateHarness<C> h;
    h.start_in<LeadResponsive>();
    h.percepts = light_ahead(0.0f);
    follower_at(h.percepts, pi);                       // followers behind, axis along x
    on_hill(h.percepts, deg_to_rad(15.0f));             // uphill 15 deg off the axis: within 20
    h.step();
    REQUIRE(h.in<ConnectedPhototaxis<C, LeadRole>>());
    h.step();
    CHECK(h.all_leds(Colour::blue));
    CHECK_FALSE(h.memory.lead.hill_remembered);
    on_hill(h.percepts, deg_to_rad(80.0f));  // no further checks
    h.step(20);
    CHECK(h.in<ConnectedPhototaxis<C, LeadRole>>());
}

TEST_CASE("Lead Responsive Phototaxis: hill met badly oriented -> remember it relative to the light -> Anti Phototaxis") {
    StateHarness<C> h;
    h.start_in<LeadResponsive>();
    h.percepts = light_ahead(deg_to_rad(10.0f));
    follower_at(h.percepts, pi / 2);                    // axis across the direction of travel
    on_hill(h.percepts, deg_to_rad(5.0f));
    h.step();
    CHECK(h.in<LeadAntiPhototaxis<C>>());
    CHECK(h.memory.lead.hill_remembered);
    CHECK(h.memory.lead.hill_relative_to_light == Approx(deg_to_rad(-5.0f)).margin(1e-5));
    CHECK(h.memory.lead.retreat_cycles == 1);
}

TEST_CASE("Responsive Phototaxis: a gentle hill counts once detected on hill_confirm_ticks ticks running, measured over them") {
    auto gentle = [](Percepts& p, float uphill_bearing) {  // detected, not in danger of toppling
        p.inclination = deg_to_rad(8.0f);
        p.uphill_bearing = uphill_bearing;
        p.hill_detected = true;
        p.topple_danger = false;
    };
    auto flat = [](Percepts& p) {
        p.inclination = 0.0f;
        p.hill_detected = false;
    };
    SECTION("lead: one reading is not a hill; the orientation is the mean of the readings") {
        StateHarness<C> h;
        REQUIRE(h.params.hill_confirm_ticks == 2);
        h.start_in<LeadResponsive>();
        h.percepts = light_ahead(0.0f);
        follower_at(h.percepts, pi);  // axis along x
        gentle(h.percepts, deg_to_rad(60.0f));
        h.step();
        CHECK(h.in<LeadResponsive>());  // one noisy reading: not yet
        flat(h.percepts);
        h.step();
        gentle(h.percepts, deg_to_rad(-5.0f));
        h.step();
        CHECK(h.in<LeadResponsive>());  // the run restarted on the flat tick
        gentle(h.percepts, deg_to_rad(35.0f));  // alone 35 deg off the axis; the mean is 15 deg
        h.step();
        // Two readings 40 deg apart leave the mean 15 +- 20 deg: too close to the 20 deg
        // tolerance to judge (coordination::judge_orientation), so it measures on.
        CHECK(h.in<LeadResponsive>());
        gentle(h.percepts, deg_to_rad(15.0f));
        int ticks = 0;
        while (h.in<LeadResponsive>() && ticks < h.params.hill_measure_max_ticks) {
            h.step();
            ++ticks;
        }
        CHECK(ticks < h.params.hill_measure_max_ticks - 2);  // decided by precision, not the cap
        CHECK(h.in<ConnectedPhototaxis<C, LeadRole>>());
    }
    SECTION("lead: a misoriented hill is remembered as the mean of the readings") {
        StateHarness<C> h;
        h.start_in<LeadResponsive>();
        h.percepts = light_ahead(0.0f);
        follower_at(h.percepts, pi);
        gentle(h.percepts, deg_to_rad(50.0f));
        h.step();
        gentle(h.percepts, deg_to_rad(70.0f));
        h.step();
        REQUIRE(h.in<LeadAntiPhototaxis<C>>());
        CHECK(h.memory.lead.hill_relative_to_light == Approx(deg_to_rad(60.0f)).margin(1e-4));
    }
    SECTION("follower: retreats only on a confirmed hill") {
        StateHarness<C> h;
        h.start_in<FollowerResponsive>();
        h.percepts = light_ahead();
        gripped_shows(h.percepts, Colour::red, Colour::red);
        gentle(h.percepts, 0.0f);
        h.step();
        flat(h.percepts);
        h.step();
        gentle(h.percepts, 0.0f);
        h.step();
        CHECK(h.in<FollowerResponsive>());
        h.step();
        CHECK(h.in<FollowerAntiPhototaxis<C>>());
    }
}

TEST_CASE("Lead Responsive Phototaxis: green perceived (a follower met the hill) -> Anti Phototaxis, hill towards that follower") {
    StateHarness<C> h;
    h.start_in<LeadResponsive>();
    h.percepts = light_ahead(0.2f);
    h.percepts.neighbours_seen = true;
    h.percepts.neighbour_bearing = deg_to_rad(100.0f);
    see(h.percepts.green, deg_to_rad(100.0f), 0.07f);
    h.step();
    CHECK(h.in<LeadAntiPhototaxis<C>>());
    CHECK(h.memory.lead.hill_relative_to_light == Approx(deg_to_rad(100.0f) - 0.2f).margin(1e-5));
}

TEST_CASE("Lead Responsive Phototaxis: a neighbour still rotating (red and green) is not a retreat signal") {
    StateHarness<C> h;
    h.start_in<LeadResponsive>();
    h.percepts = light_ahead();
    follower_at(h.percepts, pi);
    see(h.percepts.green, pi - 0.3f, 0.07f);
    h.step(5);
    CHECK(h.in<LeadResponsive>());
}

TEST_CASE("Lead Anti Phototaxis: green, retreats from the light, -> Rotate after the timeout") {
    StateHarness<C> h;
    h.start_in<LeadAntiPhototaxis<C>>();
    h.percepts = light_ahead(0.0f);
    h.percepts.turret_angle = pi;  // tracks already pointing away from the light
    const int ticks = static_cast<int>(std::lround(h.params.lead_retreat_duration / h.params.control_period));
    const int hold = static_cast<int>(std::lround(h.params.connected_start_hold / h.params.control_period));
    h.step(hold + 1);  // a new motion: the start hold first (behaviours::TrackSteering)
    CHECK(h.all_leds(Colour::green));
    CHECK(h.command.left_track_speed > 0.0f);  // driving along the tracks, i.e. away from the light
    h.step(ticks - hold - 1);
    CHECK(h.in<LeadAntiPhototaxis<C>>());
    h.step();
    CHECK(h.in<LeadRotate<C>>());
}

TEST_CASE("Lead Rotate: turns anti-clockwise or clockwise as needed, green towards the motion, then Responsive Phototaxis") {
    for (int sign : {+1, -1}) {
        StateHarness<C> h;
        h.start_in<LeadRotate<C>>();
        h.memory.assembly.invitation.gripped_by_another = true;  // a follower gripped it in Wait
        h.memory.lead.hill_remembered = true;
        h.memory.lead.hill_relative_to_light = 0.0f;  // hill lies towards the light
        h.percepts = light_ahead(0.0f);
        // Followers should end up behind (bearing pi); they are 60 deg off that.
        h.percepts.neighbours_seen = true;
        h.percepts.neighbour_bearing = wrap_angle(pi - sign * deg_to_rad(60.0f));
        h.step();
        REQUIRE(h.in<LeadRotate<C>>());
        const float error = h.machine.state<LeadRotate<C>>().last_error;
        CHECK(error * static_cast<float>(sign) > 0.0f);
        // The lead moves perpendicular to the axis: towards axis - 90 deg for anti-clockwise.
        const float move = h.percepts.neighbour_bearing + (sign > 0 ? -pi / 2 : pi / 2);
        const std::size_t towards = static_cast<std::size_t>(std::lround(wrap_angle(move) / led_spacing_rad + 8)) % 8;
        CHECK(h.command.leds[towards] == Colour::green);
        CHECK(h.command.leds[(towards + 4) % 8] == Colour::red);
        CHECK(h.command.turret_rotation_speed != 0.0f);
        // Inside the 20 deg the hill is judged by, but not yet within rotate_stop_tolerance of it:
        // it turns on, so that the drift on the way back to the hill leaves it inside the 20 deg.
        h.percepts.neighbour_bearing = wrap_angle(pi - sign * deg_to_rad(12.0f));
        h.step();
        CHECK(h.in<LeadRotate<C>>());
        // Once the axis is that close (followers behind, away from the hill) -> Responsive Phototaxis.
        h.percepts.neighbour_bearing = wrap_angle(pi - sign * deg_to_rad(3.0f));
        h.step();
        CHECK(h.in<LeadResponsive>());
    }
}

TEST_CASE("Follower Responsive Phototaxis: hill detected or green -> Anti Phototaxis, blue -> Connected Phototaxis") {
    {
        StateHarness<C> h;
        h.start_in<FollowerResponsive>();
        h.percepts = light_ahead();
        gripped_shows(h.percepts, Colour::red, Colour::red);
        h.step();
        CHECK(h.all_leds(Colour::red));
        CHECK(h.in<FollowerResponsive>());
        on_hill(h.percepts, 0.0f);
        h.step();
        CHECK(h.in<FollowerAntiPhototaxis<C>>());  // a follower met the hill first: it starts the retreat
        h.step();
        CHECK(h.all_leds(Colour::green));           // ...which travels up the chain
    }
    {
        StateHarness<C> h;
        h.start_in<FollowerResponsive>();
        h.percepts = light_ahead();
        gripped_shows(h.percepts, Colour::green, Colour::green);
        h.step();
        CHECK(h.in<FollowerAntiPhototaxis<C>>());
    }
    {
        StateHarness<C> h;
        h.start_in<FollowerResponsive>();
        h.percepts = light_ahead();
        gripped_shows(h.percepts, Colour::blue, Colour::blue);
        h.step();
        REQUIRE(h.in<ConnectedPhototaxis<C, FollowerRole>>());
        h.step();
        CHECK(h.all_leds(Colour::blue));
    }
}

TEST_CASE("Follower Responsive Phototaxis: the gripped s-bot's own LEDs say retreat, whatever the s-bot behind shows") {
    // The middle of a chain of three; the last follower, gripping this one from behind, is red.
    // The gripped s-bot green on both sides is its retreat; red on one side and green on the
    // other is how Rotate reads (Follower Rotate), not a retreat.
    struct Case {
        Colour left, right;
        bool retreats;
    };
    for (const Case k : {Case{Colour::green, Colour::green, true}, Case{Colour::red, Colour::green, false}}) {
        StateHarness<C> h;
        h.start_in<FollowerResponsive>();
        h.percepts = light_ahead();
        h.percepts.gripper.connected = true;
        gripped_shows(h.percepts, k.left, k.right);
        see(h.percepts.red, pi, 0.07f);
        h.step(5);
        CHECK(h.in<FollowerAntiPhototaxis<C>>() == k.retreats);
    }
}

TEST_CASE("Lead leaving Rotate: drives lead_advance_delay after its start hold, so the chain's far end starts with it") {
    StateHarness<C> h;
    h.start_in<LeadRotate<C>>();
    h.memory.assembly.invitation.gripped_by_another = true;  // a follower gripped it in Wait
    h.memory.lead.hill_remembered = true;
    h.memory.lead.hill_relative_to_light = 0.0f;  // hill towards the light
    h.percepts = light_ahead(0.0f);
    follower_at(h.percepts, pi);  // followers behind, away from the hill: the axis is right
    h.step();
    REQUIRE(h.in<LeadResponsive>());
    const auto wait_ticks =
        static_cast<int>(std::lround((h.params.connected_start_hold + h.params.lead_advance_delay) / h.params.control_period));
    REQUIRE(h.params.lead_advance_delay > 0.0f);
    h.step(wait_ticks - 1);
    CHECK(h.in<LeadResponsive>());
    CHECK(h.command.left_track_speed == 0.0f);
    CHECK(h.command.right_track_speed == 0.0f);
    h.step();
    CHECK(h.command.left_track_speed > 0.0f);
    CHECK(h.command.right_track_speed > 0.0f);
}

TEST_CASE("Follower Anti Phototaxis: retreats until it sees red and green in front -> Rotate") {
    StateHarness<C> h;
    h.start_in<FollowerAntiPhototaxis<C>>();
    h.percepts = light_ahead();
    gripped_shows(h.percepts, Colour::green, Colour::green);
    h.step(30);
    CHECK(h.in<FollowerAntiPhototaxis<C>>());
    CHECK(h.all_leds(Colour::green));
    h.percepts = light_ahead();
    gripped_shows(h.percepts, Colour::red, Colour::green);
    h.step();
    CHECK(h.in<FollowerRotate<C>>());
}

TEST_CASE("Follower Anti Phototaxis: the gripped s-bot's blue wins -> Connected Phototaxis (our addition)") {
    StateHarness<C> h;
    h.start_in<FollowerAntiPhototaxis<C>>();
    h.percepts = light_ahead();
    gripped_shows(h.percepts, Colour::blue, Colour::blue);
    h.step();
    CHECK(h.in<ConnectedPhototaxis<C, FollowerRole>>());
}

TEST_CASE("front_go_signal: a follower goes on only for blue on the s-bot it grips, not for blue beside it") {
    for (const bool front_only : {true, false}) {
        INFO("front_go_signal " << front_only);
        StateHarness<C> h;
        if (!front_only) h.params.refinements = Refinements::all().without(Refinement::front_go_signal);
        h.start_in<FollowerResponsive>();
        h.percepts = light_ahead();
        gripped_shows(h.percepts, Colour::red, Colour::red);
        see(h.percepts.blue, 2.0f, 0.1f);  // a release request beside the chain, within neighbour_range
        h.step();
        CHECK(h.in<FollowerResponsive>() == front_only);
        if (!front_only) continue;
        gripped_shows(h.percepts, Colour::blue, Colour::blue);  // the s-bot it grips went on
        h.step();
        CHECK(h.in<ConnectedPhototaxis<C, FollowerRole>>());
    }
}

TEST_CASE("Follower Rotate: red left + green right -> clockwise (move left), red right + green left -> anti-clockwise (move right)") {
    StateHarness<C> h;
    h.start_in<FollowerRotate<C>>();
    // Past the connected start hold (behaviours::TrackSteering): ticks of one motion.
    const int hold_ticks = static_cast<int>(std::lround(h.params.connected_start_hold / h.params.control_period));
    h.percepts = light_ahead();
    h.percepts.turret_angle = pi / 2;  // tracks already pointing left
    gripped_shows(h.percepts, Colour::red, Colour::green);
    h.step(hold_ticks + 1);
    CHECK(h.machine.state<FollowerRotate<C>>().last == coordination::RotateInstruction::clockwise);
    CHECK(h.command.left_track_speed > 0.0f);  // drives along tracks pointing left
    // It repeats what it sees: red on its left, green on its right.
    CHECK(h.command.leds[2] == Colour::red);    // 90 deg, left
    CHECK(h.command.leds[6] == Colour::green);  // 270 deg, right
    h.percepts = light_ahead();
    h.percepts.turret_angle = -pi / 2;
    gripped_shows(h.percepts, Colour::green, Colour::red);
    h.step(hold_ticks + 1);
    CHECK(h.machine.state<FollowerRotate<C>>().last == coordination::RotateInstruction::anticlockwise);
    CHECK(h.command.left_track_speed > 0.0f);
    CHECK(h.command.leds[2] == Colour::green);
    CHECK(h.command.leds[6] == Colour::red);
}

TEST_CASE("Follower Rotate: only red in front on advance_confirm_ticks ticks running -> Responsive Phototaxis") {
    StateHarness<C> h;
    REQUIRE(h.params.advance_confirm_ticks == 3);
    h.start_in<FollowerRotate<C>>();
    const int hold_ticks = static_cast<int>(std::lround(h.params.connected_start_hold / h.params.control_period));
    Percepts rotating = light_ahead();
    rotating.turret_angle = -pi / 2;
    gripped_shows(rotating, Colour::green, Colour::red);
    Percepts advance = light_ahead();
    advance.turret_angle = -pi / 2;
    gripped_shows(advance, Colour::red, Colour::red);  // only red in front: the green LEDs missed, or "advance"
    h.percepts = rotating;
    h.step(hold_ticks + 1);
    REQUIRE(h.command.left_track_speed > 0.0f);
    h.percepts = advance;
    h.step(2);  // two ticks: not yet an instruction; it keeps rotating the swarm-bot
    CHECK(h.in<FollowerRotate<C>>());
    CHECK(h.command.left_track_speed > 0.0f);
    CHECK(h.command.leds[2] == Colour::green);
    h.percepts = rotating;
    h.step();
    h.percepts = advance;
    h.step(2);
    CHECK(h.in<FollowerRotate<C>>());  // the run restarted
    h.step();
    CHECK(h.in<FollowerResponsive>());
}

TEST_CASE("Follower Rotate: the gripped s-bot's blue -> Connected Phototaxis (our addition)") {
    StateHarness<C> h;
    h.start_in<FollowerRotate<C>>();
    h.percepts = light_ahead();
    gripped_shows(h.percepts, Colour::blue, Colour::blue);  // the lead went on without a stop in Responsive Phototaxis
    h.step();
    CHECK(h.in<ConnectedPhototaxis<C, FollowerRole>>());
}

TEST_CASE("Lead and follower Connected Phototaxis are blue, basic's is red") {
    STATIC_REQUIRE(ConnectedPhototaxis<C, LeadRole>::colour == Colour::blue);
    STATIC_REQUIRE(ConnectedPhototaxis<C, FollowerRole>::colour == Colour::blue);
    STATIC_REQUIRE(ConnectedPhototaxis<strategies::Basic, BaseRole>::colour == Colour::red);
}

// ---- linear morphology (our addition to Figure 2 for the lead/follower protocol) ----

TEST_CASE("Linear morphology: the seed invites all round until gripped, then goes dark for good") {
    StateHarness<C> h;
    h.start_in<AssemblySeed<C>>();
    h.percepts = light_ahead();
    h.step();
    CHECK(h.all_leds(Colour::red));
    gripped_at(h.percepts, 0.5f);  // a gripping s-bot's red gripper LED on its ring
    h.step();
    CHECK(h.all_leds(Colour::off));
    grip_signals_end(h.percepts);  // its grip signal ends: the seed stays closed
    h.percepts.green.seen = true;     // another s-bot still assembling: the seed waits
    h.step(40);
    CHECK(h.in<Wait<C>>());
    CHECK(h.all_leds(Colour::off));
    CHECK(h.memory.assembly.invitation.gripped_by_another);
}

TEST_CASE("Linear morphology: an s-bot that grips invites only at its rear, signalling at its gripper at first") {
    StateHarness<C> h;
    h.start_in<Wait<C>>();
    h.percepts = light_ahead();
    h.percepts.gripper.connected = true;
    h.percepts.green.seen = true;  // someone still assembling: stay
    h.step();
    const std::array<Colour, led_count> signalling{Colour::red, Colour::off, Colour::off, Colour::red,
                                                   Colour::red, Colour::red, Colour::off, Colour::off};
    CHECK(h.command.leds == signalling);
    h.step(h.params.grip_signal_ticks);
    const std::array<Colour, led_count> rear{Colour::off, Colour::off, Colour::off, Colour::red,
                                             Colour::red, Colour::red, Colour::off, Colour::off};
    CHECK(h.command.leds == rear);
    CHECK(h.in<Wait<C>>());
}

TEST_CASE("Basic keeps the seed text's red all round in Assembly Seed and Wait, gripped or not") {
    using B = strategies::Basic;
    StateHarness<B> h;
    h.start_in<Wait<B>>();
    h.percepts = light_ahead();
    h.percepts.gripper.connected = true;
    gripped_at(h.percepts, 2.0f);
    gripped_at(h.percepts, -1.0f);  // and a second: basic does not mind branches
    h.percepts.green.seen = true;
    h.step(3);
    CHECK(h.all_leds(Colour::red));
    static_assert(!B::refinements.has(Refinement::linear_invitation));
    static_assert(C::refinements.has(Refinement::linear_invitation));
}

TEST_CASE("Linear morphology: a follower waits until the s-bot it grips has left Wait") {
    StateHarness<C> h;
    h.start_in<Wait<C>>();
    h.percepts = light_ahead();
    h.percepts.gripper.connected = true;  // no green anywhere, but the held s-bot is dark
    h.step(20);
    CHECK(h.in<Wait<C>>());
    h.percepts.red.seen = h.percepts.red.gripped_seen = true;  // it lights red: it moves on
    h.step();
    CHECK(h.in<FollowerResponsive>());
}

TEST_CASE("Linear morphology: of two s-bots gripping the same s-bot, the one seeing the other on its left lets go") {
    StateHarness<C> left_one, right_one;
    for (StateHarness<C>* h : {&left_one, &right_one}) {
        h->start_in<Wait<C>>();
        h->percepts = light_ahead();
        h->percepts.gripper.connected = true;
        h->percepts.green.seen = true;
    }
    left_one.percepts.gripped_ring_shared_left = true;  // the other's gripper LED on its left
    left_one.step();
    right_one.step();
    CHECK(left_one.in<Wait<C>>());  // one tick could be noise
    left_one.step();
    right_one.step(10);
    CHECK(left_one.in<SelfAssemble<C>>());
    CHECK(left_one.command.gripper == GripperCommand::open);
    CHECK(right_one.in<Wait<C>>());
}

namespace {
// LEDs within 45 deg of `bearing` green, the others blue: the held s-bot's release request.
bool shows_release_towards(const std::array<Colour, led_count>& leds, float bearing) {
    for (std::size_t i = 0; i < led_count; ++i) {
        const bool towards = std::fabs(wrap_angle(led_bearing(i) - bearing)) <= pi / 4 + 1e-3f;
        if (leds[i] != (towards ? Colour::green : Colour::blue)) return false;
    }
    return true;
}
// A seed in Assembly Seed that one s-bot has just gripped, at `first_deg`.
void seed_gripped_at(StateHarness<C>& h, float first_deg) {
    h.start_in<AssemblySeed<C>>();
    h.percepts = light_ahead();
    h.percepts.green.seen = true;
    gripped_at(h.percepts, deg_to_rad(first_deg));
    h.step();
}
}  // namespace

TEST_CASE("branch_release_once: an s-bot that let go of a branch once keeps its next grip, beside red or not") {
    StateHarness<C> h;
    h.start_in<Wait<C>>();
    h.percepts = light_ahead();
    h.percepts.gripper.connected = true;
    h.percepts.green.seen = true;
    h.percepts.gripped_ring_shared_left = true;
    h.step(2);
    REQUIRE(h.in<SelfAssemble<C>>());
    CHECK(h.memory.assembly.released_branch);
    // It grips again, on a ring another gripper shares: it stays in Wait this time.
    h.start_in<Wait<C>>();
    h.step(10);
    CHECK(h.in<Wait<C>>());
    // Without the refinement the same s-bot lets go again.
    h.params.refinements = Refinements::all().without(Refinement::branch_release_once);
    h.step(2);
    CHECK(h.in<SelfAssemble<C>>());
}

TEST_CASE("branch_release_once: the release is remembered only with the refinement on") {
    StateHarness<C> h;
    h.start_in<SelfAssemble<C>>();
    CHECK_FALSE(released_once<C>(h.context()));
    h.memory.assembly.released_branch = true;
    CHECK(released_once<C>(h.context()));
    h.params.refinements = Refinements::all().without(Refinement::branch_release_once);
    CHECK_FALSE(released_once<C>(h.context()));
}

TEST_CASE("Linear morphology: a seed gripped from two sides asks the anti-clockwise gripper to let go, for a while") {
    StateHarness<C> h;
    seed_gripped_at(h, -60.0f);
    CHECK(h.all_leds(Colour::off));
    grip_signals_end(h.percepts);
    gripped_at(h.percepts, deg_to_rad(-60.0f));
    gripped_at(h.percepts, deg_to_rad(80.0f));  // a second, 140 deg round, anti-clockwise of it
    h.step();
    CHECK(shows_release_towards(h.command.leds, deg_to_rad(80.0f)));
    grip_signals_end(h.percepts);
    h.step(h.params.release_signal_ticks - 1);
    CHECK(shows_release_towards(h.command.leds, deg_to_rad(80.0f)));
    h.step();
    CHECK(h.all_leds(Colour::off));  // request over: dark again, still gripped
    CHECK(h.in<AssemblySeed<C>>());
}

TEST_CASE("Linear morphology: of two grips together the anti-clockwise one is released even if it came first") {
    StateHarness<C> h;
    seed_gripped_at(h, 100.0f);
    gripped_at(h.percepts, deg_to_rad(-30.0f));  // clockwise of the first, one tick later
    h.step();
    CHECK(shows_release_towards(h.command.leds, deg_to_rad(100.0f)));
}

TEST_CASE("Linear morphology: a grip long after the first is the one released, wherever it is") {
    StateHarness<C> h;
    seed_gripped_at(h, 100.0f);
    grip_signals_end(h.percepts);
    h.step(h.params.grip_signal_ticks + 1);
    gripped_at(h.percepts, deg_to_rad(-30.0f));
    h.step();
    CHECK(shows_release_towards(h.command.leds, deg_to_rad(-30.0f)));
}

TEST_CASE("Linear morphology: grip signals less than second_grip_separation apart are left to the grippers") {
    StateHarness<C> h;
    seed_gripped_at(h, 0.0f);
    gripped_at(h.percepts, deg_to_rad(80.0f));
    h.step(3);
    CHECK(h.all_leds(Colour::off));
    CHECK(h.params.second_grip_separation > deg_to_rad(80.0f));
}

TEST_CASE("Linear morphology: a gripper whose held ring faces it green among blue lets go, green alone or late does not") {
    auto gripper_in_wait = [](StateHarness<C>& h) {
        h.start_in<Wait<C>>();
        h.percepts = light_ahead();
        h.percepts.gripper.connected = true;
        h.percepts.green.seen = true;  // the request's green, or an s-bot assembling
    };
    SECTION("the request: facing LED green, blue LEDs round the held ring") {
        StateHarness<C> h;
        gripper_in_wait(h);
        h.percepts.held_ring_colour = Colour::green;
        see(h.percepts.blue, 0.6f, 0.09f);
        h.step();
        CHECK(h.in<Wait<C>>());  // one tick could be a glimpse
        h.step();
        CHECK(h.in<SelfAssemble<C>>());
        CHECK(h.command.gripper == GripperCommand::open);
    }
    SECTION("green there without blue is an s-bot assembling beside the held one") {
        StateHarness<C> h;
        gripper_in_wait(h);
        h.percepts.held_ring_colour = Colour::green;
        h.step(5);
        CHECK(h.in<Wait<C>>());
    }
    SECTION("the other gripper: its facing LED is blue") {
        StateHarness<C> h;
        gripper_in_wait(h);
        h.percepts.held_ring_colour = Colour::blue;
        see(h.percepts.blue, 0.0f, 0.07f);
        h.step(5);
        CHECK(h.in<Wait<C>>());
    }
    SECTION("long after the grip it is not a request") {
        StateHarness<C> h;
        gripper_in_wait(h);
        h.step(2 * h.params.grip_signal_ticks);
        h.percepts.held_ring_colour = Colour::green;
        see(h.percepts.blue, 0.6f, 0.09f);
        h.step(5);
        CHECK(h.in<Wait<C>>());
    }
}

TEST_CASE("Lead Responsive Phototaxis: the verdict waits while the mean uphill bearing is too uncertain to judge") {
    Parameters prm;
    auto reading = [](coordination::HillMeasurement& m, float deg_uphill, const Parameters& q) {
        Percepts p;
        p.inclination = deg_to_rad(10.0f);
        p.uphill_bearing = deg_to_rad(deg_uphill);
        const bool confirms = m.ticks + 1 >= q.hill_confirm_ticks;
        REQUIRE(m.observe(p, q, q.hill_detection_inclination, q.hill_confirm_ticks) == confirms);
    };
    using coordination::Judgement;
    SECTION("consistent readings: decided at once either way") {
        coordination::HillMeasurement m;
        reading(m, 10.0f, prm);
        reading(m, 10.0f, prm);
        CHECK(m.bearing_standard_error() == Approx(0.0f).margin(1e-3));
        CHECK(coordination::judge_orientation(m, 0.0f, prm, true, prm.hill_confirm_ticks) == Judgement::appropriate);
        CHECK(coordination::judge_orientation(m, deg_to_rad(40.0f), prm, true, prm.hill_confirm_ticks) == Judgement::inappropriate);
    }
    SECTION("scattered readings: undecided near the tolerance, decided far from it, forced at the cap") {
        coordination::HillMeasurement m;
        reading(m, -10.0f, prm);
        reading(m, 30.0f, prm);  // mean 10 deg, standard error about 20 deg
        CHECK(m.bearing_standard_error() > deg_to_rad(15.0f));
        CHECK(coordination::judge_orientation(m, 0.0f, prm, true, prm.hill_confirm_ticks) == Judgement::undecided);
        CHECK(coordination::judge_orientation(m, deg_to_rad(90.0f), prm, true, prm.hill_confirm_ticks) == Judgement::inappropriate);
        Parameters capped = prm;
        capped.hill_measure_max_ticks = 2;
        CHECK(coordination::judge_orientation(m, 0.0f, capped, true, capped.hill_confirm_ticks) == Judgement::appropriate);
        Parameters off = prm;
        off.hill_decision_margin = 0.0f;
        CHECK(coordination::judge_orientation(m, 0.0f, off, true, off.hill_confirm_ticks) == Judgement::appropriate);
    }
    SECTION("a steep mean reading (danger of toppling) forces the verdict") {
        coordination::HillMeasurement m;
        Percepts p;
        p.inclination = deg_to_rad(30.0f);
        for (float b : {-10.0f, 30.0f}) {
            p.uphill_bearing = deg_to_rad(b);
            m.observe(p, prm, prm.hill_detection_inclination, prm.hill_confirm_ticks);
        }
        CHECK(m.mean_topple_danger(prm));
        CHECK(coordination::judge_orientation(m, 0.0f, prm, true, prm.hill_confirm_ticks) == Judgement::appropriate);
    }
}

TEST_CASE("Responsive Phototaxis: a reading below the noise-raised threshold is not a hill") {
    Parameters prm;
    coordination::HillMeasurement m;
    Percepts p;
    p.inclination = deg_to_rad(8.0f);
    p.hill_detected = true;  // above the nominal 6 deg
    const float raised = deg_to_rad(12.0f);
    for (int t = 0; t < 5; ++t) CHECK_FALSE(m.observe(p, prm, raised, prm.hill_confirm_ticks));
    CHECK(m.ticks == 0);
    // Danger confirms at once only as far above the raised threshold as 11 deg is above 6.
    p.inclination = deg_to_rad(15.0f);
    CHECK_FALSE(m.observe(p, prm, raised, prm.hill_confirm_ticks));
    coordination::HillMeasurement m2;
    p.inclination = deg_to_rad(17.5f);
    CHECK(m2.observe(p, prm, raised, prm.hill_confirm_ticks));
}

namespace {
// Connected coordination's controller estimates the accelerometer's noise every tick before the
// states run (Controller::tick); here the harness's memory is given readings the same way.
// 5 deg of noise exactly: readings alternating +-5 deg about the x axis, so every step is 10 deg.
void noisy_history(StateHarness<C>& h) {
    const float s = deg_to_rad(5.0f);
    for (int t = 0; t < 500; ++t) {
        Percepts p;
        p.inclination = s;
        p.uphill_bearing = t % 2 == 0 ? 0.0f : pi;
        h.memory.accelerometer_noise.observe(p, h.params);
    }
}
// This tick's reading: `deg` of tilt towards `uphill`, observed by the estimate, then perceived.
void reads(StateHarness<C>& h, float deg, float uphill = 0.0f) {
    h.percepts.inclination = deg_to_rad(deg);
    h.percepts.uphill_bearing = uphill;
    h.percepts.topple_danger = h.percepts.inclination > h.params.topple_danger_inclination;
    h.percepts.hill_detected = h.percepts.inclination > h.params.hill_detection_inclination;
    h.memory.accelerometer_noise.observe(h.percepts, h.params);
}
}  // namespace

TEST_CASE("Independent Phototaxis under accelerometer noise: one reading past 11 deg is no retreat, the mean decides") {
    StateHarness<C> h;
    h.start();
    h.percepts = light_ahead();
    noisy_history(h);
    for (int t = 0; t < 3; ++t) reads(h, 0.0f);
    reads(h, 14.0f);  // on flat ground, one reading far out: the mean is 3.5 deg
    REQUIRE(h.percepts.topple_danger);
    h.step();
    CHECK(h.in<IndependentPhototaxis<C>>());
    CHECK(h.command.left_track_speed > 0.0f);  // drives on
    for (int t = 0; t < 4; ++t) reads(h, 9.0f);  // the mean at 9 deg: uncertain, it holds still
    h.step();
    CHECK(h.in<IndependentPhototaxis<C>>());
    CHECK(h.command.left_track_speed == 0.0f);
    CHECK(h.command.right_track_speed == 0.0f);
    for (int t = 0; t < 4; ++t) reads(h, 12.0f);  // the mean beyond 11 deg: danger
    h.step();
    CHECK(h.in<AntiPhototaxis<C>>());
}

TEST_CASE("Avoid Obstacle under accelerometer noise: holds still while the mean is uncertain") {
    StateHarness<C> h;
    h.start_in<AvoidObstacle<C>>();
    h.percepts = light_ahead();
    swarmbot::testing::obstacle_at(h.percepts, 0);
    noisy_history(h);
    for (int t = 0; t < 4; ++t) reads(h, 9.0f);
    h.step();
    CHECK(h.in<AvoidObstacle<C>>());
    CHECK(h.command.left_track_speed == 0.0f);
    CHECK(h.command.right_track_speed == 0.0f);
    for (int t = 0; t < 4; ++t) reads(h, 12.0f);
    h.step();
    CHECK(h.in<AntiPhototaxis<C>>());
}

TEST_CASE("Self Assemble under accelerometer noise: backs off along the mean's downhill while it is uncertain") {
    StateHarness<C> h;
    h.start_in<SelfAssemble<C>>();
    h.percepts = light_ahead();
    noisy_history(h);
    for (int t = 0; t < 4; ++t) reads(h, t == 3 ? 4.0f : 10.0f, pi);  // mean 8.5 deg, uphill behind
    REQUIRE_FALSE(h.percepts.topple_danger);
    h.step();
    CHECK(h.command.left_track_speed > 0.0f);  // downhill is straight ahead
    CHECK(h.command.right_track_speed == Approx(h.command.left_track_speed));
    for (int t = 0; t < 4; ++t) reads(h, 0.0f);  // clear again: the perceptron drives
    h.step();
    CHECK(h.in<SelfAssemble<C>>());
}

TEST_CASE("Anti Phototaxis under accelerometer noise: on flat ground single readings past 6 deg are no slope") {
    StateHarness<C> h;
    h.start_in<AntiPhototaxis<C>>();
    h.percepts = light_ahead(0.0f);
    h.percepts.turret_angle = pi;  // facing away from the light
    noisy_history(h);
    for (int t = 0; t < 3; ++t) reads(h, 0.0f);
    reads(h, 8.0f, deg_to_rad(90.0f));  // "downhill" would be at -90 deg: a single reading would turn it on the spot
    REQUIRE(h.percepts.hill_detected);
    h.step();
    CHECK(h.command.left_track_speed > 0.0f);  // retreats straight away from the light
    CHECK(h.command.right_track_speed == Approx(h.command.left_track_speed));
    for (int t = 0; t < 4; ++t) reads(h, 12.0f, deg_to_rad(90.0f));  // a real slope: turns to face downhill
    h.step();
    CHECK(h.command.left_track_speed == Approx(-h.command.right_track_speed));
    CHECK(h.command.left_track_speed != 0.0f);
}

}  // namespace unit_test_states_coordination

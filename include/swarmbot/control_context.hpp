// SPDX-License-Identifier: MIT
#pragma once
// What every state sees in one control tick.

#include <algorithm>
#include <cmath>
#include <cstdint>

#include "swarmbot/accelerometer_noise.hpp"
#include "swarmbot/behaviours.hpp"
#include "swarmbot/hal.hpp"
#include "swarmbot/parameters.hpp"
#include "swarmbot/percepts.hpp"
#include "swarmbot/random.hpp"

namespace swarmbot {

// Memory that outlives a single state.
struct Memory {
    // Set when this s-bot stayed Assembly Seed until the timeout: in the connected
    // coordination strategy it continues as the lead s-bot; otherwise as a follower.
    bool seeded = false;
    // self_assemble_give_up: set when Self Assemble gave up and this s-bot waits as a seed would;
    // cleared when it becomes a seed. It does not go back to Aggregate from Wait (lone_seed_rejoins).
    bool gave_up_assembly = false;
    // Who has gripped this one since it last became a seed or assembled (linear_invitation,
    // branch_release). Reset by Assembly Seed and Self Assemble on entry.
    behaviours::GripInvitation invitation{};
    // Lead s-bot: the remembered hill orientation, as the direction of steepest ascent measured
    // relative to the bearing of the light (so it stays valid while the swarm-bot rotates).
    bool hill_remembered = false;
    float hill_relative_to_light = 0.0f;
    int retreat_cycles = 0;  // lead: how many retreat-and-rotate cycles it has started
    // Lead: no driving in Responsive Phototaxis before this tick (lead_advance_delay).
    std::uint64_t lead_drive_after = 0;
    // connected_start_hold: a connected s-bot's track steering, across its states.
    behaviours::TrackSteering tracks{};
    // The accelerometer's noise, estimated every tick (Controller::tick) where a refinement reads it.
    AccelerometerNoise accelerometer_noise{};
};

struct ControlContext {
    const Percepts& percepts;
    const Parameters& params;
    ActuatorCommands& command;
    Random& rng;
    Memory& memory;
    std::uint64_t tick;  // control ticks since the controller started

    float time() const { return static_cast<float>(tick) * params.control_period; }
    // Seconds since the tick `since` (e.g. when a state was entered).
    float seconds_since(std::uint64_t since) const { return static_cast<float>(tick - since) * params.control_period; }
    // Whether this s-bot is alone, not part of a swarm-bot: it grips nothing, no red LED has
    // touched its ring for Parameters::alone_confirm_ticks ticks running (note_ring_contact), and
    // nothing gripped it while it invited grips (Memory::invitation).
    bool alone() const {
        return !percepts.gripper.connected && !memory.invitation.gripped_by_another &&
               memory.invitation.untouched_ticks >= params.alone_confirm_ticks;
    }
    // Alone as lone_steering reads it: alone(), or no LED of another s-bot within
    // Parameters::axis_led_range for alone_confirm_ticks ticks running (a seed whose only gripper
    // let go: nothing that grips it could stay unseen so long).
    // Or, not gripping, its connected steering's error stood still while unaligned for three
    // times alone_confirm_ticks: turning its tracks turned its turret instead, so nothing holds it.
    bool steers_alone() const {
        const behaviours::GripInvitation& v = memory.invitation;
        return alone() || (!percepts.gripper.connected &&
                           (v.unseen_ticks >= params.alone_confirm_ticks || v.stalled_ticks >= 3 * params.alone_confirm_ticks));
    }
    // Count the ticks running on which steering towards `bearing` stood unaligned with an error
    // that did not change, while nothing else made it alone (steers_alone()). Sticky once counted
    // out, until it grips or is alone for another reason.
    void note_steering_error(float bearing) {
        behaviours::GripInvitation& v = memory.invitation;
        const float error = wrap_angle(bearing - percepts.turret_angle);
        // cos(error) <= 0.7: steer_tracks_towards does not drive; acos(0.7) = 0.7954 rad.
        const bool unaligned = std::fabs(error) >= 0.7954f, still = std::fabs(error - v.last_steer_error) < 0.01f;
        if (percepts.gripper.connected || alone() || v.unseen_ticks >= params.alone_confirm_ticks) {
            v.stalled_ticks = 0;
        } else if (v.stalled_ticks < 3 * params.alone_confirm_ticks) {
            v.stalled_ticks = unaligned && still ? v.stalled_ticks + 1 : 0;
        }
        v.last_steer_error = error;
    }
    // Count the ticks running on which nothing touched this s-bot's ring (alone()) and on which
    // no other s-bot's LED was near (steers_alone()).
    void note_ring_contact() {
        int& untouched = memory.invitation.untouched_ticks;
        untouched = (percepts.gripper.connected || percepts.red_attached()) ? 0 : std::min(untouched + 1, params.alone_confirm_ticks);
        int& unseen = memory.invitation.unseen_ticks;
        unseen = (percepts.neighbours_seen || percepts.red_attached()) ? 0 : std::min(unseen + 1, params.alone_confirm_ticks);
    }
};

// Whether strategy configuration X runs refinement r in this tick (refinements.hpp).
template <class X>
constexpr bool uses(const ControlContext& c, Refinement r) {
    return uses<X>(c.params.refinements, r);
}

// Danger of toppling of an s-bot on its own, the uphill bearing to back off from, and whether it
// stands on a slope: this tick's reading, or with noise_aware_danger the mean of the last few
// (AccelerometerNoise::topple_risk, uphill_bearing, on_slope).
template <class X>
ToppleRisk topple_risk(const ControlContext& c) {
    if (uses<X>(c, Refinement::noise_aware_danger)) return c.memory.accelerometer_noise.topple_risk(c.percepts, c.params);
    return c.percepts.topple_danger ? ToppleRisk::danger : ToppleRisk::clear;
}
template <class X>
float uphill_bearing(const ControlContext& c) {
    if (uses<X>(c, Refinement::noise_aware_danger)) return c.memory.accelerometer_noise.uphill_bearing(c.percepts, c.params);
    return c.percepts.uphill_bearing;
}
template <class X>
bool on_slope(const ControlContext& c) {
    if (uses<X>(c, Refinement::noise_aware_danger)) return c.memory.accelerometer_noise.on_slope(c.percepts, c.params);
    return c.percepts.hill_detected;
}

// A connected s-bot: rotate the tracks relative to the fixed turret towards `bearing` (turret
// frame) and drive at `speed`. With connected_start_hold it first only turns at every new
// motion (behaviours::TrackSteering); with lone_steering an s-bot that is alone (its turret is
// not fixed) steers as a lone s-bot.
template <class X>
void steer_connected(ControlContext& c, float bearing, float speed) {
    c.note_ring_contact();
    if (uses<X>(c, Refinement::lone_steering)) {
        c.note_steering_error(bearing);
        if (c.steers_alone()) {
            c.memory.tracks = behaviours::TrackSteering{};  // a new motion if it is gripped later
            behaviours::head_towards(c.command, c.percepts, c.params, bearing, speed);
            behaviours::align_tracks_with_turret(c.command, c.percepts, c.params);
            return;
        }
    }
    if (uses<X>(c, Refinement::connected_start_hold)) {
        c.memory.tracks.steer(c.command, c.percepts, c.params, c.tick, bearing, speed);
        return;
    }
    behaviours::steer_tracks_towards(c.command, c.percepts, c.params, bearing, speed);
}

// How an s-bot that invites grips lights up (behaviours::invite_grips).
template <class X>
constexpr behaviours::InvitationRules invitation(const ControlContext& c) {
    return {uses<X>(c, Refinement::linear_invitation), uses<X>(c, Refinement::branch_release)};
}

// The accelerometer noise estimate runs only where a refinement reads it.
template <class X>
constexpr bool estimates_noise(Refinements on) {
    return uses<X>(on, Refinement::noise_aware_danger) || uses<X>(on, Refinement::noise_aware_hill);
}

}  // namespace swarmbot

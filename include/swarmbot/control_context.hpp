// SPDX-License-Identifier: MIT
#pragma once
// What every state sees in one control tick.

#include <cstdint>

#include "swarmbot/accelerometer_noise.hpp"
#include "swarmbot/behaviours.hpp"
#include "swarmbot/hal.hpp"
#include "swarmbot/parameters.hpp"
#include "swarmbot/percepts.hpp"
#include "swarmbot/random.hpp"

namespace swarmbot {

// What self-assembly remembers across states: written by Assembly Seed, Self Assemble and Wait.
struct AssemblyMemory {
    // Set when this s-bot stayed Assembly Seed until the timeout: in the connected
    // coordination strategy it continues as the lead s-bot; otherwise as a follower.
    bool seeded = false;
    // self_assemble_give_up: set when Self Assemble gave up and this s-bot waits as a seed would;
    // cleared when it becomes a seed. It does not go back to Aggregate from Wait (lone_seed_rejoins).
    bool gave_up_assembly = false;
    // branch_release_once: set when Wait let go of a branch grip; from then on this s-bot keeps
    // whatever it grips (branch_release and branch_avoidance no longer apply to it).
    bool released_branch = false;
    // Who has gripped this one since it last became a seed or assembled (linear_invitation,
    // branch_release). Reset by Assembly Seed and Self Assemble on entry.
    behaviours::GripInvitation invitation{};
};

// What the lead s-bot of connected coordination remembers across its states: written by its
// Responsive Phototaxis, Anti Phototaxis and Rotate only.
struct LeadMemory {
    // The remembered hill orientation, as the direction of steepest ascent measured relative to
    // the bearing of the light (so it stays valid while the swarm-bot rotates).
    bool hill_remembered = false;
    float hill_relative_to_light = 0.0f;
    int retreat_cycles = 0;  // how many retreat-and-rotate cycles it has started
    // No driving in Responsive Phototaxis before this tick (lead_advance_delay).
    std::uint64_t drive_after = 0;
};

// Memory that outlives a single state, by who writes it.
struct Memory {
    AssemblyMemory assembly{};
    LeadMemory lead{};
    // connected_start_hold: a connected s-bot's track steering, across its states (steer_connected).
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
// branch_release_once: this s-bot already let go of a branch once, so it keeps its next grip.
template <class X>
bool released_once(const ControlContext& c) {
    return uses<X>(c, Refinement::branch_release_once) && c.memory.assembly.released_branch;
}
template <class X>
bool on_slope(const ControlContext& c) {
    if (uses<X>(c, Refinement::noise_aware_danger)) return c.memory.accelerometer_noise.on_slope(c.percepts, c.params);
    return c.percepts.hill_detected;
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

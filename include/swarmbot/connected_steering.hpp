// SPDX-License-Identifier: MIT
#pragma once
// How a connected s-bot steers: its tracks turn relative to its fixed turret.

#include "swarmbot/alone.hpp"
#include "swarmbot/behaviours.hpp"
#include "swarmbot/control_context.hpp"

namespace swarmbot {

// A connected s-bot: rotate the tracks relative to the fixed turret towards `bearing` (turret
// frame) and drive at `speed`. With connected_start_hold it first only turns at every new
// motion (behaviours::TrackSteering); with lone_steering an s-bot that is alone (its turret is
// not fixed) steers as a lone s-bot.
template <class X>
void steer_connected(ControlContext& c, float bearing, float speed) {
    note_ring_contact(c);
    if (uses<X>(c, Refinement::lone_steering)) {
        note_steering_error(c, bearing);
        if (steers_alone(c)) {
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

}  // namespace swarmbot

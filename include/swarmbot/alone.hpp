// SPDX-License-Identifier: MIT
#pragma once
// Whether an s-bot is alone, not part of a swarm-bot, from what it has seen over the last ticks
// (AssemblyMemory::invitation's counters).

#include <algorithm>
#include <cmath>

#include "swarmbot/units.hpp"
#include "swarmbot/control_context.hpp"

namespace swarmbot {

// Alone: it grips nothing, no red LED has touched its ring for Parameters::alone_confirm_ticks
// ticks running (note_ring_contact), and nothing gripped it while it invited grips.
inline bool alone(const ControlContext& c) {
    return !c.percepts.gripper.connected && !c.memory.assembly.invitation.gripped_by_another &&
           c.memory.assembly.invitation.untouched_ticks >= c.params.alone_confirm_ticks;
}

// Alone as lone_steering reads it: alone(), or no LED of another s-bot within
// Parameters::axis_led_range for alone_confirm_ticks ticks running (a seed whose only gripper
// let go: nothing that grips it could stay unseen so long).
// Or, not gripping, its connected steering's error stood still while unaligned for three
// times alone_confirm_ticks: turning its tracks turned its turret instead, so nothing holds it.
inline bool steers_alone(const ControlContext& c) {
    const behaviours::GripInvitation& v = c.memory.assembly.invitation;
    return alone(c) || (!c.percepts.gripper.connected &&
                        (v.unseen_ticks >= c.params.alone_confirm_ticks || v.stalled_ticks >= 3 * c.params.alone_confirm_ticks));
}

// Count the ticks running on which steering towards `bearing` stood unaligned with an error
// that did not change, while nothing else made it alone (steers_alone()). Sticky once counted
// out, until it grips or is alone for another reason.
inline void note_steering_error(ControlContext& c, float bearing) {
    behaviours::GripInvitation& v = c.memory.assembly.invitation;
    const float error = wrap_angle(bearing - c.percepts.turret_angle);
    // cos(error) <= 0.7: steer_tracks_towards does not drive; acos(0.7) = 0.7954 rad.
    const bool unaligned = std::fabs(error) >= 0.7954f, still = std::fabs(error - v.last_steer_error) < 0.01f;
    if (c.percepts.gripper.connected || alone(c) || v.unseen_ticks >= c.params.alone_confirm_ticks) {
        v.stalled_ticks = 0;
    } else if (v.stalled_ticks < 3 * c.params.alone_confirm_ticks) {
        v.stalled_ticks = unaligned && still ? v.stalled_ticks + 1 : 0;
    }
    v.last_steer_error = error;
}

// Count the ticks running on which nothing touched this s-bot's ring (alone()) and on which
// no other s-bot's LED was near (steers_alone()).
inline void note_ring_contact(ControlContext& c) {
    const Percepts& p = c.percepts;
    int& untouched = c.memory.assembly.invitation.untouched_ticks;
    untouched = (p.gripper.connected || p.red_attached()) ? 0 : std::min(untouched + 1, c.params.alone_confirm_ticks);
    int& unseen = c.memory.assembly.invitation.unseen_ticks;
    unseen = (p.neighbours_seen || p.red_attached()) ? 0 : std::min(unseen + 1, c.params.alone_confirm_ticks);
}

}  // namespace swarmbot

// SPDX-License-Identifier: MIT
#pragma once
// What lead and follower s-bots read from each other's LEDs (Figure 9): retreat (green),
// rotation instructions (red and green halves), go (blue).

#include <cmath>
#include <cstddef>
#include <cstdint>

#include "swarmbot/angles.hpp"
#include "swarmbot/control_context.hpp"
#include "swarmbot/parameters.hpp"
#include "swarmbot/percepts.hpp"

namespace swarmbot::coordination {

// An s-bot gripping this one shows green at its gripper and no red there (one in Rotate shows both).
inline bool gripper_retreats(const Percepts& p, const Parameters& prm) {
    for (std::size_t g = 0; g < p.green_attached_count; ++g) {
        bool red_too = false;
        for (std::size_t r = 0; r < p.attached_count; ++r)
            red_too = red_too || std::fabs(wrap_angle(p.attached_bearings[r] - p.green_attached_bearings[g])) < prm.same_ring_separation;
        if (!red_too) return true;
    }
    return false;
}

// narrow_retreat_signal: a neighbouring s-bot shows green and no red (one still in Rotate shows
// both), or the s-bot this follower grips shows green on both sides and no red, whatever the
// s-bot that grips this one still shows behind it, or an s-bot gripping this one retreats
// (gripper_retreats), whatever the others touching it still show. The last two pass a retreat
// along a chain of any length, from either end (the seed's any-green rule does so too).
inline bool retreat_signalled(const Percepts& p, const Parameters& prm) {
    const bool green_near = p.green.seen && p.green.distance < prm.neighbour_range;
    const bool red_near = p.red.seen && p.red.distance < prm.neighbour_range;
    const bool gripped_retreats =
        p.gripper.connected && p.green.gripped_left && p.green.gripped_right && !p.red.gripped_seen;
    return (green_near && !red_near) || gripped_retreats || gripper_retreats(p, prm);
}

// "Perceives green" in Responsive Phototaxis: any green (the seed), or retreat_signalled.
template <class X>
bool perceives_retreat(const ControlContext& c) {
    if (uses<X>(c, Refinement::narrow_retreat_signal)) return retreat_signalled(c.percepts, c.params);
    return c.percepts.green.seen;
}

// Blue near (near_go_signal, follower_goes_on_blue): the lead has gone on to Connected
// Phototaxis, and a member of its swarm-bot shows it.
// front_go_signal: only blue on the s-bot this follower grips (Percepts' gripped region:
// followers mimic the s-bot they grip), so a release request's blue beside the chain is no go.
template <class X>
bool go_signalled(const ControlContext& c) {
    if (uses<X>(c, Refinement::front_go_signal)) return c.percepts.blue.gripped_seen;
    return c.percepts.blue.seen && c.percepts.blue.distance < c.params.neighbour_range;
}

// What a follower reads from the gripped s-bot's LEDs in Rotate.
enum class RotateInstruction : std::uint8_t { none, clockwise, anticlockwise, advance };

inline RotateInstruction read_rotate_instruction(const Percepts& p) {
    const bool red_left = p.red.gripped_left, red_right = p.red.gripped_right;
    const bool green_left = p.green.gripped_left, green_right = p.green.gripped_right;
    if (red_left && green_right && !green_left) return RotateInstruction::clockwise;
    if (red_right && green_left && !green_right) return RotateInstruction::anticlockwise;
    if (p.red.gripped_seen && !p.green.gripped_seen) return RotateInstruction::advance;
    return RotateInstruction::none;
}

// Lead, in Rotate: signed angle (turret frame) by which the swarm-bot must turn so that the
// followers lie on the side away from the remembered hill (the lead then meets it first).
inline float lead_rotation_error(const Percepts& p, const Memory& m) {
    const float hill = p.light_bearing + m.lead.hill_relative_to_light;  // remembered uphill direction now
    return wrap_angle(hill + pi - p.neighbour_bearing);
}

// signal_timeout: a state that waits for another s-bot's signal has waited Parameters::signal_timeout.
template <class X>
bool signal_timed_out(const ControlContext& c, std::uint64_t entered_at) {
    return uses<X>(c, Refinement::signal_timeout) && c.seconds_since(entered_at) >= c.params.signal_timeout;
}

// Responsive Phototaxis: the hill threshold (noise_aware_hill: clear of the estimated noise) and
// the ticks that confirm a hill (hill_confirmation).
template <class X>
float hill_threshold(const ControlContext& c) {
    if (uses<X>(c, Refinement::noise_aware_hill)) return c.memory.accelerometer_noise.hill_threshold(c.params);
    return c.params.hill_detection_inclination;
}
template <class X>
int hill_confirm_ticks(const ControlContext& c) {
    return uses<X>(c, Refinement::hill_confirmation) ? c.params.hill_confirm_ticks : 1;
}

}  // namespace swarmbot::coordination

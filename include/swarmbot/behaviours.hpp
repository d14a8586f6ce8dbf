// SPDX-License-Identifier: MIT
#pragma once
// Motor behaviours: small functions that turn a goal into ActuatorCommands.
// Bearings are in the turret frame; the tracks' own heading relative to the turret
// (Percepts::turret_angle) is taken into account so the s-bot drives where it means to.

#include <algorithm>
#include <cmath>
#include <cstdint>

#include "swarmbot/angles.hpp"
#include "swarmbot/hal.hpp"
#include "swarmbot/parameters.hpp"
#include "swarmbot/percepts.hpp"
#include "swarmbot/random.hpp"

namespace swarmbot::behaviours {

inline void set_leds(ActuatorCommands& cmd, Colour c) { cmd.leds.fill(c); }

// The red an assembled s-bot (Wait) or a seed (Assembly Seed) shows to invite grips.
// any: all LEDs red, as the seed text says. linear (linear_invitation): once another s-bot has
// gripped it, it invites no more (dark); an s-bot that grips another invites only at its rear
// (LEDs 3, 4, 5) so the next s-bot extends the chain, and, while `signal_grip`, shows red at its
// gripper (LED 0) so the s-bot it holds sees a red LED on its ring; the seed invites all round.
enum class Morphology : std::uint8_t { any, linear };

inline void set_invitation_leds(ActuatorCommands& cmd, Morphology m, const Percepts& p, bool gripped_by_another,
                                bool signal_grip = false) {
    if (m == Morphology::any) {
        set_leds(cmd, Colour::red);
        return;
    }
    if (gripped_by_another) {
        set_leds(cmd, Colour::off);
        return;
    }
    if (!p.gripper.connected) {
        set_leds(cmd, Colour::red);
        return;
    }
    set_leds(cmd, Colour::off);
    if (signal_grip) cmd.leds[0] = Colour::red;
    for (std::size_t i = led_count / 2 - 1; i <= led_count / 2 + 1; ++i) cmd.leds[i] = Colour::red;
}

// What an s-bot that invites grips (Assembly Seed, Wait) remembers of the s-bots gripping it.
struct GripInvitation {
    bool gripped_by_another = false;  // linear: an s-bot has gripped this one; invite no more
    float first_grip_bearing = 0.0f;  // turret frame: where that s-bot's grip signal was
    std::uint64_t first_grip_tick = 0;
    int release_ticks = 0;            // > 0 while asking a second gripper to let go
    float release_bearing = 0.0f;     // turret frame: where the second gripper is
    int untouched_ticks = 0;          // connected states: ticks running with no red LED on the ring
    int unseen_ticks = 0;             // connected states: ticks running with no LED within axis range
    int stalled_ticks = 0;            // connected steering: ticks running its error stood still, unaligned
    float last_steer_error = 0.0f;    // that error on the last steering tick
};

// The invitation rules a strategy runs: linear_invitation, and branch_release's request.
struct InvitationRules {
    bool linear = false;
    bool release = false;
};

// Note who grips this s-bot (Percepts::attached_bearings). With `release` (branch_release), a
// second grip at least Parameters::second_grip_separation round from the first is a branch: the
// held s-bot asks that gripper to let go for release_signal_ticks, lighting green the LEDs
// within 45 deg of its grip signal and blue the others. Of two grips within a grip signal of
// each other the anti-clockwise one lets go, as the grippers' own rule picks (wait.hpp).
inline void note_grips(GripInvitation& inv, const Percepts& p, const Parameters& prm, std::uint64_t tick, bool release) {
    for (std::size_t k = 0; k < p.attached_count; ++k) {
        const float b = p.attached_bearings[k];
        if (!inv.gripped_by_another) {
            inv.gripped_by_another = true;
            inv.first_grip_bearing = b;
            inv.first_grip_tick = tick;
            continue;
        }
        if (!release) continue;
        const float round = wrap_angle(b - inv.first_grip_bearing);
        if (inv.release_ticks > 0 || std::fabs(round) < prm.second_grip_separation) continue;
        const bool together = tick - inv.first_grip_tick <= static_cast<std::uint64_t>(prm.grip_signal_ticks);
        const bool release_first = together && round < 0.0f;
        inv.release_ticks = prm.release_signal_ticks;
        inv.release_bearing = release_first ? inv.first_grip_bearing : b;
        if (release_first) inv.first_grip_bearing = b;
    }
}

inline void set_release_leds(ActuatorCommands& cmd, float bearing) {
    for (std::size_t i = 0; i < led_count; ++i) {
        cmd.leds[i] = std::fabs(wrap_angle(led_bearing(i) - bearing)) <= pi / 4 + 1e-3f ? Colour::green : Colour::blue;
    }
}

// Assembly Seed and Wait: light the invitation; linear, note who grips this s-bot first, and
// show a pending release request.
inline void invite_grips(ActuatorCommands& cmd, InvitationRules rules, const Percepts& p, GripInvitation& inv,
                         const Parameters& prm, std::uint64_t tick, bool signal_grip = false) {
    if (!rules.linear) {
        set_leds(cmd, Colour::red);
        return;
    }
    note_grips(inv, p, prm, tick, rules.release);
    set_invitation_leds(cmd, Morphology::linear, p, inv.gripped_by_another, signal_grip);
    if (inv.release_ticks > 0) {
        set_release_leds(cmd, inv.release_bearing);
        --inv.release_ticks;
    }
}

// LEDs within 90 degrees of `bearing` get `towards`, the others `away` (Rotate's signal).
inline void set_led_halves(ActuatorCommands& cmd, float bearing, Colour towards, Colour away) {
    for (std::size_t i = 0; i < led_count; ++i) {
        cmd.leds[i] = std::fabs(wrap_angle(led_bearing(i) - bearing)) < pi / 2 ? towards : away;
    }
}

inline void stop_tracks(ActuatorCommands& cmd) {
    cmd.left_track_speed = 0.0f;
    cmd.right_track_speed = 0.0f;
}

inline float clamp_speed(float v, const Parameters& prm) {
    return std::clamp(v, -prm.max_track_speed, prm.max_track_speed);
}

// A free s-bot keeps its tracks aligned with its turret (gripper forward).
inline void align_tracks_with_turret(ActuatorCommands& cmd, const Percepts& p, const Parameters& prm) {
    cmd.turret_rotation_speed = std::clamp(-prm.turret_gain * p.turret_angle, -prm.max_turret_speed, prm.max_turret_speed);
}

// Differential steering towards `bearing` at forward speed `speed` (m/s). Beyond
// `turn_in_place` of error the s-bot turns on the spot instead of driving an arc.
inline void head_towards(ActuatorCommands& cmd, const Percepts& p, const Parameters& prm, float bearing, float speed,
                         float turn_in_place) {
    const float error = wrap_angle(bearing - p.turret_angle);  // in the tracks' frame
    if (std::fabs(error) > turn_in_place) {
        const float spin = (error > 0.0f ? 1.0f : -1.0f) * 0.5f * speed;
        cmd.left_track_speed = clamp_speed(-spin, prm);
        cmd.right_track_speed = clamp_speed(spin, prm);
        return;
    }
    const float turn = prm.turn_gain * error * speed * 0.5f;
    const float forward = speed * (1.0f - 0.5f * std::fabs(error) / turn_in_place);
    cmd.left_track_speed = clamp_speed(forward - turn, prm);
    cmd.right_track_speed = clamp_speed(forward + turn, prm);
}
inline void head_towards(ActuatorCommands& cmd, const Percepts& p, const Parameters& prm, float bearing, float speed) {
    head_towards(cmd, p, prm, bearing, speed, prm.turn_in_place_bearing);
}

// A connected s-bot's turret is fixed in the swarm-bot: rotate the tracks relative to the
// turret until they point along `bearing`, and drive while they roughly do.
inline void steer_tracks_towards(ActuatorCommands& cmd, const Percepts& p, const Parameters& prm, float bearing, float speed) {
    const float error = wrap_angle(bearing - p.turret_angle);
    cmd.turret_rotation_speed = std::clamp(prm.turret_gain * error, -prm.max_turret_speed, prm.max_turret_speed);
    const float alignment = std::cos(error);
    const float v = alignment > 0.7f ? speed * alignment : 0.0f;
    cmd.left_track_speed = clamp_speed(v, prm);
    cmd.right_track_speed = clamp_speed(v, prm);
}

// connected_start_hold: a connected s-bot's track steering across ticks. A swarm-bot is one
// rigid body; at the start of a new motion (the goal bearing jumps by more than
// Parameters::connected_new_motion_jump, or it did not steer on the previous tick) every member
// only turns its tracks for Parameters::connected_start_hold, then they all drive.
struct TrackSteering {
    float goal = 0.0f;              // bearing steered towards on the last steering tick
    std::uint64_t last_tick = 0;    // that tick
    std::uint64_t hold_until = 0;   // no driving before this tick
    bool steered = false;           // steered at least once

    void steer(ActuatorCommands& cmd, const Percepts& p, const Parameters& prm, std::uint64_t tick, float bearing,
               float speed) {
        const bool continuing = steered && tick == last_tick + 1 &&
                                std::fabs(wrap_angle(bearing - goal)) <= prm.connected_new_motion_jump;
        if (!continuing) {
            hold_until = tick + static_cast<std::uint64_t>(ticks_of(prm.connected_start_hold, prm));
        }
        steered = true;
        goal = bearing;
        last_tick = tick;
        steer_tracks_towards(cmd, p, prm, bearing, tick < hold_until ? 0.0f : speed);
    }
};

// Speed of Independent Phototaxis: maximum speed reduced linearly with inclination.
inline float inclination_limited_speed(const Percepts& p, const Parameters& prm) {
    const float fraction = 1.0f - prm.speed_reduction_per_degree * rad_to_deg(p.inclination);
    return prm.max_track_speed * std::max(prm.min_speed_fraction, fraction);
}

// Random walk: forward at `speed` with a turn rate that changes at random moments.
struct RandomWalk {
    float turn = 0.0f;  // -1..1, fraction of speed used as track difference
    void step(ActuatorCommands& cmd, Random& rng, const Parameters& prm, float speed) {
        if (rng.chance(prm.random_walk_turn_probability)) turn = rng.uniform(-1.0f, 1.0f);
        cmd.left_track_speed = clamp_speed(speed * (1.0f - turn), prm);
        cmd.right_track_speed = clamp_speed(speed * (1.0f + turn), prm);
    }
};

}  // namespace swarmbot::behaviours

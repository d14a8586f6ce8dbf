#pragma once
// Connected coordination, follower s-bot extension (Figure 9): every s-bot that did not seed
// follows the instructions shown by the LEDs of the s-bot it grips (nearer the lead in a
// linear swarm-bot) and repeats them with its own LEDs, so they travel down the chain. A
// follower that meets the hill first starts the retreat itself, which travels up the chain.
//
// Which LEDs belong to the gripped s-bot: blobs nearer than Parameters::gripped_led_range and
// within Parameters::gripped_led_sector of the gripper (Percepts' `gripped_*` fields); those
// on the left of the gripper axis are "front left", on the right "front right".

#include "swarmbot/behaviours.hpp"
#include "swarmbot/control_context.hpp"
#include "swarmbot/hsm/machine.hpp"
#include "swarmbot/coordination/lead.hpp"
#include "swarmbot/states/connected_phototaxis.hpp"

namespace swarmbot {

template <class X> struct FollowerResponsivePhototaxis;
template <class X> struct FollowerAntiPhototaxis;
template <class X> struct FollowerRotate;

template <class X>
struct FollowerSbot {
    static constexpr const char* name = "Follower s-bot";
};

namespace coordination {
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
// The s-bot it grips (or another member) shows blue: the lead has gone on to Connected
// Phototaxis, and so does this follower, from whichever extension state it is in.
inline bool go_signalled(const Percepts& p, const Parameters& prm) {
    return p.blue.seen && p.blue.distance < prm.neighbour_range;
}
}  // namespace coordination

// Responsive Phototaxis (red LEDs), follower: collective phototaxis; hill detected (confirmed
// over a few ticks, coordination::HillMeasurement) or green
// perceived -> Anti Phototaxis; blue perceived -> Connected Phototaxis.
template <class X>
struct FollowerResponsivePhototaxis {
    static constexpr const char* name = "Responsive Phototaxis";
    using transitions = hsm::transitions<FollowerAntiPhototaxis<X>, ConnectedPhototaxis<X, FollowerRole>>;

    coordination::HillMeasurement hill{};

    template <class Control>
    void enter(ControlContext&, Control&) {
        hill.reset();
    }

    template <class Control>
    void update(ControlContext& c, Control& ctl) {
        const Percepts& p = c.percepts;
        const bool hill_confirmed = hill.observe(p, c.params, c.memory.accelerometer_noise.hill_threshold(c.params));
        behaviours::set_leds(c.command, Colour::red);
        c.command.gripper = GripperCommand::hold;
        if (coordination::go_signalled(p, c.params)) {
            ctl.template transit<ConnectedPhototaxis<X, FollowerRole>>();
            return;
        }
        if (hill_confirmed || coordination::retreat_signalled(p, c.params)) {
            ctl.template transit<FollowerAntiPhototaxis<X>>();
            return;
        }
        if (p.light_visible) {
            c.steer_connected(p.light_bearing, c.params.max_track_speed);
        } else {
            behaviours::stop_tracks(c.command);
        }
    }
};

// Anti Phototaxis (green LEDs), follower: retreat; -> Rotate on seeing red and green LEDs in front.
// Our addition to Figure 9: blue perceived -> Connected Phototaxis, as from Responsive
// Phototaxis. A follower that meets the hill in the same tick as the lead decides the
// orientation is appropriate retreats while the lead (which no longer checks) advances; the
// lead's blue, which it mimics, must win, or the two pull the swarm-bot round and it topples.
template <class X>
struct FollowerAntiPhototaxis {
    static constexpr const char* name = "Anti Phototaxis";
    using transitions = hsm::transitions<FollowerRotate<X>, ConnectedPhototaxis<X, FollowerRole>>;

    template <class Control>
    void update(ControlContext& c, Control& ctl) {
        const Percepts& p = c.percepts;
        const Parameters& prm = c.params;
        behaviours::set_leds(c.command, Colour::green);
        if (coordination::go_signalled(p, prm)) {
            ctl.template transit<ConnectedPhototaxis<X, FollowerRole>>();
            return;
        }
        if (p.red.gripped_seen && p.green.gripped_seen) {
            ctl.template transit<FollowerRotate<X>>();
            return;
        }
        c.steer_connected(p.light_bearing + pi, prm.max_track_speed * prm.anti_phototaxis_speed_fraction);
    }
};

// Rotate (red and green LEDs), follower: red front-left and green front-right -> turn the
// swarm-bot clockwise by moving left; red front-right and green front-left -> anti-clockwise by
// moving right; only red in front, on Parameters::advance_confirm_ticks ticks running ->
// Responsive Phototaxis. Repeats what it sees. Our addition to Figure 9: blue perceived ->
// Connected Phototaxis (the lead can pass through Responsive Phototaxis into Connected
// Phototaxis within those ticks; a follower that then waited for red would hold the swarm-bot
// back for good).
// Why "running": the gripped s-bot shows green on one half only, and the follower sees two or
// three of those LEDs; when the camera misses blobs (10% each) all of them go unseen in about
// one tick in a hundred, and a follower taking that for "advance" drives for the light while
// the lead still rotates the swarm-bot, dragging it onto the hill (camera 10%, 200 trials:
// swarm-bots toppled in Rotate 6 -> 25 without it).
template <class X>
struct FollowerRotate {
    static constexpr const char* name = "Rotate";
    using transitions = hsm::transitions<FollowerResponsivePhototaxis<X>, ConnectedPhototaxis<X, FollowerRole>>;

    coordination::RotateInstruction last = coordination::RotateInstruction::none;  // for tests and logs
    coordination::RotateInstruction moving = coordination::RotateInstruction::none;  // what it does
    int advance_ticks = 0;  // consecutive ticks reading "advance"

    template <class Control>
    void enter(ControlContext&, Control&) {
        moving = coordination::RotateInstruction::none;
        advance_ticks = 0;
    }

    template <class Control>
    void update(ControlContext& c, Control& ctl) {
        using coordination::RotateInstruction;
        const Percepts& p = c.percepts;
        const Parameters& prm = c.params;
        if (coordination::go_signalled(p, prm)) {
            ctl.template transit<ConnectedPhototaxis<X, FollowerRole>>();
            return;
        }
        last = coordination::read_rotate_instruction(p);
        if (last == RotateInstruction::advance) {
            if (++advance_ticks >= prm.advance_confirm_ticks) {
                ctl.template transit<FollowerResponsivePhototaxis<X>>();
                return;
            }
            // not yet: keep doing what it did
        } else {
            advance_ticks = 0;
            moving = last;
        }
        const float speed = prm.max_track_speed * prm.rotate_speed_fraction;
        switch (moving) {
            case RotateInstruction::clockwise:  // seen: red left, green right; move left
                behaviours::set_led_halves(c.command, -pi / 2, Colour::green, Colour::red);
                c.steer_connected(pi / 2, speed);
                return;
            case RotateInstruction::anticlockwise:  // seen: green left, red right; move right
                behaviours::set_led_halves(c.command, pi / 2, Colour::green, Colour::red);
                c.steer_connected(-pi / 2, speed);
                return;
            case RotateInstruction::none:
            case RotateInstruction::advance:  // (never stored in `moving`)
                behaviours::set_led_halves(c.command, 0.0f, Colour::red, Colour::green);
                behaviours::stop_tracks(c.command);
                c.command.turret_rotation_speed = 0.0f;
                return;
        }
    }
};

}  // namespace swarmbot

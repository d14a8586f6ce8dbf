// SPDX-License-Identifier: MIT
#pragma once
#include <cstdint>

#include "swarmbot/behaviours.hpp"
#include "swarmbot/connected_steering.hpp"
#include "swarmbot/control_context.hpp"
#include "swarmbot/coordination/forward.hpp"
#include "swarmbot/coordination/signals.hpp"
#include "swarmbot/hsm/machine.hpp"
#include "swarmbot/refinement_edges.hpp"
#include "swarmbot/states/connected_phototaxis.hpp"

namespace swarmbot {

// Rotate (red and green LEDs), follower: red front-left and green front-right -> turn the
// swarm-bot clockwise by moving left; red front-right and green front-left -> anti-clockwise by
// moving right; only red in front -> Responsive Phototaxis. Repeats what it sees.
// advance_confirmation: "only red" must be read on Parameters::advance_confirm_ticks ticks
// running, meanwhile it keeps moving as it did. follower_goes_on_blue: blue near -> Connected
// Phototaxis. signal_timeout: still in Rotate after Parameters::signal_timeout -> Responsive
// Phototaxis.
template <class X>
struct FollowerRotate {
    static constexpr const char* name = "Rotate";
    using transitions = hsm::concat_t<hsm::transitions<FollowerResponsivePhototaxis<X>>,
                                      refinement_edge<X, Refinement::follower_goes_on_blue, ConnectedPhototaxis<X, FollowerRole>>>;

    coordination::RotateInstruction last = coordination::RotateInstruction::none;  // for tests and logs
    coordination::RotateInstruction moving = coordination::RotateInstruction::none;  // what it does
    int advance_ticks = 0;  // consecutive ticks reading "advance"
    std::uint64_t entered_at = 0;

    void enter(ControlContext& c) {
        moving = coordination::RotateInstruction::none;
        advance_ticks = 0;
        entered_at = c.tick;
    }

    template <class Control>
    void update(ControlContext& c, Control& ctl) {
        using coordination::RotateInstruction;
        const Percepts& p = c.percepts;
        const Parameters& prm = c.params;
        if constexpr (X::refinements.has(Refinement::follower_goes_on_blue)) {
            if (uses<X>(c, Refinement::follower_goes_on_blue) && coordination::go_signalled<X>(c)) {
                hsm::transit<ConnectedPhototaxis<X, FollowerRole>>(ctl);
                return;
            }
        }
        last = coordination::read_rotate_instruction(p);
        if (coordination::signal_timed_out<X>(c, entered_at)) {
            hsm::transit<FollowerResponsivePhototaxis<X>>(ctl);
            return;
        }
        if (last == RotateInstruction::advance) {
            const int confirm = uses<X>(c, Refinement::advance_confirmation) ? prm.advance_confirm_ticks : 1;
            if (++advance_ticks >= confirm) {
                hsm::transit<FollowerResponsivePhototaxis<X>>(ctl);
                return;
            }
        } else {
            advance_ticks = 0;
            moving = last;
        }
        const float speed = prm.max_track_speed * prm.rotate_speed_fraction;
        switch (moving) {
            case RotateInstruction::clockwise:  // seen: red left, green right; move left
                behaviours::set_led_halves(c.command, -pi / 2, Colour::green, Colour::red);
                steer_connected<X>(c, pi / 2, speed);
                return;
            case RotateInstruction::anticlockwise:  // seen: green left, red right; move right
                behaviours::set_led_halves(c.command, pi / 2, Colour::green, Colour::red);
                steer_connected<X>(c, -pi / 2, speed);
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

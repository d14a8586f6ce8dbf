// SPDX-License-Identifier: MIT
#pragma once
#include "swarmbot/behaviours.hpp"
#include "swarmbot/connected_steering.hpp"
#include "swarmbot/control_context.hpp"
#include "swarmbot/coordination/forward.hpp"
#include "swarmbot/coordination/hill_measurement.hpp"
#include "swarmbot/coordination/signals.hpp"
#include "swarmbot/hsm/machine.hpp"
#include "swarmbot/states/connected_phototaxis.hpp"

namespace swarmbot {

// Responsive Phototaxis (red LEDs), follower: collective phototaxis; a hill detected or green
// perceived -> Anti Phototaxis; blue perceived -> Connected Phototaxis. Refinements:
// hill_confirmation, noise_aware_hill, narrow_retreat_signal, near_go_signal (blue near, read
// first).
template <class X>
struct FollowerResponsivePhototaxis {
    static constexpr const char* name = "Responsive Phototaxis";
    using transitions = hsm::transitions<FollowerAntiPhototaxis<X>, ConnectedPhototaxis<X, FollowerRole>>;

    coordination::HillMeasurement hill{};

    void enter(ControlContext&) {
        hill.reset();
    }

    template <class Control>
    void update(ControlContext& c, Control& ctl) {
        const Percepts& p = c.percepts;
        const bool hill_confirmed =
            hill.observe(p, c.params, coordination::hill_threshold<X>(c), coordination::hill_confirm_ticks<X>(c));
        behaviours::set_leds(c.command, Colour::red);
        c.command.gripper = GripperCommand::hold;
        const bool go_first = uses<X>(c, Refinement::near_go_signal);
        if (go_first && coordination::go_signalled<X>(c)) {
            hsm::transit<ConnectedPhototaxis<X, FollowerRole>>(ctl);
            return;
        }
        if (hill_confirmed || coordination::perceives_retreat<X>(c)) {
            hsm::transit<FollowerAntiPhototaxis<X>>(ctl);
            return;
        }
        if (!go_first && p.blue.seen) {
            hsm::transit<ConnectedPhototaxis<X, FollowerRole>>(ctl);
            return;
        }
        if (p.light_visible) {
            steer_connected<X>(c, p.light_bearing, c.params.max_track_speed);
        } else {
            behaviours::stop_tracks(c.command);
        }
    }
};

}  // namespace swarmbot

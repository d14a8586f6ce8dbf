// SPDX-License-Identifier: MIT
#pragma once
#include <cmath>
#include <cstdint>

#include "swarmbot/behaviours.hpp"
#include "swarmbot/connected_steering.hpp"
#include "swarmbot/control_context.hpp"
#include "swarmbot/coordination/forward.hpp"
#include "swarmbot/coordination/signals.hpp"
#include "swarmbot/hsm/machine.hpp"

namespace swarmbot {

// Rotate (red and green LEDs), lead: turn the swarm-bot until its axis is appropriate for the
// remembered hill with the lead nearest the hill, by moving perpendicular to the axis; green
// LEDs on the side it moves towards, red on the other. Then -> Responsive Phototaxis.
// Refinements: rotate_past_tolerance (stop within rotate_stop_tolerance, not the 20 deg),
// lead_advance_delay (hold the drive on leaving), lone_lead (no follower seen: nothing to rotate),
// signal_timeout (still rotating after Parameters::signal_timeout: go on as if turned).
template <class X>
struct LeadRotate {
    static constexpr const char* name = "Rotate";
    using transitions = hsm::transitions<LeadResponsivePhototaxis<X>>;

    float last_error = 0.0f;  // for tests and logs
    std::uint64_t entered_at = 0;

    void enter(ControlContext& c) {
        entered_at = c.tick;
    }

    template <class Control>
    void update(ControlContext& c, Control& ctl) {
        const Percepts& p = c.percepts;
        const Parameters& prm = c.params;
        if (uses<X>(c, Refinement::lone_lead) && !p.neighbours_seen) {
            hsm::transit<LeadResponsivePhototaxis<X>>(ctl);
            return;
        }
        last_error = coordination::lead_rotation_error(p, c.memory);
        const float stop = uses<X>(c, Refinement::rotate_past_tolerance) ? prm.rotate_stop_tolerance : prm.orientation_tolerance;
        if (std::fabs(last_error) <= stop || coordination::signal_timed_out<X>(c, entered_at)) {
            if (uses<X>(c, Refinement::lead_advance_delay)) {
                const float hold = uses<X>(c, Refinement::connected_start_hold) ? prm.connected_start_hold : 0.0f;
                c.memory.lead.drive_after = c.tick + static_cast<std::uint64_t>(ticks_of(hold + prm.lead_advance_delay, prm));
            }
            hsm::transit<LeadResponsivePhototaxis<X>>(ctl);
            return;
        }
        // Anti-clockwise rotation (error > 0) moves the lead, at the end opposite the followers,
        // towards axis - 90 degrees; clockwise towards axis + 90 degrees.
        const float move = p.neighbour_bearing + (last_error > 0.0f ? -pi / 2 : pi / 2);
        behaviours::set_led_halves(c.command, move, Colour::green, Colour::red);
        steer_connected<X>(c, move, prm.max_track_speed * prm.rotate_speed_fraction);
    }
};

}  // namespace swarmbot

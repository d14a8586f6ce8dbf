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

// Responsive Phototaxis (red LEDs), lead: collective phototaxis while checking any hill met.
// Hill appropriate -> Connected Phototaxis, no further checks; not appropriate -> remember the
// hill's orientation relative to the light -> Anti Phototaxis. Green perceived (a follower met
// the hill first) -> Anti Phototaxis, taking the hill to lie towards the followers (along the
// swarm-bot's axis). Refinements: hill_confirmation, noise_aware_hill, hill_decision_margin,
// narrow_retreat_signal (read first), lone_lead (no follower seen: no axis to get wrong).
template <class X>
struct LeadResponsivePhototaxis {
    static constexpr const char* name = "Responsive Phototaxis";
    using transitions = hsm::transitions<ConnectedPhototaxis<X, LeadRole>, LeadAntiPhototaxis<X>>;

    coordination::HillMeasurement hill{};

    void enter(ControlContext&) {
        hill.reset();
    }

    template <class Control>
    void update(ControlContext& c, Control& ctl) {
        const Percepts& p = c.percepts;
        behaviours::set_leds(c.command, Colour::red);
        c.command.gripper = GripperCommand::hold;
        const bool retreat_first = uses<X>(c, Refinement::narrow_retreat_signal);
        if (retreat_first && coordination::perceives_retreat<X>(c) && p.neighbours_seen) {
            retreat_towards_followers(c, ctl);
            return;
        }
        const int confirm = coordination::hill_confirm_ticks<X>(c);
        if (hill.observe(p, c.params, coordination::hill_threshold<X>(c), confirm) && judge(c, ctl, confirm)) return;
        if (!retreat_first && coordination::perceives_retreat<X>(c)) {
            retreat_towards_followers(c, ctl);
            return;
        }
        if (p.light_visible) {
            // Leaving Rotate, it may wait for the chain's far end (lead_advance_delay).
            const bool waiting = c.tick < c.memory.lead.drive_after;
            steer_connected<X>(c, p.light_bearing, waiting ? 0.0f : c.params.max_track_speed);
        } else {
            behaviours::stop_tracks(c.command);
        }
    }

private:
    template <class Control>
    void retreat_towards_followers(ControlContext& c, Control& ctl) {
        c.memory.lead.hill_relative_to_light = wrap_angle(c.percepts.neighbour_bearing - c.percepts.light_bearing);
        c.memory.lead.hill_remembered = true;
        hsm::transit<LeadAntiPhototaxis<X>>(ctl);
    }

    // A confirmed hill: true when the verdict took a transition.
    template <class Control>
    bool judge(ControlContext& c, Control& ctl, int confirm) {
        const Percepts& p = c.percepts;
        if (uses<X>(c, Refinement::lone_lead) && !p.neighbours_seen) {
            hsm::transit<ConnectedPhototaxis<X, LeadRole>>(ctl);
            return true;
        }
        const bool margin = uses<X>(c, Refinement::hill_decision_margin);
        switch (coordination::judge_orientation(hill, p.neighbour_bearing, c.params, margin, confirm)) {
            case coordination::Judgement::appropriate:
                hsm::transit<ConnectedPhototaxis<X, LeadRole>>(ctl);
                return true;
            case coordination::Judgement::inappropriate:
                c.memory.lead.hill_remembered = true;
                c.memory.lead.hill_relative_to_light = wrap_angle(hill.uphill_bearing() - p.light_bearing);
                hsm::transit<LeadAntiPhototaxis<X>>(ctl);
                return true;
            case coordination::Judgement::undecided:
                return false;  // measure on, driving on
        }
        return false;
    }
};

}  // namespace swarmbot

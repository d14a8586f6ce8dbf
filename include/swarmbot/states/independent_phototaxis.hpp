// SPDX-License-Identifier: MIT
#pragma once
#include "swarmbot/behaviours.hpp"
#include "swarmbot/control_context.hpp"
#include "swarmbot/hsm/machine.hpp"
#include "swarmbot/states/forward.hpp"

namespace swarmbot {

// State Independent Phototaxis (blue LEDs): the starting state of the basic strategy. Head for
// the light, the maximum track speed reduced as a linear function of inclination; in independent
// execution (no Anti Phototaxis) at a constant speed irrespective of terrain (Figure 5), unless
// independent_slows. Danger of toppling, or red or green objects seen -> Anti Phototaxis (where
// the machine has it); proximity over the threshold -> Avoid Obstacle.
template <class X>
struct IndependentPhototaxis {
    static constexpr const char* name = "Independent Phototaxis";
    using transitions = hsm::transitions<AntiPhototaxis<X>, AvoidObstacle<X>>;

    template <class Control>
    void update(ControlContext& c, Control& ctl) {
        const Percepts& p = c.percepts;
        behaviours::set_leds(c.command, Colour::blue);
        const ToppleRisk risk = topple_risk<X>(c);
        constexpr bool self_assembly = Control::template has<AntiPhototaxis<X>>;
        if constexpr (self_assembly) {
            if (risk == ToppleRisk::danger || p.red.seen || p.green.seen) {
                hsm::transit<AntiPhototaxis<X>>(ctl);
                return;
            }
        }
        if (p.obstacle) {
            hsm::transit<AvoidObstacle<X>>(ctl);
            return;
        }
        behaviours::align_tracks_with_turret(c.command, p, c.params);
        if (p.light_visible && risk != ToppleRisk::uncertain) {  // uncertain (noise_aware_danger): do not climb
            const bool slows = self_assembly || uses<X>(c, Refinement::independent_slows);
            const float speed = slows ? behaviours::inclination_limited_speed(p, c.params) : c.params.max_track_speed;
            behaviours::head_towards(c.command, p, c.params, p.light_bearing, speed);
        } else {
            behaviours::stop_tracks(c.command);
        }
    }
};

}  // namespace swarmbot

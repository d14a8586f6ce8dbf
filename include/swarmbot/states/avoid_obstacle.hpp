// SPDX-License-Identifier: MIT
#pragma once
#include "swarmbot/behaviours.hpp"
#include "swarmbot/control_context.hpp"
#include "swarmbot/hsm/machine.hpp"
#include "swarmbot/refinement_edges.hpp"
#include "swarmbot/states/forward.hpp"

namespace swarmbot {

// State Avoid Obstacle (blue LEDs): move away from obstacles (arena walls and other s-bots);
// when no proximity reading exceeds the threshold -> Independent Phototaxis.
// avoid_slows: the speed is reduced with the inclination; avoid_retreats: danger of toppling ->
// Anti Phototaxis.
template <class X>
struct AvoidObstacle {
    static constexpr const char* name = "Avoid Obstacle";
    using transitions = hsm::concat_t<hsm::transitions<IndependentPhototaxis<X>>,
                                      refinement_edge<X, Refinement::avoid_retreats, AntiPhototaxis<X>>>;

    template <class Control>
    void update(ControlContext& c, Control& ctl) {
        const Percepts& p = c.percepts;
        behaviours::set_leds(c.command, Colour::blue);
        const ToppleRisk risk = topple_risk<X>(c);
        if constexpr (X::refinements.has(Refinement::avoid_retreats) && Control::template has<AntiPhototaxis<X>>) {
            if (uses<X>(c, Refinement::avoid_retreats) && risk == ToppleRisk::danger) {
                hsm::transit<AntiPhototaxis<X>>(ctl);
                return;
            }
        }
        if (!p.obstacle) {
            hsm::transit<IndependentPhototaxis<X>>(ctl);
            return;
        }
        behaviours::align_tracks_with_turret(c.command, p, c.params);
        if (risk == ToppleRisk::uncertain) {  // noise_aware_danger: do not climb while the readings decide
            behaviours::stop_tracks(c.command);
            return;
        }
        const float speed = uses<X>(c, Refinement::avoid_slows) ? behaviours::inclination_limited_speed(p, c.params)
                                                                 : c.params.max_track_speed;
        behaviours::head_towards(c.command, p, c.params, p.obstacle_bearing + pi, speed);
    }
};

}  // namespace swarmbot

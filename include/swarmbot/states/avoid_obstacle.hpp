#pragma once
#include "swarmbot/behaviours.hpp"
#include "swarmbot/control_context.hpp"
#include "swarmbot/hsm/machine.hpp"
#include "swarmbot/states/forward.hpp"

namespace swarmbot {

// State Avoid Obstacle (blue LEDs): move away from obstacles (arena walls and other s-bots);
// when no proximity reading exceeds the threshold -> Independent Phototaxis.
template <class X>
struct AvoidObstacle {
    static constexpr const char* name = "Avoid Obstacle";
    using transitions = hsm::transitions<IndependentPhototaxis<X>>;

    template <class Control>
    void update(ControlContext& c, Control& ctl) {
        const Percepts& p = c.percepts;
        behaviours::set_leds(c.command, Colour::blue);
        if (!p.obstacle) {
            ctl.template transit<IndependentPhototaxis<X>>();
            return;
        }
        behaviours::align_tracks_with_turret(c.command, p, c.params);
        behaviours::head_towards(c.command, p, c.params, p.obstacle_bearing + pi, c.params.max_track_speed);
    }
};

}  // namespace swarmbot

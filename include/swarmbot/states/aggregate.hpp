// SPDX-License-Identifier: MIT
#pragma once
#include "swarmbot/behaviours.hpp"
#include "swarmbot/control_context.hpp"
#include "swarmbot/hsm/machine.hpp"
#include "swarmbot/states/forward.hpp"

namespace swarmbot {

// State Aggregate (green LEDs), Figure 3 (left), literally:
//   red close -> Self Assemble; red far -> approach red;
//   green close -> with probability 0.04 (re-drawn every tick) -> Assembly Seed;
//   green far -> approach green; otherwise random walk.
template <class X>
struct Aggregate {
    static constexpr const char* name = "Aggregate";
    using transitions = hsm::transitions<SelfAssemble<X>, AssemblySeed<X>>;

    behaviours::RandomWalk walk{};

    template <class Control>
    void update(ControlContext& c, Control& ctl) {
        const Percepts& p = c.percepts;
        const Parameters& prm = c.params;
        behaviours::set_leds(c.command, Colour::green);
        behaviours::align_tracks_with_turret(c.command, p, prm);
        const float speed = prm.max_track_speed * prm.approach_speed_fraction;
        if (p.red.close) {
            ctl.template transit<SelfAssemble<X>>();
        } else if (p.red.far()) {
            behaviours::head_towards(c.command, p, prm, p.red.bearing, speed);
        } else if (p.green.close) {
            behaviours::stop_tracks(c.command);
            if (c.rng.chance(prm.seed_probability)) ctl.template transit<AssemblySeed<X>>();
        } else if (p.green.far()) {
            behaviours::head_towards(c.command, p, prm, p.green.bearing, speed);
        } else {
            walk.step(c.command, c.rng, prm, speed);
        }
    }
};

}  // namespace swarmbot

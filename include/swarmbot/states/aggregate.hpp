// SPDX-License-Identifier: MIT
#pragma once
#include <cstdint>

#include "swarmbot/behaviours.hpp"
#include "swarmbot/control_context.hpp"
#include "swarmbot/hsm/machine.hpp"
#include "swarmbot/states/forward.hpp"

namespace swarmbot {

// State Aggregate (green LEDs), Figure 3 (left), literally:
//   red close -> Self Assemble; red far -> approach red;
//   green close -> with probability 0.04 (re-drawn every tick) -> Assembly Seed;
//   green far -> approach green; otherwise random walk.
// lonely_seed: neither red nor green seen for Parameters::lonely_aggregate_time -> Assembly Seed
// (an existing edge; a seed nobody grips drives to the light alone). blocked_approach: red far
// approached with an obstacle towards it for Parameters::blocked_approach_time -> Self Assemble.
template <class X>
struct Aggregate {
    static constexpr const char* name = "Aggregate";
    using transitions = hsm::transitions<SelfAssemble<X>, AssemblySeed<X>>;

    behaviours::RandomWalk walk{};
    std::uint64_t last_company = 0;  // lonely_seed: the last tick red or green was seen
    std::uint64_t last_unblocked = 0;  // blocked_approach: the last tick not approaching red into an obstacle

    void enter(ControlContext& c) {
        last_company = c.tick;
        last_unblocked = c.tick;
    }

    template <class Control>
    void update(ControlContext& c, Control& ctl) {
        const Percepts& p = c.percepts;
        const Parameters& prm = c.params;
        if (p.red.seen || p.green.seen) last_company = c.tick;
        const bool watch_blocked = uses<X>(c, Refinement::blocked_approach);
        if (!watch_blocked || !(p.red.far() && p.obstacle_towards(p.red.bearing, prm.turn_in_place_bearing)))
            last_unblocked = c.tick;
        behaviours::set_leds(c.command, Colour::green);
        behaviours::align_tracks_with_turret(c.command, p, prm);
        const float speed = prm.max_track_speed * prm.approach_speed_fraction;
        if (p.red.close || (watch_blocked && c.seconds_since(last_unblocked) >= prm.blocked_approach_time)) {
            hsm::transit<SelfAssemble<X>>(ctl);
        } else if (p.red.far()) {
            behaviours::head_towards(c.command, p, prm, p.red.bearing, speed);
        } else if (p.green.close) {
            behaviours::stop_tracks(c.command);
            if (c.rng.chance(prm.seed_probability)) hsm::transit<AssemblySeed<X>>(ctl);
        } else if (p.green.far()) {
            behaviours::head_towards(c.command, p, prm, p.green.bearing, speed);
        } else if (uses<X>(c, Refinement::lonely_seed) && c.seconds_since(last_company) >= prm.lonely_aggregate_time) {
            hsm::transit<AssemblySeed<X>>(ctl);
        } else {
            walk.step(c.command, c.rng, prm, speed);
        }
    }
};

}  // namespace swarmbot

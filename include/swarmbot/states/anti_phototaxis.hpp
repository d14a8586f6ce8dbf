// SPDX-License-Identifier: MIT
#pragma once
#include "swarmbot/behaviours.hpp"
#include "swarmbot/control_context.hpp"
#include "swarmbot/hsm/machine.hpp"
#include "swarmbot/states/forward.hpp"

namespace swarmbot {

// State Anti Phototaxis (green LEDs): retreat from the light (and the hill) at reduced speed
// for a set time, then -> Aggregate. Pauses, instead of avoiding, while an obstacle is in its
// path, so as not to collide with s-bots still approaching the hill.
// downhill_retreat: on a slope it retreats straight downhill, turning on the spot until it faces
// that way.
template <class X>
struct AntiPhototaxis {
    static constexpr const char* name = "Anti Phototaxis";
    using transitions = hsm::transitions<Aggregate<X>>;

    std::uint64_t entered_at = 0;
    bool paused = false;  // for tests and logs: the last tick paused for an obstacle

    void enter(ControlContext& c) {
        entered_at = c.tick;
        paused = false;
    }

    template <class Control>
    void update(ControlContext& c, Control& ctl) {
        const Percepts& p = c.percepts;
        const Parameters& prm = c.params;
        behaviours::set_leds(c.command, Colour::green);
        if (c.seconds_since(entered_at) >= prm.anti_phototaxis_duration) {
            hsm::transit<Aggregate<X>>(ctl);
            return;
        }
        behaviours::align_tracks_with_turret(c.command, p, prm);
        const bool downhill = uses<X>(c, Refinement::downhill_retreat) && on_slope<X>(c);
        const float away = downhill ? uphill_bearing<X>(c) + pi : (p.light_visible ? p.light_bearing + pi : 0.0f);
        const float turn_limit = downhill ? prm.careful_turn_bearing : prm.turn_in_place_bearing;
        // The path is where the tracks drive; turning on the spot towards `away` moves nowhere.
        const bool turning_on_spot = std::fabs(wrap_angle(away - p.turret_angle)) > turn_limit;
        paused = !turning_on_spot && p.obstacle_towards(p.turret_angle, prm.path_half_width);
        if (paused) {
            behaviours::stop_tracks(c.command);
            return;
        }
        behaviours::head_towards(c.command, p, prm, away, prm.max_track_speed * prm.anti_phototaxis_speed_fraction, turn_limit);
    }
};

}  // namespace swarmbot

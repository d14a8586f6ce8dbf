// SPDX-License-Identifier: MIT
#pragma once
#include <type_traits>

#include "swarmbot/behaviours.hpp"
#include "swarmbot/connected_steering.hpp"
#include "swarmbot/control_context.hpp"
#include "swarmbot/hsm/machine.hpp"
#include "swarmbot/states/forward.hpp"

namespace swarmbot {

// State Connected Phototaxis: greedy collective phototaxis. The turret is fixed (it is part of
// the swarm-bot), so the s-bot keeps rotating its tracks relative to the turret to point them
// at the light, and drives. Red LEDs in the basic strategy (Figure 2); blue in connected
// coordination's lead and follower extensions (Figure 9). No transitions out.
template <class X, class Role>
struct ConnectedPhototaxis {
    static constexpr const char* name = "Connected Phototaxis";
    static constexpr Colour colour = std::is_same_v<Role, BaseRole> ? Colour::red : Colour::blue;

    template <class Control>
    void update(ControlContext& c, Control&) {
        const Percepts& p = c.percepts;
        behaviours::set_leds(c.command, colour);
        c.command.gripper = GripperCommand::hold;
        if (!p.light_visible) {
            behaviours::stop_tracks(c.command);
            c.command.turret_rotation_speed = 0.0f;
            return;
        }
        steer_connected<X>(c, p.light_bearing, c.params.max_track_speed);
    }
};

}  // namespace swarmbot

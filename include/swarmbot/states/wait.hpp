#pragma once
#include "swarmbot/behaviours.hpp"
#include "swarmbot/control_context.hpp"
#include "swarmbot/hsm/machine.hpp"
#include "swarmbot/states/forward.hpp"

namespace swarmbot {

// State Wait (red LEDs): keeps assembled s-bots from leaving while others still assemble.
// Stationary while any green object is seen; as soon as none is, control passes to what the
// strategy puts after Wait: Connected Phototaxis (basic, preemptive), or Responsive
// Phototaxis of the lead or follower extension (connected coordination).
template <class X>
struct Wait {
    static constexpr const char* name = "Wait";
    using transitions = typename X::after_wait;

    template <class Control>
    void update(ControlContext& c, Control& ctl) {
        behaviours::set_leds(c.command, Colour::red);
        behaviours::stop_tracks(c.command);
        c.command.turret_rotation_speed = 0.0f;
        if (!c.percepts.green.seen) X::leave_wait(c, ctl);
    }
};

}  // namespace swarmbot

// SPDX-License-Identifier: MIT
#pragma once
#include "swarmbot/control_context.hpp"

namespace swarmbot {

// Safe Stop: where a fault (a HAL error, stale sensor data) takes any state. Tracks and turret
// stopped, gripper unchanged, LEDs off. The controller leaves it when the data is fresh again,
// back to the state that was active (hsm::history).
struct SafeStop {
    static constexpr const char* name = "Safe Stop";

    template <class Control>
    void update(ControlContext& c, Control&) {
        c.command = ActuatorCommands::safe();
    }
};

}  // namespace swarmbot

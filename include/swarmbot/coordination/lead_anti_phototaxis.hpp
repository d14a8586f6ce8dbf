// SPDX-License-Identifier: MIT
#pragma once
#include <cstdint>

#include "swarmbot/behaviours.hpp"
#include "swarmbot/connected_steering.hpp"
#include "swarmbot/control_context.hpp"
#include "swarmbot/coordination/forward.hpp"
#include "swarmbot/hsm/machine.hpp"

namespace swarmbot {

// Anti Phototaxis (green LEDs), lead: retreat from the light; after a timeout -> Rotate.
template <class X>
struct LeadAntiPhototaxis {
    static constexpr const char* name = "Anti Phototaxis";
    using transitions = hsm::transitions<LeadRotate<X>>;

    std::uint64_t entered_at = 0;

    void enter(ControlContext& c) {
        entered_at = c.tick;
        ++c.memory.lead.retreat_cycles;
    }

    template <class Control>
    void update(ControlContext& c, Control& ctl) {
        const Percepts& p = c.percepts;
        const Parameters& prm = c.params;
        behaviours::set_leds(c.command, Colour::green);
        if (c.seconds_since(entered_at) >= prm.lead_retreat_duration) {
            hsm::transit<LeadRotate<X>>(ctl);
            return;
        }
        steer_connected<X>(c, p.light_bearing + pi, prm.max_track_speed * prm.anti_phototaxis_speed_fraction);
    }
};

}  // namespace swarmbot

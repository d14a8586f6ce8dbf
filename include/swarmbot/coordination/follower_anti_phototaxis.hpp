// SPDX-License-Identifier: MIT
#pragma once
#include <cstdint>

#include "swarmbot/behaviours.hpp"
#include "swarmbot/connected_steering.hpp"
#include "swarmbot/control_context.hpp"
#include "swarmbot/coordination/forward.hpp"
#include "swarmbot/coordination/signals.hpp"
#include "swarmbot/hsm/machine.hpp"
#include "swarmbot/refinement_edges.hpp"
#include "swarmbot/states/connected_phototaxis.hpp"

namespace swarmbot {

// Anti Phototaxis (green LEDs), follower: retreat; -> Rotate on seeing red and green LEDs in front
// (on the s-bot it grips). follower_goes_on_blue: blue near -> Connected Phototaxis.
// signal_timeout: no Rotate signal within Parameters::signal_timeout (its chain has lost its
// lead) -> Responsive Phototaxis.
template <class X>
struct FollowerAntiPhototaxis {
    static constexpr const char* name = "Anti Phototaxis";
    using transitions = hsm::concat_t<hsm::transitions<FollowerRotate<X>>,
                                      refinement_edge<X, Refinement::follower_goes_on_blue, ConnectedPhototaxis<X, FollowerRole>>,
                                      refinement_edge<X, Refinement::signal_timeout, FollowerResponsivePhototaxis<X>>>;

    std::uint64_t entered_at = 0;

    void enter(ControlContext& c) {
        entered_at = c.tick;
    }

    template <class Control>
    void update(ControlContext& c, Control& ctl) {
        const Percepts& p = c.percepts;
        const Parameters& prm = c.params;
        behaviours::set_leds(c.command, Colour::green);
        if constexpr (X::refinements.has(Refinement::follower_goes_on_blue)) {
            if (uses<X>(c, Refinement::follower_goes_on_blue) && coordination::go_signalled<X>(c)) {
                hsm::transit<ConnectedPhototaxis<X, FollowerRole>>(ctl);
                return;
            }
        }
        if (p.red.gripped_seen && p.green.gripped_seen) {
            hsm::transit<FollowerRotate<X>>(ctl);
            return;
        }
        if constexpr (X::refinements.has(Refinement::signal_timeout)) {
            if (coordination::signal_timed_out<X>(c, entered_at)) {
                hsm::transit<FollowerResponsivePhototaxis<X>>(ctl);
                return;
            }
        }
        steer_connected<X>(c, p.light_bearing + pi, prm.max_track_speed * prm.anti_phototaxis_speed_fraction);
    }
};

}  // namespace swarmbot

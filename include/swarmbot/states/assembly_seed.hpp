#pragma once
#include "swarmbot/behaviours.hpp"
#include "swarmbot/control_context.hpp"
#include "swarmbot/hsm/machine.hpp"
#include "swarmbot/states/forward.hpp"

namespace swarmbot {

// State Assembly Seed (red LEDs): triggers self-assembly. Stationary. A red object seen within
// 3 s of entry -> Aggregate (so two nearby seeds both revert); otherwise, after the timeout,
// -> Wait, remembering that this s-bot seeded (the lead of connected coordination).
template <class X>
struct AssemblySeed {
    static constexpr const char* name = "Assembly Seed";
    using transitions = hsm::transitions<Aggregate<X>, Wait<X>>;

    std::uint64_t entered_at = 0;

    template <class Control>
    void enter(ControlContext& c, Control&) {
        entered_at = c.tick;
        c.memory.seeded = false;
    }

    template <class Control>
    void update(ControlContext& c, Control& ctl) {
        const Parameters& prm = c.params;
        behaviours::set_leds(c.command, Colour::red);
        behaviours::stop_tracks(c.command);
        c.command.turret_rotation_speed = 0.0f;
        const float elapsed = static_cast<float>(c.tick - entered_at) * prm.control_period;
        if (c.percepts.red.seen) {
            if (elapsed < prm.seed_timeout) ctl.template transit<Aggregate<X>>();
            // After the timeout the seed stays a seed: red then is an s-bot assembled to it.
        }
        if (!ctl.transition_requested() && elapsed >= prm.seed_timeout) {
            c.memory.seeded = true;
            ctl.template transit<Wait<X>>();
        }
    }
};

}  // namespace swarmbot

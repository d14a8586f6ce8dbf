#pragma once
#include "swarmbot/behaviours.hpp"
#include "swarmbot/control_context.hpp"
#include "swarmbot/hsm/machine.hpp"
#include "swarmbot/states/forward.hpp"

namespace swarmbot {

// State Assembly Seed (red LEDs): triggers self-assembly. Stationary. A red object seen within
// 3 s of entry -> Aggregate (so two nearby seeds both revert); otherwise, after the timeout,
// -> Wait, remembering that this s-bot seeded (the lead of connected coordination).
//
// Interpretation: the red that sends a seed back is another seed ("if two nearby s-bots switch
// to state Assembly Seed, both will revert"). Two seeds start within a tick of each other (the
// second would otherwise have seen the first's red and gone to Self Assemble), so each sees the
// other's red at once. An s-bot that grips this seed also turns red (Wait), but only after it
// has seen the red, turned, approached and gripped; in the mock that can still happen inside
// 3 s, and counting it would make the seed abandon the assembly it started and leave the
// swarm-bot without a lead. So red counts during Parameters::competing_seed_window (0.3 s) after
// entry; the seed stays stationary and red, and goes to Wait, after the 3 s timeout either way.
template <class X>
struct AssemblySeed {
    static constexpr const char* name = "Assembly Seed";
    using transitions = hsm::transitions<Aggregate<X>, Wait<X>>;

    std::uint64_t entered_at = 0;

    template <class Control>
    void enter(ControlContext& c, Control&) {
        entered_at = c.tick;
        c.memory.seeded = false;
        c.memory.gave_up_assembly = false;
        c.memory.invitation = behaviours::GripInvitation{};
    }

    template <class Control>
    void update(ControlContext& c, Control& ctl) {
        const Parameters& prm = c.params;
        behaviours::invite_grips(c.command, X::morphology, c.percepts, c.memory.invitation, prm, c.tick);
        behaviours::stop_tracks(c.command);
        c.command.turret_rotation_speed = 0.0f;
        const float elapsed = c.seconds_since(entered_at);
        if (c.percepts.red.seen && elapsed < prm.competing_seed_window) ctl.template transit<Aggregate<X>>();
        if (!ctl.transition_requested() && elapsed >= prm.seed_timeout) {
            c.memory.seeded = true;
            ctl.template transit<Wait<X>>();
        }
    }
};

}  // namespace swarmbot

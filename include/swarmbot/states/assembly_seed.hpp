// SPDX-License-Identifier: MIT
#pragma once
#include "swarmbot/behaviours.hpp"
#include "swarmbot/control_context.hpp"
#include "swarmbot/hsm/machine.hpp"
#include "swarmbot/states/forward.hpp"

namespace swarmbot {

// State Assembly Seed (red LEDs): triggers self-assembly. Stationary. A red object seen within
// 3 s of entry -> Aggregate (so two nearby seeds both revert); otherwise, after the timeout,
// -> Wait, remembering that this s-bot seeded (the lead of connected coordination).
// competing_seed_window: only red seen within Parameters::competing_seed_window of entry counts
// (later red is an s-bot that assembled to this seed), and, within the 3 s, red that does not
// touch this s-bot while nobody has gripped it (another swarm-bot: join it instead); the timeout
// stays 3 s.
// linear_invitation: the seed invites all round until an s-bot grips it, then goes dark.
template <class X>
struct AssemblySeed {
    static constexpr const char* name = "Assembly Seed";
    using transitions = hsm::transitions<Aggregate<X>, Wait<X>>;

    std::uint64_t entered_at = 0;

    void enter(ControlContext& c) {
        entered_at = c.tick;
        c.memory.assembly.seeded = false;
        c.memory.assembly.gave_up_assembly = false;
        c.memory.assembly.invitation = behaviours::GripInvitation{};
    }

    template <class Control>
    void update(ControlContext& c, Control& ctl) {
        const Parameters& prm = c.params;
        behaviours::invite_grips(c.command, invitation<X>(c), c.percepts, c.memory.assembly.invitation, prm, c.tick);
        behaviours::stop_tracks(c.command);
        c.command.turret_rotation_speed = 0.0f;
        const float elapsed = c.seconds_since(entered_at);
        if (c.percepts.red.seen && competing_red(c, elapsed)) hsm::transit<Aggregate<X>>(ctl);
        if (!ctl.transition_requested() && elapsed >= prm.seed_timeout) {
            c.memory.assembly.seeded = true;
            hsm::transit<Wait<X>>(ctl);
        }
    }

private:
    // Whether red seen `elapsed` seconds after entry is a competing seed's (or swarm-bot's).
    static bool competing_red(const ControlContext& c, float elapsed) {
        const Parameters& prm = c.params;
        if (!uses<X>(c, Refinement::competing_seed_window)) return elapsed < prm.seed_timeout;
        const bool elsewhere = !c.percepts.red_attached() && !c.memory.assembly.invitation.gripped_by_another;
        return elapsed < prm.competing_seed_window || (elsewhere && elapsed < prm.seed_timeout);
    }
};

}  // namespace swarmbot

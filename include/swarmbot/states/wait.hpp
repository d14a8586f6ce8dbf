// SPDX-License-Identifier: MIT
#pragma once
#include <cstdint>

#include "swarmbot/behaviours.hpp"
#include "swarmbot/alone.hpp"
#include "swarmbot/control_context.hpp"
#include "swarmbot/hsm/machine.hpp"
#include "swarmbot/states/forward.hpp"

namespace swarmbot {

// State Wait (red LEDs): keeps assembled s-bots from leaving while others still assemble.
// Stationary while any green object is seen; as soon as none is, control passes to what the
// strategy puts after Wait: Connected Phototaxis (basic, preemptive), or Responsive
// Phototaxis of the lead or follower extension (connected coordination).
// Refinements:
// - linear_invitation: the invitation LEDs of behaviours::invite_grips; for its first
//   Parameters::grip_signal_ticks an s-bot that grips shows red at its gripper, and it leaves
//   Wait only once the s-bot it holds lights again (red, or blue when it already went on to
//   Connected Phototaxis), so a chain sets off from its lead.
// - branch_release: an s-bot that sees another gripper's signal on the ring it holds, on its
//   left, or the held s-bot's release request, for two ticks running lets go and assembles again
//   (Wait -> Self Assemble).
// - lone_seed_rejoins: a seed nobody gripped, alone for alone_confirm_ticks, that sees red goes
//   back to Aggregate (Wait -> Aggregate); not an s-bot that gave up Self Assemble.
template <class X>
struct Wait {
    static constexpr const char* name = "Wait";
    using transitions = typename X::template wait_transitions<>;

    std::uint64_t entered_at = 0;
    int shared_ticks = 0;
    int release_ticks = 0;

    void enter(ControlContext& c) {
        entered_at = c.tick;
        shared_ticks = 0;
        release_ticks = 0;
    }

    // The held s-bot's release request (behaviours::note_grips): its LED facing this one green
    // and blue LEDs on it, within a few ticks of the grip. Green alone near the held ring is an
    // s-bot assembling beside it; blue is seen near only here and from a moving swarm-bot.
    bool release_requested(const ControlContext& c, const Percepts& p) const {
        const bool fresh = c.tick - entered_at < 2 * static_cast<std::uint64_t>(c.params.grip_signal_ticks);
        return fresh && p.held_ring_colour == Colour::green && p.blue.seen && p.blue.distance < c.params.gripped_led_range;
    }

    template <class Control>
    void update(ControlContext& c, Control& ctl) {
        const Percepts& p = c.percepts;
        const bool linear = uses<X>(c, Refinement::linear_invitation);
        const bool signal_grip = c.tick - entered_at < static_cast<std::uint64_t>(c.params.grip_signal_ticks);
        behaviours::invite_grips(c.command, invitation<X>(c), p, c.memory.assembly.invitation, c.params, c.tick, signal_grip);
        behaviours::stop_tracks(c.command);
        c.command.turret_rotation_speed = 0.0f;
        note_ring_contact(c);
        if constexpr (X::refinements.has(Refinement::lone_seed_rejoins)) {
            if (uses<X>(c, Refinement::lone_seed_rejoins) && c.memory.assembly.seeded && !c.memory.assembly.gave_up_assembly && alone(c) &&
                p.red.seen) {
                c.memory.assembly.seeded = false;
                hsm::transit<Aggregate<X>>(ctl);
                return;
            }
        }
        if constexpr (X::refinements.has(Refinement::branch_release)) {
            if (uses<X>(c, Refinement::branch_release) && !released_once<X>(c) && lets_go(c, p)) {
                c.memory.assembly.released_branch = true;
                hsm::transit<SelfAssemble<X>>(ctl);
                return;
            }
        }
        bool settled = true;
        if (linear) {
            // Stay long enough for the grip signals to be seen, and, gripping, until the s-bot
            // held has left Wait (it shows red or blue again: it went dark in Wait once gripped).
            const bool front_moved_on = p.gripper.connected && (p.red.gripped_seen || p.blue.gripped_seen);
            settled = !signal_grip && (!p.gripper.connected || front_moved_on);
        }
        if (settled && !p.green.seen) X::leave_wait(c, ctl);
    }

private:
    // branch_release, the gripper's side: another gripper's signal on the held ring, on the left,
    // or the held s-bot's release request, two ticks running.
    bool lets_go(const ControlContext& c, const Percepts& p) {
        shared_ticks = (p.gripper.connected && p.gripped_ring_shared_left) ? shared_ticks + 1 : 0;
        release_ticks = (p.gripper.connected && release_requested(c, p)) ? release_ticks + 1 : 0;
        return shared_ticks >= 2 || release_ticks >= 2;
    }
};

}  // namespace swarmbot

#pragma once
#include <cstdint>

#include "swarmbot/behaviours.hpp"
#include "swarmbot/control_context.hpp"
#include "swarmbot/hsm/machine.hpp"
#include "swarmbot/states/forward.hpp"

namespace swarmbot {

// State Wait (red LEDs): keeps assembled s-bots from leaving while others still assemble.
// Stationary while any green object is seen; as soon as none is, control passes to what the
// strategy puts after Wait: Connected Phototaxis (basic, preemptive), or Responsive
// Phototaxis of the lead or follower extension (connected coordination).
//
// Linear morphology (connected coordination; our addition to Figure 2, see behaviours.hpp):
// two s-bots that grip the same s-bot in the same moment would make a branched swarm-bot. For
// the first Parameters::grip_signal_ticks of Wait each shows red at its gripper; an s-bot that
// sees such a red LED on the ring it holds, on its left, for two ticks running lets go and
// assembles again (Self Assemble), now to the rear of the other. Exactly one of the two sees
// the other on its left, so exactly one lets go. From further apart they cannot see each
// other; the held s-bot sees both and lights green the LEDs facing the second, blue the others
// (behaviours::note_grips): an s-bot that reads that request (release_requested) for two
// ticks running lets go in the same way.
//
// Our addition, Wait -> Aggregate: a seed whose timeout expired with nobody gripping it, alone
// (ControlContext::alone) for a second, that sees a red s-bot goes back to Aggregate and
// assembles to it. That red is a second seed it could not see within its 3 s (an s-bot stood
// between them) or a swarm-bot assembled to one; the seed text sends a seed that sees such red
// back to Aggregate ("this prevents multiple seeding"), and without this the seed left alone
// went on through the connected states as a swarm-bot of one and climbed the steep hill.
// An s-bot that gave up Self Assemble (Memory::gave_up_assembly) does not: it gave up on
// that red, and going back would keep the others waiting for its green again.
template <class X>
struct Wait {
    static constexpr const char* name = "Wait";
    using transitions = typename X::wait_transitions;

    std::uint64_t entered_at = 0;
    int shared_ticks = 0;
    int release_ticks = 0;

    template <class Control>
    void enter(ControlContext& c, Control&) {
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
        const bool signal_grip = c.tick - entered_at < static_cast<std::uint64_t>(c.params.grip_signal_ticks);
        behaviours::invite_grips(c.command, X::morphology, p, c.memory.invitation, c.params, c.tick, signal_grip);
        behaviours::stop_tracks(c.command);
        c.command.turret_rotation_speed = 0.0f;
        c.note_ring_contact();
        if (c.memory.seeded && !c.memory.gave_up_assembly && c.alone() && p.red.seen) {
            c.memory.seeded = false;
            ctl.template transit<Aggregate<X>>();
            return;
        }
        bool settled = true;
        if constexpr (X::morphology == behaviours::Morphology::linear) {
            shared_ticks = (p.gripper.connected && p.gripped_ring_shared_left) ? shared_ticks + 1 : 0;
            release_ticks = (p.gripper.connected && release_requested(c, p)) ? release_ticks + 1 : 0;
            if (shared_ticks >= 2 || release_ticks >= 2) {
                ctl.template transit<SelfAssemble<X>>();
                return;
            }
            // Stay long enough for the grip signals to be seen, and, gripping, until the s-bot
            // held has left Wait (it shows red again: it went dark in Wait once gripped), so a
            // swarm-bot sets off from the lead down the chain and no follower drags a lead that
            // still waits for an s-bot assembling out of the follower's sight.
            const bool held_moves_on = !p.gripper.connected || p.red.gripped_seen;
            settled = !signal_grip && held_moves_on;
        }
        if (settled && !p.green.seen) X::leave_wait(c, ctl);
    }
};

}  // namespace swarmbot

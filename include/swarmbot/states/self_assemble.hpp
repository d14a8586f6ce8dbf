// SPDX-License-Identifier: MIT
#pragma once
#include <cmath>

#include "swarmbot/behaviours.hpp"
#include "swarmbot/control_context.hpp"
#include "swarmbot/hsm/machine.hpp"
#include "swarmbot/linear_self_assembly_weights.hpp"
#include "swarmbot/perceptron.hpp"
#include "swarmbot/self_assembly_weights.hpp"
#include "swarmbot/states/forward.hpp"

namespace swarmbot {

// Grasping requirements (the seed leaves them open; our reading): something is between the jaws
// (optical barrier), and the nearest LED in front of the gripper is red and within reach, so the
// gripper closes on an assembled s-bot, not on a green one that happens to be in the way.
inline bool grasping_requirements_met(const Percepts& p, const Parameters& prm) {
    return p.gripper.object_between_jaws && p.front_colour == Colour::red && p.front_distance < prm.grasp_max_distance;
}

// State Self Assemble (green LEDs), Figure 3 (right): the evolved perceptron drives the tracks
// (o1, o2); when o3 > 0.5 and the grasping requirements are met, close the gripper; connected
// -> Wait, otherwise open the gripper and carry on. A close is over when the gripper reports
// connected, the jaws closed past a ring's width (Parameters::gripper_empty_aperture), or
// gripper_close_timeout passed; the next close waits for the jaws to open again.
// Refinements: grasp_lapse, self_assemble_downhill, self_assemble_give_up (-> Wait as a seed),
// self_assemble_unstick, branch_avoidance; linear_invitation picks the weights evolved for
// rear-lit chain ends.
template <class X>
struct SelfAssemble {
    static constexpr const char* name = "Self Assemble";
    using transitions = hsm::transitions<Wait<X>>;

    int closing_ticks = -1;  // >= 0 while the jaws close (ticks since the close)
    int failed_grips = 0;    // for tests and logs
    int lapsed_ticks = 0;    // ticks running, while closing, without the grasping requirements
    std::uint64_t entered_at = 0;
    static constexpr int long_ago = 1 << 20;  // ticks_since_red_beside before any was seen
    int ticks_since_red_beside = long_ago;
    int pressing_ticks = 0;      // ticks running driven forward with something ahead
    int back_off_ticks = 0;      // > 0 while backing off and turning (self_assemble_unstick)
    float turn_direction = 1.0f;  // +1 anti-clockwise, -1 clockwise
    const PerceptronWeights* weights = nullptr;  // set: these weights (evolution swaps candidates in)

    // The weights this tick's perceptron runs.
    const PerceptronWeights& active_weights(const ControlContext& c) const {
        if (weights != nullptr) return *weights;
        return uses<X>(c, Refinement::linear_invitation) ? linear_self_assembly_weights : self_assembly_weights;
    }

    void enter(ControlContext& c) {
        closing_ticks = -1;
        ticks_since_red_beside = long_ago;
        pressing_ticks = 0;
        back_off_ticks = 0;
        entered_at = c.tick;
        c.command.gripper = GripperCommand::open;
        c.memory.assembly.invitation = behaviours::GripInvitation{};
    }

    template <class Control>
    void update(ControlContext& c, Control& ctl) {
        const Percepts& p = c.percepts;
        const Parameters& prm = c.params;
        behaviours::set_leds(c.command, Colour::green);
        behaviours::align_tracks_with_turret(c.command, p, prm);
        if (closing_ticks >= 0) {
            await_close(c, ctl);
            return;
        }
        if (uses<X>(c, Refinement::self_assemble_downhill) && topple_risk<X>(c) != ToppleRisk::clear) {
            behaviours::head_towards(c.command, p, prm, uphill_bearing<X>(c) + pi,
                                     prm.max_track_speed * prm.anti_phototaxis_speed_fraction);
            return;
        }
        if (uses<X>(c, Refinement::self_assemble_give_up) && c.seconds_since(entered_at) >= prm.self_assemble_give_up_time) {
            behaviours::stop_tracks(c.command);
            c.memory.assembly.seeded = true;
            c.memory.assembly.gave_up_assembly = true;
            hsm::transit<Wait<X>>(ctl);
            return;
        }
        const float speed = prm.max_track_speed * prm.self_assemble_speed_fraction;
        if (back_off_ticks > 0) {
            back_off(c, speed);
            return;
        }
        const PerceptronOutput out = evaluate(active_weights(c), perceptron_input(p));
        ticks_since_red_beside = p.red_beside ? 0 : ticks_since_red_beside + 1;
        const bool branch =
            uses<X>(c, Refinement::branch_avoidance) && !released_once<X>(c) && ticks_since_red_beside < prm.branch_memory_ticks;
        const bool jaws_open = p.gripper.aperture >= prm.gripper_ready_aperture;  // still opening after a miss: wait
        if (out.o3 > 0.5f && grasping_requirements_met(p, prm) && !branch && jaws_open) {
            c.command.gripper = GripperCommand::close;
            behaviours::stop_tracks(c.command);
            closing_ticks = 0;
            lapsed_ticks = 0;
            return;
        }
        if (uses<X>(c, Refinement::self_assemble_unstick)) note_pressing(c, out);
        c.command.left_track_speed = behaviours::clamp_speed(out.o1 * speed, prm);
        c.command.right_track_speed = behaviours::clamp_speed(out.o2 * speed, prm);
    }

private:
    // The jaws are closing: stand until connected (-> Wait) or the close is over (open again).
    template <class Control>
    void await_close(ControlContext& c, Control& ctl) {
        const Percepts& p = c.percepts;
        const Parameters& prm = c.params;
        behaviours::stop_tracks(c.command);
        if (p.gripper.connected) {
            hsm::transit<Wait<X>>(ctl);
            return;
        }
        const bool closed_on_nothing = p.gripper.aperture <= prm.gripper_empty_aperture;
        lapsed_ticks = grasping_requirements_met(p, prm) ? 0 : lapsed_ticks + 1;
        const bool lapsed = uses<X>(c, Refinement::grasp_lapse) && lapsed_ticks >= prm.grasp_lapse_ticks;
        if (closed_on_nothing || lapsed || ++closing_ticks >= ticks_of(prm.gripper_close_timeout, prm)) {
            c.command.gripper = GripperCommand::open;  // missed: open and go on
            closing_ticks = -1;
            ++failed_grips;
        }
    }

    // self_assemble_unstick: pressing forward against something ahead for too long starts a
    // back-off and a turn on the spot in a random direction.
    void note_pressing(ControlContext& c, const PerceptronOutput& out) {
        const Parameters& prm = c.params;
        const bool pressing = out.o1 + out.o2 > 0.0f && c.percepts.obstacle_towards(0.0f, prm.path_half_width);
        pressing_ticks = pressing ? pressing_ticks + 1 : 0;
        if (pressing_ticks >= ticks_of(prm.self_assemble_stuck_time, prm)) {
            pressing_ticks = 0;
            back_off_ticks = ticks_of(prm.self_assemble_back_off_time, prm) + ticks_of(prm.self_assemble_turn_time, prm);
            turn_direction = c.rng.uniform() < 0.5f ? -1.0f : 1.0f;
        }
    }

    void back_off(ControlContext& c, float speed) {
        --back_off_ticks;
        const bool turning = back_off_ticks < ticks_of(c.params.self_assemble_turn_time, c.params);
        c.command.left_track_speed = turning ? -turn_direction * speed : -speed;
        c.command.right_track_speed = turning ? turn_direction * speed : -speed;
    }
};

}  // namespace swarmbot

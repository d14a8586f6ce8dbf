// SPDX-License-Identifier: MIT
#pragma once
// The gripper: what lies between the jaws, what the gripper reads, and what its commands do.
//
// Another robot's ring is "between the jaws" of robot i when the ring-to-ring gap
// (centre distance - 2 radius) is at most sbot.gripper_reach and the other robot's centre lies
// within sbot.gripper_tolerance_deg of i's gripper axis (its turret heading). Commands are
// applied at the start of World::step, in robot index order. The jaws move at
// sbot.gripper_jaw_speed (rad/s of aperture): at the default a close or an open is done within
// the step; slower jaws take several steps.
//   close: the jaws close. In the step in which they reach a ring's width (aperture 0.30), if a
//          ring is between them (the nearest one if several), the robot grips it (connected)
//          and the two bodies become one rigid swarm-bot, unless the fault
//          gripper_failure_probability strikes, the other robot has toppled, or the other robot
//          already grips this one; otherwise they close on through to empty (aperture 0). A
//          ring that arrives between the jaws after they passed its width is not gripped: a
//          finished close (gripping or empty) must be opened before the gripper can grip again.
//          No mutual grips: if B grips A, B's gripper sits in front of B's ring, holding A's
//          ring just where A's jaws would have to close on B's ring, so A cannot grip B (when
//          both close in the same step, the first in index order grips, the other closes empty).
//   open:  the jaws open; if they were gripping, that grip (and only that one) is released at
//          once, as they let go of the ring as soon as they move apart.
//   hold:  no new order: a close or an open under way goes on until it is done, then the jaws
//          stay; a connection persists until its gripper is opened. (The controller writes
//          hold in every tick in which it gives no gripper order.)
// A toppled robot's gripper no longer acts.

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstdint>

#include "swarmbot/hal.hpp"
#include "swarmbot/hal/mock/geometry.hpp"
#include "swarmbot/hal/mock/world_state.hpp"

namespace swarmbot::mock {

// Whether robot j's ring is between robot i's jaws.
inline bool ring_between_jaws(const WorldState& w, std::size_t i, std::size_t j) {
    if (i == j) return false;
    const SbotParams& s = w.params.sbot;
    const Vec2 d = w.robots[j].position - w.robots[i].position;
    const double dist = d.norm();
    if (!(dist > 0.0) || dist - 2.0 * s.radius > s.gripper_reach) return false;
    return d.dot(w.robots[i].heading_dir) >= dist * w.cos_gripper_tolerance;
}

// The robot whose ring is between robot i's jaws (nearest; lowest index on ties), or -1.
// Needs a current grid. `near`, when given, holds the entries within
// WorldState::sensor_range() of robot i.
inline std::int32_t robot_in_jaws(const WorldState& w, std::size_t i, const NearbyEntries* near = nullptr) {
    std::int32_t best = -1;
    double best_d2 = 0.0;
    const Vec2 p = w.robots[i].position;
    const double reach = 2.0 * w.radius() + w.params.sbot.gripper_reach;
    w.grid.for_each_nearby(near, p, [&](const GridEntry& e) {
        if ((e.position - p).norm2() > reach * reach) return;  // cheap reject (entries are current)
        const std::size_t j = e.index;
        if (!ring_between_jaws(w, i, j)) return;
        const double d2 = (w.robots[j].position - p).norm2();
        if (best < 0 || d2 < best_d2 || (d2 == best_d2 && static_cast<std::int32_t>(j) < best)) {
            best = static_cast<std::int32_t>(j);
            best_d2 = d2;
        }
    });
    return best;
}

inline GripperReading gripper_reading(const WorldState& w, std::size_t i, const NearbyEntries* near = nullptr) {
    const RobotState& r = w.robots[i];
    GripperReading g;
    g.aperture = static_cast<float>(r.aperture);
    g.connected = r.grips >= 0;
    g.object_between_jaws = g.connected || robot_in_jaws(w, i, near) >= 0;
    return g;
}

// Whether robot i's close would grip robot j's ring now: j's ring is between the jaws, j has
// not toppled and does not grip i, and the fault gripper_failure_probability does not strike.
inline bool close_grips(WorldState& w, std::size_t i, std::int32_t j) {
    if (j < 0) return false;
    const RobotState& other = w.robots[static_cast<std::size_t>(j)];
    if (other.toppled || other.grips == static_cast<std::int32_t>(i)) return false;
    if (w.params.faults.gripper_failure_probability > 0.0)
        return !w.rng.chance(static_cast<float>(w.params.faults.gripper_failure_probability));
    return true;
}

// Apply robot i's gripper command for one control period and move its jaws. Returns true when
// a grip was made or released (the bodies must then be rebuilt).
inline bool apply_gripper_command(WorldState& w, std::size_t i) {
    RobotState& r = w.robots[i];
    if (r.toppled) return false;
    const SbotParams& s = w.params.sbot;
    bool regroup = false;
    switch (w.commands[i].gripper) {
        case GripperCommand::hold:  // no new order: a close or open under way goes on
            break;
        case GripperCommand::open:
            regroup = r.grips >= 0;  // the jaws let go of the ring as soon as they move apart
            r.grips = -1;
            r.gripper_closed = false;
            r.jaws = r.aperture < s.aperture_open ? JawMotion::opening : JawMotion::still;
            break;
        case GripperCommand::close:
            if (r.gripper_closed) return false;  // a finished close: open first
            r.jaws = JawMotion::closing;
            break;
    }
    const double travel = s.gripper_jaw_speed * control_period;
    if (r.jaws == JawMotion::opening) {
        r.aperture = std::min(s.aperture_open, r.aperture + travel);
        if (r.aperture >= s.aperture_open) r.jaws = JawMotion::still;
    } else if (r.jaws == JawMotion::closing) {
        const double next = r.aperture - travel;
        // The jaws reach a ring's width this period: they close on the ring between them, if
        // there is one; otherwise they go on closing.
        if (r.aperture > s.aperture_gripped + 1e-9 && next <= s.aperture_gripped + 1e-9) {
            const std::int32_t j = robot_in_jaws(w, i);
            if (close_grips(w, i, j)) {
                r.grips = j;
                r.aperture = s.aperture_gripped;
                r.gripper_closed = true;
                r.jaws = JawMotion::still;
                return true;
            }
        }
        r.aperture = std::max(s.aperture_closed, next);
        if (r.aperture <= s.aperture_closed) {
            r.gripper_closed = true;
            r.jaws = JawMotion::still;
        }
    }
    return regroup;
}

}  // namespace swarmbot::mock

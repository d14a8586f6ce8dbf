#pragma once
// The gripper: what lies between the jaws, what the gripper reads, and what its commands do.
//
// Another robot's ring is "between the jaws" of robot i when the ring-to-ring gap
// (centre distance - 2 radius) is at most sbot.gripper_reach and the other robot's centre lies
// within sbot.gripper_tolerance_deg of i's gripper axis (its turret heading). Commands are
// level-triggered and applied at the start of World::step, in robot index order:
//   close: if the gripper is open, it closes. If a ring is between the jaws (the nearest one
//          if several), the robot grips it (aperture 0.30, connected) and the two bodies become
//          one rigid swarm-bot, unless the fault gripper_failure_probability strikes, the other
//          robot has toppled, or the other robot already grips this one, in which case it closes
//          empty (aperture 0). A closed gripper must be opened before it can grip again.
//          No mutual grips: if B grips A, B's gripper sits in front of B's ring, holding A's
//          ring just where A's jaws would have to close on B's ring, so A cannot grip B (when
//          both close in the same step, the first in index order grips, the other closes empty).
//   open:  opens; if it was gripping, that grip (and only that one) is released.
//   hold:  nothing changes; a connection persists until its gripper is opened.
// A toppled robot's gripper no longer acts.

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

// Apply robot i's gripper command. Returns true when a grip was made or released (the bodies
// must then be rebuilt).
inline bool apply_gripper_command(WorldState& w, std::size_t i) {
    RobotState& r = w.robots[i];
    if (r.toppled) return false;
    const SbotParams& s = w.params.sbot;
    switch (w.commands[i].gripper) {
        case GripperCommand::hold:
            return false;
        case GripperCommand::open: {
            const bool was_gripping = r.grips >= 0;
            r.grips = -1;
            r.gripper_closed = false;
            r.aperture = s.aperture_open;
            return was_gripping;
        }
        case GripperCommand::close: {
            if (r.gripper_closed) return false;
            r.gripper_closed = true;
            const std::int32_t j = robot_in_jaws(w, i);
            bool grip = j >= 0 && !w.robots[static_cast<std::size_t>(j)].toppled &&
                        w.robots[static_cast<std::size_t>(j)].grips != static_cast<std::int32_t>(i);
            if (grip && w.params.faults.gripper_failure_probability > 0.0)
                grip = !w.rng.chance(static_cast<float>(w.params.faults.gripper_failure_probability));
            r.grips = grip ? j : -1;
            r.aperture = grip ? s.aperture_gripped : s.aperture_closed;
            return grip;
        }
    }
    return false;
}

}  // namespace swarmbot::mock

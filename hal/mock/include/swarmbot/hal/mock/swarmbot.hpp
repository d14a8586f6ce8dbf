// SPDX-License-Identifier: MIT
#pragma once
// Rigid swarm-bots: which robots form one body, and how a body moves.
//
// Grip edges (robot -> robot whose ring it holds) join robots into connected components; each
// component is one rigid body (a lone robot is a body of one). A body's motion over a substep is
// a planar twist (vx, vy, omega) about its centroid: the least-squares fit of what its members'
// tracks demand. Each member contributes its two tracks' contact lines (half the track separation
// either side of its centre) as points that ask to move along the tracks' heading at that track's
// speed and not at all sideways. For a lone robot this is exactly differential drive
// (v = (l + r) / 2, omega = (r - l) / b); for a swarm-bot the fit resolves members pulling in
// different directions. All members then move by the same rigid transform, so their relative
// poses are kept exactly (up to rounding).
//
// Turret/tracks rotation (ActuatorCommands::turret_rotation_speed): a lone robot's tracks keep
// their world heading and its turret turns over them; a swarm-bot member's turret is fixed in the
// swarm-bot, so its tracks turn under it (and its demand direction changes with them).

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstdint>

#include <Eigen/Dense>

#include "swarmbot/hal/mock/geometry.hpp"
#include "swarmbot/hal/mock/world_state.hpp"

namespace swarmbot::mock {

// Recompute the bodies from the grip edges (union-find; roots are the smallest index).
inline void rebuild_bodies(WorldState& w) {
    const std::size_t n = w.size();
    auto& parent = w.scratch;
    for (std::size_t i = 0; i < n; ++i) parent[i] = static_cast<std::uint32_t>(i);
    auto find = [&parent](std::uint32_t x) {
        while (parent[x] != x) {
            parent[x] = parent[parent[x]];
            x = parent[x];
        }
        return x;
    };
    for (std::size_t i = 0; i < n; ++i) {
        const std::int32_t j = w.robots[i].grips;
        if (j < 0) continue;
        std::uint32_t a = find(static_cast<std::uint32_t>(i)), b = find(static_cast<std::uint32_t>(j));
        if (a == b) continue;
        if (a < b) parent[b] = a; else parent[a] = b;
    }
    std::size_t bodies = 0;
    for (std::size_t i = 0; i < n; ++i) {
        std::uint32_t r = find(static_cast<std::uint32_t>(i));
        w.body_of[i] = r == i ? static_cast<std::uint32_t>(bodies++) : w.body_of[r];
    }
    w.body_count = bodies;
    std::fill(w.body_start.begin(), w.body_start.begin() + static_cast<std::ptrdiff_t>(bodies + 1), 0u);
    for (std::size_t i = 0; i < n; ++i) ++w.body_start[w.body_of[i] + 1];
    for (std::size_t b = 0; b < bodies; ++b) w.body_start[b + 1] += w.body_start[b];
    auto& cursor = w.scratch;  // parents are no longer needed
    for (std::size_t b = 0; b < bodies; ++b) cursor[b] = w.body_start[b];
    for (std::size_t i = 0; i < n; ++i) w.body_members[cursor[w.body_of[i]]++] = static_cast<std::uint32_t>(i);
}

// Track speeds a robot achieves this substep: its command saturated at max_track_speed, scaled
// by connected_drive_efficiency while it belongs to a swarm-bot and by the uphill rule
// (parameters.hpp, stall_angle_deg); zero when toppled or frozen. A swarm-bot member's demand in
// fit_twist uses the rule's parts instead: only its uphill component is cut.
struct TrackDrive {
    double commanded_left = 0.0;   // m/s, the command saturated, times the efficiency (before the uphill rule)
    double commanded_right = 0.0;
    double turret = 0.0;           // rad/s, tracks relative to turret
    double uphill = 1.0;           // the uphill rule's factor
    Vec2 uphill_dir{};             // unit uphill direction of the ground (zero on flat ground)
    // Achieved track speeds: the commands scaled by the uphill rule.
    double left() const { return commanded_left * uphill; }
    double right() const { return commanded_right * uphill; }
};

inline double saturate(double v, double limit) {
    if (!(v == v)) return 0.0;  // NaN: MockHAL::write rejects it; be safe anyway
    return v > limit ? limit : (v < -limit ? -limit : v);
}

// Factor by which the ground slows a robot whose tracks head `track_heading` and drive forwards
// (sign > 0) or backwards (sign < 0) over ground of gradient g.
inline double uphill_factor(Vec2 g, double track_heading, double sign, double sin_stall) {
    double grade = g.dot(unit(track_heading)) * (sign < 0.0 ? -1.0 : 1.0);  // tan of uphill pitch
    if (!(grade > 0.0)) return 1.0;
    double sin_pitch = grade / std::sqrt(1.0 + grade * grade);
    return std::max(0.0, 1.0 - sin_pitch / sin_stall);
}

inline TrackDrive track_drive(const WorldState& w, std::size_t i) {
    const RobotState& r = w.robots[i];
    if (r.toppled || static_cast<int>(i) == w.params.faults.frozen_robot) return {};
    const SbotParams& s = w.params.sbot;
    const ActuatorCommands& c = w.commands[i];
    TrackDrive d;
    // A swarm-bot member's motors are loaded by the others (parameters.hpp).
    const double efficiency = w.body_size(w.body_of[i]) > 1 ? s.connected_drive_efficiency : 1.0;
    d.commanded_left = saturate(c.left_track_speed, s.max_track_speed) * efficiency;
    d.commanded_right = saturate(c.right_track_speed, s.max_track_speed) * efficiency;
    d.turret = saturate(c.turret_rotation_speed, s.max_turret_rotation_speed);
    const double v = 0.5 * (d.commanded_left + d.commanded_right);
    if (v != 0.0 && w.terrain.hill_count() > 0) {
        const Vec2 g = w.terrain.footprint_gradient(r.position, s.support_radius);
        d.uphill = uphill_factor(g, w.track_heading(i), v, w.sin_stall);
        const double gn = g.norm();
        if (gn > 0.0) d.uphill_dir = g * (1.0 / gn);
    }
    return d;
}

struct Twist {
    double vx = 0.0;
    double vy = 0.0;
    double omega = 0.0;
    Vec2 centre{};  // the point the twist is expressed about
};

// Least-squares twist of body b given its members' drives (drives indexed by robot).
template <class DriveOf>
Twist fit_twist(const WorldState& w, std::size_t b, DriveOf&& drive_of) {
    const std::uint32_t* m = w.body_members.data() + w.body_start[b];
    const std::size_t count = w.body_size(b);
    Twist t;
    Vec2 c{};
    for (std::size_t k = 0; k < count; ++k) c = c + w.robots[m[k]].position;
    c = c * (1.0 / static_cast<double>(count));
    t.centre = c;
    const double half_b = 0.5 * w.params.sbot.track_separation;
    Eigen::Matrix3d normal = Eigen::Matrix3d::Zero();
    Eigen::Vector3d rhs = Eigen::Vector3d::Zero();
    for (std::size_t k = 0; k < count; ++k) {
        const std::size_t i = m[k];
        const TrackDrive d = drive_of(i);
        const Vec2 u = unit(w.track_heading(i));
        const Vec2 left_normal{-u.y, u.x};
        for (int side = 0; side < 2; ++side) {
            const double speed = side == 0 ? d.commanded_left : d.commanded_right;
            const Vec2 q = w.robots[i].position + left_normal * (side == 0 ? half_b : -half_b) - c;
            // The uphill rule cuts the uphill component only (parameters.hpp, stall_angle_deg).
            Vec2 demand = u * speed;
            const double climb = demand.dot(d.uphill_dir);
            if (climb > 0.0) demand = demand - d.uphill_dir * ((1.0 - d.uphill) * climb);
            // Rows [1, 0, -q.y] and [0, 1, q.x] of the velocity-at-q map (vx, vy, omega).
            normal(0, 0) += 1.0;
            normal(1, 1) += 1.0;
            normal(0, 2) += -q.y;
            normal(1, 2) += q.x;
            normal(2, 2) += q.x * q.x + q.y * q.y;
            rhs(0) += demand.x;
            rhs(1) += demand.y;
            rhs(2) += -q.y * demand.x + q.x * demand.y;
        }
    }
    normal(2, 0) = normal(0, 2);
    normal(2, 1) = normal(1, 2);
    const Eigen::Vector3d x = normal.ldlt().solve(rhs);
    t.vx = x(0);
    t.vy = x(1);
    t.omega = x(2);
    return t;
}

// Advance bodies [first, last) that have not toppled by h seconds. A body's motion reads and
// writes only its own members, so ranges of bodies can move on different threads.
inline void move_bodies(WorldState& w, double h, std::size_t first, std::size_t last) {
    const double b_sep = w.params.sbot.track_separation;
    for (std::size_t b = first; b < last; ++b) {
        const std::uint32_t* m = w.body_members.data() + w.body_start[b];
        const std::size_t count = w.body_size(b);
        if (w.robots[m[0]].toppled) continue;
        if (count == 1) {
            RobotState& r = w.robots[m[0]];
            const TrackDrive d = track_drive(w, m[0]);
            r.measured_left = static_cast<float>(d.left());
            r.measured_right = static_cast<float>(d.right());
            const double v = 0.5 * (d.left() + d.right());
            const double omega = (d.right() - d.left()) / b_sep;
            const double phi = r.heading + r.track_angle;
            // Midpoint rule along the arc.
            r.position = r.position + unit(phi + 0.5 * omega * h) * (v * h);
            const double phi_new = phi + omega * h;
            r.track_angle = wrap_angle(r.track_angle + d.turret * h);
            r.heading = wrap_angle(phi_new - r.track_angle);
            continue;
        }
        const Twist t = fit_twist(w, b, [&w](std::size_t i) { return track_drive(w, i); });
        const double a = t.omega * h;
        const double ca = std::cos(a), sa = std::sin(a);
        const Vec2 shift{t.vx * h, t.vy * h};
        for (std::size_t k = 0; k < count; ++k) {
            RobotState& r = w.robots[m[k]];
            const TrackDrive d = track_drive(w, m[k]);
            r.measured_left = static_cast<float>(d.left());
            r.measured_right = static_cast<float>(d.right());
            r.position = t.centre + shift + rotate(r.position - t.centre, ca, sa);
            r.heading = wrap_angle(r.heading + a);
            r.track_angle = wrap_angle(r.track_angle + d.turret * h);
        }
    }
}

// Advance every body that has not toppled by h seconds.
inline void move_bodies(WorldState& w, double h) { move_bodies(w, h, 0, w.body_count); }

}  // namespace swarmbot::mock

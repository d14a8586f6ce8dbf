// SPDX-License-Identifier: MIT
#pragma once
// Quasi-static toppling of a body (lone s-bot or rigid swarm-bot).
//
// The ground a body stands on is taken as the mean of its members' footprint gradients (each
// member's ground averaged over its own support, terrain.hpp). So a swarm-bot straddling a ridge
// is judged by the ground actually under it: members on opposite slopes cancel (a line lying
// across the crest is held by both sides), members on one slope add up, and a member on flat
// ground dilutes the tilt. With g that mean gradient, tan(inclination) = |g| and the slope
// direction is downhill d = -g / |g|. The support extent is the distance from the body's centre
// of mass (the members' centroid: equal masses) to the downhill edge of its support along d:
//   extent = max over members j of (p_j - c) . d  +  support_radius.
// The body topples when com_height * tan(inclination) > extent. For a lone s-bot this is a
// tipping angle atan(support_radius / com_height) (13.6 deg by default, parameters.hpp).

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstdint>

#include "swarmbot/hal/mock/geometry.hpp"
#include "swarmbot/hal/mock/world_state.hpp"

namespace swarmbot::mock {

struct ToppleCheck {
    double inclination = 0.0;  // rad, of the body's mean ground
    double downhill = 0.0;     // rad, downhill direction (0 on flat ground)
    double extent = 0.0;       // m, support extent from the centre of mass along downhill
    double moment_arm = 0.0;   // m, com_height * tan(inclination)
    bool topples = false;
};

// Tipping angle of a lone s-bot with these parameters (rad).
inline double lone_tipping_angle(const SbotParams& s) { return std::atan(s.support_radius / s.com_height); }

inline ToppleCheck evaluate_topple(const WorldState& w, std::size_t b) {
    const SbotParams& s = w.params.sbot;
    const std::uint32_t* m = w.body_members.data() + w.body_start[b];
    const std::size_t count = w.body_size(b);
    Vec2 g{}, c{};
    for (std::size_t k = 0; k < count; ++k) {
        const Vec2 p = w.robots[m[k]].position;
        g = g + w.terrain.footprint_gradient(p, s.support_radius);
        c = c + p;
    }
    const double inv = 1.0 / static_cast<double>(count);
    g = g * inv;
    c = c * inv;
    ToppleCheck t;
    const double slope = g.norm();
    t.extent = s.support_radius;
    if (!(slope > 0.0)) return t;
    const Vec2 d = g * (-1.0 / slope);
    double reach = 0.0;
    for (std::size_t k = 0; k < count; ++k) reach = std::max(reach, (w.robots[m[k]].position - c).dot(d));
    t.inclination = std::atan(slope);
    t.downhill = std::atan2(d.y, d.x);
    t.extent = reach + s.support_radius;
    t.moment_arm = s.com_height * slope;
    t.topples = t.moment_arm > t.extent;
    return t;
}

// Mark every body that topples now (with the current tick). Toppled bodies stay toppled.
inline void apply_toppling(WorldState& w) {
    if (w.terrain.hill_count() == 0) return;
    for (std::size_t b = 0; b < w.body_count; ++b) {
        const std::uint32_t first = w.body_members[w.body_start[b]];
        if (w.robots[first].toppled) continue;
        if (!evaluate_topple(w, b).topples) continue;
        for (std::uint32_t k = w.body_start[b]; k < w.body_start[b + 1]; ++k) {
            RobotState& r = w.robots[w.body_members[k]];
            r.toppled = true;
            r.topple_tick = w.tick;
            r.measured_left = r.measured_right = 0.0f;
        }
    }
}

}  // namespace swarmbot::mock

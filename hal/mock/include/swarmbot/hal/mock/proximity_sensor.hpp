// SPDX-License-Identifier: MIT
#pragma once
// IR proximity model: 15 sensors on the turret ring, sensor k at bearing k * 24 deg
// counter-clockwise from the gripper, each looking outwards within a cone of half-angle
// sbot.proximity_half_angle_deg. A sensor measures the distance from itself (on the ring) to the
// nearest point of a wall or of another robot's body (a disc) that lies inside its cone, and
// reports it through the calibration curve of proximity.hpp (raw 0..8191, 0 beyond 20 cm).
// The controller's normalised value is swarmbot::proximity_normalised(raw).
// Noise (faults.proximity_noise, off by default): raw * (1 + sigma * N(0, 1)), rounded and kept
// in 0..8191; a zero reading stays zero (nothing reflects).

#include <array>
#include <bit>
#include <cmath>
#include <cstddef>
#include <cstdint>

#include "swarmbot/hal.hpp"
#include "swarmbot/proximity.hpp"
#include "swarmbot/random.hpp"
#include "swarmbot/hal/mock/geometry.hpp"
#include "swarmbot/hal/mock/world_state.hpp"

namespace swarmbot::mock {

// Distance from a sensor at s looking along u (cone half-angle with cosine ch, sine sh) to the
// disc of radius r at q; `none` when the disc is not in the cone.
inline double cone_distance_to_disc(Vec2 s, Vec2 u, double ch, double sh, Vec2 q, double r, double none) {
    const Vec2 v = q - s;
    const Vec2 b_left = rotate(u, ch, sh), b_right = rotate(u, ch, -sh);
    if (v.dot(u) > 0.0 && b_right.cross(v) >= 0.0 && v.cross(b_left) >= 0.0) {
        const double d = v.norm() - r;  // the disc's nearest point is along v, inside the cone
        return d > 0.0 ? d : 0.0;
    }
    // Centre outside the cone: the nearest point inside it is on the boundary ray nearer v.
    const Vec2 b = u.cross(v) > 0.0 ? b_left : b_right;
    const double along = v.dot(b), perp = std::abs(b.cross(v));
    if (along <= 0.0 || perp >= r) return none;
    const double t = along - std::sqrt(r * r - perp * perp);
    return t > 0.0 ? t : 0.0;
}

// Distance from a sensor at s looking along u to a wall with outward normal n at perpendicular
// distance d (>= 0) from s; `none` when the wall is not in the cone.
inline double cone_distance_to_wall(Vec2 u, double ch, double sh, Vec2 n, double d, double none) {
    if (d <= 0.0) return 0.0;
    if (u.dot(n) >= ch) return d;  // the perpendicular foot is inside the cone
    const double cl = rotate(u, ch, sh).dot(n), cr = rotate(u, ch, -sh).dot(n);
    const double c = cl > cr ? cl : cr;
    return c > 0.0 ? d / c : none;
}

// Distance (m) each sensor of robot i sees, proximity_range when nothing is in range. `near`,
// when given, holds the entries within WorldState::sensor_range() of robot i.
inline std::array<float, proximity_sensor_count> proximity_distances(const WorldState& w, std::size_t i,
                                                                     const NearbyEntries* near = nullptr) {
    const double none = static_cast<double>(proximity_range);
    const double r = w.radius();
    const double ch = w.cone_cos, sh = w.cone_sin;
    const RobotState& self = w.robots[i];
    const double c = self.heading_dir.x, s = self.heading_dir.y;
    std::array<Vec2, proximity_sensor_count> dir{}, pos{};
    std::array<double, proximity_sensor_count> best{};
    for (std::size_t k = 0; k < proximity_sensor_count; ++k) {
        dir[k] = rotate(w.proximity_dirs[k], c, s);
        pos[k] = self.position + dir[k] * r;
        best[k] = none;
    }
    // Walls: outward normals and distances from each sensor. A wall no sensor is nearer than
    // `none` to cannot change any reading (each is skipped by the `dist >= best` test below), so
    // robots farther than radius + none (+ a margin over rounding) from every wall skip them all.
    const double L = w.params.arena_length, W = w.params.arena_width;
    const Vec2 p0 = self.position;
    const double clear = r + none + 1e-9;
    const bool near_wall = p0.x < clear || p0.y < clear || L - p0.x < clear || W - p0.y < clear;
    for (std::size_t k = 0; k < proximity_sensor_count && near_wall; ++k) {
        const Vec2 p = pos[k];
        const double dist[4] = {p.x, L - p.x, p.y, W - p.y};
        const Vec2 normal[4] = {{-1.0, 0.0}, {1.0, 0.0}, {0.0, -1.0}, {0.0, 1.0}};
        for (int wall = 0; wall < 4; ++wall) {
            if (dist[wall] >= best[k]) continue;
            const double d = cone_distance_to_wall(dir[k], ch, sh, normal[wall], dist[wall], none);
            if (d < best[k]) best[k] = d;
        }
    }
    // Other robots within reach of any sensor. Seen from the robot's centre, every point of
    // sensor k's cone lies within the cone's half-angle h of dir[k] (the cone starts on the ring
    // and opens along dir[k]), and every point of a disc at distance D within asin(r / D) of its
    // centre; so the disc can only meet cones whose axis is within h + asin(r / D) of it:
    // dir[k] . (q - p) >= D cos(h + asin(r / D)) = cos h sqrt(D^2 - r^2) - sin h r. Sensors
    // failing that (with a margin far above rounding) would return `none`; they are not asked.
    const double reach = 2.0 * r + none;
    w.grid.for_each_nearby(near, self.position, [&](const GridEntry& e) {
        if (e.index == i) return;
        const Vec2 q = e.position;
        const Vec2 v0 = q - self.position;
        const double d2 = v0.norm2();
        if (d2 >= reach * reach) return;
        const double excess = d2 - r * r;
        const double window = excess > 1e-6 * r * r ? ch * std::sqrt(excess) - sh * r - 1e-9 : -reach;
        for (std::size_t k = 0; k < proximity_sensor_count; ++k) {
            if (dir[k].dot(v0) < window) continue;
            const double d = cone_distance_to_disc(pos[k], dir[k], ch, sh, q, r, none);
            if (d < best[k]) best[k] = d;
        }
    });
    std::array<float, proximity_sensor_count> out{};
    for (std::size_t k = 0; k < proximity_sensor_count; ++k) out[k] = static_cast<float>(best[k]);
    return out;
}

// Raw readings (0..8191) of robot i's sensors; `noise` draws the optional noise.
inline std::array<std::uint16_t, proximity_sensor_count> proximity_readings(const WorldState& w, std::size_t i,
                                                                            Random& noise,
                                                                            const NearbyEntries* near = nullptr) {
    const auto dist = proximity_distances(w, i, near);
    const double sigma = w.params.faults.proximity_noise;
    // A sensor with nothing within proximity_range reads 0 (proximity_raw_from_distance's first
    // test), and draws no noise: only the others, usually a few, are converted. They are found
    // branch-free first (which sensors see something is unpredictable) and taken in sensor order,
    // so the noise draws come in the same order.
    static_assert(proximity_sensor_count <= 32, "one bit per sensor in a 32-bit mask");
    std::uint32_t seen = 0;
    for (std::size_t k = 0; k < proximity_sensor_count; ++k)
        seen |= static_cast<std::uint32_t>(dist[k] < proximity_range) << k;
    std::array<std::uint16_t, proximity_sensor_count> raw{};
    for (; seen != 0; seen &= seen - 1) {
        const auto k = static_cast<std::size_t>(std::countr_zero(seen));
        std::uint16_t v = proximity_raw_from_distance(dist[k]);
        if (sigma > 0.0 && v > 0) {
            double noisy = std::round(static_cast<double>(v) * (1.0 + sigma * static_cast<double>(noise.normal())));
            if (noisy < 0.0) noisy = 0.0;
            if (noisy > proximity_raw_max) noisy = proximity_raw_max;
            v = static_cast<std::uint16_t>(noisy);
        }
        raw[k] = v;
    }
    return raw;
}

}  // namespace swarmbot::mock

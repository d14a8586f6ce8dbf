// SPDX-License-Identifier: MIT
#pragma once
// Accelerometer model: the specific force of a robot at rest on the ground, in its turret frame
// (x towards the gripper, y to the left, z up along the ground normal).
//
// The body's ground is its footprint gradient g (terrain.hpp), normal n ~ (-g.x, -g.y, 1). The
// turret frame is z_b = n, x_b = the ground-plane direction whose azimuth (seen from above) is
// the turret heading, i.e. (cos h, sin h, g . (cos h, sin h)) normalised, y_b = z_b x x_b; the
// reading is gravity * (world up expressed in that frame):
//   flat ground:          (0, 0, +9.81)
//   on a slope:           the horizontal part (ax, ay) points UPHILL in the turret frame, so
//     inclination = atan2(hypot(ax, ay), az), uphill bearing = atan2(ay, ax) (downhill = +pi),
//     pitch (gripper up) = asin(ax / g), with tan(pitch) = the ground's grade along the heading,
//     roll (left side up) = asin(ay / g).
//   The uphill bearing is measured in the tilted turret plane: it is exact when the robot faces
//   along or across the slope and otherwise differs from (uphill azimuth - heading) by a
//   fraction of a degree on the hills we use (< 0.02 rad at 12 deg).
// A toppled robot lies on its downhill side: its former uphill direction points up, so it reads
// gravity * (cos b, sin b, 0) with b the uphill bearing in its turret frame.
// Noise (faults.accelerometer_noise_deg, off by default): the reading is tilted by two
// independent random angles (std-dev as given) about the turret x and y axes.

#include <cmath>
#include <cstddef>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "swarmbot/random.hpp"
#include "swarmbot/hal/mock/geometry.hpp"
#include "swarmbot/hal/mock/world_state.hpp"

namespace swarmbot::mock {

// Reading for a robot whose turret heading has cosine c and sine s, on ground of gradient g (no
// noise).
inline Eigen::Vector3d accelerometer_on_ground(Vec2 g, double c, double s) {
    const Eigen::Vector3d n = Eigen::Vector3d(-g.x, -g.y, 1.0).normalized();
    const Eigen::Vector3d xb = Eigen::Vector3d(c, s, g.x * c + g.y * s).normalized();
    const Eigen::Vector3d yb = n.cross(xb);
    return gravity * Eigen::Vector3d(xb.z(), yb.z(), n.z());
}
inline Eigen::Vector3d accelerometer_on_ground(Vec2 g, double heading) {
    return accelerometer_on_ground(g, std::cos(heading), std::sin(heading));
}

inline Eigen::Vector3f accelerometer_reading(const WorldState& w, std::size_t i, Random& noise) {
    const RobotState& r = w.robots[i];
    const Vec2 g = w.terrain.footprint_gradient(r.position, w.params.sbot.support_radius);
    Eigen::Vector3d a;
    if (r.toppled) {
        const double b = Terrain::uphill_direction_of(g) - r.heading;
        a = Eigen::Vector3d(gravity * std::cos(b), gravity * std::sin(b), 0.0);
    } else {
        // heading_dir is unit(heading) whenever sensors read (WorldState keeps it so): the same
        // cosine and sine, without computing them again.
        a = accelerometer_on_ground(g, r.heading_dir.x, r.heading_dir.y);
    }
    const double sigma = deg_to_rad(w.params.faults.accelerometer_noise_deg);
    if (sigma > 0.0) {
        const double ex = sigma * static_cast<double>(noise.normal());
        const double ey = sigma * static_cast<double>(noise.normal());
        a = Eigen::AngleAxisd(ex, Eigen::Vector3d::UnitX()) * (Eigen::AngleAxisd(ey, Eigen::Vector3d::UnitY()) * a);
    }
    return a.cast<float>();
}

}  // namespace swarmbot::mock

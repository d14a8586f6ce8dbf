// SPDX-License-Identifier: MIT
#pragma once
// Small angle helpers (radians, counter-clockwise).

#include <cmath>

#include "swarmbot/hal.hpp"

namespace swarmbot {

constexpr float deg_to_rad(float deg) { return deg * (pi / 180.0f); }
constexpr float rad_to_deg(float rad) { return rad * (180.0f / pi); }

// Wrap to [-pi, pi).
inline float wrap_angle(float a) {
    if (!std::isfinite(a)) return 0.0f;
    a = std::fmod(a + pi, 2.0f * pi);
    if (a < 0.0f) a += 2.0f * pi;
    return a - pi;
}

// Smallest angle between two undirected axes (lines), in [0, pi/2].
inline float axis_difference(float a, float b) {
    float d = std::fabs(wrap_angle(a - b));
    return d > pi / 2 ? pi - d : d;
}

}  // namespace swarmbot

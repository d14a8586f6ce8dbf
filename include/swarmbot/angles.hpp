// SPDX-License-Identifier: MIT
#pragma once
// Small angle helpers (radians, counter-clockwise); the wrap to [-pi, pi) is units.hpp's.

#include <cmath>

#include "swarmbot/hal.hpp"
#include "swarmbot/units.hpp"  // wrap_angle

namespace swarmbot {

constexpr float deg_to_rad(float deg) { return deg * (pi / 180.0f); }
constexpr float rad_to_deg(float rad) { return rad * (180.0f / pi); }

// Smallest angle between two undirected axes (lines), in [0, pi/2].
inline float axis_difference(float a, float b) {
    float d = std::fabs(wrap_angle(a - b));
    return d > pi / 2 ? pi - d : d;
}

}  // namespace swarmbot

// SPDX-License-Identifier: MIT
#pragma once
// Small 2-D helpers shared by the mock's models (double precision: world state must keep rigid
// distances to 1e-6 m over thousands of ticks).

#include <cmath>

#include "swarmbot/units.hpp"

namespace swarmbot::mock {

// pi and the angle wrap are the framework's (swarmbot/units.hpp), named here for the mock's users.
using swarmbot::pi_d;
using swarmbot::two_pi_d;
using swarmbot::wrap_angle;
using swarmbot::wrap_angle_as;

constexpr double deg_to_rad(double deg) { return deg * (pi_d / 180.0); }
constexpr double rad_to_deg(double rad) { return rad * (180.0 / pi_d); }

struct Vec2 {
    double x = 0.0;
    double y = 0.0;
    constexpr Vec2 operator+(Vec2 o) const { return {x + o.x, y + o.y}; }
    constexpr Vec2 operator-(Vec2 o) const { return {x - o.x, y - o.y}; }
    constexpr Vec2 operator*(double s) const { return {x * s, y * s}; }
    constexpr double dot(Vec2 o) const { return x * o.x + y * o.y; }
    constexpr double cross(Vec2 o) const { return x * o.y - y * o.x; }
    constexpr double norm2() const { return x * x + y * y; }
    double norm() const { return std::sqrt(norm2()); }
};

// Coefficients of fast_atan2's polynomial in s = a^2, lowest power first. The camera's SIMD
// copies of fast_atan2 (camera_sensor.hpp) read them from here and evaluate them in the same
// order, so every path gives the same bearing bit for bit.
inline constexpr double fast_atan2_c0 = 0.9998660, fast_atan2_c1 = -0.3302995, fast_atan2_c2 = 0.1801410,
                        fast_atan2_c3 = -0.0851330, fast_atan2_c4 = 0.0208351;

// atan2 from a polynomial (Abramowitz & Stegun 4.4.49: |error| <= 1e-5 rad), several times
// cheaper than std::atan2; used for sensor bearings, whose real resolution is far coarser.
inline double fast_atan2(double y, double x) {
    const double ax = std::abs(x), ay = std::abs(y);
    const double hi = ax > ay ? ax : ay, lo = ax > ay ? ay : ax;
    if (hi == 0.0) return 0.0;
    const double a = lo / hi, s = a * a;
    double r = a * (fast_atan2_c0 + s * (fast_atan2_c1 + s * (fast_atan2_c2 + s * (fast_atan2_c3 + s * fast_atan2_c4))));
    if (ay > ax) r = 0.5 * pi_d - r;
    if (x < 0.0) r = pi_d - r;
    return y < 0.0 ? -r : r;
}

inline Vec2 unit(double angle) { return {std::cos(angle), std::sin(angle)}; }
// Rotate by the angle whose cosine and sine are c and s.
constexpr Vec2 rotate(Vec2 v, double c, double s) { return {c * v.x - s * v.y, s * v.x + c * v.y}; }

}  // namespace swarmbot::mock

// SPDX-License-Identifier: MIT
#pragma once
// Small 2-D helpers shared by the mock's models (double precision: world state must keep rigid
// distances to 1e-6 m over thousands of ticks).

#include <cmath>

namespace swarmbot::mock {

inline constexpr double pi_d = 3.14159265358979323846;
inline constexpr double two_pi_d = 2.0 * pi_d;

constexpr double deg_to_rad(double deg) { return deg * (pi_d / 180.0); }
constexpr double rad_to_deg(double rad) { return rad * (180.0 / pi_d); }

// Angle wrapped to [-pi, pi).
inline double wrap_angle(double a) {
    if (a >= -pi_d && a < pi_d) return a;
    // fmod(t, 2 pi) for t = a + pi. It is exact, so where the result is a single subtraction or
    // t itself it is computed without the library call (one turn out is the common case: a
    // difference of two wrapped angles): for t in [2 pi, 4 pi) t - 2 pi is exact (Sterbenz), for
    // t in (-2 pi, 0) fmod returns t.
    const double t = a + pi_d;
    double w;
    if (t >= two_pi_d && t < 2.0 * two_pi_d) w = t - two_pi_d;
    else if (t < 0.0 && t > -two_pi_d) w = t;
    else w = std::fmod(t, two_pi_d);
    if (w < 0.0) w += two_pi_d;
    w -= pi_d;
    return w >= pi_d ? -pi_d : w;
}

inline float wrap_angle_f(double a) {
    float w = static_cast<float>(wrap_angle(a));
    // Rounding to float can land exactly on +pi; keep the half-open range.
    return w >= 3.14159265358979323846f ? -3.14159265358979323846f : w;
}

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

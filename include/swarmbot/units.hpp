// SPDX-License-Identifier: MIT
#pragma once
// The constants and the one angle wrap every part of swarmbot shares: pi, wrap_angle, and the
// s-bot's control period. The framework, the CAN codec and the mock all use these, so a bearing
// is wrapped the same way wherever it is computed.

#include <cmath>
#include <concepts>
#include <cstdint>

namespace swarmbot {

// ---- pi --------------------------------------------------------------------------------------
inline constexpr double pi_d = 3.14159265358979323846;
inline constexpr float pi = 3.14159265358979323846f;
inline constexpr double two_pi_d = 2.0 * pi_d;
// pi rounded to T (the float is pi_d rounded, which is also pi correctly rounded).
template <std::floating_point T>
inline constexpr T pi_of = static_cast<T>(pi_d);
static_assert(pi_of<float> == pi && pi_of<double> == pi_d);

// ---- the angle wrap ----------------------------------------------------------------------------
// wrap_angle_as<T>(a): the angle a (radians, float or double) reduced to [-pi, pi) in the
// arithmetic of a's type A and rounded to T. One rule for every type:
//  - the reduction is fmod(a + pi, 2 pi), plus 2 pi if negative, minus pi, each step rounded to A
//    (fmod is exact; the shortcuts below are exact equivalents of it);
//  - the range is half-open after rounding: a result at +pi (of A, or of T after rounding to a
//    narrower T) is returned as -pi, the same angle; so the result is never +pi;
//  - a non-finite angle gives 0.
// A double angle already in [-pi, pi) comes back unchanged (the mock keeps its world state to
// 1e-6 m over thousands of steps). A float angle is not short-cut: it always goes through a + pi in
// float, so it comes back rounded to the float resolution of a + pi (up to 2.4e-7 rad), as the
// controller has always reduced its angles (its trajectories depend on those roundings).
// Reduce a float in double, wrap_angle_as<float>(double(a)), to keep all its bits.
template <std::floating_point A>
inline constexpr bool wrap_keeps_angles_in_range = sizeof(A) >= sizeof(double);

template <std::floating_point T, std::floating_point A>
T wrap_angle_as(A a) {
    constexpr A p = pi_of<A>, two_p = 2 * pi_of<A>;
    A w = a;
    if (!(wrap_keeps_angles_in_range<A> && a >= -p && a < p)) {
        if (!std::isfinite(a)) return T{0};
        // fmod(t, 2 pi) without the library call where it is t itself or one subtraction (the
        // common cases: an angle in range, or a difference of two wrapped angles): for t in
        // (-2 pi, 2 pi) fmod returns t, for t in [2 pi, 4 pi) t - 2 pi is exact (Sterbenz).
        const A t = a + p;
        if (t < two_p && t > -two_p) w = t;
        else if (t >= two_p && t < 2 * two_p) w = t - two_p;
        else w = std::fmod(t, two_p);
        if (w < 0) w += two_p;
        w -= p;
        if (w >= p) w = -p;
    }
    if constexpr (sizeof(T) >= sizeof(A)) {
        return static_cast<T>(w);
    } else {
        const T r = static_cast<T>(w);  // rounding to a narrower type can land on +pi
        return r >= pi_of<T> ? -pi_of<T> : r;
    }
}

// The angle a reduced to [-pi, pi) in its own type (the rule of wrap_angle_as).
template <std::floating_point T>
T wrap_angle(T a) {
    return wrap_angle_as<T>(a);
}

// ---- the control period --------------------------------------------------------------------------
// The s-bot's controllers, boards and the mock all step at 10 Hz (docs/sbot.md).
inline constexpr double control_rate = 10.0;           // Hz
inline constexpr double control_period = 0.1;          // s, 1 / control_rate
inline constexpr long control_period_ns = 100000000L;  // ns, for the real-time loops
static_assert(control_period * 1e9 == static_cast<double>(control_period_ns));
// The time at the end of tick `ticks`, in seconds: ticks / 10, correctly rounded (2.3 at tick 23,
// where ticks * 0.1 gives 2.3000000000000003).
constexpr double seconds_of(std::uint64_t ticks) { return static_cast<double>(ticks) / control_rate; }

}  // namespace swarmbot

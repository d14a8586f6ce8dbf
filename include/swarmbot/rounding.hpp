// SPDX-License-Identifier: MIT
#pragma once
// std::llround without the library call, for the hot paths (sensor quantisation, the
// trajectory hash, the proximity model). Same result, bit for bit, as std::llround.

#include <cmath>
#include <concepts>
#include <cstdint>

namespace swarmbot {

// std::llround(x) for a finite x with |x| < 2^(digits - 1) of F (2^23 for float, 2^52 for
// double): there truncation and x - trunc(x) are exact, so adding one step when the fraction
// is at least a half rounds half away from zero exactly as llround does.
template <std::floating_point F>
constexpr std::int64_t round_half_away(F x) {
    const auto t = static_cast<std::int64_t>(x);
    const F f = x - static_cast<F>(t);
    return t + (f >= F(0.5) ? 1 : 0) - (f <= F(-0.5) ? 1 : 0);
}

// std::llround(x) for any double: inline where that is exact, the library beyond.
inline std::int64_t llround_inline(double x) {
    if (x > -4.0e15 && x < 4.0e15) return round_half_away(x);
    return static_cast<std::int64_t>(std::llround(x));
}

}  // namespace swarmbot

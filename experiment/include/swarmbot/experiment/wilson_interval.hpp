// SPDX-License-Identifier: MIT
#pragma once
// A success rate's 95 % Wilson score interval: sound at small n and at rates near 0 or 1, where
// the normal approximation's interval leaves [0, 1].

#include <algorithm>
#include <cmath>
#include <cstddef>

namespace swarmbot::experiment {

// [low, high], both in [0, 1].
struct Interval {
    double low = 0.0, high = 0.0;
};

// The interval of `successes` out of `trials`; [0, 1] for no trials.
inline Interval wilson_interval(std::size_t successes, std::size_t trials) {
    if (trials == 0) return {0.0, 1.0};
    constexpr double z = 1.959963984540054;
    const double n = static_cast<double>(trials);
    const double p = static_cast<double>(successes) / n;
    const double denom = 1.0 + z * z / n;
    const double centre = (p + z * z / (2.0 * n)) / denom;
    const double half = z * std::sqrt(p * (1.0 - p) / n + z * z / (4.0 * n * n)) / denom;
    // The bounds are exactly 0 and 1 at 0 and n successes; rounding would leave a few ulps.
    return {successes == 0 ? 0.0 : std::max(0.0, centre - half), successes == trials ? 1.0 : std::min(1.0, centre + half)};
}

}  // namespace swarmbot::experiment

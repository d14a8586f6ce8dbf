// SPDX-License-Identifier: MIT
#pragma once
// A hill met in Responsive Phototaxis and the lead's verdict on it (Figure 9: the swarm-bot's
// axis perpendicular to the hill within 20 deg).

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>

#include "swarmbot/angles.hpp"
#include "swarmbot/parameters.hpp"
#include "swarmbot/percepts.hpp"

namespace swarmbot::coordination {

// The swarm-bot meets the hill appropriately when its axis is perpendicular to the ridge,
// i.e. parallel to the slope direction, within the tolerance (20 degrees).
inline bool orientation_appropriate(float axis_bearing, float uphill_bearing, const Parameters& prm) {
    return axis_difference(axis_bearing, uphill_bearing) <= prm.orientation_tolerance;
}

// A hill measured over consecutive ticks with an inclination beyond `threshold`: confirmed after
// `confirm_ticks` of them (1: the seed's single detection; hill_confirmation: more), or at once
// when the reading is in danger of toppling; its uphill bearing is the mean of the horizontal
// gravity of those ticks (a connected s-bot's turret turns slowly with the swarm-bot).
struct HillMeasurement {
    int ticks = 0;       // consecutive ticks with a hill detected
    float sum_x = 0.0f;  // sum of their horizontal gravity, turret frame (sin(inclination) uphill)
    float sum_y = 0.0f;
    float sum_xx = 0.0f;  // and of its squares and product, for the scatter across the mean
    float sum_yy = 0.0f;
    float sum_xy = 0.0f;

    void reset() { *this = HillMeasurement{}; }
    // Take this tick's percepts; true when the hill is confirmed. The danger of toppling
    // confirms at once when it lies as far above `threshold` as topple_danger_inclination lies
    // above hill_detection_inclination.
    bool observe(const Percepts& p, const Parameters& prm, float threshold, int confirm_ticks) {
        if (!(p.inclination > threshold)) {
            reset();
            return false;
        }
        ++ticks;
        const auto [x, y] = horizontal_gravity(p);
        sum_x += x;
        sum_y += y;
        sum_xx += x * x;
        sum_yy += y * y;
        sum_xy += x * y;
        const float danger = threshold + (prm.topple_danger_inclination - prm.hill_detection_inclination);
        return ticks >= confirm_ticks || p.inclination > danger;
    }
    // Standard error (rad) of the mean uphill bearing: the readings' scatter across the mean
    // direction, over the mean's length; infinite below two readings.
    float bearing_standard_error() const {
        if (ticks < 2) return std::numeric_limits<float>::infinity();
        const float n = static_cast<float>(ticks);
        const float mx = sum_x / n, my = sum_y / n;
        const float length2 = mx * mx + my * my;
        if (!(length2 > 0.0f)) return std::numeric_limits<float>::infinity();
        // Sum over the readings of (v . w)^2, w the unit vector across the mean; the mean's own
        // component across is 0, so the variance has n - 1 degrees of freedom.
        const float across = (my * my * sum_xx - 2.0f * mx * my * sum_xy + mx * mx * sum_yy) / length2;
        const float variance = std::max(across, 0.0f) / (n - 1.0f);
        return std::atan(std::sqrt(variance / n) / std::sqrt(length2));
    }
    // The mean reading, not one of them, is in danger of toppling.
    bool mean_topple_danger(const Parameters& prm) const {
        const float n = static_cast<float>(ticks);
        return ticks > 0 && std::hypot(sum_x / n, sum_y / n) > std::sin(prm.topple_danger_inclination);
    }
    float uphill_bearing() const { return std::atan2(sum_y, sum_x); }
};

// The lead's verdict on a confirmed hill. With hill_decision_margin (`margin`), while the axis's
// difference from the mean uphill bearing is within Parameters::hill_decision_margin standard
// errors of the tolerance either verdict may be wrong, so the lead measures on (undecided), up to
// hill_measure_max_ticks or until the mean reading is in danger of toppling. Without it, at once.
enum class Judgement : std::uint8_t { appropriate, inappropriate, undecided };
inline Judgement judge_orientation(const HillMeasurement& hill, float axis_bearing, const Parameters& prm, bool margin,
                                   int confirm_ticks) {
    const float difference = axis_difference(axis_bearing, hill.uphill_bearing());
    const bool appropriate = orientation_appropriate(axis_bearing, hill.uphill_bearing(), prm);
    const bool forced = !margin || hill.ticks >= prm.hill_measure_max_ticks || hill.mean_topple_danger(prm) ||
                        hill.ticks < confirm_ticks;  // confirmed by one reading's danger
    const float standard_errors = prm.hill_decision_margin * hill.bearing_standard_error();
    if (forced || std::fabs(difference - prm.orientation_tolerance) > standard_errors) {
        return appropriate ? Judgement::appropriate : Judgement::inappropriate;
    }
    return Judgement::undecided;
}

}  // namespace swarmbot::coordination

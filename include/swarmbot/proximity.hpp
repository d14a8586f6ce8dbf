// SPDX-License-Identifier: MIT
#pragma once
// Calibration curve of the s-bot's IR proximity sensors (raw reading <-> distance).
//
// Calibration points from IRIDIA's s-bot interface: raw 20 at 15 cm, 50 at 5 cm, 1000 at
// 1 cm, 3700 at 0.5 cm (range 0..8191). Between points the curve is interpolated linearly in
// log(distance)/log(raw) space, which matches the near power-law fall-off of reflected IR.
// Outside the points (modelling choices): the reading falls linearly from 20 at 15 cm to 0
// at 20 cm (the sensor's range), and rises linearly from 3700 at 0.5 cm to 8191 at contact.

#include <array>
#include <cmath>
#include <cstddef>
#include <cstdint>

#include "swarmbot/hal.hpp"
#include "swarmbot/rounding.hpp"

namespace swarmbot {

struct ProximityCalibrationPoint {
    float distance;  // m
    float raw;
};

inline constexpr std::array<ProximityCalibrationPoint, 4> proximity_calibration{{
    {0.005f, 3700.0f},
    {0.01f, 1000.0f},
    {0.05f, 50.0f},
    {0.15f, 20.0f},
}};
inline constexpr float proximity_range = 0.20f;  // m, raw reading 0 at and beyond

namespace detail {

// The logarithms the interpolation of proximity_raw_from_distance() takes of the calibration
// points: log(distance[i + 1] / distance[i]) and log(raw[i]). They are constants; computing
// them once, by the same std::log calls on the same arguments, gives the same values as
// computing them on every reading (where they were most of the cost).
struct ProximityCalibrationLogs {
    std::array<float, proximity_calibration.size() - 1> distance_step{};
    std::array<float, proximity_calibration.size()> raw{};
};
inline const ProximityCalibrationLogs& proximity_calibration_logs() {
    static const ProximityCalibrationLogs logs = [] {
        const auto& c = proximity_calibration;
        ProximityCalibrationLogs l;
        for (std::size_t i = 0; i < c.size(); ++i) {
            l.raw[i] = std::log(c[i].raw);
            if (i + 1 < c.size()) l.distance_step[i] = std::log(c[i + 1].distance / c[i].distance);
        }
        return l;
    }();
    return logs;
}

}  // namespace detail

// Raw reading for an obstacle at `distance` metres (distance < 0 is treated as contact).
inline std::uint16_t proximity_raw_from_distance(float distance) {
    const auto& c = proximity_calibration;
    if (!(distance < proximity_range)) return 0;  // also catches NaN
    if (distance <= 0.0f) return proximity_raw_max;
    // Every value rounded below is in [0, proximity_raw_max].
    if (distance < c.front().distance) {
        float t = distance / c.front().distance;
        return static_cast<std::uint16_t>(round_half_away(proximity_raw_max + t * (c.front().raw - proximity_raw_max)));
    }
    if (distance >= c.back().distance) {
        float t = (proximity_range - distance) / (proximity_range - c.back().distance);
        return static_cast<std::uint16_t>(round_half_away(t * c.back().raw));
    }
    const detail::ProximityCalibrationLogs& logs = detail::proximity_calibration_logs();
    for (std::size_t i = 0; i + 1 < c.size(); ++i) {
        if (distance < c[i + 1].distance) {
            float t = std::log(distance / c[i].distance) / logs.distance_step[i];
            float log_raw = logs.raw[i] + t * (logs.raw[i + 1] - logs.raw[i]);
            return static_cast<std::uint16_t>(round_half_away(std::exp(log_raw)));
        }
    }
    return 0;
}

// Distance estimate (m) for a raw reading; readings of 0 map to the sensor's range.
inline float proximity_distance_from_raw(std::uint16_t raw) {
    const auto& c = proximity_calibration;
    const float r = static_cast<float>(raw > proximity_raw_max ? proximity_raw_max : raw);
    if (r <= 0.0f) return proximity_range;
    if (r >= c.front().raw) {
        float t = (proximity_raw_max - r) / (proximity_raw_max - c.front().raw);
        return t * c.front().distance;
    }
    if (r <= c.back().raw) {
        float t = r / c.back().raw;
        return proximity_range - t * (proximity_range - c.back().distance);
    }
    for (std::size_t i = 0; i + 1 < c.size(); ++i) {
        if (r > c[i + 1].raw) {
            float t = std::log(r / c[i].raw) / std::log(c[i + 1].raw / c[i].raw);
            float log_d = std::log(c[i].distance) + t * (std::log(c[i + 1].distance) - std::log(c[i].distance));
            return std::exp(log_d);
        }
    }
    return proximity_range;
}

// The normalised reading the controller uses: raw / 8191, in [0, 1].
constexpr float proximity_normalised(std::uint16_t raw) {
    return static_cast<float>(raw > proximity_raw_max ? proximity_raw_max : raw) / static_cast<float>(proximity_raw_max);
}

}  // namespace swarmbot

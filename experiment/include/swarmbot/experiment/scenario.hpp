#pragma once
// What one hill-crossing trial is: a strategy, a scenario (hill slope and orientation, number
// of s-bots, time limit, sensor noise) and a seed; and the world it runs in.

#include <cmath>
#include <cstddef>
#include <cstdint>
#include <optional>
#include <string_view>

#include "swarmbot/hal/mock/mock.hpp"

namespace swarmbot::experiment {

enum class StrategyId : std::uint8_t { independent, basic, preemptive, coordination };
inline constexpr StrategyId all_strategies[] = {StrategyId::independent, StrategyId::basic, StrategyId::preemptive,
                                                 StrategyId::coordination};

constexpr const char* strategy_name(StrategyId s) {
    switch (s) {
        case StrategyId::independent: return "independent";
        case StrategyId::basic: return "basic";
        case StrategyId::preemptive: return "preemptive";
        case StrategyId::coordination: return "coordination";
    }
    return "?";
}

inline std::optional<StrategyId> parse_strategy(std::string_view name) {
    for (StrategyId s : all_strategies) {
        if (name == strategy_name(s)) return s;
    }
    return std::nullopt;
}

// Limits every front end validates against (documented in hill_crossing --help).
inline constexpr double max_hill_slope_deg = 60.0;  // slopes in [0, 60)
inline constexpr std::size_t max_robots = 1000;
// Default time limit: long enough for retreat, aggregation, assembly (p = 0.04 seeding, 3 s
// seed timeout), and for connected coordination's retreat-and-rotate cycles, at 0.15 m/s.
inline constexpr double default_time_limit_s = 600.0;

struct Scenario {
    double hill_slope_deg = 0.0;  // 0 = flat ground
    double hill_angle_deg = 0.0;  // 0 = ridge met straight on, 90 = parallel to the start->light axis
    std::size_t robots = 3;
    double time_limit_s = default_time_limit_s;
    // Sensor noise level in [0, 1] mapped onto the mock's fault injection:
    // camera misses 10% * L, accelerometer noise 2 deg * L, proximity noise 5% * L.
    double noise = 0.0;

    friend bool operator==(const Scenario&, const Scenario&) = default;
};

struct TrialSpec {
    StrategyId strategy = StrategyId::basic;
    Scenario scenario{};
    std::uint64_t seed = 1;
};

// The mock world of a trial. The world seed is the trial seed; each controller's seed is
// swarmbot::controller_seed(trial seed, robot index).
inline mock::WorldParams world_params(const Scenario& sc, std::uint64_t seed) {
    mock::WorldParams w;
    w.robots = sc.robots;
    w.seed = seed;
    w.hill.slope_deg = sc.hill_slope_deg;
    w.hill.angle_deg = sc.hill_angle_deg;
    w.faults.camera_miss_probability = 0.1 * sc.noise;
    w.faults.accelerometer_noise_deg = 2.0 * sc.noise;
    w.faults.proximity_noise = 0.05 * sc.noise;
    return w;
}

// The study's comparison: flat; 10 deg; 30 deg met straight on; 30 deg met obliquely.
inline constexpr Scenario default_scenarios[] = {
    {0.0, 0.0, 3, default_time_limit_s, 0.0},
    {10.0, 0.0, 3, default_time_limit_s, 0.0},
    {30.0, 0.0, 3, default_time_limit_s, 0.0},
    {30.0, 60.0, 3, default_time_limit_s, 0.0},
};
inline constexpr std::size_t default_trials_per_cell = 20;

}  // namespace swarmbot::experiment

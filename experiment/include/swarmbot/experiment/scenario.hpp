// SPDX-License-Identifier: MIT
#pragma once
// What one hill-crossing trial is: a strategy, a scenario (hill slope and orientation, number
// of s-bots, time limit, sensor noise, injected faults) and a seed; and the world it runs in.

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <iterator>
#include <optional>
#include <string_view>

#include "swarmbot/hal/mock/mock.hpp"
#include "swarmbot/refinements.hpp"
#include "swarmbot/strategies.hpp"
#include "swarmbot/units.hpp"

namespace swarmbot::experiment {

// A strategy of the experiment: its position in the strategy sets of both families
// (RefinedStrategies, StudyStrategies), which list the same names in the same order.
enum class StrategyId : std::uint8_t { independent, basic, preemptive, coordination };
inline constexpr StrategyId all_strategies[] = {StrategyId::independent, StrategyId::basic, StrategyId::preemptive,
                                                 StrategyId::coordination};
static_assert(std::size(all_strategies) == RefinedStrategies::size && RefinedStrategies::size == StudyStrategies::size);
static_assert(
    [] {
        for (std::size_t i = 0; i < RefinedStrategies::size; ++i)
            if (std::string_view{RefinedStrategies::names[i]} != StudyStrategies::names[i]) return false;
        return true;
    }(),
    "StrategyId: the two families list their strategies in another order");


constexpr std::size_t strategy_index(StrategyId s) { return static_cast<std::size_t>(s); }

constexpr const char* strategy_name(StrategyId s) {
    return strategy_index(s) < RefinedStrategies::size ? RefinedStrategies::names[strategy_index(s)] : "?";
}

// The enum's names are the sets' names (the enum is only their positions).
static_assert(std::string_view{strategy_name(StrategyId::independent)} == "independent" &&
                  std::string_view{strategy_name(StrategyId::basic)} == "basic" &&
                  std::string_view{strategy_name(StrategyId::preemptive)} == "preemptive" &&
                  std::string_view{strategy_name(StrategyId::coordination)} == "coordination",
              "StrategyId: the enum's order is not the strategy sets' order");

inline std::optional<StrategyId> parse_strategy(std::string_view name) {
    const std::size_t i = RefinedStrategies::index_of(name);
    if (i == RefinedStrategies::size) return std::nullopt;
    return static_cast<StrategyId>(i);
}

inline std::optional<Family> parse_family(std::string_view name) {
    for (Family f : {Family::study, Family::refined}) {
        if (name == family_name(f)) return f;
    }
    return std::nullopt;
}

// The refinements that strategy `s` of the refined family honours (its X::refinements).
constexpr Refinements applicable_refinements(StrategyId s) {
    return strategy_index(s) < RefinedStrategies::size ? RefinedStrategies::refinements[strategy_index(s)]
                                                       : Refinements::none();
}

// Which controller a trial runs: the study family, or the refined family with a set of
// refinements switched on (the refined controller with every refinement off is the study's).
struct ControllerSpec {
    Family family = Family::refined;
    Refinements refinements = Refinements::all();

    static constexpr ControllerSpec study() { return {Family::study, Refinements::none()}; }
    static constexpr ControllerSpec refined(Refinements on = Refinements::all()) { return {Family::refined, on}; }
    // The refinements that run for strategy s.
    constexpr Refinements effective(StrategyId s) const {
        return family == Family::study ? Refinements::none() : refinements & applicable_refinements(s);
    }
    friend constexpr bool operator==(const ControllerSpec&, const ControllerSpec&) = default;
};

// Limits every front end validates against (documented in hill_crossing --help).
inline constexpr double max_hill_slope_deg = 60.0;  // slopes in [0, 60)
inline constexpr std::size_t max_robots = 1000;
// Default time limit: long enough for retreat, aggregation, assembly (p = 0.04 seeding, 3 s
// seed timeout), and for connected coordination's retreat-and-rotate cycles, at 0.15 m/s.
inline constexpr double default_time_limit_s = 600.0;

// Field by field (mock::FaultParams has no operator==: the mock has no use for one).
inline bool same_faults(const mock::FaultParams& a, const mock::FaultParams& b) {
    return a.camera_miss_probability == b.camera_miss_probability && a.proximity_noise == b.proximity_noise &&
           a.accelerometer_noise_deg == b.accelerometer_noise_deg &&
           a.gripper_failure_probability == b.gripper_failure_probability && a.frozen_robot == b.frozen_robot;
}

struct Scenario {
    double hill_slope_deg = 0.0;  // 0 = flat ground
    double hill_angle_deg = 0.0;  // 0 = ridge met straight on, 90 = parallel to the start->light axis
    std::size_t robots = 3;
    double time_limit_s = default_time_limit_s;
    // Sensor noise level in [0, 1] mapped onto the mock's fault injection:
    // camera misses 10% * L, accelerometer noise 2 deg * L, proximity noise 5% * L.
    double noise = 0.0;
    // Faults injected on top of `noise`, each named explicitly (fault_sweep's cells). All off by
    // default, so a scenario without them makes the same world as before they existed.
    // combined_faults() says how the two combine.
    mock::FaultParams faults{};

    friend bool operator==(const Scenario& a, const Scenario& b) {
        return a.hill_slope_deg == b.hill_slope_deg && a.hill_angle_deg == b.hill_angle_deg && a.robots == b.robots &&
               a.time_limit_s == b.time_limit_s && a.noise == b.noise && same_faults(a.faults, b.faults);
    }
};

struct TrialSpec {
    StrategyId strategy = StrategyId::basic;
    Scenario scenario{};
    std::uint64_t seed = 1;
    ControllerSpec controller{};
};

// Along-axis layout of a trial's arena. The mock's ridge runs across the whole arena, so on an
// oblique hill it comes closer to the start zone (and the target zone) the larger the angle:
// at the default 1.2 m a 30 deg ridge at angle 60 already reaches the corner of the start zone
// and at angle 80 it runs through it, so s-bots would start on the slope. The layout therefore
// keeps, measured along the ridge normal, at least `slope_clearance` of flat ground between the
// hill's slopes and both zones, moving the hill and the light further out (and the arena longer)
// only when the default layout does not give that. Flat ground and hills met at small angles
// keep the default 3 m arena.
inline constexpr double slope_clearance = 0.1;        // m, modelling choice
inline constexpr double max_hill_angle_deg = 85.0;    // |cos| of the angle must stay >= cos 85 deg

// Fold an angle onto [0, 90]: a ridge at angle a is the same as at a + 180 and the mirror of -a.
inline double folded_hill_angle_deg(double angle_deg) {
    const double a = std::fmod(std::abs(angle_deg), 180.0);
    return a > 90.0 ? 180.0 - a : a;
}

// An angle the layout can honour: finite, |angle| <= 360, and the ridge not within
// 90 - max_hill_angle_deg of parallel to the start->light axis (such a ridge is never crossed).
inline bool hill_angle_accepted(double angle_deg) {
    return std::isfinite(angle_deg) && std::abs(angle_deg) <= 360.0 &&
           folded_hill_angle_deg(angle_deg) <= max_hill_angle_deg;
}

struct ArenaLayout {
    double hill_position = 0.0;  // hill centre from the start zone centre along the axis
    double light_x = 0.0;
    double arena_length = 0.0;
};

inline ArenaLayout arena_layout(const mock::WorldParams& defaults, double slope_deg, double angle_deg) {
    const double start_x = defaults.start_zone.centre.x;
    const double light_gap = defaults.arena_length - defaults.light.x;  // light to the far wall
    ArenaLayout lay{defaults.hill.position, defaults.light.x, defaults.arena_length};
    if (slope_deg <= 0.0) return lay;
    constexpr double deg = pi_d / 180.0;
    const double a = folded_hill_angle_deg(angle_deg) * deg;
    const double c = std::cos(a), s = std::sin(a);
    const mock::HillParams& h = defaults.hill;
    const double half_hill = 0.5 * h.plateau_width + h.height / std::tan(slope_deg * deg);
    // Extent of the start zone (and of a robot at its edge) along the ridge normal.
    const double start_half = 0.5 * defaults.start_zone.length * c + 0.5 * defaults.start_zone.width * s +
                              defaults.sbot.radius;
    const double near = (half_hill + start_half + slope_clearance) / c;
    const double far = (half_hill + defaults.target_zone_radius + slope_clearance) / c;
    const double default_hill_to_light = defaults.light.x - start_x - defaults.hill.position;
    if (near <= defaults.hill.position && far <= default_hill_to_light) return lay;  // exactly the default
    lay.hill_position = std::max(defaults.hill.position, near);
    const double hill_to_light = std::max(default_hill_to_light, far);
    lay.light_x = start_x + lay.hill_position + hill_to_light;
    lay.arena_length = lay.light_x + light_gap;
    return lay;
}

// The target zone of a group of `robots` s-bots: a disc around the light that holds a straight
// line of all of them, gripped one behind another (centre pitch 2 radius + grip_gap) with the
// first one's ring over the light, i.e. a radius of (robots - 1) pitch + radius; never smaller
// than base.target_zone_radius (0.3 m by default: three s-bots, 0.298 m, keep it).
inline double group_target_zone_radius(const mock::WorldParams& base, std::size_t robots) {
    if (robots == 0) return base.target_zone_radius;
    const double pitch = 2.0 * base.sbot.radius + base.sbot.grip_gap;
    const double line = static_cast<double>(robots - 1) * pitch + base.sbot.radius;
    return std::max(base.target_zone_radius, line);
}

// How a scenario's noise level and its explicit faults make the mock's faults. They are
// independent sources of error: a blob is missed when either misses it (1 - (1 - a)(1 - b),
// written a + b - ab so that b = 0 gives a exactly); Gaussian errors add their variances
// (hypot, exact when one of them is 0). Gripper failures and the frozen robot come from
// `faults` alone. With no explicit faults this is exactly the noise mapping of Scenario::noise,
// bit for bit, so every result without them is unchanged.
inline mock::FaultParams combined_faults(double noise, const mock::FaultParams& explicit_faults) {
    mock::FaultParams f = explicit_faults;
    const double miss = 0.1 * noise;
    const double extra = explicit_faults.camera_miss_probability;
    const double either = miss + extra - miss * extra;
    f.camera_miss_probability = either > 1.0 ? 1.0 : either;  // rounding only; NaN stays NaN for validate()
    f.accelerometer_noise_deg = std::hypot(2.0 * noise, explicit_faults.accelerometer_noise_deg);
    f.proximity_noise = std::hypot(0.05 * noise, explicit_faults.proximity_noise);
    return f;
}

// The mock world of a trial, from `base` (the mock's defaults unless a program set some): the
// target zone fits the group (group_target_zone_radius), and the layout keeps it off the hill; the
// world seed is the trial seed (each controller's seed is swarmbot::controller_seed(trial seed,
// robot index)); the hill and the layout come from the scenario; the faults are the scenario's
// noise combined with its explicit faults, or, if it has none, with base's.
inline mock::WorldParams world_params(const Scenario& sc, std::uint64_t seed, const mock::WorldParams& base = {}) {
    mock::WorldParams w = base;
    w.robots = sc.robots;
    w.seed = seed;
    w.hill.slope_deg = sc.hill_slope_deg;
    w.hill.angle_deg = sc.hill_angle_deg;
    w.target_zone_radius = group_target_zone_radius(base, sc.robots);
    const ArenaLayout lay = arena_layout(w, sc.hill_slope_deg, sc.hill_angle_deg);
    w.hill.position = lay.hill_position;
    w.light.x = lay.light_x;
    w.arena_length = lay.arena_length;
    w.faults = combined_faults(sc.noise, same_faults(sc.faults, mock::FaultParams{}) ? base.faults : sc.faults);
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

// SPDX-License-Identifier: MIT
#pragma once
// Validation of WorldParams: every invalid value is reported (which parameter, and why) and
// nothing is clamped. World::create refuses parameters that do not pass.

#include <cmath>
#include <cstddef>
#include <initializer_list>
#include <optional>

#include "swarmbot/hal/mock/geometry.hpp"
#include "swarmbot/hal/mock/parameters.hpp"

namespace swarmbot::mock {

struct WorldError {
    const char* parameter;  // e.g. "hill.slope_deg"
    const char* reason;     // e.g. "must be in [0, 90)"
};

// Number of slots of the placement lattice (pitch = 2 radius + clearance) in a length x width
// rectangle. Robots are placed one per slot, so this is how many fit.
inline std::size_t placement_slots(double length, double width, double pitch) {
    if (!(pitch > 0.0) || !(length >= pitch) || !(width >= pitch)) return 0;
    double nx = std::floor(length / pitch);
    double ny = std::floor(width / pitch);
    if (nx * ny > static_cast<double>(max_robots) * 4.0) return max_robots * 4;  // plenty, avoid overflow
    return static_cast<std::size_t>(nx) * static_cast<std::size_t>(ny);
}

inline double placement_pitch(const WorldParams& p) { return 2.0 * p.sbot.radius + p.placement_clearance; }

namespace detail {
inline bool finite(double v) { return std::isfinite(v); }
inline bool positive(double v) { return std::isfinite(v) && v > 0.0; }
inline bool non_negative(double v) { return std::isfinite(v) && v >= 0.0; }
inline bool probability(double v) { return std::isfinite(v) && v >= 0.0 && v <= 1.0; }
inline bool inside_open(double v, double lo, double hi) { return std::isfinite(v) && v > lo && v < hi; }

inline constexpr const char* positive_finite = "must be a positive finite number";
inline constexpr const char* non_negative_finite = "must be a finite number >= 0";
inline constexpr const char* finite_number = "must be a finite number";
inline constexpr const char* prob = "must be a probability in [0, 1]";

// The arena.
inline std::optional<WorldError> validate_arena(const WorldParams& p) {
    if (!positive(p.arena_length)) return WorldError{"arena_length", positive_finite};
    if (!positive(p.arena_width)) return WorldError{"arena_width", positive_finite};
    if (p.arena_length > max_arena_side) return WorldError{"arena_length", "exceeds max_arena_side (1000 m)"};
    if (p.arena_width > max_arena_side) return WorldError{"arena_width", "exceeds max_arena_side (1000 m)"};
    if (p.arena_length * p.arena_width > max_arena_area)
        return WorldError{"arena_length", "arena area exceeds max_arena_area (1e5 m^2)"};
    return std::nullopt;
}

// The s-bot model (checked before the zones, which depend on the robot's size).
inline std::optional<WorldError> validate_sbot(const WorldParams& p) {
    const SbotParams& s = p.sbot;
    if (!positive(s.radius)) return WorldError{"sbot.radius", positive_finite};
    if (s.radius < 0.01 || s.radius > 1.0)
        return WorldError{"sbot.radius", "must be in [0.01, 1] m (it sizes the collision grid)"};
    if (!positive(s.max_track_speed)) return WorldError{"sbot.max_track_speed", positive_finite};
    if (!positive(s.track_separation)) return WorldError{"sbot.track_separation", positive_finite};
    // Found by fuzz_world: a positive but tiny separation (a denormal) made the turning rate,
    // (right - left) / track_separation, infinite and the pose NaN after one step.
    if (s.track_separation < 0.001)
        return WorldError{"sbot.track_separation", "must be at least 0.001 m (the turning rate divides by it)"};
    if (s.track_separation > 2.0 * s.radius)
        return WorldError{"sbot.track_separation", "must not exceed the diameter (2 * sbot.radius)"};
    if (!positive(s.max_turret_rotation_speed)) return WorldError{"sbot.max_turret_rotation_speed", positive_finite};
    if (!(std::isfinite(s.stall_angle_deg) && s.stall_angle_deg > 0.0 && s.stall_angle_deg <= 90.0))
        return WorldError{"sbot.stall_angle_deg", "must be in (0, 90]"};
    if (!positive(s.com_height)) return WorldError{"sbot.com_height", positive_finite};
    if (!positive(s.support_radius)) return WorldError{"sbot.support_radius", positive_finite};
    // Found by fuzz_world: a tiny (denormal) support radius made the footprint gradient, a
    // central difference divided by 2 * support_radius, 0 * inf = NaN in the accelerometer.
    if (s.support_radius < 0.001)
        return WorldError{"sbot.support_radius", "must be at least 0.001 m (the footprint gradient divides by it)"};
    if (!non_negative(s.gripper_reach)) return WorldError{"sbot.gripper_reach", non_negative_finite};
    if (!inside_open(s.gripper_tolerance_deg, 0.0, 90.0))
        return WorldError{"sbot.gripper_tolerance_deg", "must be in (0, 90)"};
    if (!non_negative(s.grip_gap)) return WorldError{"sbot.grip_gap", non_negative_finite};
    if (s.grip_gap > s.gripper_reach) return WorldError{"sbot.grip_gap", "must not exceed sbot.gripper_reach"};
    // Found by fuzz_world: any finite aperture was accepted, and one beyond float's range (e.g.
    // 1e300 rad) read back as an infinite GripperReading::aperture. The gripper opens from 0
    // (closed) to 1 rad (open) (hal.hpp, docs/sbot.md), the range the boards' scaling carries.
    const char* aperture_range = "must be in [0, 1] rad (0 closed, 1 open)";
    if (!(finite(s.aperture_open) && s.aperture_open >= 0.0 && s.aperture_open <= 1.0))
        return WorldError{"sbot.aperture_open", aperture_range};
    if (!(finite(s.aperture_closed) && s.aperture_closed >= 0.0 && s.aperture_closed <= 1.0))
        return WorldError{"sbot.aperture_closed", aperture_range};
    if (!(finite(s.aperture_gripped) && s.aperture_gripped >= 0.0 && s.aperture_gripped <= 1.0))
        return WorldError{"sbot.aperture_gripped", aperture_range};
    if (!positive(s.gripper_jaw_speed)) return WorldError{"sbot.gripper_jaw_speed", positive_finite};
    if (!(finite(s.connected_drive_efficiency) && s.connected_drive_efficiency > 0.0 && s.connected_drive_efficiency <= 1.0))
        return WorldError{"sbot.connected_drive_efficiency", "must be in (0, 1]"};
    if (!positive(s.camera_range)) return WorldError{"sbot.camera_range", positive_finite};
    if (s.camera_range > 10.0) return WorldError{"sbot.camera_range", "must be at most 10 m (spatial grid cell size)"};
    if (!inside_open(s.proximity_half_angle_deg, 0.0, 90.0))
        return WorldError{"sbot.proximity_half_angle_deg", "must be in (0, 90)"};
    return std::nullopt;
}

// The start zone (inside the walls), the light and the target zone.
inline std::optional<WorldError> validate_zones(const WorldParams& p) {
    const Zone& z = p.start_zone;
    if (!finite(z.centre.x)) return WorldError{"start_zone.centre.x", finite_number};
    if (!finite(z.centre.y)) return WorldError{"start_zone.centre.y", finite_number};
    if (!positive(z.length)) return WorldError{"start_zone.length", positive_finite};
    if (!positive(z.width)) return WorldError{"start_zone.width", positive_finite};
    if (z.centre.x - 0.5 * z.length < 0.0 || z.centre.x + 0.5 * z.length > p.arena_length)
        return WorldError{"start_zone", "must lie inside the arena along x"};
    if (z.centre.y - 0.5 * z.width < 0.0 || z.centre.y + 0.5 * z.width > p.arena_width)
        return WorldError{"start_zone", "must lie inside the arena along y"};

    // Light and target zone.
    if (!finite(p.light.x)) return WorldError{"light.x", finite_number};
    if (!finite(p.light.y)) return WorldError{"light.y", finite_number};
    if (!(p.light.x > 0.0 && p.light.x < p.arena_length && p.light.y > 0.0 && p.light.y < p.arena_width))
        return WorldError{"light", "must lie inside the arena"};
    if (p.light.x == z.centre.x && p.light.y == z.centre.y)
        return WorldError{"light", "must differ from the start zone centre (the start->light axis is undefined)"};
    if (!positive(p.target_zone_radius)) return WorldError{"target_zone_radius", positive_finite};
    return std::nullopt;
}

// The hill.
inline std::optional<WorldError> validate_hill(const WorldParams& p) {
    const HillParams& h = p.hill;
    if (!(std::isfinite(h.slope_deg) && h.slope_deg >= 0.0 && h.slope_deg < 90.0))
        return WorldError{"hill.slope_deg", "must be in [0, 90)"};
    if (!finite(h.angle_deg)) return WorldError{"hill.angle_deg", finite_number};
    if (!non_negative(h.height)) return WorldError{"hill.height", non_negative_finite};
    if (h.slope_deg > 0.0 && !(h.height > 0.0))
        return WorldError{"hill.height", "must be > 0 when hill.slope_deg > 0"};
    if (!non_negative(h.plateau_width)) return WorldError{"hill.plateau_width", non_negative_finite};
    if (!finite(h.position)) return WorldError{"hill.position", finite_number};
    return std::nullopt;
}

// The simulation's substeps and collision solver.
inline std::optional<WorldError> validate_simulation(const WorldParams& p) {
    if (p.sim.substeps < 1 || p.sim.substeps > 100) return WorldError{"sim.substeps", "must be in [1, 100]"};
    if (p.sim.collision_iterations < 1 || p.sim.collision_iterations > 1000)
        return WorldError{"sim.collision_iterations", "must be in [1, 1000]"};
    if (!(std::isfinite(p.sim.collision_tolerance) && p.sim.collision_tolerance > 0.0 && p.sim.collision_tolerance <= 0.001))
        return WorldError{"sim.collision_tolerance", "must be in (0, 0.001] m"};
    if (p.sim.sensing != SensingModel::same_tick && p.sim.sensing != SensingModel::previous_tick)
        return WorldError{"sim.sensing", "must be same_tick (0) or previous_tick (1)"};
    return std::nullopt;
}

// The injected faults.
inline std::optional<WorldError> validate_faults(const WorldParams& p) {
    const FaultParams& f = p.faults;
    if (!probability(f.camera_miss_probability)) return WorldError{"faults.camera_miss_probability", prob};
    if (!non_negative(f.proximity_noise)) return WorldError{"faults.proximity_noise", non_negative_finite};
    if (!non_negative(f.accelerometer_noise_deg) || f.accelerometer_noise_deg >= 90.0)
        return WorldError{"faults.accelerometer_noise_deg", "must be a finite number in [0, 90)"};
    if (!probability(f.gripper_failure_probability)) return WorldError{"faults.gripper_failure_probability", prob};
    return std::nullopt;
}

// The robots: how many, and that they fit where they are placed.
inline std::optional<WorldError> validate_robots(const WorldParams& p) {
    const Zone& z = p.start_zone;
    const FaultParams& f = p.faults;
    if (!non_negative(p.placement_clearance)) return WorldError{"placement_clearance", non_negative_finite};
    if (p.robots > max_robots) return WorldError{"robots", "exceeds max_robots (100000)"};
    if (f.frozen_robot < -1 || (f.frozen_robot >= 0 && static_cast<std::size_t>(f.frozen_robot) >= p.robots))
        return WorldError{"faults.frozen_robot", "must be -1 or the index of a robot"};
    const double pitch = placement_pitch(p);
    if (p.place_robots) {
        if (p.robots > placement_slots(z.length, z.width, pitch))
            return WorldError{"robots", "more robots than fit in the start zone"};
    } else if (p.robots > placement_slots(p.arena_length, p.arena_width, pitch)) {
        return WorldError{"robots", "more robots than fit in the arena"};
    }
    return std::nullopt;
}

}  // namespace detail

// The first invalid value of p, in the order arena, s-bot, zones, hill, simulation, faults,
// robots; nullopt when all are valid.
inline std::optional<WorldError> validate(const WorldParams& p) {
    for (auto check : {detail::validate_arena, detail::validate_sbot, detail::validate_zones, detail::validate_hill,
                       detail::validate_simulation, detail::validate_faults, detail::validate_robots})
        if (auto e = check(p)) return e;
    return std::nullopt;
}

}  // namespace swarmbot::mock

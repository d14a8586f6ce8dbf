// SPDX-License-Identifier: MIT
#pragma once
// The mock world's parameter table (arena, hill shape, s-bot body and devices, simulation, fault
// injection), in the shape of swarmbot/parameter_info.hpp. Names are the ones validate() reports.
// Ranges are each value's own; validate() also checks how values relate (validation.hpp).

#include <cstddef>

#include "swarmbot/hal/mock/parameters.hpp"
#include "swarmbot/parameter_info.hpp"

namespace swarmbot::mock {

namespace table_detail {
using Row = ParameterRow<WorldParams>;
using parameter_access::get_in;
using parameter_access::set_in;
constexpr ParameterSource sbot = ParameterSource::sbot;
constexpr ParameterSource choice = ParameterSource::choice;
constexpr ParameterSource calibrated = ParameterSource::calibrated;

template <auto Member>
constexpr Row top(const char* name, const char* unit, ParameterRange r, ParameterSource s, const char* origin, const char* meaning) {
    return {name, unit, r, false, s, origin, meaning, &parameter_access::get<Member, WorldParams>,
            &parameter_access::set<Member, WorldParams>};
}
template <auto Group, auto Member>
constexpr Row in(const char* name, const char* unit, ParameterRange r, bool integer, ParameterSource s, const char* origin,
                 const char* meaning) {
    return {name, unit, r, integer, s, origin, meaning, &get_in<Group, Member, WorldParams>, &set_in<Group, Member, WorldParams>};
}
constexpr ParameterRange positive(double max) { return {0.0, max, true, false}; }
constexpr ParameterRange closed(double min, double max) { return {min, max, false, false}; }
constexpr ParameterRange any_length() { return {-max_arena_side, max_arena_side, false, false}; }
}  // namespace table_detail

inline constexpr table_detail::Row world_parameters[] = {
    // ---- arena (a trial's layout moves the hill, the light and the far wall for oblique hills) ----
    table_detail::top<&WorldParams::arena_length>("arena_length", "m", table_detail::positive(max_arena_side), table_detail::choice,
        "about 3 m x 2 m, so that a trial runs fast", "arena length along the start->light axis"),
    table_detail::top<&WorldParams::arena_width>("arena_width", "m", table_detail::positive(max_arena_side), table_detail::choice,
        "about 3 m x 2 m, so that a trial runs fast", "arena width"),
    {"start_zone.centre.x", "m", table_detail::any_length(), false, table_detail::choice, "near the x = 0 wall",
     "start zone centre, x", +[](const WorldParams& w) { return w.start_zone.centre.x; },
     +[](WorldParams& w, double v) { w.start_zone.centre.x = v; }},
    {"start_zone.centre.y", "m", table_detail::any_length(), false, table_detail::choice, "on the arena's centre line",
     "start zone centre, y", +[](const WorldParams& w) { return w.start_zone.centre.y; },
     +[](WorldParams& w, double v) { w.start_zone.centre.y = v; }},
    table_detail::in<&WorldParams::start_zone, &Zone::length>("start_zone.length", "m", table_detail::positive(max_arena_side), false,
        table_detail::choice, "0.5 m x 0.8 m holds 15 s-bots on the placement lattice", "start zone length (x)"),
    table_detail::in<&WorldParams::start_zone, &Zone::width>("start_zone.width", "m", table_detail::positive(max_arena_side), false,
        table_detail::choice, "0.5 m x 0.8 m holds 15 s-bots on the placement lattice", "start zone width (y)"),
    table_detail::in<&WorldParams::light, &Point::x>("light.x", "m", table_detail::any_length(), false, table_detail::choice,
        "near the far wall", "target light, x"),
    table_detail::in<&WorldParams::light, &Point::y>("light.y", "m", table_detail::any_length(), false, table_detail::choice,
        "on the arena's centre line", "target light, y"),
    table_detail::top<&WorldParams::target_zone_radius>("target_zone_radius", "m", table_detail::positive(max_arena_side),
        table_detail::choice, "a circle that three s-bots fit into",
        "success: every s-bot within this of the light (the experiment widens it for a group's line, docs/experiment.md)"),
    table_detail::top<&WorldParams::placement_clearance>("placement_clearance", "m", table_detail::closed(0.0, max_arena_side),
        table_detail::choice, "room for random jitter between starting s-bots", "free space around each s-bot on the placement lattice"),
    table_detail::in<&WorldParams::hill, &HillParams::height>("hill.height", "m", table_detail::closed(0.0, max_arena_side), false,
        table_detail::choice, "a few s-bot heights: the slope, not the height, decides", "hill height"),
    table_detail::in<&WorldParams::hill, &HillParams::plateau_width>("hill.plateau_width", "m", table_detail::closed(0.0, max_arena_side),
        false, table_detail::choice, "wider than a lone s-bot, narrower than a chain", "flat top of the hill, along the ridge normal"),
    table_detail::in<&WorldParams::hill, &HillParams::position>("hill.position", "m", table_detail::any_length(), false,
        table_detail::choice, "about half way from the start zone to the light", "hill centre from the start zone centre, along the axis"),
    // ---- the s-bot ----
    table_detail::in<&WorldParams::sbot, &SbotParams::radius>("sbot.radius", "m", table_detail::closed(0.01, 1.0), false,
        table_detail::sbot, "turret ring diameter 116 mm (docs/sbot.md)", "body radius"),
    table_detail::in<&WorldParams::sbot, &SbotParams::max_track_speed>("sbot.max_track_speed", "m/s", table_detail::positive(100.0),
        false, table_detail::choice, "of the order of the s-bot's top speed", "track speed saturation"),
    table_detail::in<&WorldParams::sbot, &SbotParams::track_separation>("sbot.track_separation", "m", table_detail::closed(0.001, 2.0),
        false, table_detail::choice, "a little less than the diameter: the treels sit under the turret",
        "distance between the tracks' lines of contact"),
    table_detail::in<&WorldParams::sbot, &SbotParams::max_turret_rotation_speed>("sbot.max_turret_rotation_speed", "rad/s",
        table_detail::positive(100.0), false, table_detail::choice, "half a turn in about 2 s", "track-turret joint saturation"),
    table_detail::in<&WorldParams::sbot, &SbotParams::stall_angle_deg>("sbot.stall_angle_deg", "deg", {0.0, 90.0, true, false}, false,
        table_detail::choice, "80% of the speed at 10 deg, 42% at 30 deg", "uphill speed: scaled by 1 - sin(pitch) / sin(this)"),
    table_detail::in<&WorldParams::sbot, &SbotParams::com_height>("sbot.com_height", "m", table_detail::positive(100.0), false,
        table_detail::choice, "the study's behaviours bound it to (0.204, 0.296] m; 0.24 keeps the lone tipping angle 3.6 deg above 10 deg",
        "centre-of-mass height of the quasi-static toppling rule"),
    table_detail::in<&WorldParams::sbot, &SbotParams::support_radius>("sbot.support_radius", "m", table_detail::closed(0.001, 100.0), false,
        table_detail::choice, "the ring", "half-extent of a lone s-bot's support"),
    table_detail::in<&WorldParams::sbot, &SbotParams::gripper_reach>("sbot.gripper_reach", "m", table_detail::closed(0.0, 100.0), false,
        table_detail::choice, "covers Aggregate's 8 cm hand-over to Self Assemble", "ring gap the jaws reach across"),
    table_detail::in<&WorldParams::sbot, &SbotParams::gripper_tolerance_deg>("sbot.gripper_tolerance_deg", "deg", {0.0, 90.0, true, true},
        false, table_detail::choice, "a grip off the axis by less than the ring's half-width", "the other's centre within this of the gripper axis"),
    table_detail::in<&WorldParams::sbot, &SbotParams::grip_gap>("sbot.grip_gap", "m", table_detail::closed(0.0, 100.0), false,
        table_detail::choice, "the jaws' thickness", "ring-to-ring gap of a forced connection"),
    table_detail::in<&WorldParams::sbot, &SbotParams::aperture_open>("sbot.aperture_open", "rad", table_detail::closed(0.0, 1.0), false,
        table_detail::sbot, "IRIDIA's s-bot interface: 1.0 open (docs/sbot.md)", "gripper aperture, open"),
    table_detail::in<&WorldParams::sbot, &SbotParams::aperture_closed>("sbot.aperture_closed", "rad", table_detail::closed(0.0, 1.0), false,
        table_detail::sbot, "IRIDIA's s-bot interface: 0.0 closed (docs/sbot.md)", "gripper aperture, closed on nothing"),
    table_detail::in<&WorldParams::sbot, &SbotParams::aperture_gripped>("sbot.aperture_gripped", "rad", table_detail::closed(0.0, 1.0),
        false, table_detail::sbot, "IRIDIA's s-bot interface: about 0.30 on an object (docs/sbot.md)", "gripper aperture, closed on a ring"),
    table_detail::in<&WorldParams::sbot, &SbotParams::gripper_jaw_speed>("sbot.gripper_jaw_speed", "rad/s", table_detail::positive(1e6),
        false, table_detail::choice, "a close within one step; no figure for the s-bot's jaws", "how fast the jaws close and open"),
    table_detail::in<&WorldParams::sbot, &SbotParams::connected_drive_efficiency>("sbot.connected_drive_efficiency", "",
        {0.0, 1.0, true, false}, false, table_detail::calibrated,
        "hill_crossing sweep sbot.connected_drive_efficiency=1,0.95,0.9 --strategy preemptive --trials 1000 --seed 100001 (against independent's median)",
        "share of its commanded track speed a swarm-bot member achieves"),
    table_detail::in<&WorldParams::sbot, &SbotParams::camera_range>("sbot.camera_range", "m", table_detail::positive(10.0), false,
        table_detail::sbot, "the omnidirectional camera sees LEDs up to about 50 cm (docs/sbot.md)", "camera range, to the LED"),
    {"sbot.camera_self_occlusion", "", table_detail::closed(0.0, 1.0), true, table_detail::choice,
     "the study's LEDs are seen whenever lit within range; only other bodies occlude", "1: LEDs behind their own ring are hidden",
     +[](const WorldParams& w) { return w.sbot.camera_self_occlusion ? 1.0 : 0.0; },
     +[](WorldParams& w, double v) { w.sbot.camera_self_occlusion = v != 0.0; }},
    table_detail::in<&WorldParams::sbot, &SbotParams::proximity_half_angle_deg>("sbot.proximity_half_angle_deg", "deg",
        {0.0, 90.0, true, true}, false, table_detail::choice, "half the 24 deg spacing, so the 15 cones tile the circle",
        "half-angle of each IR sensor's cone"),
    // ---- simulation ----
    table_detail::in<&WorldParams::sim, &SimParams::substeps>("sim.substeps", "", table_detail::closed(1, 100), true,
        table_detail::choice, "two keep pushes and contacts smooth at 0.15 m/s", "motion and collision substeps per 100 ms step"),
    table_detail::in<&WorldParams::sim, &SimParams::collision_iterations>("sim.collision_iterations", "", table_detail::closed(1, 1000),
        true, table_detail::choice, "a bound reached only in pile-ups", "collision projection passes per substep, at most"),
    table_detail::in<&WorldParams::sim, &SimParams::collision_tolerance>("sim.collision_tolerance", "m", {0.0, 0.001, true, false}, false,
        table_detail::choice, "a tenth of a millimetre", "overlap left unresolved"),
    {"sim.sensing", "", table_detail::closed(0.0, 1.0), true, table_detail::choice,
     "0 keeps earlier results; 1 is a real camera's frame latency and lets robots be sensed in parallel (docs/mock.md)",
     "LEDs a camera sees: 0 as last written this tick (robot order), 1 as of the previous step",
     +[](const WorldParams& w) { return w.sim.sensing == SensingModel::previous_tick ? 1.0 : 0.0; },
     +[](WorldParams& w, double v) { w.sim.sensing = v != 0.0 ? SensingModel::previous_tick : SensingModel::same_tick; }},
    // ---- fault injection (off by default) ----
    table_detail::in<&WorldParams::faults, &FaultParams::camera_miss_probability>("faults.camera_miss_probability", "",
        table_detail::closed(0.0, 1.0), false, table_detail::choice, "off: the sensor models are exact", "each blob missed with this chance"),
    table_detail::in<&WorldParams::faults, &FaultParams::proximity_noise>("faults.proximity_noise", "", table_detail::closed(0.0, 1e6),
        false, table_detail::choice, "off: the sensor models are exact", "relative standard deviation of IR readings"),
    table_detail::in<&WorldParams::faults, &FaultParams::accelerometer_noise_deg>("faults.accelerometer_noise_deg", "deg",
        {0.0, 90.0, false, true}, false, table_detail::choice, "off: the sensor models are exact", "standard deviation of the tilt reading"),
    table_detail::in<&WorldParams::faults, &FaultParams::gripper_failure_probability>("faults.gripper_failure_probability", "",
        table_detail::closed(0.0, 1.0), false, table_detail::choice, "off: the sensor models are exact", "a close that would grip closes empty"),
    table_detail::in<&WorldParams::faults, &FaultParams::frozen_robot>("faults.frozen_robot", "", table_detail::closed(-1, 99999), true,
        table_detail::choice, "off (-1)", "index of an s-bot whose tracks and turret never move"),
};
inline constexpr std::size_t world_parameter_count = sizeof world_parameters / sizeof world_parameters[0];

}  // namespace swarmbot::mock

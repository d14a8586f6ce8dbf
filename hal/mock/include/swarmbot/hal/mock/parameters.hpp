// SPDX-License-Identifier: MIT
#pragma once
// Every parameter of the kinematic mock, with its default, in one place.
//
// Each default says where it comes from: "docs/sbot.md" for a known s-bot fact, "modelling choice"
// for a value we picked (and why). Units are SI (metres, seconds); angles given in degrees are
// named *_deg, everything else is radians. validate() (validation.hpp) rejects any value
// outside its documented range; nothing is clamped silently.

#include <cstddef>
#include <cstdint>

namespace swarmbot::mock {

struct Point {
    double x = 0.0;
    double y = 0.0;
};

// Axis-aligned rectangle given by its centre and its size.
struct Zone {
    Point centre{};
    double length = 0.0;  // along x
    double width = 0.0;   // along y
};

// One hill: a ridge with two equal slopes and a flat plateau on top, running across the whole
// arena. Its cross-section is measured along the ridge normal; the normal is the start->light
// axis rotated by angle_deg (counter-clockwise) about the hill centre, so angle_deg = 0 means
// the ridge line is perpendicular to the axis (met straight on) and 90 means it is parallel.
struct HillParams {
    // Modelling choice: flat ground unless an experiment asks for a hill. Must be in [0, 90);
    // 0 means no hill at all (flat ground everywhere).
    double slope_deg = 0.0;
    double angle_deg = 0.0;       // hill_angle, see above; any finite value
    double height = 0.09;         // m; modelling choice (lead's suggestion 0.08..0.1)
    double plateau_width = 0.2;   // m, flat top measured along the ridge normal; modelling choice
    // m, hill centre measured from the start zone centre along the start->light axis. Default:
    // about halfway between the start zone (x = 0.35) and the light (x = 2.9) of the default arena.
    double position = 1.2;
};

// Fault injection (all off by default, so unit tests see exact sensor models).
struct FaultParams {
    double camera_miss_probability = 0.0;     // each blob independently missed, [0, 1]
    double proximity_noise = 0.0;             // relative std-dev of raw IR readings (0.1 = 10 %), >= 0
    double accelerometer_noise_deg = 0.0;     // std-dev of the tilt error of the gravity reading, >= 0
    double gripper_failure_probability = 0.0; // a close that would grip closes empty instead, [0, 1]
    int frozen_robot = -1;                    // index of a robot whose tracks and turret never move; -1 = none
};

// The s-bot's body and devices as the mock models them.
struct SbotParams {
    double radius = 0.058;  // m, turret ring: diameter 116 mm (docs/sbot.md)
    // m/s, per track. Modelling choice: the real s-bot's top speed is of this order (lead's note);
    // commands beyond it are saturated like a motor controller does.
    double max_track_speed = 0.15;
    // m, distance between the two tracks' lines of contact. Modelling choice: a little less than
    // the diameter, as the treels sit under the turret.
    double track_separation = 0.08;
    // rad/s, saturation of the turret/tracks rotation actuator. Modelling choice (half a turn in
    // about 2 s).
    double max_turret_rotation_speed = 1.6;
    // deg. Uphill speed rule (modelling choice): on an uphill grade of pitch p along the direction
    // of travel the achievable track speed is scaled by f = max(0, 1 - sin(p) / sin(stall_angle_deg));
    // downhill and cross-slope travel are not slowed. 60 deg gives 80 % of the speed at 10 deg
    // and 42 % at 30 deg. A lone s-bot's tracks cannot slip sideways, so its whole speed is scaled.
    // In a swarm-bot each member's demand loses the same (1 - f) share of its uphill component
    // only (swarmbot.hpp, fit_twist): what slows it is gravity, which acts along the slope, so a
    // line lying along the slope direction is slowed without being turned (scaling the whole
    // demand along the tracks put a moment on it that gravity does not: with that rule, lines of
    // 3 that connected coordination had aligned within 20 deg with a 30 deg hill at angle 60
    // turned a further 10-30 deg while climbing, some past the 48 deg that topples them).
    double stall_angle_deg = 60.0;
    // m, height of the centre of mass used by the quasi-static toppling rule (toppling.hpp):
    // a body topples when com_height * tan(inclination) > extent, the distance from its centre
    // of mass to the downhill edge of its support along the slope direction (support_radius for
    // a lone s-bot; end-member offset * |cos phi| + support_radius for a line).
    // The four required behaviours bound it (r = 0.058, line spacing s = 2r + grip_gap = 0.12):
    //   lone crosses 10 deg:            h <= r / tan 10            = 0.329
    //   lone topples on 30 deg:         h >  r / tan 30            = 0.100
    //   line of 3 at phi <= 20 crosses: h <= (s cos 20 + r)/tan 30 = 0.296
    //   line of 3 at phi > 60 topples:  h >  (s cos 60 + r)/tan 30 = 0.204
    // so h is in (0.204, 0.296]; middle 0.25. We take 0.24, slightly below the middle, so that
    // the lone tipping angle atan(r / h) = 13.6 deg stays more than 3 deg above 10 deg. With it a
    // line of 3 on 30 deg tips once phi exceeds 47.8 deg. (Modelling choice: the real s-bot's
    // COM is lower, but its tracks' footprint is also narrower than the ring; the rule only needs
    // the ratio.)
    double com_height = 0.24;
    // m, half-extent of a lone s-bot's support in every direction (modelling choice: its ring).
    double support_radius = 0.058;
    // m, how far beyond the ring the jaws reach: another ring whose gap to ours is at most this
    // is "between the jaws". Modelling choice: covers the seed's Aggregate -> Self Assemble hand
    // over (a red LED within 8 cm of the observer's centre is a ring gap of about 2.2 cm).
    double gripper_reach = 0.03;
    // deg, the other robot's centre must lie within this of the gripper axis. Modelling choice.
    double gripper_tolerance_deg = 20.0;
    // m, ring-to-ring gap a forced connection (World::connect(..., force)) leaves. Modelling choice.
    double grip_gap = 0.004;
    double aperture_open = 1.0;     // rad (docs/sbot.md); each aperture in [0, 1] rad
    double aperture_closed = 0.0;   // rad, closed on nothing (docs/sbot.md)
    double aperture_gripped = 0.30; // rad, closed on a ring (docs/sbot.md)
    // rad/s, how fast the jaws close and open (gripper.hpp). Modelling choice: a close or an
    // open completes within one 100 ms step; the s-bot's jaws are very likely slower, but we
    // have no figure (docs/calibration.md: what slower jaws do).
    double gripper_jaw_speed = 10.0;
    // Share of its commanded track speed that an s-bot's tracks achieve while it belongs to a
    // swarm-bot (swarmbot.hpp, track_drive), in (0, 1]. Calibrated, not measured: the kinematic
    // mock has no forces, and connected s-bots load each other's motors through the gripper
    // joint; the study's flat-ground finding on preemptive self-assembly bounds it
    // (docs/calibration.md gives the bound, the sweep and the choice).
    double connected_drive_efficiency = 0.9;
    double camera_range = 0.5;      // m, observer centre to LED (docs/sbot.md: about 50 cm)
    // Modelling choice: LEDs on the far side of another robot's own ring are seen too (the spec
    // asks for every lit LED group within range; only other bodies occlude). true hides them.
    bool camera_self_occlusion = false;
    // deg, half-angle of each IR sensor's cone. Modelling choice: half the 24 deg spacing, so the
    // 15 cones tile the circle.
    double proximity_half_angle_deg = 12.0;
};

// What a camera sees of the other robots' LEDs within a tick (docs/mock.md).
//   same_tick:     the LEDs as last written: robot j, read after robot i < j wrote this tick,
//                  sees i's new LEDs and the LEDs of robots i > j from the previous tick (the
//                  result depends on the order robots are read in; results of earlier versions).
//   previous_tick: the LEDs as of the last World::step() for every robot, whatever the order
//                  (a real camera's frame latency gives the same); sensing then writes nothing
//                  that sensing reads, so robots can be sensed in parallel (World::set_threads).
enum class SensingModel : std::uint8_t { same_tick, previous_tick };

struct SimParams {
    int substeps = 2;              // motion + collision substeps per 100 ms control period
    // Upper bound on projection passes per substep (collisions.hpp); passes stop as soon as no
    // pair overlaps by more than collision_tolerance, so the bound only matters in pile-ups.
    int collision_iterations = 50;
    double collision_tolerance = 1e-4;  // m
    // Modelling choice: same_tick keeps every earlier result; previous_tick is needed for threads.
    SensingModel sensing = SensingModel::same_tick;
};

struct WorldParams {
    // Arena: walls at x = 0, x = arena_length, y = 0, y = arena_width (modelling choice: about
    // 3 m x 2 m so an experiment runs fast).
    double arena_length = 3.0;
    double arena_width = 2.0;
    // Start zone near the x = 0 end; 0.5 m x 0.8 m holds 15 robots on the placement lattice.
    Zone start_zone{{0.35, 1.0}, 0.5, 0.8};
    // The target light, near the far end on the arena's centre line. Must be inside the arena.
    Point light{2.9, 1.0};
    double target_zone_radius = 0.3;  // m, around the light (lead's suggestion)
    HillParams hill{};
    SbotParams sbot{};
    SimParams sim{};
    FaultParams faults{};
    std::size_t robots = 4;
    std::uint64_t seed = 1;
    // true: robots start at random, non-overlapping slots of the start zone with random
    // headings. false: robots are parked on a lattice over the whole arena, heading +x, in
    // index order (for tests that then call set_pose); no start-zone capacity limit applies.
    bool place_robots = true;
    // m, free space around each robot on the placement lattice (pitch = 2 radius + clearance).
    // Modelling choice; part of the slack is used for random jitter.
    double placement_clearance = 0.04;
};

// Resource limits (modelling choices that keep a World's memory bounded).
inline constexpr double max_arena_side = 1000.0;     // m
inline constexpr double max_arena_area = 100000.0;   // m^2
inline constexpr std::size_t max_robots = 100000;

}  // namespace swarmbot::mock

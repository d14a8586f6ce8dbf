// SPDX-License-Identifier: MIT
#pragma once
// Every tunable value of the controller, in one place. Where each value comes from (the seed's
// text, an s-bot figure, a choice of ours, or a calibration with its command) is listed in the
// parameter table (parameter_table.hpp, docs/parameters.md); the comments here say what it is.

#include <cmath>

#include "swarmbot/angles.hpp"
#include "swarmbot/refinements.hpp"
#include "swarmbot/units.hpp"

namespace swarmbot {

struct Parameters {
    // ---- refinements (refinements.hpp): which of ours the refined family runs ----
    Refinements refinements = Refinements::all();

    // ---- timing ----
    float control_period = static_cast<float>(swarmbot::control_period);  // s; the s-bot's 10 Hz control step

    // ---- motion ----
    float max_track_speed = 0.15f;                    // m/s
    float turn_gain = 1.5f;                           // track-speed difference per rad of bearing error (fraction of speed)
    float turn_in_place_bearing = deg_to_rad(60.0f);  // beyond this error an s-bot turns on the spot
    float turret_gain = 3.0f;                         // rad/s of turret rotation per rad of error
    float max_turret_speed = 1.5f;                    // rad/s
    float connected_start_hold = 2.1f;                // s; connected_start_hold: track turn before driving (half a turn)
    float connected_new_motion_jump = deg_to_rad(30.0f);  // connected_start_hold: goal change per tick that starts a new motion
    int alone_confirm_ticks = 10;  // lone_steering, lone_seed_rejoins: ticks with nothing on the ring that make an s-bot alone
    // Independent Phototaxis: speed = max * max(min_speed_fraction, 1 - speed_reduction_per_degree * inclination in deg).
    float speed_reduction_per_degree = 0.05f;
    float min_speed_fraction = 0.3f;

    // ---- perception ----
    float close_distance = 0.08f;              // m; "within 8cm of a red object" (camera distance to the LED)
    float front_sector = deg_to_rad(90.0f);    // front-left = (0, +sector], front-right = [-sector, 0)
    float neighbour_range = 0.20f;             // m; LEDs this near belong to s-bots of the same swarm-bot
    float axis_led_range = 0.32f;              // m; LEDs used for the swarm-bot's axis (all of a chain of three)
    float attached_led_range = 0.095f;         // m; an LED this near sits on a ring touching ours
    float held_ring_sector = deg_to_rad(50.0f);  // while gripping, the held ring's LEDs lie within this of the gripper axis
    int grip_signal_ticks = 5;                 // linear_invitation: ticks a new gripper shows red at its gripper
    float same_ring_separation = deg_to_rad(60.0f);  // attached LEDs this close in bearing are one s-bot's
    float second_grip_separation = deg_to_rad(90.0f);  // branch_release: a second grip signal this far round is a second gripper
    int release_signal_ticks = 10;             // branch_release: ticks the held s-bot asks a second gripper to let go
    float gripped_led_range = 0.16f;           // m; the gripped s-bot's LEDs are nearer than this...
    float gripped_led_sector = deg_to_rad(75.0f);  // ...and within this bearing of the gripper
    float shared_ring_sector = deg_to_rad(45.0f);  // branch_release: another gripper's signal lies within this of our gripper axis
    float topple_danger_inclination = deg_to_rad(11.0f);  // danger of toppling for an s-bot on its own
    float hill_detection_inclination = deg_to_rad(6.0f);  // a hill is detected beyond this (connected coordination)
    int hill_confirm_ticks = 2;                // hill_confirmation: ticks running that confirm a hill
    float hill_noise_multiple = 2.5f;          // noise_aware_hill: a hill reading stands this many noise deviations clear
    float noise_estimate_rate = 0.02f;         // noise_aware_*: weight of each step in the noise estimate
    float danger_noise_multiple = 4.0f;        // noise_aware_danger: threshold this many deviations of the mean above flat
    float danger_hold_margin = 2.0f;           // noise_aware_danger: hold still within this many deviations below it
    float hill_decision_margin = 2.0f;         // hill_decision_margin: standard errors clear of the tolerance
    int hill_measure_max_ticks = 20;           // hill_decision_margin: longest measurement
    int obstacle_threshold_raw = 150;          // proximity raw value over which an obstacle is seen (about 3 cm)
    float path_half_width = deg_to_rad(50.0f);  // sensors within this of the motion direction look "ahead"
    float stale_after = 0.35f;                 // s; older device data puts the controller in its safe stop

    // ---- Anti Phototaxis: "a set time-period at a reduced speed" ----
    float anti_phototaxis_duration = 6.0f;  // s
    float anti_phototaxis_speed_fraction = 0.6f;
    float careful_turn_bearing = deg_to_rad(20.0f);  // downhill_retreat: on a slope, turn on the spot until this close

    // ---- Aggregate ----
    float seed_probability = 0.04f;             // per time step, green close and no red seen
    float random_walk_turn_probability = 0.1f;  // per tick, start a new random heading change
    float approach_speed_fraction = 0.7f;

    // ---- Assembly Seed ----
    float seed_timeout = 3.0f;            // s; red seen within it -> Aggregate, else -> Wait
    float competing_seed_window = 0.3f;   // s; competing_seed_window: only red this soon is a competing seed

    // ---- Self Assemble ----
    float grasp_max_distance = 0.09f;             // m; grasping requirements: red LED this near in front...
    float grasp_max_bearing = deg_to_rad(35.0f);  // ...within this of the gripper axis
    float gripper_empty_aperture = 0.15f;         // rad; jaws closed past this hold nothing
    float gripper_close_timeout = 3.0f;           // s; a close that neither grips nor empties by then is given up
    float gripper_ready_aperture = 0.9f;          // rad; jaws open at least this far before the next close
    int grasp_lapse_ticks = 2;                    // grasp_lapse: ticks without the requirements that open closing jaws
    int branch_memory_ticks = 5;                  // branch_avoidance: no grip this soon after red touched the side
    float self_assemble_speed_fraction = 0.5f;    // perceptron outputs are scaled by this times max speed
    float self_assemble_give_up_time = 120.0f;    // s; self_assemble_give_up
    float self_assemble_stuck_time = 5.0f;        // s; self_assemble_unstick: pressing this long without a grip...
    float self_assemble_back_off_time = 1.0f;     // s; ...backs off this long...
    float self_assemble_turn_time = 1.5f;         // s; ...and turns on the spot this long

    // ---- Connected coordination ----
    float orientation_tolerance = deg_to_rad(20.0f);  // perpendicular to the hill within this
    float rotate_stop_tolerance = deg_to_rad(5.0f);   // rotate_past_tolerance: the lead's Rotate stops this close
    float lead_advance_delay = 0.8f;                  // s; lead_advance_delay
    float lead_retreat_duration = 6.0f;               // s; the lead's Anti Phototaxis timeout
    float rotate_speed_fraction = 0.5f;
    int advance_confirm_ticks = 3;                    // advance_confirmation: ticks of "only red in front"
    float signal_timeout = 60.0f;                     // s; signal_timeout: longest wait for a lead's signal
    float lonely_aggregate_time = 30.0f;              // s; lonely_seed: Aggregate without red or green this long
    float blocked_approach_time = 5.0f;               // s; blocked_approach: red approached into an obstacle this long
};

// A duration in control ticks (rounded to the nearest tick).
inline int ticks_of(float seconds, const Parameters& prm) { return static_cast<int>(std::lround(seconds / prm.control_period)); }

}  // namespace swarmbot

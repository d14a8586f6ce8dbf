// SPDX-License-Identifier: MIT
#pragma once
// The controller's parameter table: every field of Parameters (but the refinement switches,
// refinements.hpp) with its unit, range, source and meaning. docs/parameters.md is generated from
// it (and the mock's table); programs' --set NAME=VALUE and --params FILE read it.

#include <cstddef>

#include "swarmbot/parameter_info.hpp"
#include "swarmbot/parameters.hpp"

namespace swarmbot {

namespace detail {
using Row = ParameterRow<Parameters>;
constexpr ParameterRange positive(double max) { return {0.0, max, true, false}; }
constexpr ParameterRange closed(double min, double max) { return {min, max, false, false}; }
constexpr ParameterRange fraction() { return {0.0, 1.0, true, false}; }
constexpr ParameterRange probability() { return {0.0, 1.0, false, false}; }

template <auto M>
constexpr Row real(const char* name, const char* unit, ParameterRange r, ParameterSource s, const char* origin,
                   const char* meaning) {
    return {name, unit, r, false, s, origin, meaning, &parameter_access::get<M, Parameters>,
            &parameter_access::set<M, Parameters>};
}
template <auto M>
constexpr Row degrees(const char* name, ParameterRange r, ParameterSource s, const char* origin, const char* meaning) {
    return {name, "deg", r, false, s, origin, meaning, &parameter_access::get_degrees<M, Parameters>,
            &parameter_access::set_degrees<M, Parameters>};
}
template <auto M>
constexpr Row integer(const char* name, const char* unit, ParameterRange r, ParameterSource s, const char* origin,
                      const char* meaning) {
    return {name, unit, r, true, s, origin, meaning, &parameter_access::get<M, Parameters>,
            &parameter_access::set<M, Parameters>};
}

constexpr ParameterSource seed = ParameterSource::seed;
constexpr ParameterSource sbot = ParameterSource::sbot;
constexpr ParameterSource choice = ParameterSource::choice;
constexpr ParameterSource calibrated = ParameterSource::calibrated;
using P = Parameters;
}  // namespace detail

inline constexpr detail::Row controller_parameters[] = {
    // ---- timing and motion ----
    detail::real<&detail::P::control_period>("control_period", "s", detail::closed(control_period, control_period),
        detail::sbot,
        "the s-bot's 10 Hz control step (docs/sbot.md); fixed: the mock and the boards step at it", "control step"),
    detail::real<&detail::P::max_track_speed>("max_track_speed", "m/s", detail::positive(1.0), detail::choice,
        "of the order of the s-bot's top speed; equal to the mock's sbot.max_track_speed", "highest track speed commanded"),
    detail::real<&detail::P::turn_gain>("turn_gain", "", detail::positive(100.0), detail::choice,
        "a proportional steering gain that turns within a few ticks", "track-speed difference per rad of bearing error, as a fraction of the speed"),
    detail::degrees<&detail::P::turn_in_place_bearing>("turn_in_place_bearing", detail::closed(0.0, 180.0), detail::choice,
        "beyond this error an arc would drive away from the goal", "bearing error beyond which an s-bot turns on the spot"),
    detail::real<&detail::P::turret_gain>("turret_gain", "1/s", detail::positive(100.0), detail::choice,
        "settles the track-turret joint within about half a second", "turret rotation speed per rad of error"),
    detail::real<&detail::P::max_turret_speed>("max_turret_speed", "rad/s", detail::positive(100.0), detail::choice,
        "just below the mock's actuator saturation (sbot.max_turret_rotation_speed)", "highest turret rotation speed commanded"),
    detail::real<&detail::P::connected_start_hold>("connected_start_hold", "s", detail::closed(0.0, 60.0), detail::choice,
        "half a turn at max_turret_speed: pi / 1.5 rad/s", "connected_start_hold: track turn before a swarm-bot member drives"),
    detail::degrees<&detail::P::connected_new_motion_jump>("connected_new_motion_jump", detail::closed(0.0, 180.0), detail::choice,
        "larger than a tick's drift of the light's bearing while driving", "connected_start_hold: goal change per tick that starts a new motion"),
    detail::integer<&detail::P::alone_confirm_ticks>("alone_confirm_ticks", "ticks", detail::closed(1, 1000), detail::calibrated,
        "hill_crossing sweep alone_confirm_ticks=1,5,10,20 --strategy basic --hill-slope 30 --hill-angle 60 --set faults.camera_miss_probability=0.3",
        "lone_steering, lone_seed_rejoins: ticks with nothing on its ring that make an s-bot alone"),
    detail::real<&detail::P::speed_reduction_per_degree>("speed_reduction_per_degree", "1/deg", detail::closed(0.0, 1.0), detail::calibrated,
        "hill_crossing sweep speed_reduction_per_degree=0.02,0.05 --strategy coordination --hill-slope 30 --hill-angle 60 --set faults.camera_miss_probability=0.1 --set faults.accelerometer_noise_deg=2",
        "Independent Phototaxis's speed: max * (1 - this * inclination in deg), the seed's linear reduction"),
    detail::real<&detail::P::min_speed_fraction>("min_speed_fraction", "", detail::closed(0.0, 1.0), detail::choice,
        "keeps a steep but passable slope climbable", "lowest fraction of max_track_speed the inclination leaves"),
    // ---- perception ----
    detail::real<&detail::P::close_distance>("close_distance", "m", detail::positive(0.5), detail::seed,
        "Aggregate: 'within 8cm of a red object'", "red or green this near is close (camera distance to the LED)"),
    detail::degrees<&detail::P::front_sector>("front_sector", detail::closed(0.0, 180.0), detail::choice,
        "front-left and front-right as the two front quadrants", "half-width of front-left (0, +x] and front-right [-x, 0)"),
    detail::real<&detail::P::neighbour_range>("neighbour_range", "m", detail::positive(0.5), detail::choice,
        "a little over the 0.12 m between the centres of gripped neighbours, with their ring", "LEDs this near belong to s-bots of the same swarm-bot"),
    detail::real<&detail::P::axis_led_range>("axis_led_range", "m", detail::positive(0.5), detail::calibrated,
        "hill_crossing sweep axis_led_range=0.20,0.26,0.32,0.40 --strategy coordination --hill-slope 30 --hill-angle 60",
        "LEDs this near give the swarm-bot's axis ('the positions of nearby LEDs')"),
    detail::real<&detail::P::attached_led_range>("attached_led_range", "m", detail::positive(0.5), detail::choice,
        "one ring radius (58 mm) plus the mock's gripper reach (30 mm) and a margin", "an LED this near sits on a ring touching ours"),
    detail::degrees<&detail::P::held_ring_sector>("held_ring_sector", detail::closed(0.0, 180.0), detail::choice,
        "a touching ring subtends about 28 deg each side, the grip tolerates 20 deg off axis", "while gripping, the held ring's LEDs lie within this of the gripper axis"),
    detail::integer<&detail::P::grip_signal_ticks>("grip_signal_ticks", "ticks", detail::closed(0, 1000), detail::choice,
        "long enough for the held s-bot to see the signal through one missed frame", "linear_invitation: ticks a new gripper shows red at its gripper"),
    detail::degrees<&detail::P::same_ring_separation>("same_ring_separation", detail::closed(0.0, 180.0), detail::choice,
        "a touching ring subtends about 29 deg each side", "attached LEDs this close in bearing are one s-bot's"),
    detail::degrees<&detail::P::second_grip_separation>("second_grip_separation", detail::closed(0.0, 180.0), detail::choice,
        "two rings touching ours cannot be nearer than about 60 deg round", "branch_release: a second grip signal this far round is a second gripper"),
    detail::integer<&detail::P::release_signal_ticks>("release_signal_ticks", "ticks", detail::closed(0, 1000), detail::choice,
        "two grip-signal periods", "branch_release: ticks the held s-bot asks a second gripper to let go"),
    detail::real<&detail::P::gripped_led_range>("gripped_led_range", "m", detail::positive(0.5), detail::choice,
        "the gripped s-bot's ring (centre 0.12 m away) and its far LEDs", "the gripped s-bot's LEDs are nearer than this..."),
    detail::degrees<&detail::P::gripped_led_sector>("gripped_led_sector", detail::closed(0.0, 180.0), detail::choice,
        "the held ring seen from the gripper, with the grip's tolerance", "...and within this bearing of the gripper"),
    detail::degrees<&detail::P::shared_ring_sector>("shared_ring_sector", detail::closed(0.0, 180.0), detail::choice,
        "another gripper's signal lies 20-45 deg off our axis, its rear LEDs 50 deg or more (measured in the mock)",
        "branch_release: a red LED this near our gripper axis on the held ring is another gripper's signal"),
    detail::degrees<&detail::P::topple_danger_inclination>("topple_danger_inclination", detail::closed(0.0, 90.0), detail::calibrated,
        "hill_crossing sweep topple_danger_inclination=10,10.5,11,12 --strategy basic",
        "danger of toppling for an s-bot on its own (between the 10 deg it crosses and the mock's 13.6 deg tipping angle)"),
    detail::degrees<&detail::P::hill_detection_inclination>("hill_detection_inclination", detail::closed(0.0, 90.0), detail::choice,
        "well above flat ground's noise, well below a swarm-bot's tipping angle", "a hill is detected beyond this inclination (Responsive Phototaxis)"),
    detail::integer<&detail::P::hill_confirm_ticks>("hill_confirm_ticks", "ticks", detail::closed(1, 1000), detail::choice,
        "the fewest that tell a hill from one noisy reading", "hill_confirmation: ticks running that confirm a hill"),
    detail::real<&detail::P::hill_noise_multiple>("hill_noise_multiple", "", detail::closed(0.0, 100.0), detail::calibrated,
        "hill_crossing sweep hill_noise_multiple=2,2.5,3,3.5 --strategy coordination --hill-slope 30 --hill-angle 60 --set faults.accelerometer_noise_deg=5",
        "noise_aware_hill: a hill reading stands this many estimated noise deviations clear"),
    detail::real<&detail::P::noise_estimate_rate>("noise_estimate_rate", "", detail::fraction(), detail::choice,
        "averages over about 50 ticks (5 s), longer than a hill's climb", "noise_aware_*: weight of each step in the noise estimate"),
    detail::real<&detail::P::danger_noise_multiple>("danger_noise_multiple", "", detail::closed(0.0, 100.0), detail::choice,
        "flat ground passes 4 deviations of the mean on 3.4e-4 of ticks", "noise_aware_danger: the danger threshold lies this many deviations of the mean above flat"),
    detail::real<&detail::P::danger_hold_margin>("danger_hold_margin", "", detail::closed(0.0, 100.0), detail::choice,
        "a tilt at the threshold reads clear on 2.3% of ticks", "noise_aware_danger: hold still within this many deviations below the threshold"),
    detail::real<&detail::P::hill_decision_margin>("hill_decision_margin", "", detail::closed(0.0, 100.0), detail::choice,
        "two standard errors: a wrong verdict on about one hill in forty", "hill_decision_margin: standard errors clear of the tolerance before judging"),
    detail::integer<&detail::P::hill_measure_max_ticks>("hill_measure_max_ticks", "ticks", detail::closed(1, 100000), detail::choice,
        "2 s: the swarm-bot climbs a few cm meanwhile", "hill_decision_margin: longest measurement before a verdict"),
    detail::integer<&detail::P::obstacle_threshold_raw>("obstacle_threshold_raw", "raw", detail::closed(0, 8191), detail::choice,
        "about 3 cm on the IR calibration curve (docs/sbot.md)", "proximity reading over which an obstacle is seen"),
    detail::degrees<&detail::P::path_half_width>("path_half_width", detail::closed(0.0, 180.0), detail::choice,
        "the sensors that face the body's width in the direction of motion", "sensors within this of the motion direction look ahead"),
    detail::real<&detail::P::stale_after>("stale_after", "s", detail::positive(60.0), detail::choice,
        "three missed 100 ms frames and a half", "older device data puts the controller in Safe Stop"),
    // ---- Anti Phototaxis ----
    detail::real<&detail::P::anti_phototaxis_duration>("anti_phototaxis_duration", "s", detail::closed(0.0, 3600.0), detail::choice,
        "the seed leaves it open ('chosen by trial and error'): about 0.5 m of retreat", "Anti Phototaxis lasts this long"),
    detail::real<&detail::P::anti_phototaxis_speed_fraction>("anti_phototaxis_speed_fraction", "", detail::fraction(), detail::choice,
        "the seed's 'reduced speed', value open", "Anti Phototaxis speed as a fraction of max_track_speed"),
    detail::degrees<&detail::P::careful_turn_bearing>("careful_turn_bearing", detail::closed(0.0, 180.0), detail::choice,
        "an arc of less than 20 deg off downhill climbs little", "downhill_retreat: on a slope, turn on the spot until this close to downhill"),
    // ---- Aggregate ----
    detail::real<&detail::P::seed_probability>("seed_probability", "", detail::probability(), detail::seed,
        "Aggregate: 'a 0.04 probability to trigger state Assembly Seed (reapplied at each timestep)'", "chance per tick, green close and no red, of becoming the seed"),
    detail::real<&detail::P::random_walk_turn_probability>("random_walk_turn_probability", "", detail::probability(), detail::choice,
        "a new heading change about once a second", "random walk: chance per tick of a new turn rate"),
    detail::real<&detail::P::approach_speed_fraction>("approach_speed_fraction", "", detail::fraction(), detail::choice,
        "slow enough to stop within a tick at close_distance", "Aggregate's approach speed as a fraction of max_track_speed"),
    // ---- Assembly Seed ----
    detail::real<&detail::P::seed_timeout>("seed_timeout", "s", detail::positive(3600.0), detail::seed,
        "Assembly Seed: 'if a red object is detected within 3 s of state initiation'", "the seed's timeout"),
    detail::real<&detail::P::competing_seed_window>("competing_seed_window", "s", detail::closed(0.0, 3600.0), detail::choice,
        "two seeds see each other after 0.1 s; the fastest grip shows red after 0.4 s", "competing_seed_window: only red seen this soon is another seed"),
    // ---- Self Assemble ----
    detail::real<&detail::P::grasp_max_distance>("grasp_max_distance", "m", detail::positive(0.5), detail::choice,
        "the seed's 8 cm plus the gripper's reach margin", "grasping requirements: a red LED this near in front..."),
    detail::degrees<&detail::P::grasp_max_bearing>("grasp_max_bearing", detail::closed(0.0, 180.0), detail::choice,
        "the ring's LEDs within the jaws' reach", "...within this of the gripper axis"),
    detail::real<&detail::P::gripper_empty_aperture>("gripper_empty_aperture", "rad", detail::closed(0.0, 1.0), detail::choice,
        "half way between closed (0) and closed on a ring (0.30, docs/sbot.md)", "jaws closed past this hold nothing"),
    detail::real<&detail::P::gripper_close_timeout>("gripper_close_timeout", "s", detail::positive(3600.0), detail::choice,
        "several times a close's duration", "a close that neither grips nor empties by then is given up"),
    detail::real<&detail::P::gripper_ready_aperture>("gripper_ready_aperture", "rad", detail::closed(0.0, 1.0), detail::choice,
        "nearly open (1.0, docs/sbot.md)", "the jaws open at least this far before the next close"),
    detail::integer<&detail::P::grasp_lapse_ticks>("grasp_lapse_ticks", "ticks", detail::closed(1, 1000), detail::choice,
        "one missed camera frame does not count", "grasp_lapse: ticks without the grasping requirements that open closing jaws"),
    detail::integer<&detail::P::branch_memory_ticks>("branch_memory_ticks", "ticks", detail::closed(0, 1000), detail::choice,
        "half a second", "branch_avoidance: no grip this soon after red touched the side"),
    detail::real<&detail::P::self_assemble_speed_fraction>("self_assemble_speed_fraction", "", detail::fraction(), detail::choice,
        "the speed the perceptron was evolved at", "perceptron outputs are scaled by this times max_track_speed"),
    detail::real<&detail::P::self_assemble_give_up_time>("self_assemble_give_up_time", "s", detail::positive(1e6), detail::calibrated,
        "hill_crossing sweep self_assemble_give_up_time=45,60,120,1000000 --strategy coordination --hill-slope 30",
        "self_assemble_give_up: Self Assemble gives up after this long"),
    detail::real<&detail::P::self_assemble_stuck_time>("self_assemble_stuck_time", "s", detail::positive(3600.0), detail::calibrated,
        "hill_crossing sweep self_assemble_stuck_time=3,4,5,8 --strategy coordination --hill-slope 30 --hill-angle 60",
        "self_assemble_unstick: pressing forward this long without a grip..."),
    detail::real<&detail::P::self_assemble_back_off_time>("self_assemble_back_off_time", "s", detail::closed(0.0, 3600.0), detail::choice,
        "about 4 cm back at the Self Assemble speed", "...backs off this long..."),
    detail::real<&detail::P::self_assemble_turn_time>("self_assemble_turn_time", "s", detail::closed(0.0, 3600.0), detail::choice,
        "about 160 deg at the Self Assemble speed", "...and turns on the spot this long"),
    // ---- Connected coordination ----
    detail::degrees<&detail::P::orientation_tolerance>("orientation_tolerance", detail::closed(0.0, 90.0), detail::seed,
        "Responsive Phototaxis: 'perpendicular with a tolerance of 20 deg'", "the swarm-bot meets the hill appropriately within this"),
    detail::degrees<&detail::P::rotate_stop_tolerance>("rotate_stop_tolerance", detail::closed(0.0, 90.0), detail::calibrated,
        "hill_crossing sweep rotate_stop_tolerance=3,5,7,10,20 --strategy coordination --hill-slope 30 --hill-angle 45",
        "rotate_past_tolerance: the lead's Rotate stops this close to the remembered hill"),
    detail::real<&detail::P::lead_advance_delay>("lead_advance_delay", "s", detail::closed(0.0, 3600.0), detail::calibrated,
        "hill_crossing sweep lead_advance_delay=0,0.4,0.8,1.2 --strategy coordination --hill-slope 30 --hill-angle 80",
        "lead_advance_delay: leaving Rotate the lead waits this long after its start hold"),
    detail::real<&detail::P::lead_retreat_duration>("lead_retreat_duration", "s", detail::closed(0.0, 3600.0), detail::choice,
        "as anti_phototaxis_duration: the seed's 'given length of time', value open", "the lead's Anti Phototaxis timeout"),
    detail::real<&detail::P::rotate_speed_fraction>("rotate_speed_fraction", "", detail::fraction(), detail::choice,
        "a chain of three turns at a few deg/s", "Rotate's speed as a fraction of max_track_speed"),
    detail::integer<&detail::P::advance_confirm_ticks>("advance_confirm_ticks", "ticks", detail::closed(1, 1000), detail::choice,
        "all of the lead's two or three green LEDs missed on two ticks running is rare", "advance_confirmation: ticks of 'only red in front' before advancing"),
    detail::real<&detail::P::signal_timeout>("signal_timeout", "s", detail::closed(0.0, 3600.0), detail::choice,
        "ten lead retreats; a lead's Rotate of a chain of ten through 180 deg takes about 40 s",
        "signal_timeout: a follower's Anti Phototaxis or Rotate, or a lead's Rotate, ends after this long"),
    detail::real<&detail::P::lonely_aggregate_time>("lonely_aggregate_time", "s", detail::closed(0.0, 3600.0), detail::choice,
        "a random walk covers the default arena's start half in about this long",
        "lonely_seed: Aggregate with neither red nor green seen this long becomes a seed"),
    detail::real<&detail::P::blocked_approach_time>("blocked_approach_time", "s", detail::closed(0.0, 3600.0), detail::choice,
        "as self_assemble_stuck_time", "blocked_approach: approaching red into an obstacle this long goes on to Self Assemble"),
};
inline constexpr std::size_t controller_parameter_count = sizeof controller_parameters / sizeof controller_parameters[0];

// Every value of `p` within its row's range: nullptr, or the first row that is not.
inline const ParameterRow<Parameters>* invalid_parameter(const Parameters& p) {
    for (const auto& row : controller_parameters) {
        const double v = row.get(p);
        if (!row.range.contains(v)) return &row;
    }
    return nullptr;
}

}  // namespace swarmbot

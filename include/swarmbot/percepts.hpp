// SPDX-License-Identifier: MIT
#pragma once
// What the controller's states reason about: the SensorSnapshot digested into the terms of
// the study's controller text (red close/far, danger of toppling, obstacle, ...).

#include <array>
#include <cstddef>

#include <cmath>

#include "swarmbot/angles.hpp"
#include "swarmbot/hal.hpp"

namespace swarmbot {

// The closest object of one colour, and where that colour appears in front.
struct ColourPercept {
    bool seen = false;
    float bearing = 0.0f;   // rad, turret frame, of the closest blob of this colour
    float distance = 0.0f;  // m, to the closest blob
    bool close = false;     // distance < Parameters::close_distance
    bool front_left = false;   // a blob of this colour in (0, front_sector]
    bool front_right = false;  // a blob of this colour in [-front_sector, 0)
    float front_left_closeness = 0.0f;   // 1 - d / camera range of the nearest front-left blob, 0 if none
    float front_right_closeness = 0.0f;
    // The same, restricted to the LEDs of the s-bot this one grips (see Parameters::gripped_led_*).
    bool gripped_left = false;
    bool gripped_right = false;
    bool gripped_seen = false;

    bool far() const { return seen && !close; }
};

struct Percepts {
    ColourPercept red{}, green{}, blue{};

    bool light_visible = false;
    float light_bearing = 0.0f;  // rad, turret frame

    float inclination = 0.0f;      // rad, tilt of the s-bot from horizontal
    float uphill_bearing = 0.0f;   // rad, turret frame, direction of steepest ascent (valid when inclination > 0)
    bool topple_danger = false;    // inclination > Parameters::topple_danger_inclination
    bool hill_detected = false;    // inclination > Parameters::hill_detection_inclination

    std::array<float, proximity_sensor_count> proximity{};  // normalised 0..1 (raw / 8191)
    std::array<bool, proximity_sensor_count> proximity_over{};  // raw > obstacle threshold
    bool obstacle = false;           // any proximity reading above the threshold
    float obstacle_bearing = 0.0f;   // rad, turret frame, reading-weighted direction of obstacles

    // Swarm-bot axis as seen from this s-bot: direction (turret frame) of the centroid of the
    // LEDs within Parameters::axis_led_range, i.e. along the rest of a linear swarm-bot.
    bool neighbours_seen = false;
    float neighbour_bearing = 0.0f;

    // The nearest LED of any colour within Parameters::grasp_max_bearing of the gripper axis:
    // what the gripper would close on.
    Colour front_colour = Colour::off;  // off when none
    // Red LEDs within Parameters::attached_led_range of this s-bot's centre, not on the ring it
    // holds (Parameters::held_ring_sector): assembled s-bots touching its ring, i.e. (in Wait or
    // Assembly Seed) ones that have gripped it. Their bearings (turret frame), nearest first, one
    // per ring: a second entry is a second s-bot gripping this one (a branch; linear morphology
    // repairs it, behaviours.hpp).
    static constexpr std::size_t attached_capacity = 4;
    std::array<float, attached_capacity> attached_bearings{};
    std::size_t attached_count = 0;
    bool red_attached() const { return attached_count > 0; }
    // The same for green LEDs: s-bots gripping this one that retreat (connected coordination's
    // Anti Phototaxis), one bearing per ring.
    std::array<float, attached_capacity> green_attached_bearings{};
    std::size_t green_attached_count = 0;
    // A red LED within Parameters::attached_led_range beyond held_ring_sector of the gripper
    // axis: an assembled s-bot touching this one's side (Self Assemble, linear morphology).
    bool red_beside = false;
    // While gripping: the colour of the nearest lit LED on the ring this s-bot holds (within
    // Parameters::held_ring_sector and attached_led_range), i.e. the held s-bot's LED facing
    // this one; off when none is lit.
    Colour held_ring_colour = Colour::off;
    // While gripping: exactly one red LED where the held s-bot's LEDs are seen (gripped_led_*),
    // on the left of the gripper axis. Once the held s-bot has gone dark (another s-bot gripped
    // it), that is the grip signal of a second s-bot gripping it beside this one.
    bool gripped_ring_shared_left = false;
    float front_distance = 0.0f;

    GripperReading gripper{};
    float turret_angle = 0.0f;  // rad, tracks relative to turret

    // True when a sensor within `half_width` of `bearing` reads over the obstacle threshold.
    bool obstacle_towards(float bearing, float half_width) const {
        for (std::size_t i = 0; i < proximity_sensor_count; ++i) {
            if (proximity_over[i] && std::fabs(wrap_angle(proximity_sensor_bearing(i) - bearing)) <= half_width) return true;
        }
        return false;
    }
};

// The horizontal part of the gravity the accelerometer reads, turret frame: sin(inclination)
// towards uphill (what hill measurements average, and what the noise estimate differences).
struct HorizontalGravity {
    float x = 0.0f;
    float y = 0.0f;
};
inline HorizontalGravity horizontal_gravity(const Percepts& p) {
    return {std::sin(p.inclination) * std::cos(p.uphill_bearing), std::sin(p.inclination) * std::sin(p.uphill_bearing)};
}

}  // namespace swarmbot

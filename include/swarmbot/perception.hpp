// SPDX-License-Identifier: MIT
#pragma once
// perceive(snapshot, parameters) -> Percepts: a pure function, no allocation.

#include <cmath>

#include "swarmbot/angles.hpp"
#include "swarmbot/hal.hpp"
#include "swarmbot/parameters.hpp"
#include "swarmbot/percepts.hpp"
#include "swarmbot/proximity.hpp"

namespace swarmbot {

inline constexpr float camera_range = 0.5f;  // m; the omnidirectional camera sees LEDs this far

namespace detail {
inline ColourPercept& percept_for(Percepts& p, Colour c) {
    switch (c) {
        case Colour::red: return p.red;
        case Colour::green: return p.green;
        default: return p.blue;
    }
}

// Adds an attached red LED's bearing to Percepts::attached_bearings. Blobs come nearest first,
// so the list is too. A touching ring subtends about 29 deg each side as seen from here, so a
// bearing within Parameters::same_ring_separation of a kept one is the same s-bot's.
inline void note_attached(std::array<float, Percepts::attached_capacity>& bearings, std::size_t& count, float bearing,
                          const Parameters& params) {
    for (std::size_t k = 0; k < count; ++k) {
        if (std::fabs(wrap_angle(bearings[k] - bearing)) < params.same_ring_separation) return;
    }
    if (count < Percepts::attached_capacity) bearings[count++] = bearing;
}
}  // namespace detail

namespace detail {

// The phases of perceive() are always inlined: one pass, as one function would be (out of line
// they cost the tick about 30 instructions, docs/performance.md).

// What the camera pass sums over the blobs beyond each blob's own percepts.
struct CameraTally {
    float sum_x = 0.0f, sum_y = 0.0f;  // LEDs within axis_led_range, turret frame
    int near_count = 0;
    int shared_count = 0;  // red LEDs of the gripped ring inside shared_ring_sector
    bool shared_left = false;
    float held_ring_distance = 0.0f;
};

// One lit blob, at `bearing` (wrapped): its colour's closest blob, sectors, the held and the
// touching rings, the neighbours' axis.
[[gnu::always_inline]] inline void perceive_blob(const Blob& b, float bearing, bool gripping, const Parameters& params, Percepts& p,
                          CameraTally& t) {
    ColourPercept& cp = percept_for(p, b.colour);
    if (!cp.seen || b.distance < cp.distance) {
        cp.seen = true;
        cp.distance = b.distance;
        cp.bearing = bearing;
    }
    const float closeness = b.distance < camera_range ? 1.0f - b.distance / camera_range : 0.0f;
    if (bearing > 0.0f && bearing <= params.front_sector) {
        cp.front_left = true;
        if (closeness > cp.front_left_closeness) cp.front_left_closeness = closeness;
    } else if (bearing < 0.0f && bearing >= -params.front_sector) {
        cp.front_right = true;
        if (closeness > cp.front_right_closeness) cp.front_right_closeness = closeness;
    }
    const bool in_gripped_region = b.distance < params.gripped_led_range && std::fabs(bearing) <= params.gripped_led_sector;
    if (in_gripped_region) {
        cp.gripped_seen = true;
        if (bearing > 0.0f) cp.gripped_left = true;
        if (bearing < 0.0f) cp.gripped_right = true;
    }
    if (std::fabs(bearing) < params.grasp_max_bearing && (p.front_colour == Colour::off || b.distance < p.front_distance)) {
        p.front_colour = b.colour;
        p.front_distance = b.distance;
    }
    // On a ring touching ours; in front (where a held ring is) or beside.
    const bool touching = b.distance < params.attached_led_range;
    const bool in_front = std::fabs(bearing) <= params.held_ring_sector;
    const bool on_held_ring = gripping && in_front;
    if (touching && on_held_ring && (p.held_ring_colour == Colour::off || b.distance < t.held_ring_distance)) {
        p.held_ring_colour = b.colour;
        t.held_ring_distance = b.distance;
    }
    if (b.colour == Colour::green && touching && !on_held_ring)
        note_attached(p.green_attached_bearings, p.green_attached_count, bearing, params);
    if (b.colour == Colour::red) {
        if (touching && !in_front) p.red_beside = true;
        if (touching && !on_held_ring) note_attached(p.attached_bearings, p.attached_count, bearing, params);
        if (gripping && in_gripped_region && std::fabs(bearing) <= params.shared_ring_sector) {
            ++t.shared_count;
            t.shared_left = bearing > 0.0f;
        }
    }
    if (b.distance < params.axis_led_range) {
        t.sum_x += b.distance * std::cos(bearing);
        t.sum_y += b.distance * std::sin(bearing);
        ++t.near_count;
    }
}

// Camera: closest blob of each colour, sectors, neighbours, the light.
[[gnu::always_inline]] inline void perceive_camera(const SensorSnapshot& s, const Parameters& params, Percepts& p) {
    CameraTally t;
    const std::size_t count = s.camera.count < max_blobs ? s.camera.count : max_blobs;
    for (std::size_t i = 0; i < count; ++i) {
        const Blob& b = s.camera.blobs[i];
        if (b.colour == Colour::off || !std::isfinite(b.bearing) || !std::isfinite(b.distance) || b.distance < 0.0f) continue;
        perceive_blob(b, wrap_angle(b.bearing), s.gripper.connected, params, p, t);
    }
    p.gripped_ring_shared_left = t.shared_count == 1 && t.shared_left;
    for (ColourPercept* cp : {&p.red, &p.green, &p.blue}) cp->close = cp->seen && cp->distance < params.close_distance;
    if (t.near_count > 0 && (t.sum_x != 0.0f || t.sum_y != 0.0f)) {
        p.neighbours_seen = true;
        p.neighbour_bearing = std::atan2(t.sum_y, t.sum_x);
    }
    p.light_visible = s.camera.light_visible && std::isfinite(s.camera.light_bearing);
    p.light_bearing = p.light_visible ? wrap_angle(s.camera.light_bearing) : 0.0f;
}

// Accelerometer: at rest it measures world "up" in the turret frame, so its horizontal part
// points uphill and its tilt from z is the inclination.
[[gnu::always_inline]] inline void perceive_accelerometer(const SensorSnapshot& s, const Parameters& params, Percepts& p) {
    const Eigen::Vector3f a = s.accelerometer;
    const float norm = a.norm();
    if (std::isfinite(norm) && norm > 1e-3f) {
        // A level reading (no horizontal part, z up) needs no library call: hypot(0, 0) and
        // atan2(+0, z > 0) are +0 exactly (C's Annex F).
        const bool level = a.x() == 0.0f && a.y() == 0.0f && a.z() > 0.0f;
        const float horizontal = level ? 0.0f : std::hypot(a.x(), a.y());
        p.inclination = level ? 0.0f : std::atan2(horizontal, a.z());
        p.uphill_bearing = horizontal > 1e-6f ? std::atan2(a.y(), a.x()) : 0.0f;
    }
    p.topple_danger = p.inclination > params.topple_danger_inclination;
    p.hill_detected = p.inclination > params.hill_detection_inclination;
}

// Proximity: each sensor normalised, over the threshold or not, and the obstacle's bearing.
[[gnu::always_inline]] inline void perceive_proximity(const SensorSnapshot& s, const Parameters& params, Percepts& p) {
    // A sensor reading 0 needs nothing written: Percepts{} holds its 0 (0 / proximity_raw_max) and,
    // for a threshold of at least 0, its "not over". Most read 0 (nothing within range).
    const bool zero_is_clear = params.obstacle_threshold_raw >= 0;
    std::uint16_t any_reading = 0;
    for (const std::uint16_t raw : s.proximity) any_reading |= raw;
    if (any_reading == 0 && zero_is_clear) return;
    float ox = 0.0f, oy = 0.0f;
    for (std::size_t i = 0; i < proximity_sensor_count; ++i) {
        const std::uint16_t raw = s.proximity[i];
        if (raw == 0 && zero_is_clear) continue;
        p.proximity[i] = proximity_normalised(raw);
        p.proximity_over[i] = raw > params.obstacle_threshold_raw;
        if (p.proximity_over[i]) {
            p.obstacle = true;
            ox += p.proximity[i] * std::cos(proximity_sensor_bearing(i));
            oy += p.proximity[i] * std::sin(proximity_sensor_bearing(i));
        }
    }
    if (p.obstacle) p.obstacle_bearing = std::atan2(oy, ox);
}

}  // namespace detail

inline Percepts perceive(const SensorSnapshot& s, const Parameters& params) {
    Percepts p;
    detail::perceive_camera(s, params, p);
    detail::perceive_accelerometer(s, params, p);
    detail::perceive_proximity(s, params, p);
    p.gripper = s.gripper;
    p.turret_angle = std::isfinite(s.turret_angle) ? wrap_angle(s.turret_angle) : 0.0f;
    return p;
}

}  // namespace swarmbot

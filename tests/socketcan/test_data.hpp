// SPDX-License-Identifier: MIT
#pragma once
// Random but in-range commands and sensor readings for the codec tests, the bench and the
// HIL tests (seeded: the same seed gives the same data).
#include "swarmbot/hal.hpp"
#include "swarmbot/random.hpp"

namespace swarmbot::socketcan::test_data {

inline ActuatorCommands random_commands(Random& rng) {
    ActuatorCommands c;
    c.left_track_speed = rng.uniform(-0.3f, 0.3f);
    c.right_track_speed = rng.uniform(-0.3f, 0.3f);
    c.turret_rotation_speed = rng.uniform(-2.0f, 2.0f);
    c.gripper = static_cast<GripperCommand>(rng.below(3));
    for (auto& l : c.leds) l = static_cast<Colour>(rng.below(4));
    return c;
}

inline SensorSnapshot random_snapshot(Random& rng) {
    SensorSnapshot s;
    for (auto& p : s.proximity) p = static_cast<std::uint16_t>(rng.below(proximity_raw_max + 1));
    s.camera.count = static_cast<std::uint8_t>(rng.below(max_blobs + 1));
    for (std::size_t i = 0; i < s.camera.count; ++i) {
        s.camera.blobs[i].colour = static_cast<Colour>(1 + rng.below(3));
        s.camera.blobs[i].bearing = rng.uniform(-pi, pi);
        s.camera.blobs[i].distance = rng.uniform(0.0f, 0.6f);
    }
    s.camera.light_visible = rng.chance(0.8f);
    s.camera.light_bearing = rng.uniform(-pi, pi);
    for (int i = 0; i < 3; ++i) s.accelerometer[i] = rng.uniform(-19.0f, 19.0f);
    s.gripper.aperture = rng.uniform(0.0f, 1.0f);
    s.gripper.object_between_jaws = rng.chance(0.5f);
    s.gripper.connected = rng.chance(0.5f);
    s.turret_angle = rng.uniform(-pi, pi);
    s.left_track_speed = rng.uniform(-0.3f, 0.3f);
    s.right_track_speed = rng.uniform(-0.3f, 0.3f);
    return s;
}

}  // namespace swarmbot::socketcan::test_data

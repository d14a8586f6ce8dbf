// SPDX-License-Identifier: MIT
#pragma once
// A deterministic stream of plausible sensor snapshots for running a Controller without a
// robot: the firmware's stub HAL and the allocation test use it. Every few ticks a new
// "episode" is drawn (open ground or an obstacle, s-bots of each colour near or far, a slope,
// a grip, now and then a silent camera) so the controller walks through many of its states.

#include <cmath>
#include <cstdint>

#include "swarmbot/hal.hpp"
#include "swarmbot/random.hpp"

namespace sbot_firmware {

class SyntheticFeed {
public:
    explicit SyntheticFeed(std::uint64_t seed) : rng_(seed) {}

    // The next snapshot; every device's data is fresh unless the episode silences the camera.
    void fill(swarmbot::SensorSnapshot& s) {
        if (remaining_ == 0) new_episode();
        --remaining_;
        s = episode_;
        s.camera.light_bearing = wrap(episode_.camera.light_bearing + 0.05f * rng_.normal());
        for (auto& p : s.proximity) p = static_cast<std::uint16_t>(p + rng_.below(8));
    }

private:
    static float wrap(float a) {
        while (a >= swarmbot::pi) a -= 2.0f * swarmbot::pi;
        while (a < -swarmbot::pi) a += 2.0f * swarmbot::pi;
        return a;
    }

    void new_episode() {
        using swarmbot::Colour;
        swarmbot::SensorSnapshot s{};
        remaining_ = 5 + rng_.below(40);

        for (auto& p : s.proximity) p = static_cast<std::uint16_t>(rng_.below(40));
        if (rng_.chance(0.2f)) s.proximity[rng_.below(swarmbot::proximity_sensor_count)] = static_cast<std::uint16_t>(200 + rng_.below(3000));

        s.camera.count = static_cast<std::uint8_t>(rng_.below(5));
        for (std::uint8_t i = 0; i < s.camera.count; ++i) {
            auto& b = s.camera.blobs[i];
            b.colour = static_cast<Colour>(1 + rng_.below(3));
            b.bearing = rng_.uniform(-swarmbot::pi, swarmbot::pi);
            b.distance = rng_.uniform(0.03f, 0.5f);
        }
        s.camera.light_visible = rng_.chance(0.9f);
        s.camera.light_bearing = rng_.uniform(-swarmbot::pi, swarmbot::pi);

        const float g = 9.81f;
        const float tilt = rng_.chance(0.3f) ? rng_.uniform(0.0f, 0.45f) : 0.0f;  // up to about 26 degrees
        const float towards = rng_.uniform(-swarmbot::pi, swarmbot::pi);
        s.accelerometer = Eigen::Vector3f(g * std::sin(tilt) * std::cos(towards), g * std::sin(tilt) * std::sin(towards),
                                          g * std::cos(tilt));

        s.gripper.object_between_jaws = rng_.chance(0.3f);
        s.gripper.connected = s.gripper.object_between_jaws && rng_.chance(0.5f);
        s.gripper.aperture = s.gripper.connected ? 0.3f : 1.0f;

        if (rng_.chance(0.03f)) s.age[static_cast<std::size_t>(swarmbot::Device::camera)] = 1.0f;
        episode_ = s;
    }

    swarmbot::Random rng_;
    swarmbot::SensorSnapshot episode_{};
    std::uint32_t remaining_ = 0;
};

}  // namespace sbot_firmware

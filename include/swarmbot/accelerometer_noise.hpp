#pragma once
// An s-bot's running estimate of its accelerometer's noise, so that hill detection can stand
// clear of it. Connected coordination detects a hill at 6 deg of inclination; with 5 deg of
// noise (per axis) flat ground reads more than that on about one tick in two, and two such ticks
// running, which confirm a hill, come about once in four ticks: the swarm-bot retreated from
// hills that were not there, remembering their random orientations (fault_sweep, accelerometer
// 5 deg: 31.5% success against 88.5% at 2 deg).
//
// The estimate uses the horizontal part of gravity the accelerometer reads (sin(inclination)
// towards uphill, turret frame): between two ticks the true value hardly changes (a robot turning
// at 1 rad/s on a 10 deg slope moves it by about 0.5 deg of tilt; climbing onto a hill by a few
// degrees a tick for a second), while independent noise of sigma per axis makes the step's
// squared length 4 sigma^2 on average. An exponential average of that square over about
// 1 / Parameters::noise_estimate_rate ticks is dominated by flat ground and long slopes. It
// starts at 0 (no noise assumed) and is kept across states.

#include <algorithm>
#include <cmath>

#include "swarmbot/parameters.hpp"
#include "swarmbot/percepts.hpp"

namespace swarmbot {

struct AccelerometerNoise {
    float previous_x = 0.0f;
    float previous_y = 0.0f;
    bool has_previous = false;
    float mean_square_step = 0.0f;  // exponential average of |reading - previous reading|^2

    void observe(const Percepts& p, const Parameters& prm) {
        const auto [x, y] = horizontal_gravity(p);
        if (!std::isfinite(x) || !std::isfinite(y)) return;
        if (has_previous) {
            const float dx = x - previous_x, dy = y - previous_y;
            mean_square_step += prm.noise_estimate_rate * (dx * dx + dy * dy - mean_square_step);
        }
        previous_x = x;
        previous_y = y;
        has_previous = true;
    }
    // Estimated noise per axis, rad (small angles: a tilt of e moves the reading by about e).
    float sigma() const { return std::sqrt(std::max(mean_square_step, 0.0f) / 4.0f); }
    // Inclination beyond which a reading counts as a hill: the nominal threshold, or
    // Parameters::hill_noise_multiple noise deviations if that is higher (the chance that one
    // flat-ground reading passes k sigma is exp(-k^2 / 2): 1.1% at k = 3).
    float hill_threshold(const Parameters& prm) const {
        return std::max(prm.hill_detection_inclination, prm.hill_noise_multiple * sigma());
    }
};

}  // namespace swarmbot

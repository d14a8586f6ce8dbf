#pragma once
// An s-bot's running estimate of its accelerometer's noise, so that hill detection and the
// danger of toppling can stand clear of it.
//
// Hill detection. Connected coordination detects a hill at 6 deg of inclination; with 5 deg of
// noise (per axis) flat ground reads more than that on about one tick in two, and two such ticks
// running, which confirm a hill, come about once in four ticks: the swarm-bot retreated from
// hills that were not there, remembering their random orientations (fault_sweep, accelerometer
// 5 deg: 31.5% success against 88.5% at 2 deg).
//
// Danger of toppling (an s-bot on its own: Independent Phototaxis, Avoid Obstacle, Self
// Assemble). One reading beyond 11 deg is danger; on flat ground a reading passes that with
// probability exp(-(11 / sigma)^2 / 2) (the reading's horizontal part is a 2-D Gaussian): 1e-7
// at 2 deg, 0.12% at 3 deg, 2.3% at 4 deg, 8.9% at 5 deg. That is the cliff of fault_sweep
// between 3 and 4 deg (connected coordination, 30 deg hill at angle 60, 200 trials: 79% -> 57%
// -> 48% at 3 / 4 / 5 deg): three s-bots in Independent Phototaxis read about 30 ticks a second
// between them, so from 4 deg one of them "sees" danger within the first second (the first
// retreat came at 8.4 s on average at 3 deg, at 2.4 s at 4 deg, at 0.4 s at 5 deg), retreats,
// shows green, and the others follow it into Anti Phototaxis (they see green): the group
// assembles in the start zone (at 5 deg every seed within 0.6 m of its back wall, against
// 0.6-1.8 m without noise), where the assembling s-bot's perceptron (evolved in the open)
// slides along the wall, loses the seed and is left behind; left alone in Self Assemble it
// either never assembles (timeout) or chases the red swarm-bot onto the hill, where at 5 deg
// its single readings miss the real danger on about four ticks in ten, and topples (5 deg: 36
// such topples and 21 such timeouts in 104 failures).
// So under noise the danger test reads the mean of the last few readings (topple_risk): enough
// of them that the threshold lies Parameters::danger_noise_multiple deviations of that mean
// above flat ground, at most tilt_capacity of them (each one more lags a climbing s-bot's tilt
// by half a tick), and while the mean is near the threshold the s-bot does not climb
// (ToppleRisk::uncertain, Parameters::danger_hold_margin), so the lag costs it no tilt.
// Anti Phototaxis reads the slope it retreats down from the same mean (on_slope).
//
// The estimate uses the horizontal part of gravity the accelerometer reads (sin(inclination)
// towards uphill, turret frame): between two ticks the true value hardly changes (a robot turning
// at 1 rad/s on a 10 deg slope moves it by about 0.5 deg of tilt; climbing onto a hill by a few
// degrees a tick for a second), while independent noise of sigma per axis makes the step's
// squared length 4 sigma^2 on average. An exponential average of that square over about
// 1 / Parameters::noise_estimate_rate ticks is dominated by flat ground and long slopes. It
// starts at 0 (no noise assumed) and is kept across states. It is divided by the weight the
// steps seen so far carry (1 - (1 - rate)^steps), so at first it is their plain mean: the
// danger test needs the estimate in the first second of a trial, when the s-bots drive off and
// the undivided average would still be a small fraction of the noise (sigma_upper() bounds
// what those first few steps can say).

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <limits>

#include "swarmbot/parameters.hpp"
#include "swarmbot/percepts.hpp"

namespace swarmbot {

// What the danger test of an s-bot on its own concludes (AccelerometerNoise::topple_risk).
enum class ToppleRisk : std::uint8_t {
    clear,      // drive on
    uncertain,  // under noise: the tilt may be near the danger threshold; do not climb
    danger,     // danger of toppling
};

struct AccelerometerNoise {
    // The readings the danger test may average. A lone s-bot driving onto a steep slope tilts
    // by about 1.6 deg a tick (parameters.hpp, speed_reduction_per_degree); the mean of n
    // readings lags that by (n - 1) / 2 ticks, and 4 readings (1.5 ticks, 2.4 deg) use up the
    // margin between the danger threshold (11 deg) and the lone tipping angle (13.6 deg).
    static constexpr std::size_t tilt_capacity = 4;

    float mean_square_step = 0.0f;  // exponential average of |reading - previous reading|^2
    float weight = 0.0f;            // 1 - (1 - rate)^steps: what the average's steps sum to
    float weight_square = 0.0f;     // the sum of the squares of the steps' weights
    // The last tilt_capacity readings (horizontal gravity), newest at `newest` (the previous
    // reading the next step is measured from).
    std::array<HorizontalGravity, tilt_capacity> tilt{};
    std::size_t newest = 0;
    std::size_t tilt_count = 0;

    void observe(const Percepts& p, const Parameters& prm) {
        const auto [x, y] = horizontal_gravity(p);
        if (!std::isfinite(x) || !std::isfinite(y)) return;
        if (tilt_count > 0) {
            const float dx = x - tilt[newest].x, dy = y - tilt[newest].y;
            mean_square_step += prm.noise_estimate_rate * (dx * dx + dy * dy - mean_square_step);
            const float keep = 1.0f - prm.noise_estimate_rate;
            weight = keep * weight + prm.noise_estimate_rate;
            weight_square = keep * keep * weight_square + prm.noise_estimate_rate * prm.noise_estimate_rate;
        }
        newest = tilt_count == 0 ? 0 : (newest + 1) % tilt_capacity;
        tilt[newest] = HorizontalGravity{x, y};
        tilt_count = std::min(tilt_count + 1, tilt_capacity);
    }
    // Estimated noise per axis, rad (small angles: a tilt of e moves the reading by about e).
    float sigma() const {
        if (!(weight > 0.0f)) return 0.0f;
        return std::sqrt(std::max(mean_square_step, 0.0f) / weight / 4.0f);
    }
    // Inclination beyond which a reading counts as a hill: the nominal threshold, or
    // Parameters::hill_noise_multiple noise deviations if that is higher (the chance that one
    // flat-ground reading passes k sigma is exp(-k^2 / 2): 1.1% at k = 3).
    float hill_threshold(const Parameters& prm) const {
        return std::max(prm.hill_detection_inclination, prm.hill_noise_multiple * sigma());
    }

    // The steps the estimate effectively rests on: (sum of weights)^2 / sum of squared weights,
    // the steps seen at first, about 2 / rate - 1 = 99 in the long run.
    float effective_steps() const { return weight_square > 0.0f ? weight * weight / weight_square : 0.0f; }
    // An upper bound on the noise that the danger test can trust while the estimate is young:
    // the estimate is a mean of squares, chi-square distributed with (taking one degree of
    // freedom per step, fewer than the two axes give, since consecutive steps share a reading)
    // k = effective_steps(); 95% of the time sigma^2 <= estimate * k / q, q the 5% quantile of
    // chi-square(k) (Wilson-Hilferty approximation). After one step thousands of times the
    // estimate (in effect: average all the readings held); after 10 steps 1.6 times, after 50
    // 1.2 times, in the long run 1.13 times; 0 while no noise was seen at all.
    float sigma_upper() const {
        const float k = effective_steps();
        const float h = 2.0f / (9.0f * k);
        const float c = 1.0f - h - 1.645f * std::sqrt(h);  // (q / k)^(1/3)
        if (!(c > 0.0f)) return sigma() > 0.0f ? std::numeric_limits<float>::infinity() : 0.0f;
        return sigma() / std::sqrt(c * c * c);
    }

    // How many of the last readings the danger test averages: the fewest n whose mean's noise,
    // sigma / sqrt(n), puts topple_danger_inclination Parameters::danger_noise_multiple
    // deviations above flat ground, sigma being sigma_upper() (three s-bots read 30 times a
    // second between them: trusting the young estimate's low draws, the first retreat was from
    // flat ground near the start in 19 of 200 trials at 5 deg, with the bound in 4); 1 (the
    // reading itself) at low noise (up to 2.75 deg with the defaults, once the estimate has
    // matured), at most the readings held.
    std::size_t danger_readings(const Parameters& prm) const {
        const float allowed = prm.topple_danger_inclination / prm.danger_noise_multiple;  // noise of the mean
        const float ratio = sigma_upper() / allowed;
        const float needed = std::ceil(ratio * ratio);  // +inf for an infinite bound
        if (!(needed > 1.0f)) return 1;
        const std::size_t n =
            needed >= static_cast<float>(tilt_capacity) ? tilt_capacity : static_cast<std::size_t>(needed);
        return std::max<std::size_t>(std::min(n, tilt_count), 1);
    }
    // Mean horizontal gravity of the last n readings held (n >= 1, at most tilt_count).
    HorizontalGravity mean_tilt(std::size_t n) const {
        float sx = 0.0f, sy = 0.0f;
        for (std::size_t k = 0; k < n; ++k) {
            const HorizontalGravity& g = tilt[(newest + tilt_capacity - k) % tilt_capacity];
            sx += g.x;
            sy += g.y;
        }
        const float inv = 1.0f / static_cast<float>(n);
        return {sx * inv, sy * inv};
    }
    // Danger of toppling for an s-bot on its own. While the noise is low, or nothing has been
    // observed (strategies that do not estimate the noise), this tick's percept decides:
    // danger or clear. Under noise the mean of danger_readings() readings does: beyond
    // topple_danger_inclination, danger; within Parameters::danger_hold_margin deviations of the
    // mean below it, uncertain; lower, clear.
    ToppleRisk topple_risk(const Percepts& p, const Parameters& prm) const {
        const std::size_t n = danger_readings(prm);
        if (n <= 1) {
            if (!p.topple_danger) return ToppleRisk::clear;
            // The first reading, with no step yet to tell noise from tilt: three s-bots' first
            // readings at 5 deg of noise passed 11 deg in one trial in four, and the retreat it
            // started took the whole group back to the start zone.
            return tilt_count == 1 ? ToppleRisk::uncertain : ToppleRisk::danger;
        }
        const HorizontalGravity m = mean_tilt(n);
        const float length = std::hypot(m.x, m.y);
        if (length > std::sin(prm.topple_danger_inclination)) return ToppleRisk::danger;
        const float mean_sigma = sigma() / std::sqrt(static_cast<float>(n));
        const float clear_below = prm.topple_danger_inclination - prm.danger_hold_margin * mean_sigma;
        return length > std::sin(clear_below) ? ToppleRisk::uncertain : ToppleRisk::clear;
    }
    // An s-bot on its own stands on a slope (Anti Phototaxis retreats straight downhill there):
    // this tick's percept (beyond hill_detection_inclination) at low noise; under noise the
    // mean of the same readings as topple_risk, beyond that inclination or hill_noise_multiple
    // deviations of the mean, whichever is higher. With single readings at 5 deg of noise flat
    // ground passed 6 deg on every other tick, and each such tick turned the retreating s-bot
    // on the spot towards a random "downhill": it stayed where it was for the whole retreat,
    // and the group assembled at the foot of the hill, where s-bots still assembling pushed
    // the waiting ones onto the slope (5 deg: 12 swarm-bots of two toppled in Wait, 1 at 0 deg).
    bool on_slope(const Percepts& p, const Parameters& prm) const {
        const std::size_t n = danger_readings(prm);
        if (n <= 1) return p.hill_detected;
        const HorizontalGravity m = mean_tilt(n);
        const float mean_sigma = sigma() / std::sqrt(static_cast<float>(n));
        const float threshold = std::max(prm.hill_detection_inclination, prm.hill_noise_multiple * mean_sigma);
        return std::hypot(m.x, m.y) > std::sin(threshold);
    }
    // Uphill bearing (turret frame) for the same test: that of the same readings' mean.
    float uphill_bearing(const Percepts& p, const Parameters& prm) const {
        const std::size_t n = danger_readings(prm);
        if (n <= 1) return p.uphill_bearing;
        const HorizontalGravity m = mean_tilt(n);
        return std::atan2(m.y, m.x);
    }
};

}  // namespace swarmbot

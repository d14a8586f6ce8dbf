// SPDX-License-Identifier: MIT
#pragma once
// The resolution of the s-bot's sensors and actuators: each board measures and obeys in fixed
// steps over a fixed range (physical = raw * factor + offset). One table, used by both
// backends: the CAN protocol (hal/socketcan/protocol.hpp) builds its signals from these
// scalings and packs and unpacks them with these functions, and the kinematic mock delivers
// its readings and applies its commands through the same round trip (quantise_sensors,
// quantise_commands). So a controller sees, bit for bit, the same values in-process as over
// CAN, and a run over the bus reproduces an in-process run exactly.
//
// Every quantisation here is idempotent (quantising a quantised value changes nothing), which
// is what lets a board emulator re-encode the mock's quantised readings without a change.
// No allocation, no exceptions.

#include <cmath>
#include <cstddef>
#include <cstdint>

#include "swarmbot/hal.hpp"
#include "swarmbot/rounding.hpp"
#include "swarmbot/units.hpp"

namespace swarmbot::resolution {

// One fixed-point scaling: raw integers in [raw_min(), raw_max()] stand for raw * factor + offset.
struct FixedPoint {
    double factor;
    double offset;
    double min;  // physical range: encoding saturates to it
    double max;

    // The small epsilon absorbs the binary representation of decimal factors (0.0001 * 5000
    // must count as 0.5).
    static constexpr double raw_epsilon = 1e-6;
    static constexpr std::int64_t ceil_to_int(double x) {
        const auto t = static_cast<std::int64_t>(x);
        return (static_cast<double>(t) < x) ? t + 1 : t;
    }
    static constexpr std::int64_t floor_to_int(double x) {
        const auto t = static_cast<std::int64_t>(x);
        return (static_cast<double>(t) > x) ? t - 1 : t;
    }
    // Smallest and largest raw values whose physical value lies in [min, max].
    constexpr std::int64_t raw_min() const { return ceil_to_int((min - offset) / factor - raw_epsilon); }
    constexpr std::int64_t raw_max() const { return floor_to_int((max - offset) / factor + raw_epsilon); }

    // Physical -> raw: rounded to the nearest step and saturated to the range (a value beyond
    // the range is limited, not wrapped). NaN encodes as the raw value nearest to 0.
    std::int64_t to_raw(double physical) const {
        const std::int64_t lo = raw_min(), hi = raw_max();
        double r = (physical - offset) / factor;
        if (std::isnan(r)) r = -offset / factor;
        if (!(r > static_cast<double>(lo))) return lo;
        if (!(r < static_cast<double>(hi))) return hi;  // so |r| is small enough for round_half_away
        const auto v = round_half_away(r);
        return v < lo ? lo : (v > hi ? hi : v);
    }
    constexpr double to_physical(std::int64_t raw) const { return static_cast<double>(raw) * factor + offset; }

    friend constexpr bool operator==(const FixedPoint&, const FixedPoint&) = default;
};

// ---- the s-bot's scalings ---------------------------------------------------------------------
inline constexpr FixedPoint track_speed{0.0001, 0.0, -0.5, 0.5};     // m/s: 0.1 mm/s, covers +-0.3 m/s with margin
inline constexpr FixedPoint turret_rate{0.0001, 0.0, -3.0, 3.0};     // rad/s: 0.1 mrad/s
// Angles in [-pi, pi] (turret angle, light bearing): 0.1 mrad. The range is pi itself, so
// every encoded angle decodes inside [-pi, pi) (saturating at +-3.1415) and re-encodes to itself.
inline constexpr FixedPoint angle{0.0001, 0.0, -pi_d, pi_d};
inline constexpr FixedPoint acceleration{0.001, 0.0, -19.613, 19.613};  // m/s^2: 1 mm/s^2, +-2 g
inline constexpr FixedPoint aperture{0.0001, 0.0, 0.0, 1.0};         // rad: 0.1 mrad
inline constexpr FixedPoint proximity{1.0, 0.0, 0.0, 8191.0};        // raw IR reading, 13 bits
inline constexpr FixedPoint blob_bearing{0.0008, 0.0, -pi_d, pi_d};  // rad: 0.8 mrad (13-bit signed)
inline constexpr FixedPoint blob_distance{0.0003, 0.0, 0.0, 0.6};    // m: 0.3 mm (11-bit unsigned)

static_assert(proximity.raw_max() == proximity_raw_max);
static_assert(angle.raw_max() == 31415 && angle.raw_min() == -31415);

// ---- raw <-> physical, per kind of signal (the CAN codec packs and unpacks with these) -------
inline std::int64_t encode_value(const FixedPoint& s, double v) { return s.to_raw(v); }
inline float decode_value(const FixedPoint& s, std::int64_t raw) { return static_cast<float>(s.to_physical(raw)); }
// An angle as a board reports it: wrapped to [-pi, pi) in double and rounded to float (units.hpp's
// wrap_angle_as), so an angle already in range keeps all its bits. Bearings are wrapped so before
// encoding. A decoded bearing (physical value v in [-pi, 3 pi)) is rounded to float
// and a result at or beyond +pi folded back by one turn in float, f - 2 pi: for v in [-pi, pi] this
// is wrap_angle_as<float>(v); beyond pi (blob_bearing's top raw values decode to 3.1416) it may
// differ from it in the last bit. The codec and the mock's quantisation share this one function,
// so a reading decodes the same over CAN and in process.
inline float board_angle(float a) { return wrap_angle_as<float>(static_cast<double>(a)); }
inline std::int64_t encode_bearing(const FixedPoint& s, float a) { return s.to_raw(board_angle(a)); }
inline float decoded_bearing(double v) {
    const auto f = static_cast<float>(v);
    return f >= pi ? f - 2.0f * pi : f;
}
inline float decode_bearing(const FixedPoint& s, std::int64_t raw) { return decoded_bearing(s.to_physical(raw)); }

inline float quantise(const FixedPoint& s, float v) { return decode_value(s, encode_value(s, v)); }
inline float quantise_bearing(const FixedPoint& s, float a) { return decode_bearing(s, encode_bearing(s, a)); }

// What the boards report of a camera reading: lit blobs only, in order, at most max_blobs.
inline constexpr bool blob_reported(const Blob& b) { return b.colour != Colour::off; }

// ---- whole snapshots and commands ---------------------------------------------------------------
// The readings as the s-bot's boards deliver them: every value at its signal's resolution and
// within its range, the camera list reduced to its lit blobs (the rest of the list cleared).
// Ages, completeness and visibility flags are left as they are (they are not measurements).
inline void quantise_sensors(SensorSnapshot& s) {
    for (auto& p : s.proximity) p = static_cast<std::uint16_t>(proximity.to_raw(p));
    CameraReading& cam = s.camera;
    std::size_t n = 0;
    for (std::size_t i = 0; i < cam.count && i < max_blobs; ++i) {
        const Blob b = cam.blobs[i];
        if (!blob_reported(b)) continue;
        cam.blobs[n++] = Blob{static_cast<Colour>(static_cast<std::uint8_t>(b.colour) & 3u),
                              quantise_bearing(blob_bearing, b.bearing), quantise(blob_distance, b.distance)};
    }
    for (std::size_t i = n; i < max_blobs; ++i) cam.blobs[i] = Blob{};
    cam.count = static_cast<std::uint8_t>(n);
    cam.light_bearing = quantise_bearing(angle, cam.light_bearing);
    for (int i = 0; i < 3; ++i) s.accelerometer[i] = quantise(acceleration, s.accelerometer[i]);
    s.gripper.aperture = quantise(aperture, s.gripper.aperture);
    s.turret_angle = quantise_bearing(angle, s.turret_angle);
    s.left_track_speed = quantise(track_speed, s.left_track_speed);
    s.right_track_speed = quantise(track_speed, s.right_track_speed);
}

// Gripper commands the boards know; anything else is `hold`.
inline constexpr GripperCommand reported_gripper(GripperCommand g) {
    return static_cast<std::uint8_t>(g) <= static_cast<std::uint8_t>(GripperCommand::close) ? g : GripperCommand::hold;
}

// The commands as the boards obey them: speeds at their resolution, saturated to their range.
inline ActuatorCommands quantise_commands(const ActuatorCommands& c) {
    ActuatorCommands q = c;
    q.left_track_speed = quantise(track_speed, c.left_track_speed);
    q.right_track_speed = quantise(track_speed, c.right_track_speed);
    q.turret_rotation_speed = quantise(turret_rate, c.turret_rotation_speed);
    q.gripper = reported_gripper(c.gripper);
    for (auto& l : q.leds) l = static_cast<Colour>(static_cast<std::uint8_t>(l) & 3u);
    return q;
}

}  // namespace swarmbot::resolution

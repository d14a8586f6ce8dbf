// SPDX-License-Identifier: MIT
#pragma once
// The boards' sensor messages but the camera's, each message's encode beside its decode:
// TRACTION_SPEED, TURRET_ANGLE, GRIPPER_STATE, PROXIMITY_A..D, IMU_ACCEL. Signals addressed by
// name (protocol.hpp). The encoders leave the counter and the CRC to seal() (encode_sensor_frames
// does it); the decoders expect a frame that classify() found valid. No allocation, no exceptions.

#include <array>
#include <cstddef>
#include <cstdint>
#include <string_view>

#include "swarmbot/hal.hpp"
#include "swarmbot/hal/socketcan/frame.hpp"
#include "swarmbot/hal/socketcan/protocol.hpp"
#include "swarmbot/hal/socketcan/signal_codec.hpp"
#include "swarmbot/signal_resolution.hpp"

namespace swarmbot::socketcan {

// ---- TRACTION_SPEED --------------------------------------------------------------------------------
static_assert(detail::scaled_as(Msg::traction_speed, "LeftSpeed", resolution::track_speed) &&
              detail::scaled_as(Msg::traction_speed, "RightSpeed", resolution::track_speed));
struct TrackSpeeds {
    float left = 0.0f;
    float right = 0.0f;
};
inline Frame encode_traction_speed(float left, float right) {
    Frame f = empty_frame(Msg::traction_speed);
    set_physical(f, sig(Msg::traction_speed, "LeftSpeed"), left);
    set_physical(f, sig(Msg::traction_speed, "RightSpeed"), right);
    return f;
}
inline TrackSpeeds decode_traction_speed(const Frame& f) {
    return {static_cast<float>(get_physical(f, sig(Msg::traction_speed, "LeftSpeed"))),
            static_cast<float>(get_physical(f, sig(Msg::traction_speed, "RightSpeed")))};
}

// ---- TURRET_ANGLE ----------------------------------------------------------------------------------
static_assert(detail::scaled_as(Msg::turret_angle, "TurretAngle", resolution::angle));
// The angle is wrapped to [-pi, pi) before it is sent.
inline Frame encode_turret_angle(float angle) {
    Frame f = empty_frame(Msg::turret_angle);
    set_physical(f, sig(Msg::turret_angle, "TurretAngle"), wrap_angle(angle));
    return f;
}
inline float decode_turret_angle(const Frame& f) { return decoded_bearing(get_physical(f, sig(Msg::turret_angle, "TurretAngle"))); }

// ---- GRIPPER_STATE ---------------------------------------------------------------------------------
static_assert(detail::scaled_as(Msg::gripper_state, "Aperture", resolution::aperture));
inline Frame encode_gripper_state(const GripperReading& g) {
    Frame f = empty_frame(Msg::gripper_state);
    set_physical(f, sig(Msg::gripper_state, "Aperture"), g.aperture);
    set_raw(f, sig(Msg::gripper_state, "ObjectBetweenJaws"), g.object_between_jaws ? 1 : 0);
    set_raw(f, sig(Msg::gripper_state, "Connected"), g.connected ? 1 : 0);
    return f;
}
inline GripperReading decode_gripper_state(const Frame& f) {
    GripperReading g;
    g.aperture = static_cast<float>(get_physical(f, sig(Msg::gripper_state, "Aperture")));
    g.object_between_jaws = get_raw(f, sig(Msg::gripper_state, "ObjectBetweenJaws")) != 0;
    g.connected = get_raw(f, sig(Msg::gripper_state, "Connected")) != 0;
    return g;
}

// ---- PROXIMITY_A..D --------------------------------------------------------------------------------
// Part p (0..3) of the readings, message PROXIMITY_A + p: sensors 4p .. min(4p+3, 14), the
// message's first rows in sensor order (checked below).
inline constexpr std::size_t proximity_part_count = 4;
constexpr Msg proximity_msg(std::size_t part) { return static_cast<Msg>(static_cast<std::size_t>(Msg::proximity_a) + part); }
constexpr std::size_t proximity_part_sensors(std::size_t part) { return part + 1 < proximity_part_count ? 4 : 3; }
static_assert(signal_run(Msg::proximity_a, std::array<std::string_view, 4>{"Prox0", "Prox1", "Prox2", "Prox3"}) == 0 &&
              signal_run(Msg::proximity_b, std::array<std::string_view, 4>{"Prox4", "Prox5", "Prox6", "Prox7"}) == 0 &&
              signal_run(Msg::proximity_c, std::array<std::string_view, 4>{"Prox8", "Prox9", "Prox10", "Prox11"}) == 0 &&
              signal_run(Msg::proximity_d, std::array<std::string_view, 3>{"Prox12", "Prox13", "Prox14"}) == 0);
static_assert(proximity_msg(proximity_part_count - 1) == Msg::proximity_d &&
              4 * (proximity_part_count - 1) + proximity_part_sensors(proximity_part_count - 1) == proximity_sensor_count);
static_assert(detail::scaled_as(Msg::proximity_a, "Prox0", resolution::proximity) &&
              detail::scaled_as(Msg::proximity_d, "Prox14", resolution::proximity));
using ProximityReadings = std::array<std::uint16_t, proximity_sensor_count>;

inline Frame encode_proximity(const ProximityReadings& prox, std::size_t part) {
    const Msg m = proximity_msg(part);
    Frame f = empty_frame(m);
    for (std::size_t i = 0; i < proximity_part_sensors(part); ++i) set_physical(f, sig_at(m, i), prox[4 * part + i]);
    return f;
}
inline void decode_proximity(const Frame& f, std::size_t part, ProximityReadings& prox) {
    const Msg m = proximity_msg(part);
    for (std::size_t i = 0; i < proximity_part_sensors(part); ++i) prox[4 * part + i] = static_cast<std::uint16_t>(get_raw(f, sig_at(m, i)));
}

// ---- IMU_ACCEL -------------------------------------------------------------------------------------
static_assert(detail::scaled_as(Msg::imu_accel, "AccelX", resolution::acceleration) &&
              detail::scaled_as(Msg::imu_accel, "AccelY", resolution::acceleration) &&
              detail::scaled_as(Msg::imu_accel, "AccelZ", resolution::acceleration));
namespace detail {
inline constexpr std::size_t accel_first = signal_run(Msg::imu_accel, std::array<std::string_view, 3>{"AccelX", "AccelY", "AccelZ"});
}  // namespace detail
inline Frame encode_imu(const Eigen::Vector3f& a) {
    Frame f = empty_frame(Msg::imu_accel);
    for (int i = 0; i < 3; ++i) set_physical(f, sig_at(Msg::imu_accel, detail::accel_first + static_cast<std::size_t>(i)), a[i]);
    return f;
}
inline Eigen::Vector3f decode_imu(const Frame& f) {
    Eigen::Vector3f a;
    for (int i = 0; i < 3; ++i) a[i] = static_cast<float>(get_physical(f, sig_at(Msg::imu_accel, detail::accel_first + static_cast<std::size_t>(i))));
    return a;
}

}  // namespace swarmbot::socketcan

// SPDX-License-Identifier: MIT
#pragma once
// The hardware abstraction every s-bot backend satisfies.
//
// A controller tick is: read a SensorSnapshot, compute, write ActuatorCommands. The
// controller is a template on its HAL (no virtual dispatch in firmware); `SBotHAL` is the
// concept that says what a backend must offer. All values are plain data in SI units
// (metres, seconds, radians; angles counter-clockwise, seen from above) so that a snapshot
// can be built by hand in a test, by the kinematic mock, or from CAN frames.

#include <array>
#include <concepts>
#include <cstddef>
#include <cstdint>

#include <Eigen/Core>

#include "swarmbot/units.hpp"

namespace swarmbot {

// ---- fixed sizes of the s-bot ----------------------------------------------------------
inline constexpr std::size_t proximity_sensor_count = 15;  // IR sensors, 24 deg apart
inline constexpr std::size_t led_count = 8;                // RGB LED groups, 45 deg apart
inline constexpr std::size_t max_blobs = 24;               // camera blob capacity (nearest kept)
inline constexpr float proximity_sensor_spacing_rad = 2.0f * pi / proximity_sensor_count;
inline constexpr float led_spacing_rad = 2.0f * pi / led_count;
inline constexpr std::uint16_t proximity_raw_max = 8191;  // 13-bit reading

// Bearing of proximity sensor `i` in the turret frame (0 = gripper, counter-clockwise).
constexpr float proximity_sensor_bearing(std::size_t i) { return static_cast<float>(i) * proximity_sensor_spacing_rad; }
// Bearing of LED group `i` in the turret frame (0 = gripper, counter-clockwise).
constexpr float led_bearing(std::size_t i) { return static_cast<float>(i) * led_spacing_rad; }

// Colour of an LED group, or of a blob the camera sees.
enum class Colour : std::uint8_t { off = 0, red = 1, green = 2, blue = 3 };
inline constexpr std::size_t colour_count = 4;

constexpr const char* colour_name(Colour c) {
    switch (c) {
        case Colour::off: return "off";
        case Colour::red: return "red";
        case Colour::green: return "green";
        case Colour::blue: return "blue";
    }
    return "?";
}

// ---- sensors ------------------------------------------------------------------------------
// A lit LED group of another s-bot, as the omnidirectional camera sees it.
struct Blob {
    Colour colour = Colour::off;
    float bearing = 0.0f;   // rad, turret frame, 0 = gripper direction, counter-clockwise, [-pi, pi)
    float distance = 0.0f;  // m, from the observer's centre to the LED
};

struct CameraReading {
    std::array<Blob, max_blobs> blobs{};  // the first `count` are valid, nearest first
    std::uint8_t count = 0;
    bool complete = true;        // false when part of the blob list was lost (e.g. a CAN frame)
    bool light_visible = true;   // the target light is seen
    float light_bearing = 0.0f;  // rad, turret frame, bearing of the target light
};

struct GripperReading {
    float aperture = 1.0f;            // rad: 1.0 open, 0.0 closed, about 0.30 on a gripped ring
    bool object_between_jaws = false; // optical barrier between the jaws is interrupted
    bool connected = false;           // the gripper holds another s-bot's ring
};

// The devices whose data a snapshot carries; each has its own age.
enum class Device : std::uint8_t { traction = 0, turret, gripper, proximity, leds, imu, camera };
inline constexpr std::size_t device_count = 7;

constexpr const char* device_name(Device d) {
    switch (d) {
        case Device::traction: return "traction";
        case Device::turret: return "turret";
        case Device::gripper: return "gripper";
        case Device::proximity: return "proximity";
        case Device::leds: return "leds";
        case Device::imu: return "imu";
        case Device::camera: return "camera";
    }
    return "?";
}

// Everything a controller sees in one tick.
struct SensorSnapshot {
    // Raw IR proximity readings, 0..8191, sensor i at bearing i*24 deg counter-clockwise from
    // the gripper. See proximity.hpp for the calibration curve (raw <-> distance).
    std::array<std::uint16_t, proximity_sensor_count> proximity{};
    CameraReading camera{};
    // Specific force measured by the accelerometer in the turret frame (x towards the
    // gripper, y to the left, z up), m/s^2. On flat ground at rest it reads (0, 0, +g).
    Eigen::Vector3f accelerometer{0.0f, 0.0f, 9.81f};
    GripperReading gripper{};
    float turret_angle = 0.0f;        // rad, heading of the tracks relative to the turret
    float left_track_speed = 0.0f;    // m/s, measured
    float right_track_speed = 0.0f;   // m/s, measured
    // Age of each device's latest data, seconds (index by Device). 0 = fresh this tick.
    std::array<float, device_count> age{};

    float age_of(Device d) const { return age[static_cast<std::size_t>(d)]; }
};

// ---- actuators ----------------------------------------------------------------------------
// hold is no new order: a close or an open under way goes on (jaws take time to move) and the
// jaws then stay; a grip persists until an open.
enum class GripperCommand : std::uint8_t { hold = 0, open = 1, close = 2 };

struct ActuatorCommands {
    float left_track_speed = 0.0f;   // m/s, positive drives forward along the tracks' heading
    float right_track_speed = 0.0f;  // m/s
    float turret_rotation_speed = 0.0f;  // rad/s, rotation of the tracks relative to the turret (CCW > 0)
    GripperCommand gripper = GripperCommand::hold;
    std::array<Colour, led_count> leds{};  // LED group i at i*45 deg counter-clockwise from the gripper

    // The safe state a backend commands at activation, deactivation and on a fault:
    // tracks and turret stopped, gripper unchanged, LEDs off.
    static constexpr ActuatorCommands safe() { return ActuatorCommands{}; }
};

// ---- status -------------------------------------------------------------------------------
enum class HalHealth : std::uint8_t { ok = 0, degraded = 1, fault = 2 };

enum class HalError : std::uint8_t {
    none = 0,
    not_configured,   // lifecycle call out of order
    not_active,
    stale_data,       // a device's data is older than the backend's limit
    device_missing,   // a device never reported
    device_error,     // a board reported an error flag
    bus_off,
    bus_error,        // error-passive, protocol or controller problems
    interface_down,
    transmit_failed,
    io_error,
};

constexpr const char* hal_error_name(HalError e) {
    switch (e) {
        case HalError::none: return "none";
        case HalError::not_configured: return "not_configured";
        case HalError::not_active: return "not_active";
        case HalError::stale_data: return "stale_data";
        case HalError::device_missing: return "device_missing";
        case HalError::device_error: return "device_error";
        case HalError::bus_off: return "bus_off";
        case HalError::bus_error: return "bus_error";
        case HalError::interface_down: return "interface_down";
        case HalError::transmit_failed: return "transmit_failed";
        case HalError::io_error: return "io_error";
    }
    return "?";
}

// Result of every HAL call: errors are values, never exceptions.
struct HalStatus {
    HalHealth health = HalHealth::ok;
    HalError error = HalError::none;
    Device device = Device::traction;  // meaningful when error concerns one device

    constexpr bool ok() const { return health == HalHealth::ok; }
    constexpr bool is_fault() const { return health == HalHealth::fault; }
    static constexpr HalStatus good() { return {}; }
    static constexpr HalStatus degraded(HalError e, Device d) { return {HalHealth::degraded, e, d}; }
    static constexpr HalStatus failed(HalError e, Device d = Device::traction) { return {HalHealth::fault, e, d}; }
};

// What a backend must offer. Lifecycle as in ros2_control's hardware components:
// configure (acquire resources) -> activate (command the safe state, start exchanging data)
// -> read/write each tick -> deactivate (command the safe state).
template <class H>
concept SBotHAL = requires(H& hal, const H& const_hal, SensorSnapshot& snapshot, const ActuatorCommands& commands) {
    { hal.configure() } -> std::same_as<HalStatus>;
    { hal.activate() } -> std::same_as<HalStatus>;
    { hal.deactivate() } -> std::same_as<HalStatus>;
    { hal.read(snapshot) } -> std::same_as<HalStatus>;
    { hal.write(commands) } -> std::same_as<HalStatus>;
    { const_hal.status() } -> std::same_as<HalStatus>;
};

}  // namespace swarmbot

// SPDX-License-Identifier: MIT
#pragma once
// The host's command messages, each message's encode beside its decode: TRACTION_CMD,
// TURRET_CMD, GRIPPER_CMD, LED_CMD <-> ActuatorCommands. Every signal is addressed by its name in
// the table (protocol.hpp). The encoders leave the counter and the CRC to seal() (e2e.hpp);
// the decoders expect a frame that classify() found valid. No allocation, no exceptions.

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

// One tick's commands as sent: the four command frames in table order, HOST_STATUS last.
using CommandFrames = std::array<Frame, command_frame_count>;

static_assert(detail::scaled_as(Msg::traction_cmd, "LeftSpeedCmd", resolution::track_speed) &&
              detail::scaled_as(Msg::traction_cmd, "RightSpeedCmd", resolution::track_speed));
static_assert(detail::scaled_as(Msg::turret_cmd, "TurretRotationCmd", resolution::turret_rate));

// ---- TRACTION_CMD ----------------------------------------------------------------------------------
inline Frame encode_traction_cmd(const ActuatorCommands& c) {
    Frame f = empty_frame(Msg::traction_cmd);
    set_physical(f, sig(Msg::traction_cmd, "LeftSpeedCmd"), c.left_track_speed);
    set_physical(f, sig(Msg::traction_cmd, "RightSpeedCmd"), c.right_track_speed);
    return f;
}
inline void decode_traction_cmd(const Frame& f, ActuatorCommands& c) {
    c.left_track_speed = static_cast<float>(get_physical(f, sig(Msg::traction_cmd, "LeftSpeedCmd")));
    c.right_track_speed = static_cast<float>(get_physical(f, sig(Msg::traction_cmd, "RightSpeedCmd")));
}

// ---- TURRET_CMD ------------------------------------------------------------------------------------
inline Frame encode_turret_cmd(const ActuatorCommands& c) {
    Frame f = empty_frame(Msg::turret_cmd);
    set_physical(f, sig(Msg::turret_cmd, "TurretRotationCmd"), c.turret_rotation_speed);
    return f;
}
inline void decode_turret_cmd(const Frame& f, ActuatorCommands& c) {
    c.turret_rotation_speed = static_cast<float>(get_physical(f, sig(Msg::turret_cmd, "TurretRotationCmd")));
}

// ---- GRIPPER_CMD -----------------------------------------------------------------------------------
// A command outside the table's values is sent as hold (resolution::reported_gripper).
inline Frame encode_gripper_cmd(const ActuatorCommands& c) {
    Frame f = empty_frame(Msg::gripper_cmd);
    set_raw(f, sig(Msg::gripper_cmd, "GripperCmd"), static_cast<std::int64_t>(resolution::reported_gripper(c.gripper)));
    return f;
}
inline void decode_gripper_cmd(const Frame& f, ActuatorCommands& c) {
    c.gripper = static_cast<GripperCommand>(get_raw(f, sig(Msg::gripper_cmd, "GripperCmd")));
}

// ---- LED_CMD ---------------------------------------------------------------------------------------
namespace detail {
// Led0..Led7 are walked by index: signal_run() checks they are consecutive rows in this order.
inline constexpr std::size_t led_first = signal_run(Msg::led_cmd, std::array<std::string_view, led_count>{
    "Led0", "Led1", "Led2", "Led3", "Led4", "Led5", "Led6", "Led7"});
}  // namespace detail

inline Frame encode_led_cmd(const ActuatorCommands& c) {
    Frame f = empty_frame(Msg::led_cmd);
    for (std::size_t i = 0; i < led_count; ++i) set_raw(f, sig_at(Msg::led_cmd, detail::led_first + i), static_cast<std::int64_t>(c.leds[i]) & 3);
    return f;
}
inline void decode_led_cmd(const Frame& f, ActuatorCommands& c) {
    for (std::size_t i = 0; i < led_count; ++i) c.leds[i] = static_cast<Colour>(get_raw(f, sig_at(Msg::led_cmd, detail::led_first + i)));
}

// ---- the four together ---------------------------------------------------------------------------
// The command frames of `c` in table order (out[0..3]; HOST_STATUS, out[4], is not touched), unsealed.
inline void encode_command_data(const ActuatorCommands& c, CommandFrames& out) {
    out[0] = encode_traction_cmd(c);
    out[1] = encode_turret_cmd(c);
    out[2] = encode_gripper_cmd(c);
    out[3] = encode_led_cmd(c);
}
inline ActuatorCommands decode_command_data(const CommandFrames& f) {
    ActuatorCommands c;
    decode_traction_cmd(f[0], c);
    decode_turret_cmd(f[1], c);
    decode_gripper_cmd(f[2], c);
    decode_led_cmd(f[3], c);
    return c;
}
static_assert(spec(Msg::traction_cmd).id < spec(Msg::turret_cmd).id && spec(Msg::turret_cmd).id < spec(Msg::gripper_cmd).id &&
              spec(Msg::gripper_cmd).id < spec(Msg::led_cmd).id && static_cast<std::size_t>(Msg::led_cmd) == 3 &&
              static_cast<std::size_t>(Msg::host_status) == command_frame_count - 1);

}  // namespace swarmbot::socketcan

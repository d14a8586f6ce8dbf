// SPDX-License-Identifier: MIT
#pragma once
// Typed encoding and decoding of the s-bot protocol: ActuatorCommands <-> command frames (host
// side and board side), sensor values <-> board frames, every frame sealed with its E2E counter
// and CRC (e2e.hpp) and, with a key, each sender's tick authenticated (authentication.hpp).
// Each message's encode and decode live side by side in its family's header, every signal
// addressed by its name in the table (protocol.hpp):
//   command_messages.hpp     TRACTION_CMD, TURRET_CMD, GRIPPER_CMD, LED_CMD
//   host_status_message.hpp  HOST_STATUS
//   board_status_message.hpp STATUS_TRACTION .. STATUS_CAMERA
//   sensor_messages.hpp      TRACTION_SPEED, TURRET_ANGLE, GRIPPER_STATE, PROXIMITY_A..D, IMU_ACCEL
//   camera_messages.hpp      CAMERA_LIGHT, CAMERA_BLOB; camera_list.hpp a whole camera list
// This header puts them together into one tick's frames; classify.hpp checks received frames,
// command_decoder.hpp is the board side's receiver, snapshot_assembler.hpp the host's.
// No allocation, no exceptions.

#include <array>
#include <cstddef>
#include <cstdint>
#include <span>

#include "swarmbot/hal.hpp"
#include "swarmbot/hal/socketcan/authentication.hpp"
#include "swarmbot/hal/socketcan/board_status_message.hpp"
#include "swarmbot/hal/socketcan/camera_list.hpp"
#include "swarmbot/hal/socketcan/camera_messages.hpp"
#include "swarmbot/hal/socketcan/classify.hpp"
#include "swarmbot/hal/socketcan/command_decoder.hpp"
#include "swarmbot/hal/socketcan/command_messages.hpp"
#include "swarmbot/hal/socketcan/e2e.hpp"
#include "swarmbot/hal/socketcan/frame.hpp"
#include "swarmbot/hal/socketcan/host_status_message.hpp"
#include "swarmbot/hal/socketcan/protocol.hpp"
#include "swarmbot/hal/socketcan/sensor_messages.hpp"
#include "swarmbot/hal/socketcan/signal_codec.hpp"

namespace swarmbot::socketcan {

// ---- host -> boards -------------------------------------------------------------------------------
// The frames of one tick's commands, HOST_STATUS last (with `report`), sealed; authenticated with `key`.
inline CommandFrames encode_commands(const ActuatorCommands& c, std::uint16_t host_tick, HostState state, std::uint8_t flags = 0,
                                     const MacKey* key = nullptr, HostReport report = {}) {
    CommandFrames out{};
    encode_command_data(c, out);
    for (std::size_t i = 0; i + 1 < command_frame_count; ++i) seal(out[i], messages[i], host_tick);
    Frame& h = out[command_frame_count - 1] = encode_host_status({host_tick, state, flags, report});
    if (key != nullptr) set_host_mac(h, host_mac(*key, host_tick, out));
    seal(h, spec(Msg::host_status), host_tick);
    return out;
}

// ---- boards -> host -------------------------------------------------------------------------------
using BoardStatuses = std::array<BoardStatus, board_count>;
using SensorFrames = std::array<Frame, max_sensor_frames>;

// Seals a board's frames of one tick (status first, data in table order, blobs by index):
// counters and CRCs, and with `key` the authentication code in the status.
inline void seal_board_tick(std::span<Frame> frames, std::uint16_t tick, const MacKey* key) {
    std::uint8_t blob = 0;
    for (std::size_t i = 1; i < frames.size(); ++i) {
        const bool is_blob = frames[i].id == spec(Msg::camera_blob).id;
        seal(frames[i], messages[message_index(frames[i].id)], tick, is_blob ? blob++ : 0);
    }
    const MessageSpec& st = messages[message_index(frames[0].id)];
    if (key != nullptr) {
        std::array<const Frame*, 2 + max_blob_frames> p{};
        for (std::size_t i = 0; i < frames.size(); ++i) p[i] = &frames[i];
        set_status_mac(frames[0], tick_mac(*key, MacDomain::boards, tick, std::span<const Frame* const>(p.data(), frames.size())));
    }
    seal(frames[0], st, tick);
}

// Everything the boards send in one tick, in the order a board emulator sends it: each board's
// status, then its data frames; sealed, and authenticated with `key`. Returns the number of
// frames written.
inline std::size_t encode_sensor_frames(const SensorSnapshot& s, std::uint16_t tick, const BoardStatuses& status, SensorFrames& out,
                                        const MacKey* key = nullptr) {
    std::size_t n = 0;
    std::size_t first = 0;
    auto open = [&](Device d) {
        first = n;
        out[n++] = encode_status(d, tick, status[static_cast<std::size_t>(d)]);
    };
    auto close = [&] { seal_board_tick(std::span<Frame>(out.data() + first, n - first), tick, key); };
    open(Device::traction);
    out[n++] = encode_traction_speed(s.left_track_speed, s.right_track_speed);
    close();
    open(Device::turret);
    out[n++] = encode_turret_angle(s.turret_angle);
    close();
    open(Device::gripper);
    out[n++] = encode_gripper_state(s.gripper);
    close();
    open(Device::proximity);
    for (std::size_t p = 0; p < proximity_part_count; ++p) out[n++] = encode_proximity(s.proximity, p);
    close();
    open(Device::leds);
    close();
    open(Device::imu);
    out[n++] = encode_imu(s.accelerometer);
    close();
    open(Device::camera);
    n += encode_camera(s.camera, std::span<Frame, 1 + max_blob_frames>(out.data() + n, 1 + max_blob_frames));
    close();
    return n;
}

}  // namespace swarmbot::socketcan

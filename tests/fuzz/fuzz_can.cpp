// SPDX-License-Identifier: MIT
// libFuzzer target: arbitrary frame sequences into the host's snapshot assembler (with and
// without authentication), the board-side command decoder and the error-frame decoder. Input:
// records of 12 bytes: [flags][id low][id high][len][8 data bytes]; flags bit 0 extended, bit 1
// remote, bit 2 error frame, bit 3 "end of tick" (build a snapshot, check it, advance), bit 4
// "seal" (set the frame's E2E counter from its data and its CRC, a blob frame's at the next place
// of its list: the fuzzer's values then pass the CRC and reach the tick logic). Invariants that
// must hold whatever arrives are checked with __builtin_trap().
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstring>

#include "swarmbot/hal/socketcan/can_error.hpp"
#include "swarmbot/hal/socketcan/codec.hpp"
#include "swarmbot/hal/socketcan/snapshot_assembler.hpp"

using namespace swarmbot;
using namespace swarmbot::socketcan;

namespace {
void check(bool ok) {
    if (!ok) __builtin_trap();
}

void check_snapshot(const SensorSnapshot& s, const SnapshotAssembler& a) {
    check(s.camera.count <= max_blobs);
    for (std::size_t i = 0; i < s.camera.count; ++i) {
        const Blob& b = s.camera.blobs[i];
        check(b.colour != Colour::off && static_cast<unsigned>(b.colour) < colour_count);
        check(b.bearing >= -pi && b.bearing < pi);
        check(b.distance >= 0.0f && b.distance <= sig(Msg::camera_blob, "DistanceA").max + 1e-4);
    }
    check(s.camera.light_bearing >= -pi && s.camera.light_bearing < pi);
    check(s.turret_angle >= -pi && s.turret_angle < pi);
    check(std::abs(s.left_track_speed) <= sig(Msg::traction_speed, "LeftSpeed").max + 1e-4 &&
          std::abs(s.right_track_speed) <= sig(Msg::traction_speed, "RightSpeed").max + 1e-4);
    check(s.gripper.aperture >= 0.0f && s.gripper.aperture <= sig(Msg::gripper_state, "Aperture").max + 1e-4);
    for (auto p : s.proximity) check(p <= proximity_raw_max);
    for (int i = 0; i < 3; ++i) check(std::isfinite(s.accelerometer[i]) && std::abs(s.accelerometer[i]) <= sig(Msg::imu_accel, "AccelX").max + 1e-4);
    for (float age : s.age) check(age >= 0.0f);
    const HalStatus h = a.health();
    check(h.ok() || h.is_fault());
    check(static_cast<unsigned>(h.device) < device_count);
}

std::uint32_t counted(const SnapshotAssembler& a) { return a.accepted() + a.malformed().total() + a.rejected().total(); }

// Seals a frame of a known message whose length is right (others stay as they are).
void seal_frame(Frame& f, std::uint8_t& next_blob) {
    const std::size_t i = message_index(f.id);
    if (f.extended || f.remote || i == message_count || f.len != messages[i].dlc) return;
    const MessageSpec& m = messages[i];
    const std::uint8_t counter = frame_counter(f, m);
    if (static_cast<Msg>(i) == Msg::camera_light) next_blob = 0;
    const std::uint8_t blob = static_cast<Msg>(i) == Msg::camera_blob ? static_cast<std::uint8_t>(next_blob++ % max_blob_frames) : 0;
    seal(f, m, counter, blob);
}
}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    MacKey key;
    for (std::size_t i = 0; i < key.bytes.size(); ++i) key.bytes[i] = static_cast<std::uint8_t>(i * 7 + 1);
    AssemblerConfig keyed;
    keyed.key = &key;
    SnapshotAssembler host, host_keyed(keyed);
    CommandDecoder board, board_keyed(&key);
    SensorSnapshot snapshot;
    std::uint32_t fed = 0;
    std::uint8_t next_blob = 0;
    for (std::size_t at = 0; at + 12 <= size; at += 12) {
        const std::uint8_t flags = data[at];
        Frame f;
        f.extended = flags & 1u;
        f.remote = flags & 2u;
        f.error = flags & 4u;
        f.id = static_cast<std::uint32_t>(data[at + 1]) | (static_cast<std::uint32_t>(data[at + 2]) << 8);
        f.len = data[at + 3];
        std::memcpy(f.data.data(), data + at + 4, 8);
        if (f.error) {
            const CanError e = decode_error_frame(f);
            check(e.kind != CanErrorKind::none && e.has(e.kind));
            continue;
        }
        if (flags & 16u) seal_frame(f, next_blob);
        const Classified c = classify(f);
        const FeedResult r = host.feed(f);
        host_keyed.feed(f);
        ++fed;
        if (!c.valid) check(r != FeedResult::accepted);
        const CommandFeed cf = board.feed(f);
        if (cf == CommandFeed::message) check(board.last_message().frames[command_frame_count - 1] == f);
        board_keyed.feed(f);
        if (flags & 8u) {
            for (SnapshotAssembler* a : {&host, &host_keyed}) {
                a->build(snapshot);
                check_snapshot(snapshot, *a);
                if (a->tick_complete()) check(a->seen(Device::camera));
                a->advance();
            }
        }
    }
    // Every frame counted once, in one class.
    check(counted(host) == fed && counted(host_keyed) == fed);
    check(host_keyed.ticks().forged <= fed);
    for (SnapshotAssembler* a : {&host, &host_keyed}) {
        a->build(snapshot);
        check_snapshot(snapshot, *a);
    }
    for (const CommandDecoder* b : {&board, &board_keyed}) {
        const ActuatorCommands& cmd = b->commands();
        check(std::abs(cmd.left_track_speed) <= sig(Msg::traction_cmd, "LeftSpeedCmd").max + 1e-4);
        check(static_cast<unsigned>(cmd.gripper) <= 2);
        check(b->host_status_count() <= fed);
    }
    return 0;
}

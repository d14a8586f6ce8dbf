#pragma once
// Typed encoding and decoding of the s-bot protocol: ActuatorCommands <-> command frames (host
// side and board side), sensor values <-> board frames. Every function works from the message
// table in protocol.hpp. No allocation, no exceptions.

#include <array>
#include <cstddef>
#include <cstdint>
#include <span>

#include "swarmbot/hal.hpp"
#include "swarmbot/hal/socketcan/frame.hpp"
#include "swarmbot/hal/socketcan/protocol.hpp"
#include "swarmbot/hal/socketcan/signal_codec.hpp"
#include "swarmbot/signal_resolution.hpp"

namespace swarmbot::socketcan {

// ---- validation ---------------------------------------------------------------------------------
// Why a received frame was ignored. Counted per kind by the receivers.
enum class Malformed : std::uint8_t {
    unsupported_format = 0,  // extended identifier, remote frame, or length above 8
    unknown_id,              // identifier not in the protocol (or not meant for this receiver)
    wrong_length,            // data length differs from the message's DLC
    out_of_range,            // a signal's value lies outside its documented range
    blob_sequence,           // camera blob frame out of order, of another list, or inconsistent
};
inline constexpr std::size_t malformed_kind_count = 5;

constexpr const char* malformed_name(Malformed m) {
    switch (m) {
        case Malformed::unsupported_format: return "unsupported_format";
        case Malformed::unknown_id: return "unknown_id";
        case Malformed::wrong_length: return "wrong_length";
        case Malformed::out_of_range: return "out_of_range";
        case Malformed::blob_sequence: return "blob_sequence";
    }
    return "?";
}

struct MalformedCounts {
    std::array<std::uint32_t, malformed_kind_count> count{};

    constexpr void add(Malformed m) { ++count[static_cast<std::size_t>(m)]; }
    constexpr std::uint32_t operator[](Malformed m) const { return count[static_cast<std::size_t>(m)]; }
    constexpr std::uint32_t total() const {
        std::uint32_t t = 0;
        for (auto c : count) t += c;
        return t;
    }
};

// Result of checking one frame against the table.
struct Classified {
    std::size_t index = message_count;  // index into `messages` when valid
    bool valid = false;
    Malformed why = Malformed::unknown_id;
};

// Checks format, identifier, length and the range of every signal.
constexpr Classified classify(const Frame& f) {
    if (f.extended || f.remote || f.error || f.len > max_frame_len) return {message_count, false, Malformed::unsupported_format};
    const std::size_t i = message_index(f.id);
    if (i == message_count) return {i, false, Malformed::unknown_id};
    const MessageSpec& m = messages[i];
    if (f.len != m.dlc) return {i, false, Malformed::wrong_length};
    for (const auto& s : m.signals)
        if (!raw_in_range(s, get_raw(f, s))) return {i, false, Malformed::out_of_range};
    return {i, true, Malformed::unknown_id};
}

// ---- small helpers ------------------------------------------------------------------------------
// Wraps an angle to [-pi, pi) (swarmbot/signal_resolution.hpp: the mock wraps the same way).
inline float wrap_angle(float a) { return resolution::wrap_angle(a); }

// A decoded bearing may be the +pi end of a range wider than pi: fold it back into [-pi, pi).
inline float decoded_bearing(double v) {
    float f = static_cast<float>(v);
    return f >= pi ? f - 2.0f * pi : f;
}

// Every physical signal is packed with the scaling of the quantity it carries, the one the mock
// quantises its readings and commands with: the values a controller sees over CAN are those it
// sees in-process, bit for bit.
namespace detail {
constexpr bool scaled_as(Msg m, std::size_t i, const resolution::FixedPoint& fp) { return scaling(spec(m).signals[i]) == fp; }
}  // namespace detail
static_assert(detail::scaled_as(Msg::traction_cmd, 0, resolution::track_speed) && detail::scaled_as(Msg::traction_cmd, 1, resolution::track_speed));
static_assert(detail::scaled_as(Msg::turret_cmd, 0, resolution::turret_rate));
static_assert(detail::scaled_as(Msg::traction_speed, 0, resolution::track_speed) && detail::scaled_as(Msg::traction_speed, 1, resolution::track_speed));
static_assert(detail::scaled_as(Msg::turret_angle, 0, resolution::angle));
static_assert(detail::scaled_as(Msg::gripper_state, 0, resolution::aperture));
static_assert(detail::scaled_as(Msg::proximity_a, 0, resolution::proximity) && detail::scaled_as(Msg::proximity_d, 2, resolution::proximity));
static_assert(detail::scaled_as(Msg::imu_accel, 0, resolution::acceleration) && detail::scaled_as(Msg::imu_accel, 2, resolution::acceleration));
static_assert(detail::scaled_as(Msg::camera_light, 0, resolution::angle));
static_assert(detail::scaled_as(Msg::camera_blob, 3, resolution::blob_bearing) && detail::scaled_as(Msg::camera_blob, 4, resolution::blob_distance));
static_assert(detail::scaled_as(Msg::camera_blob, 6, resolution::blob_bearing) && detail::scaled_as(Msg::camera_blob, 7, resolution::blob_distance));

constexpr Frame empty_frame(Msg m) {
    Frame f{};
    f.id = spec(m).id;
    f.len = spec(m).dlc;
    return f;
}

inline const SignalSpec& sig(Msg m, std::size_t i) { return spec(m).signals[i]; }

// ---- host -> boards: commands --------------------------------------------------------------------
enum class HostState : std::uint8_t { inactive = 0, active = 1, safe_stop = 2 };

using CommandFrames = std::array<Frame, command_frame_count>;

// The frames of one tick's commands, HOST_STATUS last.
inline CommandFrames encode_commands(const ActuatorCommands& c, std::uint16_t host_tick, HostState state) {
    CommandFrames out{};
    Frame& t = out[0] = empty_frame(Msg::traction_cmd);
    set_physical(t, sig(Msg::traction_cmd, 0), c.left_track_speed);
    set_physical(t, sig(Msg::traction_cmd, 1), c.right_track_speed);
    Frame& r = out[1] = empty_frame(Msg::turret_cmd);
    set_physical(r, sig(Msg::turret_cmd, 0), c.turret_rotation_speed);
    Frame& g = out[2] = empty_frame(Msg::gripper_cmd);
    set_raw(g, sig(Msg::gripper_cmd, 0), static_cast<std::int64_t>(resolution::reported_gripper(c.gripper)));
    Frame& l = out[3] = empty_frame(Msg::led_cmd);
    for (std::size_t i = 0; i < led_count; ++i) set_raw(l, sig(Msg::led_cmd, i), static_cast<std::int64_t>(c.leds[i]) & 3);
    Frame& h = out[4] = empty_frame(Msg::host_status);
    set_raw(h, sig(Msg::host_status, 0), host_tick);
    set_raw(h, sig(Msg::host_status, 1), static_cast<std::int64_t>(state));
    return out;
}

// Board side: collects the host's command frames (what a board, or the emulator, receives).
class CommandDecoder {
public:
    // Feeds one frame; returns true when it was a valid command frame. Frames of other
    // senders (sensor data of other boards) are ignored without counting; malformed command
    // frames are counted.
    bool feed(const Frame& f) {
        const Classified c = classify(f);
        if (!c.valid) {
            // Only the host's identifier range concerns a board; the rest is other traffic.
            if (!f.extended && f.id < 0x100) malformed_.add(c.why);
            return false;
        }
        const Msg m = static_cast<Msg>(c.index);
        switch (m) {
            case Msg::traction_cmd:
                commands_.left_track_speed = static_cast<float>(get_physical(f, sig(m, 0)));
                commands_.right_track_speed = static_cast<float>(get_physical(f, sig(m, 1)));
                break;
            case Msg::turret_cmd: commands_.turret_rotation_speed = static_cast<float>(get_physical(f, sig(m, 0))); break;
            case Msg::gripper_cmd: commands_.gripper = static_cast<GripperCommand>(get_raw(f, sig(m, 0))); break;
            case Msg::led_cmd:
                for (std::size_t i = 0; i < led_count; ++i) commands_.leds[i] = static_cast<Colour>(get_raw(f, sig(m, i)));
                break;
            case Msg::host_status:
                host_tick_ = static_cast<std::uint16_t>(get_raw(f, sig(m, 0)));
                host_state_ = static_cast<HostState>(get_raw(f, sig(m, 1)));
                ++host_status_count_;
                break;
            default: return false;  // another board's data
        }
        return true;
    }

    const ActuatorCommands& commands() const { return commands_; }
    std::uint16_t host_tick() const { return host_tick_; }
    HostState host_state() const { return host_state_; }
    std::uint32_t host_status_count() const { return host_status_count_; }  // HOST_STATUS frames seen
    const MalformedCounts& malformed() const { return malformed_; }

private:
    ActuatorCommands commands_ = ActuatorCommands::safe();
    std::uint16_t host_tick_ = 0;
    HostState host_state_ = HostState::inactive;
    std::uint32_t host_status_count_ = 0;
    MalformedCounts malformed_{};
};

// ---- boards -> host: sensor data ------------------------------------------------------------------
enum class BoardState : std::uint8_t { booting = 0, operational = 1, safe_state = 2, fault = 3 };

// Error flags of a board's status frame (bits of ErrorFlags, byte 2 of the status frame).
enum BoardError : std::uint8_t {
    board_error_over_current = 1u << 0,
    board_error_over_temperature = 1u << 1,
    board_error_sensor_fault = 1u << 2,
    board_error_command_timeout = 1u << 3,
    board_error_supply_voltage = 1u << 4,
    board_error_internal = 1u << 5,
};

struct BoardStatus {
    std::uint8_t error_flags = 0;  // BoardError bits
    BoardState state = BoardState::operational;
};

constexpr Node board_node(Device d) { return static_cast<Node>(static_cast<unsigned>(d) + 1); }
constexpr Device node_device(Node n) { return static_cast<Device>(static_cast<unsigned>(n) - 1); }
constexpr Msg status_msg(Device d) { return static_cast<Msg>(static_cast<unsigned>(Msg::status_traction) + static_cast<unsigned>(d)); }

inline Frame encode_status(Device d, std::uint16_t tick, BoardStatus s) {
    const Msg m = status_msg(d);
    Frame f = empty_frame(m);
    set_raw(f, sig(m, 0), tick);
    for (std::size_t b = 0; b < 6; ++b) set_raw(f, sig(m, 1 + b), (s.error_flags >> b) & 1u);
    set_raw(f, sig(m, 7), static_cast<std::int64_t>(s.state) & 3);
    return f;
}

inline Frame encode_traction_speed(float left, float right) {
    Frame f = empty_frame(Msg::traction_speed);
    set_physical(f, sig(Msg::traction_speed, 0), left);
    set_physical(f, sig(Msg::traction_speed, 1), right);
    return f;
}
inline Frame encode_turret_angle(float angle) {
    Frame f = empty_frame(Msg::turret_angle);
    set_physical(f, sig(Msg::turret_angle, 0), wrap_angle(angle));
    return f;
}
inline Frame encode_gripper_state(const GripperReading& g) {
    Frame f = empty_frame(Msg::gripper_state);
    set_physical(f, sig(Msg::gripper_state, 0), g.aperture);
    set_raw(f, sig(Msg::gripper_state, 1), g.object_between_jaws ? 1 : 0);
    set_raw(f, sig(Msg::gripper_state, 2), g.connected ? 1 : 0);
    return f;
}
// Part p (0..3) of the proximity readings: sensors 4p .. min(4p+3, 14).
inline Frame encode_proximity(const std::array<std::uint16_t, proximity_sensor_count>& prox, std::size_t part) {
    const Msg m = static_cast<Msg>(static_cast<unsigned>(Msg::proximity_a) + part);
    Frame f = empty_frame(m);
    for (std::size_t i = 0; i < spec(m).signals.size(); ++i) set_physical(f, sig(m, i), prox[4 * part + i]);
    return f;
}
inline Frame encode_imu(const Eigen::Vector3f& a) {
    Frame f = empty_frame(Msg::imu_accel);
    for (int i = 0; i < 3; ++i) set_physical(f, sig(Msg::imu_accel, static_cast<std::size_t>(i)), a[i]);
    return f;
}

// The camera's frames: CAMERA_LIGHT, then the blob frames in order. Blobs with colour `off`
// are not sent (the camera never reports an unlit LED); at most max_blobs are sent.
// Returns the number of frames written to `out` (1 + ceil(blobs / 2)).
inline std::size_t encode_camera(const CameraReading& cam, std::uint8_t list_id, std::span<Frame, 1 + max_blob_frames> out) {
    std::array<const Blob*, max_blobs> lit{};
    std::size_t n = 0;
    for (std::size_t i = 0; i < cam.count && i < max_blobs; ++i)
        if (cam.blobs[i].colour != Colour::off) lit[n++] = &cam.blobs[i];
    list_id &= 0x0F;
    Frame& light = out[0] = empty_frame(Msg::camera_light);
    set_physical(light, sig(Msg::camera_light, 0), wrap_angle(cam.light_bearing));
    set_raw(light, sig(Msg::camera_light, 1), cam.light_visible ? 1 : 0);
    set_raw(light, sig(Msg::camera_light, 2), static_cast<std::int64_t>(n));
    set_raw(light, sig(Msg::camera_light, 3), list_id);
    const std::size_t frames = (n + 1) / 2;
    for (std::size_t k = 0; k < frames; ++k) {
        Frame& f = out[1 + k] = empty_frame(Msg::camera_blob);
        set_raw(f, sig(Msg::camera_blob, 0), static_cast<std::int64_t>(k));
        set_raw(f, sig(Msg::camera_blob, 1), list_id);
        for (std::size_t j = 0; j < 2; ++j) {
            const std::size_t b = 2 * k + j;
            if (b >= n) break;  // odd count: blob B of the last frame stays off
            set_raw(f, sig(Msg::camera_blob, 2 + 3 * j), static_cast<std::int64_t>(lit[b]->colour) & 3);
            set_physical(f, sig(Msg::camera_blob, 3 + 3 * j), wrap_angle(lit[b]->bearing));
            set_physical(f, sig(Msg::camera_blob, 4 + 3 * j), lit[b]->distance);
        }
        set_raw(f, sig(Msg::camera_blob, 8), static_cast<std::int64_t>(frames));
    }
    return 1 + frames;
}

using BoardStatuses = std::array<BoardStatus, board_count>;
using SensorFrames = std::array<Frame, max_sensor_frames>;

// Everything the boards send in one tick, in the order a board emulator sends it: each board's
// data frames, then its status frame. Returns the number of frames written.
inline std::size_t encode_sensor_frames(const SensorSnapshot& s, std::uint16_t tick, const BoardStatuses& status, SensorFrames& out) {
    std::size_t n = 0;
    auto st = [&](Device d) { out[n++] = encode_status(d, tick, status[static_cast<std::size_t>(d)]); };
    out[n++] = encode_traction_speed(s.left_track_speed, s.right_track_speed);
    st(Device::traction);
    out[n++] = encode_turret_angle(s.turret_angle);
    st(Device::turret);
    out[n++] = encode_gripper_state(s.gripper);
    st(Device::gripper);
    for (std::size_t p = 0; p < 4; ++p) out[n++] = encode_proximity(s.proximity, p);
    st(Device::proximity);
    st(Device::leds);
    out[n++] = encode_imu(s.accelerometer);
    st(Device::imu);
    n += encode_camera(s.camera, static_cast<std::uint8_t>(tick & 0x0F), std::span<Frame, 1 + max_blob_frames>(out.data() + n, 1 + max_blob_frames));
    st(Device::camera);
    return n;
}

}  // namespace swarmbot::socketcan

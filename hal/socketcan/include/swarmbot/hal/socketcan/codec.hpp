// SPDX-License-Identifier: MIT
#pragma once
// Typed encoding and decoding of the s-bot protocol: ActuatorCommands <-> command frames (host
// side and board side), sensor values <-> board frames, every frame sealed with its E2E counter
// and CRC (e2e.hpp) and, with a key, each sender's tick authenticated (authentication.hpp).
// Every function works from the message table in protocol.hpp. No allocation, no exceptions.

#include <array>
#include <cstddef>
#include <cstdint>
#include <span>

#include "swarmbot/hal.hpp"
#include "swarmbot/hal/socketcan/authentication.hpp"
#include "swarmbot/hal/socketcan/e2e.hpp"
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
    blob_sequence,           // camera blob frame out of order, before its list's header, or inconsistent
    bad_crc,                 // the E2E CRC does not match: corrupted, or not written by the protocol's sender
};
inline constexpr std::size_t malformed_kind_count = 6;

constexpr const char* malformed_name(Malformed m) {
    switch (m) {
        case Malformed::unsupported_format: return "unsupported_format";
        case Malformed::unknown_id: return "unknown_id";
        case Malformed::wrong_length: return "wrong_length";
        case Malformed::out_of_range: return "out_of_range";
        case Malformed::blob_sequence: return "blob_sequence";
        case Malformed::bad_crc: return "bad_crc";
    }
    return "?";
}

// Counts per kind of an enum class whose values are 0..N-1.
template <class Kind, std::size_t N>
struct KindCounts {
    std::array<std::uint32_t, N> count{};

    constexpr void add(Kind k) { ++count[static_cast<std::size_t>(k)]; }
    constexpr std::uint32_t operator[](Kind k) const { return count[static_cast<std::size_t>(k)]; }
    constexpr std::uint32_t total() const {
        std::uint32_t t = 0;
        for (auto c : count) t += c;
        return t;
    }
};
using MalformedCounts = KindCounts<Malformed, malformed_kind_count>;

// Result of checking one frame against the table.
struct Classified {
    std::size_t index = message_count;  // index into `messages` when valid
    bool valid = false;
    Malformed why = Malformed::unknown_id;
};

// Checks format, identifier, length, the E2E CRC and the range of every signal. A CAMERA_BLOB
// frame's CRC depends on its place in the list, which only the receiver's list knows: its CRC is
// checked there (SnapshotAssembler), not here.
inline Classified classify(const Frame& f) {
    if (f.extended || f.remote || f.error || f.len > max_frame_len) return {message_count, false, Malformed::unsupported_format};
    const std::size_t i = message_index(f.id);
    if (i == message_count) return {i, false, Malformed::unknown_id};
    const MessageSpec& m = messages[i];
    if (f.len != m.dlc) return {i, false, Malformed::wrong_length};
    if (i != static_cast<std::size_t>(Msg::camera_blob) && !crc_ok(f, m)) return {i, false, Malformed::bad_crc};
    for (const auto& s : m.signals)
        if (!raw_in_range(s, get_raw(f, s))) return {i, false, Malformed::out_of_range};
    return {i, true, Malformed::unknown_id};
}

// ---- small helpers ------------------------------------------------------------------------------
// Angles are wrapped before encoding and decoded bearings folded back into [-pi, pi) as the
// mock quantises them (swarmbot/signal_resolution.hpp: board_angle, decoded_bearing).
inline float wrap_angle(float a) { return resolution::board_angle(a); }
using resolution::decoded_bearing;

// Every physical signal is packed with the scaling of the quantity it carries, the one the mock
// quantises its readings and commands with: the values a controller sees over CAN are those it
// sees in-process, bit for bit.
namespace detail {
consteval bool scaled_as(Msg m, std::string_view name, const resolution::FixedPoint& fp) {
    return scaling(spec(m).signals[checked_signal_no(m, name)]) == fp;
}
}  // namespace detail
static_assert(detail::scaled_as(Msg::traction_cmd, "LeftSpeedCmd", resolution::track_speed) &&
              detail::scaled_as(Msg::traction_cmd, "RightSpeedCmd", resolution::track_speed));
static_assert(detail::scaled_as(Msg::turret_cmd, "TurretRotationCmd", resolution::turret_rate));
static_assert(detail::scaled_as(Msg::traction_speed, "LeftSpeed", resolution::track_speed) &&
              detail::scaled_as(Msg::traction_speed, "RightSpeed", resolution::track_speed));
static_assert(detail::scaled_as(Msg::turret_angle, "TurretAngle", resolution::angle));
static_assert(detail::scaled_as(Msg::gripper_state, "Aperture", resolution::aperture));
static_assert(detail::scaled_as(Msg::proximity_a, "Prox0", resolution::proximity) &&
              detail::scaled_as(Msg::proximity_d, "Prox14", resolution::proximity));
static_assert(detail::scaled_as(Msg::imu_accel, "AccelX", resolution::acceleration) &&
              detail::scaled_as(Msg::imu_accel, "AccelZ", resolution::acceleration));
static_assert(detail::scaled_as(Msg::camera_light, "LightBearing", resolution::angle));
static_assert(detail::scaled_as(Msg::camera_blob, "BearingA", resolution::blob_bearing) &&
              detail::scaled_as(Msg::camera_blob, "DistanceA", resolution::blob_distance));
static_assert(detail::scaled_as(Msg::camera_blob, "BearingB", resolution::blob_bearing) &&
              detail::scaled_as(Msg::camera_blob, "DistanceB", resolution::blob_distance));

constexpr Frame empty_frame(Msg m) {
    Frame f{};
    f.id = spec(m).id;
    f.len = spec(m).dlc;
    return f;
}

// The signal of message m called `name` (looked up when the program is compiled).
consteval const SignalSpec& sig(Msg m, std::string_view name) { return spec(m).signals[detail::checked_signal_no(m, name)]; }
// Message m's signal at index i: for the families of signal_run(), first + k.
inline const SignalSpec& sig_at(Msg m, std::size_t i) { return spec(m).signals[i]; }

// The families the codec walks by index (signal_run() checks their order in the table).
namespace detail {
inline constexpr std::size_t led_first = signal_run(Msg::led_cmd, std::array<std::string_view, led_count>{
    "Led0", "Led1", "Led2", "Led3", "Led4", "Led5", "Led6", "Led7"});
inline constexpr std::size_t accel_first = signal_run(Msg::imu_accel, std::array<std::string_view, 3>{"AccelX", "AccelY", "AccelZ"});
inline constexpr std::size_t error_flag_first = signal_run(Msg::status_traction, std::array<std::string_view, 6>{
    "ErrOverCurrent", "ErrOverTemperature", "ErrSensorFault", "ErrCommandTimeout", "ErrSupplyVoltage", "ErrInternal"});
// Blob A's colour, bearing and distance, then blob B's, `blob_stride` rows on.
inline constexpr std::size_t blob_first = signal_run(Msg::camera_blob, std::array<std::string_view, 6>{
    "ColourA", "BearingA", "DistanceA", "ColourB", "BearingB", "DistanceB"});
inline constexpr std::size_t blob_stride = 3;
// Proximity part p's sensors 4p, 4p + 1, ... from the first row of its message.
static_assert(signal_run(Msg::proximity_a, std::array<std::string_view, 4>{"Prox0", "Prox1", "Prox2", "Prox3"}) == 0 &&
              signal_run(Msg::proximity_b, std::array<std::string_view, 4>{"Prox4", "Prox5", "Prox6", "Prox7"}) == 0 &&
              signal_run(Msg::proximity_c, std::array<std::string_view, 4>{"Prox8", "Prox9", "Prox10", "Prox11"}) == 0 &&
              signal_run(Msg::proximity_d, std::array<std::string_view, 3>{"Prox12", "Prox13", "Prox14"}) == 0);
// Every board's status message has the same rows (board_status_signals).
static_assert([] {
    for (std::size_t d = 0; d < board_count; ++d)
        if (spec(static_cast<Msg>(static_cast<std::size_t>(Msg::status_traction) + d)).signals.data() !=
            spec(Msg::status_traction).signals.data())
            return false;
    return true;
}());
}  // namespace detail

// ---- host -> boards: commands --------------------------------------------------------------------
// waiting and stalled: in lockstep, no whole board tick arrived since HostTick (the one answered
// last); the controller is paused. Waiting repeats the last commands, stalled (after the stale
// limit) commands the safe state. Neither answers a tick.
enum class HostState : std::uint8_t { inactive = 0, active = 1, safe_stop = 2, waiting = 3, stalled = 4 };

constexpr bool answers_tick(HostState s) { return s == HostState::active || s == HostState::safe_stop; }

// What the host has seen on its bus, reported in every HOST_STATUS (bits of its Seen* signals,
// in their order from bit 24; sticky: once seen, reported for the rest of the run).
enum HostFlag : std::uint8_t {
    host_flag_foreign_host = 1u << 0,    // frames of its own robot's host messages from another sender
    host_flag_board_conflict = 1u << 1,  // two different copies of a board frame in one tick
    host_flag_invalid_frames = 1u << 2,  // frames failing their CRC or the table
    host_flag_rx_overflow = 1u << 3,     // its socket dropped received frames
    host_flag_forged = 1u << 4,          // board ticks failing their authentication code
    host_flag_board_restart = 1u << 5,   // a board restarted after its first tick
};
inline constexpr std::size_t host_flag_count = 6;

using CommandFrames = std::array<Frame, command_frame_count>;

// What HOST_STATUS says the controller does: its active state (a value of active_state_values)
// and its strategy (a value of strategy_values); state_report.hpp derives them from a Controller.
struct HostReport {
    std::uint8_t active_state = active_state_none;
    std::uint8_t strategy = 0;
    friend constexpr bool operator==(const HostReport&, const HostReport&) = default;
};

namespace detail {
// The Seen* flags, in the order of their HostFlag bits.
inline constexpr std::size_t host_status_flag_signal = signal_run(Msg::host_status, std::array<std::string_view, 6>{
    "SeenForeignHost", "SeenBoardConflict", "SeenInvalidFrames", "SeenRxOverflow", "SeenForgedFrames", "SeenBoardRestart"});
inline std::uint32_t host_mac(const MacKey& key, std::uint16_t tick, const CommandFrames& f) {
    const std::array<const Frame*, command_frame_count> p{&f[0], &f[1], &f[2], &f[3], &f[4]};
    return tick_mac(key, MacDomain::host, tick, p);
}
}  // namespace detail

// The frames of one tick's commands, HOST_STATUS last (with `report`), sealed; authenticated with `key`.
inline CommandFrames encode_commands(const ActuatorCommands& c, std::uint16_t host_tick, HostState state, std::uint8_t flags = 0,
                                     const MacKey* key = nullptr, HostReport report = {}) {
    CommandFrames out{};
    Frame& t = out[0] = empty_frame(Msg::traction_cmd);
    set_physical(t, sig(Msg::traction_cmd, "LeftSpeedCmd"), c.left_track_speed);
    set_physical(t, sig(Msg::traction_cmd, "RightSpeedCmd"), c.right_track_speed);
    Frame& r = out[1] = empty_frame(Msg::turret_cmd);
    set_physical(r, sig(Msg::turret_cmd, "TurretRotationCmd"), c.turret_rotation_speed);
    Frame& g = out[2] = empty_frame(Msg::gripper_cmd);
    set_raw(g, sig(Msg::gripper_cmd, "GripperCmd"), static_cast<std::int64_t>(resolution::reported_gripper(c.gripper)));
    Frame& l = out[3] = empty_frame(Msg::led_cmd);
    for (std::size_t i = 0; i < led_count; ++i) set_raw(l, sig_at(Msg::led_cmd, detail::led_first + i), static_cast<std::int64_t>(c.leds[i]) & 3);
    for (std::size_t i = 0; i < 4; ++i) seal(out[i], messages[i], host_tick);
    Frame& h = out[4] = empty_frame(Msg::host_status);
    set_raw(h, sig(Msg::host_status, "HostTick"), host_tick);
    set_raw(h, sig(Msg::host_status, "HostState"), static_cast<std::int64_t>(state));
    for (std::size_t b = 0; b < host_flag_count; ++b) set_raw(h, sig_at(Msg::host_status, detail::host_status_flag_signal + b), (flags >> b) & 1u);
    set_raw(h, sig(Msg::host_status, "ActiveState"), report.active_state);
    set_raw(h, sig(Msg::host_status, "Strategy"), report.strategy);
    if (key != nullptr) set_raw(h, *mac_signal(spec(Msg::host_status)), detail::host_mac(*key, host_tick, out));
    seal(h, spec(Msg::host_status), host_tick);
    return out;
}

// One HOST_STATUS as the boards received it, with the commands of its tick when they all arrived.
struct HostMessage {
    std::uint16_t tick = 0;
    HostState state = HostState::inactive;
    std::uint8_t flags = 0;            // HostFlag bits
    HostReport report{};               // the controller's active state and strategy
    bool complete = false;             // the tick's four command frames arrived (and, with a key, verified)
    ActuatorCommands commands = ActuatorCommands::safe();  // when complete
    CommandFrames frames{};            // what arrived, HOST_STATUS last (for comparing duplicates)
};

// Why the board side ignored a host-range frame (besides Malformed kinds).
enum class HostReject : std::uint8_t {
    incomplete = 0,  // a HOST_STATUS whose tick's command frames did not all arrive
    conflicting,     // a second, different command frame for one tick: a second host
    forged,          // a HOST_STATUS whose authentication code is wrong
};
inline constexpr std::size_t host_reject_kind_count = 3;
constexpr const char* host_reject_name(HostReject r) {
    switch (r) {
        case HostReject::incomplete: return "incomplete";
        case HostReject::conflicting: return "conflicting";
        case HostReject::forged: return "forged";
    }
    return "?";
}
using HostRejectCounts = KindCounts<HostReject, host_reject_kind_count>;

enum class CommandFeed : std::uint8_t { staged, message, rejected, board_frame };

// Board side: collects the host's command frames (what a board, or the emulator, receives). The
// command frames of a tick are collected by their counter until the HOST_STATUS of that tick.
class CommandDecoder {
public:
    explicit CommandDecoder(const MacKey* key = nullptr) : key_(key) {}

    // Feeds one frame. `message`: a HOST_STATUS was taken in (last_message(); with a key only
    // when its code verified). `board_frame`: a valid frame of the boards' range (another board's,
    // or, for the emulator, somebody else's). Malformed host-range frames are counted.
    CommandFeed feed(const Frame& f) {
        const Classified c = classify(f);
        const bool host_range = !f.extended && f.id < 0x100;
        if (!c.valid) {
            if (host_range || c.index < message_count) {
                if (c.index < message_count && messages[c.index].sender != Node::host) return CommandFeed::board_frame;
                malformed_.add(c.why);
            }
            return CommandFeed::rejected;
        }
        const Msg m = static_cast<Msg>(c.index);
        if (m == Msg::host_status) return feed_status(f);
        if (c.index >= command_frame_count) return CommandFeed::board_frame;
        const std::uint8_t counter = frame_counter(f, spec(m));
        if (staged_mask_ != 0 && counter != staged_counter_) staged_mask_ = 0;  // a newer set began: the old one is incomplete
        staged_counter_ = counter;
        const std::uint8_t bit = static_cast<std::uint8_t>(1u << c.index);
        if (staged_mask_ & bit) {
            if (staged_[c.index] == f) return CommandFeed::staged;  // an identical repeat
            rejected_.add(HostReject::conflicting);
            alternative_[c.index] = f;
            alternative_mask_ = static_cast<std::uint8_t>(alternative_mask_ | bit);
            return CommandFeed::rejected;
        }
        staged_[c.index] = f;
        staged_mask_ = static_cast<std::uint8_t>(staged_mask_ | bit);
        alternative_mask_ = static_cast<std::uint8_t>(alternative_mask_ & ~bit);
        return CommandFeed::staged;
    }

    const HostMessage& last_message() const { return last_; }
    const ActuatorCommands& commands() const { return commands_; }  // of the latest complete message
    std::uint16_t host_tick() const { return last_.tick; }
    HostState host_state() const { return last_.state; }
    std::uint32_t host_status_count() const { return host_status_count_; }  // HOST_STATUS frames taken in
    const MalformedCounts& malformed() const { return malformed_; }
    const HostRejectCounts& rejected() const { return rejected_; }

private:
    CommandFeed feed_status(const Frame& f) {
        HostMessage msg;
        msg.tick = static_cast<std::uint16_t>(get_raw(f, sig(Msg::host_status, "HostTick")));
        msg.state = static_cast<HostState>(get_raw(f, sig(Msg::host_status, "HostState")));
        for (std::size_t b = 0; b < host_flag_count; ++b)
            msg.flags = static_cast<std::uint8_t>(msg.flags | (get_raw(f, sig_at(Msg::host_status, detail::host_status_flag_signal + b)) << b));
        msg.report.active_state = static_cast<std::uint8_t>(get_raw(f, sig(Msg::host_status, "ActiveState")));
        msg.report.strategy = static_cast<std::uint8_t>(get_raw(f, sig(Msg::host_status, "Strategy")));
        msg.complete = staged_mask_ == 0x0F && staged_counter_ == (msg.tick & 0x0F);
        for (std::size_t i = 0; i < 4; ++i) msg.frames[i] = staged_[i];
        msg.frames[4] = f;
        const std::uint8_t alternatives = msg.complete ? alternative_mask_ : 0;
        if (key_ != nullptr) {
            if (!msg.complete) {  // nothing to verify the code with
                rejected_.add(HostReject::incomplete);
                return CommandFeed::rejected;
            }
            if (!verify(msg, alternatives)) {  // the commands stay: the genuine HOST_STATUS may follow
                rejected_.add(HostReject::forged);
                return CommandFeed::rejected;
            }
        } else if (!msg.complete) {
            rejected_.add(HostReject::incomplete);
        }
        staged_mask_ = 0;
        alternative_mask_ = 0;
        if (msg.complete) msg.commands = decode(msg.frames);
        last_ = msg;
        if (msg.complete) commands_ = msg.commands;
        ++host_status_count_;
        return CommandFeed::message;
    }

    // The code over the frames as staged, else with the conflicting copies swapped in: one at a
    // time, then all (a second host's whole set first, the genuine one second).
    bool verify(HostMessage& msg, std::uint8_t alternatives) const {
        const auto mac = static_cast<std::uint32_t>(get_raw(msg.frames[4], *mac_signal(spec(Msg::host_status))));
        const auto verifies_with = [&](std::uint8_t swap) {
            CommandFrames trial = msg.frames;
            for (std::size_t i = 0; i < 4; ++i)
                if (swap & (1u << i)) trial[i] = alternative_[i];
            if (detail::host_mac(*key_, msg.tick, trial) != mac) return false;
            msg.frames = trial;
            return true;
        };
        if (verifies_with(0)) return true;
        for (std::size_t i = 0; i < 4; ++i)
            if ((alternatives & (1u << i)) && verifies_with(static_cast<std::uint8_t>(1u << i))) return true;
        return (alternatives & (alternatives - 1)) != 0 && verifies_with(alternatives);
    }

    static ActuatorCommands decode(const CommandFrames& f) {
        ActuatorCommands c;
        c.left_track_speed = static_cast<float>(get_physical(f[0], sig(Msg::traction_cmd, "LeftSpeedCmd")));
        c.right_track_speed = static_cast<float>(get_physical(f[0], sig(Msg::traction_cmd, "RightSpeedCmd")));
        c.turret_rotation_speed = static_cast<float>(get_physical(f[1], sig(Msg::turret_cmd, "TurretRotationCmd")));
        c.gripper = static_cast<GripperCommand>(get_raw(f[2], sig(Msg::gripper_cmd, "GripperCmd")));
        for (std::size_t i = 0; i < led_count; ++i) c.leds[i] = static_cast<Colour>(get_raw(f[3], sig_at(Msg::led_cmd, detail::led_first + i)));
        return c;
    }

    const MacKey* key_ = nullptr;
    CommandFrames staged_{};
    CommandFrames alternative_{};
    std::uint8_t staged_mask_ = 0;
    std::uint8_t alternative_mask_ = 0;
    std::uint8_t staged_counter_ = 0;
    HostMessage last_{};
    ActuatorCommands commands_ = ActuatorCommands::safe();
    std::uint32_t host_status_count_ = 0;
    MalformedCounts malformed_{};
    HostRejectCounts rejected_{};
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

// A board's status frame, sealed, without an authentication code (encode_sensor_frames sets it).
inline Frame encode_status(Device d, std::uint16_t tick, BoardStatus s) {
    const Msg m = status_msg(d);
    Frame f = empty_frame(m);
    set_raw(f, sig(Msg::status_traction, "Tick"), tick);
    for (std::size_t b = 0; b < 6; ++b) set_raw(f, sig_at(m, detail::error_flag_first + b), (s.error_flags >> b) & 1u);
    set_raw(f, sig(Msg::status_traction, "BoardState"), static_cast<std::int64_t>(s.state) & 3);
    seal(f, spec(m), tick);
    return f;
}

// The data encoders below leave the counter and the CRC to seal() (encode_sensor_frames does it).
inline Frame encode_traction_speed(float left, float right) {
    Frame f = empty_frame(Msg::traction_speed);
    set_physical(f, sig(Msg::traction_speed, "LeftSpeed"), left);
    set_physical(f, sig(Msg::traction_speed, "RightSpeed"), right);
    return f;
}
inline Frame encode_turret_angle(float angle) {
    Frame f = empty_frame(Msg::turret_angle);
    set_physical(f, sig(Msg::turret_angle, "TurretAngle"), wrap_angle(angle));
    return f;
}
inline Frame encode_gripper_state(const GripperReading& g) {
    Frame f = empty_frame(Msg::gripper_state);
    set_physical(f, sig(Msg::gripper_state, "Aperture"), g.aperture);
    set_raw(f, sig(Msg::gripper_state, "ObjectBetweenJaws"), g.object_between_jaws ? 1 : 0);
    set_raw(f, sig(Msg::gripper_state, "Connected"), g.connected ? 1 : 0);
    return f;
}
// Part p (0..3) of the proximity readings: sensors 4p .. min(4p+3, 14).
inline Frame encode_proximity(const std::array<std::uint16_t, proximity_sensor_count>& prox, std::size_t part) {
    const Msg m = static_cast<Msg>(static_cast<unsigned>(Msg::proximity_a) + part);
    Frame f = empty_frame(m);
    const std::size_t sensors = part < 3 ? 4 : 3;
    for (std::size_t i = 0; i < sensors; ++i) set_physical(f, sig_at(m, i), prox[4 * part + i]);
    return f;
}
inline Frame encode_imu(const Eigen::Vector3f& a) {
    Frame f = empty_frame(Msg::imu_accel);
    for (int i = 0; i < 3; ++i) set_physical(f, sig_at(Msg::imu_accel, detail::accel_first + static_cast<std::size_t>(i)), a[i]);
    return f;
}

// The camera's frames: CAMERA_LIGHT, then the blob frames in order. Blobs with colour `off`
// are not sent (the camera never reports an unlit LED); at most max_blobs are sent.
// Returns the number of frames written to `out` (1 + ceil(blobs / 2)).
inline std::size_t encode_camera(const CameraReading& cam, std::span<Frame, 1 + max_blob_frames> out) {
    std::array<const Blob*, max_blobs> lit{};
    std::size_t n = 0;
    for (std::size_t i = 0; i < cam.count && i < max_blobs; ++i)
        if (cam.blobs[i].colour != Colour::off) lit[n++] = &cam.blobs[i];
    Frame& light = out[0] = empty_frame(Msg::camera_light);
    set_physical(light, sig(Msg::camera_light, "LightBearing"), wrap_angle(cam.light_bearing));
    set_raw(light, sig(Msg::camera_light, "LightVisible"), cam.light_visible ? 1 : 0);
    set_raw(light, sig(Msg::camera_light, "BlobCount"), static_cast<std::int64_t>(n));
    const std::size_t frames = (n + 1) / 2;
    for (std::size_t k = 0; k < frames; ++k) {
        Frame& f = out[1 + k] = empty_frame(Msg::camera_blob);
        for (std::size_t j = 0; j < 2; ++j) {
            const std::size_t b = 2 * k + j;
            if (b >= n) break;  // odd count: blob B of the last frame stays off
            set_raw(f, sig_at(Msg::camera_blob, detail::blob_first + detail::blob_stride * j), static_cast<std::int64_t>(lit[b]->colour) & 3);
            set_physical(f, sig_at(Msg::camera_blob, detail::blob_first + 1 + detail::blob_stride * j), wrap_angle(lit[b]->bearing));
            set_physical(f, sig_at(Msg::camera_blob, detail::blob_first + 2 + detail::blob_stride * j), lit[b]->distance);
        }
    }
    return 1 + frames;
}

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
        set_raw(frames[0], *mac_signal(st), tick_mac(*key, MacDomain::boards, tick, std::span<const Frame* const>(p.data(), frames.size())));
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
    for (std::size_t p = 0; p < 4; ++p) out[n++] = encode_proximity(s.proximity, p);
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

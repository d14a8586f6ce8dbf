// SPDX-License-Identifier: MIT
#pragma once
// The s-bot CAN protocol: the one message table from which the codec works and from which
// hal/socketcan/sbot.dbc is generated (tests/socketcan checks the committed DBC against this
// table through canmatrix, an independent DBC reader, so the two cannot drift apart).
//
// Classic CAN 2.0A, 11-bit identifiers, budgeted for 1 Mbit/s, one bus per robot. All signals
// are Intel (little-endian) byte order; `start` is the bit position of the signal's least
// significant bit (DBC "@1" numbering). physical = raw * factor + offset.
//
// Identifier plan (lower identifier = higher arbitration priority):
//   0x010..0x01F  host -> boards: commands, then HOST_STATUS last (closes the host's tick)
//   0x100..0x1FF  boards -> host: sensor data, one block of 16 identifiers per board
//   0x701..0x707  boards -> host: heartbeat/status with error flags (CANopen-like 0x700+node),
//                 each board sends it before its data: it opens the board's tick (whole tick
//                 number, error flags, authentication code); the data frames carry the tick
//                 modulo 16

#include <array>
#include <cstddef>
#include <cstdint>
#include <span>
#include <string_view>

#include "swarmbot/hal/socketcan/frame.hpp"
#include "swarmbot/signal_resolution.hpp"

namespace swarmbot::socketcan {

// ---- nodes ------------------------------------------------------------------------------
enum class Node : std::uint8_t { host = 0, traction, turret, gripper, proximity, leds, imu, camera };
inline constexpr std::size_t node_count = 8;
inline constexpr std::size_t board_count = 7;  // every node but the host, in Device order

inline constexpr std::array<std::string_view, node_count> node_names{
    "HOST", "TRACTION", "TURRET", "GRIPPER", "PROXIMITY", "LEDS", "IMU", "CAMERA"};
inline constexpr std::array<std::string_view, node_count> node_comments{
    "Main processor running SocketCanHAL and the controller",
    "Traction board: two track motors (treels), measured track speeds",
    "Turret board: rotation of the traction system relative to the turret",
    "Gripper board: jaws, aperture, optical barrier, connection detector",
    "Proximity board: 15 IR proximity sensors, 24 deg apart",
    "LED board: 8 RGB LED groups around the ring, 45 deg apart",
    "IMU board: 3-axis accelerometer",
    "Camera board: omnidirectional camera, LED blobs and the target light"};

constexpr std::uint8_t node_bit(Node n) { return static_cast<std::uint8_t>(1u << static_cast<unsigned>(n)); }
inline constexpr std::uint8_t all_boards = 0xFE;

// ---- value tables ---------------------------------------------------------------------------
struct ValueName {
    std::int32_t value;
    std::string_view name;
};

// The name of `value` in a value table, or "" when it has none.
constexpr std::string_view value_name(std::span<const ValueName> table, std::int64_t value) {
    for (const ValueName& v : table)
        if (v.value == value) return v.name;
    return {};
}
// The value called `name` in a value table, or -1 when it has none.
constexpr std::int32_t value_of(std::span<const ValueName> table, std::string_view name) {
    for (const ValueName& v : table)
        if (v.name == name) return v.value;
    return -1;
}

inline constexpr std::array<ValueName, 4> colour_values{{{0, "off"}, {1, "red"}, {2, "green"}, {3, "blue"}}};
inline constexpr std::array<ValueName, 3> gripper_command_values{{{0, "hold"}, {1, "open"}, {2, "close"}}};
inline constexpr std::array<ValueName, 5> host_state_values{{{0, "inactive"}, {1, "active"}, {2, "safe_stop"}, {3, "waiting"}, {4, "stalled"}}};
inline constexpr std::array<ValueName, 4> board_state_values{{{0, "booting"}, {1, "operational"}, {2, "safe_state"}, {3, "fault"}}};
inline constexpr std::array<ValueName, 2> flag_values{{{0, "clear"}, {1, "set"}}};
// HOST_STATUS ActiveState: the controller's active state by its full path (hsm::Machine::
// state_path), one value per leaf of the strategies' machines (tests/socketcan checks that every
// leaf of every strategy is listed); the same value means the same state in every strategy.
inline constexpr std::uint8_t active_state_none = 0;    // no state reported (not started, or no source)
inline constexpr std::uint8_t active_state_other = 31;  // a state not in this table (a user's strategy)
inline constexpr std::array<ValueName, 19> active_state_values{{
    {0, "none"},
    {1, "Independent Phototaxis"},
    {2, "Avoid Obstacle"},
    {3, "Anti Phototaxis"},
    {4, "Aggregate"},
    {5, "Assembly Seed"},
    {6, "Self Assemble"},
    {7, "Wait"},
    {8, "Connected Phototaxis"},
    {9, "Lead s-bot / Responsive Phototaxis"},
    {10, "Lead s-bot / Anti Phototaxis"},
    {11, "Lead s-bot / Rotate"},
    {12, "Lead s-bot / Connected Phototaxis"},
    {13, "Follower s-bot / Responsive Phototaxis"},
    {14, "Follower s-bot / Anti Phototaxis"},
    {15, "Follower s-bot / Rotate"},
    {16, "Follower s-bot / Connected Phototaxis"},
    {17, "Safe Stop"},
    {31, "other"},
}};
// HOST_STATUS Strategy: the strategy the controller runs (its Strategy::name).
inline constexpr std::array<ValueName, 4> strategy_values{{{0, "independent"}, {1, "basic"}, {2, "preemptive"}, {3, "coordination"}}};

// ---- signals and messages ---------------------------------------------------------------------
struct SignalSpec {
    std::string_view name;
    std::uint8_t start;   // LSB bit position, Intel numbering
    std::uint8_t length;  // bits
    bool is_signed;
    double factor;
    double offset;
    double min;  // physical range; the codec clamps to it on encode, rejects outside it on decode
    double max;
    std::string_view unit;
    std::string_view comment;
    std::span<const ValueName> values{};
};

struct MessageSpec {
    std::uint16_t id;
    std::string_view name;
    std::uint8_t dlc;
    Node sender;
    std::uint8_t receivers;  // node_bit() mask
    std::uint16_t cycle_ms;  // GenMsgCycleTime
    std::string_view comment;
    std::span<const SignalSpec> signals;
};

// The scalings are the s-bot's sensor and actuator resolution (swarmbot/signal_resolution.hpp),
// which the kinematic mock applies too: a run over CAN sees exactly what an in-process run sees.
namespace res = swarmbot::resolution;
inline constexpr double speed_factor = res::track_speed.factor;   // m/s per bit: 0.1 mm/s
inline constexpr double speed_limit = res::track_speed.max;       // m/s, covers the s-bot's +-0.3 m/s with margin
inline constexpr double angle_factor = res::angle.factor;         // rad per bit
inline constexpr double angle_limit = res::angle.max;             // rad: pi, so decoded angles lie in [-pi, pi)
inline constexpr double turret_rate_limit = res::turret_rate.max; // rad/s
inline constexpr double accel_factor = res::acceleration.factor;  // m/s^2 per bit
inline constexpr double accel_limit = res::acceleration.max;      // m/s^2, +-2 g
inline constexpr double blob_bearing_factor = res::blob_bearing.factor;    // rad per bit (13-bit signed)
inline constexpr double blob_distance_factor = res::blob_distance.factor;  // m per bit (11-bit unsigned covers 0..0.614)
inline constexpr double blob_distance_limit = res::blob_distance.max;      // m
inline constexpr double aperture_factor = res::aperture.factor;   // rad per bit

// End-to-end protection (as AUTOSAR's E2E profiles do for automotive CAN) and authentication
// fields, the same in every message that has them:
//   Counter  the tick the frame belongs to, modulo 16 (the status frames and HOST_STATUS carry
//            the whole 16-bit tick instead): a frame of another tick is rejected, and a second,
//            different copy of a frame within one tick reveals a second sender;
//   Crc      CRC-8 (SAE J1850) over the data identifier (the CAN identifier; for CAMERA_BLOB also
//            the frame's index in its list, which is not sent) and every other byte of the frame;
//   AuthMac  (status frames and HOST_STATUS) a 24-bit message authentication code over the
//            sender's frames of the tick and the tick, with the robot's key; 0 when
//            authentication is off (authentication.hpp).
constexpr SignalSpec counter_at(std::uint8_t start) {
    return {"Counter", start, 4, false, 1.0, 0.0, 0.0, 15.0, "",
            "E2E counter: the tick this frame belongs to, modulo 16 (the tick of the status frame that opened it)"};
}
constexpr SignalSpec crc_at(std::uint8_t start) {
    return {"Crc", start, 8, false, 1.0, 0.0, 0.0, 255.0, "",
            "E2E CRC-8 (SAE J1850) over the data identifier and every other byte of the frame"};
}
constexpr SignalSpec mac_at(std::uint8_t start) {
    return {"AuthMac", start, 24, false, 1.0, 0.0, 0.0, 16777215.0, "",
            "Authentication code (SipHash-2-4 with the robot's key, truncated) over the sender's frames of this tick; 0 when authentication is off"};
}

// A one-bit flag: clear or set.
constexpr SignalSpec flag_at(std::string_view name, std::uint8_t start, std::string_view comment) {
    return {name, start, 1, false, 1.0, 0.0, 0.0, 1.0, "", comment, flag_values};
}

// Commands (host -> boards)
inline constexpr std::array<SignalSpec, 4> traction_cmd_signals{{
    {"LeftSpeedCmd", 0, 16, true, speed_factor, 0.0, -speed_limit, speed_limit, "m/s", "Commanded speed of the left track, positive forward along the tracks' heading"},
    {"RightSpeedCmd", 16, 16, true, speed_factor, 0.0, -speed_limit, speed_limit, "m/s", "Commanded speed of the right track"},
    counter_at(32), crc_at(40),
}};
inline constexpr std::array<SignalSpec, 3> turret_cmd_signals{{
    {"TurretRotationCmd", 0, 16, true, res::turret_rate.factor, 0.0, -turret_rate_limit, turret_rate_limit, "rad/s", "Commanded rotation speed of the tracks relative to the turret, counter-clockwise positive"},
    counter_at(16), crc_at(24),
}};
inline constexpr std::array<SignalSpec, 3> gripper_cmd_signals{{
    {"GripperCmd", 0, 4, false, 1.0, 0.0, 0.0, 2.0, "", "Gripper command: hold (no new order: a close or open under way goes on), open, or close", gripper_command_values},
    counter_at(4), crc_at(8),
}};
inline constexpr std::array<SignalSpec, 10> led_cmd_signals{{
    {"Led0", 0, 2, false, 1.0, 0.0, 0.0, 3.0, "", "Colour of LED group 0 (gripper direction)", colour_values},
    {"Led1", 2, 2, false, 1.0, 0.0, 0.0, 3.0, "", "Colour of LED group 1 (45 deg counter-clockwise)", colour_values},
    {"Led2", 4, 2, false, 1.0, 0.0, 0.0, 3.0, "", "Colour of LED group 2 (90 deg)", colour_values},
    {"Led3", 6, 2, false, 1.0, 0.0, 0.0, 3.0, "", "Colour of LED group 3 (135 deg)", colour_values},
    {"Led4", 8, 2, false, 1.0, 0.0, 0.0, 3.0, "", "Colour of LED group 4 (180 deg)", colour_values},
    {"Led5", 10, 2, false, 1.0, 0.0, 0.0, 3.0, "", "Colour of LED group 5 (225 deg)", colour_values},
    {"Led6", 12, 2, false, 1.0, 0.0, 0.0, 3.0, "", "Colour of LED group 6 (270 deg)", colour_values},
    {"Led7", 14, 2, false, 1.0, 0.0, 0.0, 3.0, "", "Colour of LED group 7 (315 deg)", colour_values},
    counter_at(16), crc_at(24),
}};
inline constexpr std::array<SignalSpec, 12> host_status_signals{{
    {"HostTick", 0, 16, false, 1.0, 0.0, 0.0, 65535.0, "", "Host tick: in lockstep the board tick whose data the commands answer (while waiting: the last one answered), else the host's own tick counter"},
    {"HostState", 16, 3, false, 1.0, 0.0, 0.0, 4.0, "", "Host state; waiting and stalled: no whole board tick since HostTick, the controller paused (stalled: for the stale limit, the safe state commanded)", host_state_values},
    flag_at("SeenForeignHost", 24, "The host received frames of its own robot's host messages: another sender (sticky)"),
    flag_at("SeenBoardConflict", 25, "Two different copies of a board frame arrived in one tick: a second board answering (sticky)"),
    flag_at("SeenInvalidFrames", 26, "Frames failing their CRC or the protocol table were received (sticky)"),
    flag_at("SeenRxOverflow", 27, "The host's socket dropped received frames (receive queue overflow, sticky)"),
    flag_at("SeenForgedFrames", 28, "Board ticks failing their authentication code were received (sticky)"),
    flag_at("SeenBoardRestart", 29, "A board restarted (status in state booting) after its first tick (sticky)"),
    {"ActiveState", 19, 5, false, 1.0, 0.0, 0.0, 31.0, "", "The controller's active state when this frame was sent, by its full path; none before the controller started", active_state_values},
    {"Strategy", 30, 2, false, 1.0, 0.0, 0.0, 3.0, "", "The strategy the controller runs (meaningless while ActiveState is none)", strategy_values},
    crc_at(32), mac_at(40),
}};

// Sensor data (boards -> host)
inline constexpr std::array<SignalSpec, 4> traction_speed_signals{{
    {"LeftSpeed", 0, 16, true, speed_factor, 0.0, -speed_limit, speed_limit, "m/s", "Measured speed of the left track"},
    {"RightSpeed", 16, 16, true, speed_factor, 0.0, -speed_limit, speed_limit, "m/s", "Measured speed of the right track"},
    counter_at(32), crc_at(40),
}};
inline constexpr std::array<SignalSpec, 3> turret_angle_signals{{
    {"TurretAngle", 0, 16, true, angle_factor, 0.0, -angle_limit, angle_limit, "rad", "Heading of the tracks relative to the turret, wrapped to [-pi, pi)"},
    counter_at(16), crc_at(24),
}};
inline constexpr std::array<SignalSpec, 5> gripper_state_signals{{
    {"Aperture", 0, 16, false, aperture_factor, 0.0, 0.0, 1.0, "rad", "Gripper aperture: 1.0 open, 0.0 closed, about 0.30 on a gripped ring"},
    flag_at("ObjectBetweenJaws", 16, "Optical barrier between the jaws is interrupted"),
    flag_at("Connected", 17, "The gripper holds another s-bot's ring"),
    counter_at(20), crc_at(24),
}};

#define SWARMBOT_SBOT_PROX(name, bit, what) \
    {name, bit, 13, false, 1.0, 0.0, 0.0, 8191.0, "raw", "IR proximity reading (13-bit, 0..8191) of " what}
inline constexpr std::array<SignalSpec, 6> proximity_a_signals{{
    SWARMBOT_SBOT_PROX("Prox0", 0, "sensor 0 (gripper direction)"), SWARMBOT_SBOT_PROX("Prox1", 13, "sensor 1 (24 deg)"),
    SWARMBOT_SBOT_PROX("Prox2", 26, "sensor 2 (48 deg)"), SWARMBOT_SBOT_PROX("Prox3", 39, "sensor 3 (72 deg)"), counter_at(52), crc_at(56)}};
inline constexpr std::array<SignalSpec, 6> proximity_b_signals{{
    SWARMBOT_SBOT_PROX("Prox4", 0, "sensor 4 (96 deg)"), SWARMBOT_SBOT_PROX("Prox5", 13, "sensor 5 (120 deg)"),
    SWARMBOT_SBOT_PROX("Prox6", 26, "sensor 6 (144 deg)"), SWARMBOT_SBOT_PROX("Prox7", 39, "sensor 7 (168 deg)"), counter_at(52), crc_at(56)}};
inline constexpr std::array<SignalSpec, 6> proximity_c_signals{{
    SWARMBOT_SBOT_PROX("Prox8", 0, "sensor 8 (192 deg)"), SWARMBOT_SBOT_PROX("Prox9", 13, "sensor 9 (216 deg)"),
    SWARMBOT_SBOT_PROX("Prox10", 26, "sensor 10 (240 deg)"), SWARMBOT_SBOT_PROX("Prox11", 39, "sensor 11 (264 deg)"), counter_at(52), crc_at(56)}};
inline constexpr std::array<SignalSpec, 5> proximity_d_signals{{
    SWARMBOT_SBOT_PROX("Prox12", 0, "sensor 12 (288 deg)"), SWARMBOT_SBOT_PROX("Prox13", 13, "sensor 13 (312 deg)"),
    SWARMBOT_SBOT_PROX("Prox14", 26, "sensor 14 (336 deg)"), counter_at(40), crc_at(48)}};
#undef SWARMBOT_SBOT_PROX

inline constexpr std::array<SignalSpec, 5> imu_accel_signals{{
    {"AccelX", 0, 16, true, accel_factor, 0.0, -accel_limit, accel_limit, "m/s^2", "Specific force along x (towards the gripper), turret frame"},
    {"AccelY", 16, 16, true, accel_factor, 0.0, -accel_limit, accel_limit, "m/s^2", "Specific force along y (to the left), turret frame"},
    {"AccelZ", 32, 16, true, accel_factor, 0.0, -accel_limit, accel_limit, "m/s^2", "Specific force along z (up); +g on flat ground at rest"},
    counter_at(48), crc_at(56),
}};
inline constexpr std::array<SignalSpec, 5> camera_light_signals{{
    {"LightBearing", 0, 16, true, angle_factor, 0.0, -angle_limit, angle_limit, "rad", "Bearing of the target light, turret frame, [-pi, pi)"},
    flag_at("LightVisible", 16, "The target light is seen"),
    {"BlobCount", 17, 5, false, 1.0, 0.0, 0.0, 24.0, "", "Number of blobs in this camera list; ceil(BlobCount/2) CAMERA_BLOB frames of the same tick follow, in order"},
    counter_at(24), crc_at(32),
}};
inline constexpr std::array<SignalSpec, 8> camera_blob_signals{{
    counter_at(0),
    {"ColourA", 4, 2, false, 1.0, 0.0, 0.0, 3.0, "", "Colour of the first blob of this frame (never off)", colour_values},
    {"BearingA", 6, 13, true, blob_bearing_factor, 0.0, -angle_limit, angle_limit, "rad", "Bearing of the first blob, turret frame, [-pi, pi)"},
    {"DistanceA", 19, 11, false, blob_distance_factor, 0.0, 0.0, blob_distance_limit, "m", "Distance of the first blob from the observer's centre"},
    {"ColourB", 30, 2, false, 1.0, 0.0, 0.0, 3.0, "", "Colour of the second blob; off only in the last frame of a list with an odd blob count", colour_values},
    {"BearingB", 32, 13, true, blob_bearing_factor, 0.0, -angle_limit, angle_limit, "rad", "Bearing of the second blob"},
    {"DistanceB", 45, 11, false, blob_distance_factor, 0.0, 0.0, blob_distance_limit, "m", "Distance of the second blob"},
    crc_at(56),
}};

// Every board's heartbeat/status frame has the same layout. It opens the board's tick: the
// board's data frames of that tick follow it.
inline constexpr std::array<SignalSpec, 10> board_status_signals{{
    {"Tick", 0, 16, false, 1.0, 0.0, 0.0, 65535.0, "", "Board tick counter of the data frames that follow this status"},
    flag_at("ErrOverCurrent", 16, "Motor or supply over-current"),
    flag_at("ErrOverTemperature", 17, "Board over temperature"),
    flag_at("ErrSensorFault", 18, "A sensor of this board failed its self-check"),
    flag_at("ErrCommandTimeout", 19, "No command from the host within the board's timeout: the board holds its safe state"),
    flag_at("ErrSupplyVoltage", 20, "Supply voltage out of range"),
    flag_at("ErrInternal", 21, "Internal firmware error"),
    {"BoardState", 22, 2, false, 1.0, 0.0, 0.0, 3.0, "", "State of the board; booting in the ticks after a (re)start, which lets the host accept a tick count that starts again", board_state_values},
    crc_at(24), mac_at(32),
}};
inline constexpr std::uint8_t board_error_mask = 0x3F;  // ErrorFlags bits 16..21 as one byte (byte 2)

// Indices into `messages` (kept in identifier order).
enum class Msg : std::uint8_t {
    traction_cmd = 0, turret_cmd, gripper_cmd, led_cmd, host_status,
    traction_speed, turret_angle, gripper_state, proximity_a, proximity_b, proximity_c, proximity_d,
    imu_accel, camera_light, camera_blob,
    status_traction, status_turret, status_gripper, status_proximity, status_leds, status_imu, status_camera,
};
inline constexpr std::size_t message_count = 22;

inline constexpr std::uint16_t status_id_base = 0x700;  // + node number

inline constexpr std::array<MessageSpec, message_count> messages{{
    {0x010, "TRACTION_CMD", 6, Node::host, node_bit(Node::traction), 100, "Track speed commands", traction_cmd_signals},
    {0x011, "TURRET_CMD", 4, Node::host, node_bit(Node::turret), 100, "Turret rotation command", turret_cmd_signals},
    {0x012, "GRIPPER_CMD", 2, Node::host, node_bit(Node::gripper), 100, "Gripper command", gripper_cmd_signals},
    {0x013, "LED_CMD", 4, Node::host, node_bit(Node::leds), 100, "Colours of the 8 LED groups", led_cmd_signals},
    {0x01F, "HOST_STATUS", 8, Node::host, all_boards, 100, "Host heartbeat, sent after the tick's commands; in lockstep it tells the emulator that this robot's commands for a tick are complete, or (waiting, stalled) that it has no whole board tick", host_status_signals},
    {0x100, "TRACTION_SPEED", 6, Node::traction, node_bit(Node::host), 100, "Measured track speeds", traction_speed_signals},
    {0x110, "TURRET_ANGLE", 4, Node::turret, node_bit(Node::host), 100, "Turret angle", turret_angle_signals},
    {0x120, "GRIPPER_STATE", 4, Node::gripper, node_bit(Node::host), 100, "Gripper aperture and sensors", gripper_state_signals},
    {0x130, "PROXIMITY_A", 8, Node::proximity, node_bit(Node::host), 100, "IR proximity sensors 0..3", proximity_a_signals},
    {0x131, "PROXIMITY_B", 8, Node::proximity, node_bit(Node::host), 100, "IR proximity sensors 4..7", proximity_b_signals},
    {0x132, "PROXIMITY_C", 8, Node::proximity, node_bit(Node::host), 100, "IR proximity sensors 8..11", proximity_c_signals},
    {0x133, "PROXIMITY_D", 7, Node::proximity, node_bit(Node::host), 100, "IR proximity sensors 12..14", proximity_d_signals},
    {0x140, "IMU_ACCEL", 8, Node::imu, node_bit(Node::host), 100, "Accelerometer, turret frame", imu_accel_signals},
    {0x160, "CAMERA_LIGHT", 5, Node::camera, node_bit(Node::host), 100, "Target light and the header of a camera blob list", camera_light_signals},
    {0x161, "CAMERA_BLOB", 8, Node::camera, node_bit(Node::host), 100, "Two blobs of a camera list (sent ceil(BlobCount/2) times per tick, in order; the frame's index is part of its CRC's data identifier)", camera_blob_signals},
    {0x701, "STATUS_TRACTION", 7, Node::traction, node_bit(Node::host), 100, "Traction board heartbeat and error flags", board_status_signals},
    {0x702, "STATUS_TURRET", 7, Node::turret, node_bit(Node::host), 100, "Turret board heartbeat and error flags", board_status_signals},
    {0x703, "STATUS_GRIPPER", 7, Node::gripper, node_bit(Node::host), 100, "Gripper board heartbeat and error flags", board_status_signals},
    {0x704, "STATUS_PROXIMITY", 7, Node::proximity, node_bit(Node::host), 100, "Proximity board heartbeat and error flags", board_status_signals},
    {0x705, "STATUS_LEDS", 7, Node::leds, node_bit(Node::host), 100, "LED board heartbeat and error flags", board_status_signals},
    {0x706, "STATUS_IMU", 7, Node::imu, node_bit(Node::host), 100, "IMU board heartbeat and error flags", board_status_signals},
    {0x707, "STATUS_CAMERA", 7, Node::camera, node_bit(Node::host), 100, "Camera board heartbeat and error flags", board_status_signals},
}};

constexpr const MessageSpec& spec(Msg m) { return messages[static_cast<std::size_t>(m)]; }

// The table `base` with the messages `extra` merged in, in identifier order: a user's protocol
// that extends the s-bot's (docs/extending.md); table_is_consistent() checks the result.
template <std::size_t N, std::size_t M>
constexpr std::array<MessageSpec, N + M> extend_table(const std::array<MessageSpec, N>& base,
                                                      const std::array<MessageSpec, M>& extra) {
    std::array<MessageSpec, N + M> out{};
    std::size_t i = 0, j = 0;
    for (MessageSpec& m : out) m = (j == M || (i < N && base[i].id < extra[j].id)) ? base[i++] : extra[j++];
    return out;
}

// Index of the message with identifier `id`, or message_count when unknown.
constexpr std::size_t message_index(std::uint32_t id) {
    for (std::size_t i = 0; i < messages.size(); ++i)
        if (messages[i].id == id) return i;
    return message_count;
}

// The index of the message's signal called `name`, or no_signal (the E2E fields are found by
// name). Indices, not pointers: constant evaluation under -fsanitize=undefined refuses pointer
// comparisons.
inline constexpr std::size_t no_signal = 255;
constexpr std::size_t signal_index(const MessageSpec& m, std::string_view name) {
    for (std::size_t i = 0; i < m.signals.size(); ++i)
        if (m.signals[i].name == name) return i;
    return no_signal;
}
namespace detail {
// Not constexpr: a compile-time lookup that reaches it does not compile (the name is not in the table).
inline void signal_not_in_table() {}
}  // namespace detail

namespace detail {
// signal_index() that does not compile when evaluated at compile time for a missing name (the
// consteval functions below call it; clang 14 refuses consteval calls with their parameters).
constexpr std::size_t checked_signal_no(Msg m, std::string_view name) {
    const std::size_t i = signal_index(messages[static_cast<std::size_t>(m)], name);
    if (i == no_signal) signal_not_in_table();
    return i;
}
}  // namespace detail

// The index of message m's signal called `name`, looked up when the program is compiled.
consteval std::size_t signal_no(Msg m, std::string_view name) { return detail::checked_signal_no(m, name); }
// The index of the first of `names`, which must be consecutive rows of message m in this order
// (a family the codec walks by index: Led0..Led7, AccelX..AccelZ, the Seen* flags, ...).
template <std::size_t N>
consteval std::size_t signal_run(Msg m, const std::array<std::string_view, N>& names) {
    const std::size_t first = detail::checked_signal_no(m, names[0]);
    for (std::size_t k = 0; k < N; ++k)
        if (detail::checked_signal_no(m, names[k]) != first + k) detail::signal_not_in_table();
    return first;
}

// The message's signal called `name`, or nullptr.
inline const SignalSpec* find_signal(const MessageSpec& m, std::string_view name) {
    const std::size_t i = signal_index(m, name);
    return i == no_signal ? nullptr : &m.signals[i];
}
inline const SignalSpec* counter_signal(const MessageSpec& m) { return find_signal(m, "Counter"); }
inline const SignalSpec* crc_signal(const MessageSpec& m) { return find_signal(m, "Crc"); }
inline const SignalSpec* mac_signal(const MessageSpec& m) { return find_signal(m, "AuthMac"); }

inline constexpr std::size_t max_blob_frames = 12;  // 24 blobs, two per frame
inline constexpr std::size_t command_frame_count = 5;
// Largest number of frames the boards send in one tick (every board, a full blob list).
inline constexpr std::size_t sensor_data_frame_count = 9;  // traction, turret, gripper, 4 proximity, imu, camera light
inline constexpr std::size_t max_sensor_frames = sensor_data_frame_count + max_blob_frames + board_count;

}  // namespace swarmbot::socketcan

// SPDX-License-Identifier: MIT
// Each message's encode and decode, one message at a time: what is encoded is decoded back
// within its signal's resolution, a valid frame, and the decoder sets only what its message
// carries. Every field gets its own random value, so a decoder reading another signal than its
// encoder wrote (or one field's signal for another's) fails here.
#include <catch2/catch.hpp>

#include <cmath>

#include "swarmbot/hal/socketcan/codec.hpp"
#include "swarmbot/random.hpp"
#include "test_data.hpp"

// One namespace per test file: helpers stay distinct in a unity build.
namespace socketcan_test_messages {

using namespace swarmbot;
using namespace swarmbot::socketcan;

namespace {

constexpr int rounds = 300;

// Half a step of the signal: the largest error a round trip may have.
double half_step(const SignalSpec& s) { return s.factor / 2 + 1e-6; }
double angle_error(double a, double b) { return std::abs(static_cast<double>(wrap_angle(static_cast<float>(a - b)))); }

// A sealed copy of `f` (message m, tick `tick`) must be valid.
void require_valid(Frame f, Msg m, std::uint16_t tick, std::uint8_t blob_index = 0) {
    seal(f, spec(m), tick, blob_index);
    const Classified c = m == Msg::camera_blob ? Classified{static_cast<std::size_t>(m), crc_ok(f, spec(m), blob_index), Malformed::bad_crc}
                                               : classify(f);
    REQUIRE(c.valid);
    REQUIRE(c.index == static_cast<std::size_t>(m));
}

// Commands whose every field differs from what random_commands() gives, to see what a decoder touched.
ActuatorCommands sentinel_commands() {
    ActuatorCommands c;
    c.left_track_speed = 9.0f;
    c.right_track_speed = 9.0f;
    c.turret_rotation_speed = 9.0f;
    c.gripper = static_cast<GripperCommand>(7);
    for (auto& l : c.leds) l = static_cast<Colour>(7);
    return c;
}

}  // namespace

TEST_CASE("TRACTION_CMD round trip: both track speeds, nothing else", "[messages][commands]") {
    Random rng(1);
    for (int i = 0; i < rounds; ++i) {
        const ActuatorCommands c = test_data::random_commands(rng);
        const Frame f = encode_traction_cmd(c);
        require_valid(f, Msg::traction_cmd, static_cast<std::uint16_t>(i));
        ActuatorCommands r = sentinel_commands();
        decode_traction_cmd(f, r);
        CHECK(std::abs(r.left_track_speed - c.left_track_speed) <= half_step(sig(Msg::traction_cmd, "LeftSpeedCmd")));
        CHECK(std::abs(r.right_track_speed - c.right_track_speed) <= half_step(sig(Msg::traction_cmd, "RightSpeedCmd")));
        CHECK(r.turret_rotation_speed == 9.0f);
        CHECK(static_cast<int>(r.gripper) == 7);
    }
}

TEST_CASE("TURRET_CMD round trip: the rotation speed, nothing else", "[messages][commands]") {
    Random rng(2);
    for (int i = 0; i < rounds; ++i) {
        const ActuatorCommands c = test_data::random_commands(rng);
        const Frame f = encode_turret_cmd(c);
        require_valid(f, Msg::turret_cmd, static_cast<std::uint16_t>(i));
        ActuatorCommands r = sentinel_commands();
        decode_turret_cmd(f, r);
        CHECK(std::abs(r.turret_rotation_speed - c.turret_rotation_speed) <= half_step(sig(Msg::turret_cmd, "TurretRotationCmd")));
        CHECK(r.left_track_speed == 9.0f);
        CHECK(r.right_track_speed == 9.0f);
    }
}

TEST_CASE("GRIPPER_CMD round trip: every command, and an unknown one sent as hold", "[messages][commands]") {
    for (int g = 0; g < 3; ++g) {
        ActuatorCommands c;
        c.gripper = static_cast<GripperCommand>(g);
        const Frame f = encode_gripper_cmd(c);
        require_valid(f, Msg::gripper_cmd, 5);
        ActuatorCommands r = sentinel_commands();
        decode_gripper_cmd(f, r);
        CHECK(r.gripper == c.gripper);
        CHECK(r.left_track_speed == 9.0f);
    }
    ActuatorCommands bad;
    bad.gripper = static_cast<GripperCommand>(9);
    ActuatorCommands r;
    decode_gripper_cmd(encode_gripper_cmd(bad), r);
    CHECK(r.gripper == GripperCommand::hold);
}

TEST_CASE("LED_CMD round trip: each of the eight groups its own colour", "[messages][commands]") {
    Random rng(3);
    for (int i = 0; i < rounds; ++i) {
        const ActuatorCommands c = test_data::random_commands(rng);
        const Frame f = encode_led_cmd(c);
        require_valid(f, Msg::led_cmd, static_cast<std::uint16_t>(i));
        ActuatorCommands r = sentinel_commands();
        decode_led_cmd(f, r);
        CHECK(r.leds == c.leds);
        CHECK(static_cast<int>(r.gripper) == 7);
    }
    // One group lit at a time: the group's own signal, no other.
    for (std::size_t k = 0; k < led_count; ++k) {
        ActuatorCommands c;
        c.leds[k] = Colour::blue;
        ActuatorCommands r;
        decode_led_cmd(encode_led_cmd(c), r);
        CHECK(r.leds == c.leds);
    }
}

TEST_CASE("HOST_STATUS round trip: tick, state, each Seen flag, active state and strategy", "[messages][host_status]") {
    Random rng(4);
    for (int i = 0; i < rounds; ++i) {
        HostStatus s;
        s.tick = static_cast<std::uint16_t>(rng.below(65536));
        s.state = static_cast<HostState>(rng.below(5));
        s.flags = static_cast<std::uint8_t>(rng.below(64));
        s.report = HostReport{static_cast<std::uint8_t>(rng.below(32)), static_cast<std::uint8_t>(rng.below(4))};
        const Frame f = encode_host_status(s);
        require_valid(f, Msg::host_status, s.tick);
        const HostStatus r = decode_host_status(f);
        CHECK(r.tick == s.tick);
        CHECK(r.state == s.state);
        CHECK(r.flags == s.flags);
        CHECK(r.report == s.report);
        CHECK(host_status_mac(f) == 0);
    }
    for (std::size_t b = 0; b < host_flag_count; ++b) {
        const auto flag = static_cast<std::uint8_t>(1u << b);
        const Frame f = encode_host_status({1, HostState::active, flag, {}});
        CHECK(decode_host_status(f).flags == flag);
        CHECK(get_raw(f, *find_signal(spec(Msg::host_status), host_flag_signal_names[b])) == 1);
    }
    Frame f = encode_host_status({});
    set_host_mac(f, 0xABCDEF);
    CHECK(host_status_mac(f) == 0xABCDEFu);
}

TEST_CASE("STATUS_TRACTION..STATUS_CAMERA round trip: every board's tick, each error flag and its state", "[messages][board_status]") {
    Random rng(5);
    for (int i = 0; i < rounds; ++i) {
        const auto d = static_cast<Device>(rng.below(board_count));
        const auto tick = static_cast<std::uint16_t>(rng.below(65536));
        const BoardStatus s{static_cast<std::uint8_t>(rng.below(64)), static_cast<BoardState>(rng.below(4))};
        const Frame f = encode_status(d, tick, s);
        REQUIRE(classify(f).valid);
        REQUIRE(classify(f).index == static_cast<std::size_t>(status_msg(d)));
        CHECK(decode_status_tick(f) == tick);
        CHECK(decode_board_state(f) == s.state);
        const BoardStatus r = decode_status(f);
        CHECK(r.error_flags == s.error_flags);
        CHECK(r.state == s.state);
    }
    static constexpr std::array<std::string_view, board_error_count> names{
        "ErrOverCurrent", "ErrOverTemperature", "ErrSensorFault", "ErrCommandTimeout", "ErrSupplyVoltage", "ErrInternal"};
    for (std::size_t b = 0; b < board_error_count; ++b) {
        const auto flag = static_cast<std::uint8_t>(1u << b);
        const Frame f = encode_status(Device::imu, 3, BoardStatus{flag, BoardState::operational});
        CHECK(decode_status(f).error_flags == flag);
        CHECK(get_raw(f, *find_signal(spec(Msg::status_imu), names[b])) == 1);
    }
    Frame f = encode_status(Device::camera, 1, BoardStatus{});
    set_status_mac(f, 0x123456);
    CHECK(status_mac(f) == 0x123456u);
}

TEST_CASE("TRACTION_SPEED round trip: left and right", "[messages][sensors]") {
    Random rng(6);
    for (int i = 0; i < rounds; ++i) {
        const float l = rng.uniform(-0.3f, 0.3f), r = rng.uniform(-0.3f, 0.3f);
        const Frame f = encode_traction_speed(l, r);
        require_valid(f, Msg::traction_speed, static_cast<std::uint16_t>(i));
        const TrackSpeeds v = decode_traction_speed(f);
        CHECK(std::abs(v.left - l) <= half_step(sig(Msg::traction_speed, "LeftSpeed")));
        CHECK(std::abs(v.right - r) <= half_step(sig(Msg::traction_speed, "RightSpeed")));
    }
}

TEST_CASE("TURRET_ANGLE round trip: wrapped, decoded from -pi up to pi", "[messages][sensors]") {
    Random rng(7);
    for (int i = 0; i < rounds; ++i) {
        const float a = rng.uniform(-3.0f * pi, 3.0f * pi);
        const Frame f = encode_turret_angle(a);
        require_valid(f, Msg::turret_angle, static_cast<std::uint16_t>(i));
        const float r = decode_turret_angle(f);
        CHECK(angle_error(r, a) <= half_step(sig(Msg::turret_angle, "TurretAngle")) + 1e-5);
        CHECK(r >= -pi);
        CHECK(r < pi);
    }
}

TEST_CASE("GRIPPER_STATE round trip: aperture and both sensors", "[messages][sensors]") {
    Random rng(8);
    for (int i = 0; i < rounds; ++i) {
        GripperReading g;
        g.aperture = rng.uniform(0.0f, 1.0f);
        g.object_between_jaws = rng.chance(0.5f);
        g.connected = rng.chance(0.5f);
        const Frame f = encode_gripper_state(g);
        require_valid(f, Msg::gripper_state, static_cast<std::uint16_t>(i));
        const GripperReading r = decode_gripper_state(f);
        CHECK(std::abs(r.aperture - g.aperture) <= half_step(sig(Msg::gripper_state, "Aperture")));
        CHECK(r.object_between_jaws == g.object_between_jaws);
        CHECK(r.connected == g.connected);
    }
}

TEST_CASE("PROXIMITY_A..D round trip: each part its own sensors, no other", "[messages][sensors]") {
    Random rng(9);
    for (int i = 0; i < rounds; ++i) {
        ProximityReadings p{};
        for (auto& v : p) v = static_cast<std::uint16_t>(rng.below(proximity_raw_max + 1));
        for (std::size_t part = 0; part < proximity_part_count; ++part) {
            const Frame f = encode_proximity(p, part);
            require_valid(f, proximity_msg(part), static_cast<std::uint16_t>(i));
            ProximityReadings r{};
            r.fill(0xFFFF);
            decode_proximity(f, part, r);
            for (std::size_t s = 0; s < proximity_sensor_count; ++s) {
                const bool in_part = s / 4 == part;
                CHECK(r[s] == (in_part ? p[s] : 0xFFFF));
            }
        }
    }
}

TEST_CASE("IMU_ACCEL round trip: x, y and z", "[messages][sensors]") {
    Random rng(10);
    for (int i = 0; i < rounds; ++i) {
        const Eigen::Vector3f a(rng.uniform(-19.0f, 19.0f), rng.uniform(-19.0f, 19.0f), rng.uniform(-19.0f, 19.0f));
        const Frame f = encode_imu(a);
        require_valid(f, Msg::imu_accel, static_cast<std::uint16_t>(i));
        const Eigen::Vector3f r = decode_imu(f);
        CHECK(std::abs(r.x() - a.x()) <= half_step(sig(Msg::imu_accel, "AccelX")) + 1e-5);
        CHECK(std::abs(r.y() - a.y()) <= half_step(sig(Msg::imu_accel, "AccelY")) + 1e-5);
        CHECK(std::abs(r.z() - a.z()) <= half_step(sig(Msg::imu_accel, "AccelZ")) + 1e-5);
    }
}

TEST_CASE("CAMERA_LIGHT round trip: bearing, visibility and blob count", "[messages][camera]") {
    Random rng(11);
    for (int i = 0; i < rounds; ++i) {
        const CameraLight l{rng.uniform(-pi, pi), rng.chance(0.5f), static_cast<std::uint8_t>(rng.below(max_blobs + 1))};
        const Frame f = encode_camera_light(l);
        require_valid(f, Msg::camera_light, static_cast<std::uint16_t>(i));
        const CameraLight r = decode_camera_light(f);
        CHECK(angle_error(r.bearing, l.bearing) <= half_step(sig(Msg::camera_light, "LightBearing")) + 1e-5);
        CHECK(r.visible == l.visible);
        CHECK(r.blob_count == l.blob_count);
        CHECK(decode_blob_count(f) == l.blob_count);
    }
}

TEST_CASE("CAMERA_BLOB round trip: blob A and blob B, each colour, bearing and distance", "[messages][camera]") {
    Random rng(12);
    const auto random_blob = [&] {
        Blob b;
        b.colour = static_cast<Colour>(1 + rng.below(3));
        b.bearing = rng.uniform(-pi, pi);
        b.distance = rng.uniform(0.0f, 0.6f);
        return b;
    };
    for (int i = 0; i < rounds; ++i) {
        const Blob a = random_blob(), b = random_blob();
        Frame f = empty_frame(Msg::camera_blob);
        encode_blob(f, 0, a);
        encode_blob(f, 1, b);
        const auto k = static_cast<std::uint8_t>(rng.below(max_blob_frames));
        require_valid(f, Msg::camera_blob, static_cast<std::uint16_t>(i), k);
        for (std::size_t j = 0; j < blobs_per_frame; ++j) {
            const Blob& want = j == 0 ? a : b;
            const Blob got = decode_blob(f, j);
            CHECK(got.colour == want.colour);
            CHECK(decode_blob_colour(f, j) == want.colour);
            CHECK(angle_error(got.bearing, want.bearing) <= half_step(j == 0 ? sig(Msg::camera_blob, "BearingA") : sig(Msg::camera_blob, "BearingB")) + 1e-5);
            CHECK(std::abs(got.distance - want.distance) <= half_step(j == 0 ? sig(Msg::camera_blob, "DistanceA") : sig(Msg::camera_blob, "DistanceB")));
        }
    }
    // Blob A alone leaves blob B off.
    Frame f = empty_frame(Msg::camera_blob);
    encode_blob(f, 0, random_blob());
    CHECK(decode_blob_colour(f, 1) == Colour::off);
}

}  // namespace socketcan_test_messages

// SPDX-License-Identifier: MIT
// The codec: signal packing, saturation, validation, and round trips of commands and sensor
// data through the frames (host side and board side).
#include <catch2/catch.hpp>

#include <cmath>

#include "swarmbot/hal/socketcan/bus_load.hpp"
#include "swarmbot/hal/socketcan/codec.hpp"
#include "swarmbot/hal/socketcan/snapshot_assembler.hpp"
#include "test_data.hpp"

// One namespace per test file: helpers stay distinct in a unity build.
namespace socketcan_test_codec {

using namespace swarmbot;
using namespace swarmbot::socketcan;

TEST_CASE("signals pack and unpack at any bit position, signed and unsigned", "[codec]") {
    const SignalSpec& bearing_a = sig(Msg::camera_blob, "BearingA");  // 13-bit signed at bit 6
    REQUIRE(bearing_a.name == "BearingA");
    Frame f = empty_frame(Msg::camera_blob);
    for (std::int64_t raw : {-3927, -1, 0, 1, 2047, 3927}) {
        set_raw(f, bearing_a, raw);
        CHECK(get_raw(f, bearing_a) == raw);
    }
    // Neighbouring signals are untouched.
    set_raw(f, sig(Msg::camera_blob, "ColourA"), 3);
    set_raw(f, sig(Msg::camera_blob, "DistanceA"), 2047);
    set_raw(f, bearing_a, -1);
    CHECK(get_raw(f, sig(Msg::camera_blob, "ColourA")) == 3);
    CHECK(get_raw(f, sig(Msg::camera_blob, "DistanceA")) == 2047);
    CHECK(get_raw(f, bearing_a) == -1);
}

TEST_CASE("raw limits follow the physical ranges", "[codec]") {
    const SignalSpec& left = sig(Msg::traction_cmd, "LeftSpeedCmd");
    CHECK(raw_min(left) == -5000);
    CHECK(raw_max(left) == 5000);
    const SignalSpec& dist = sig(Msg::camera_blob, "DistanceA");
    CHECK(raw_max(dist) == 2000);
    CHECK(physical_from_raw(dist, raw_max(dist)) == Approx(0.6));
    const SignalSpec& prox = sig(Msg::proximity_a, "Prox0");
    CHECK(raw_max(prox) == proximity_raw_max);
}

TEST_CASE("encoding saturates to the signal's range and maps NaN to zero", "[codec]") {
    ActuatorCommands c;
    c.left_track_speed = 2.0f;
    c.right_track_speed = -7.0f;
    c.turret_rotation_speed = std::nanf("");
    const CommandFrames frames = encode_commands(c, 7, HostState::active);
    CommandDecoder d;
    for (const auto& f : frames) CHECK(d.feed(f) != CommandFeed::rejected);
    CHECK(d.commands().left_track_speed == Approx(speed_limit));
    CHECK(d.commands().right_track_speed == Approx(-speed_limit));
    CHECK(d.commands().turret_rotation_speed == 0.0f);
    CHECK(d.host_tick() == 7);
    CHECK(d.host_state() == HostState::active);
}

TEST_CASE("commands round trip through the frames", "[codec]") {
    Random rng(11);
    for (int i = 0; i < 200; ++i) {
        const ActuatorCommands c = test_data::random_commands(rng);
        const CommandFrames frames = encode_commands(c, static_cast<std::uint16_t>(i), HostState::active);
        CHECK(frames.back().id == spec(Msg::host_status).id);  // HOST_STATUS closes the tick
        CommandDecoder d;
        for (const auto& f : frames) {
            REQUIRE(classify(f).valid);
            REQUIRE(d.feed(f) != CommandFeed::rejected);
        }
        const ActuatorCommands& r = d.commands();
        CHECK(std::abs(r.left_track_speed - c.left_track_speed) <= speed_factor / 2 + 1e-6);
        CHECK(std::abs(r.right_track_speed - c.right_track_speed) <= speed_factor / 2 + 1e-6);
        CHECK(std::abs(r.turret_rotation_speed - c.turret_rotation_speed) <= angle_factor / 2 + 1e-6);
        CHECK(r.gripper == c.gripper);
        CHECK(r.leds == c.leds);
        CHECK(d.host_tick() == i);
        CHECK(d.malformed().total() == 0);
    }
}

TEST_CASE("sensor data round trips through the frames into a snapshot", "[codec]") {
    Random rng(5);
    SnapshotAssembler a;
    for (int tick = 0; tick < 200; ++tick) {
        const SensorSnapshot s = test_data::random_snapshot(rng);
        SensorFrames frames{};
        const std::size_t n = encode_sensor_frames(s, static_cast<std::uint16_t>(tick), BoardStatuses{}, frames);
        REQUIRE(n == sensor_data_frame_count + board_count + (s.camera.count + 1u) / 2u);
        for (std::size_t i = 0; i < n; ++i) {
            REQUIRE(classify(frames[i]).valid);
            REQUIRE(a.feed(frames[i]) == FeedResult::accepted);
        }
        CHECK(a.tick_complete());
        SensorSnapshot r;
        a.build(r);
        CHECK(a.health().ok());
        CHECK(r.proximity == s.proximity);
        CHECK(std::abs(r.left_track_speed - s.left_track_speed) <= speed_factor / 2 + 1e-6);
        CHECK(std::abs(r.right_track_speed - s.right_track_speed) <= speed_factor / 2 + 1e-6);
        CHECK(std::abs(r.turret_angle - s.turret_angle) <= angle_factor / 2 + 1e-6);
        CHECK(r.turret_angle >= -pi);
        CHECK(r.turret_angle < pi);
        CHECK(std::abs(r.gripper.aperture - s.gripper.aperture) <= aperture_factor / 2 + 1e-6);
        CHECK(r.gripper.object_between_jaws == s.gripper.object_between_jaws);
        CHECK(r.gripper.connected == s.gripper.connected);
        for (int i = 0; i < 3; ++i) CHECK(std::abs(r.accelerometer[i] - s.accelerometer[i]) <= accel_factor / 2 + 1e-5);
        CHECK(r.camera.complete);
        CHECK(r.camera.light_visible == s.camera.light_visible);
        CHECK(std::abs(wrap_angle(r.camera.light_bearing - s.camera.light_bearing)) <= angle_factor / 2 + 1e-5);
        REQUIRE(r.camera.count == s.camera.count);
        for (std::size_t b = 0; b < s.camera.count; ++b) {
            CHECK(r.camera.blobs[b].colour == s.camera.blobs[b].colour);
            CHECK(std::abs(wrap_angle(r.camera.blobs[b].bearing - s.camera.blobs[b].bearing)) <= blob_bearing_factor / 2 + 1e-5);
            CHECK(std::abs(r.camera.blobs[b].distance - s.camera.blobs[b].distance) <= blob_distance_factor / 2 + 1e-6);
        }
        for (float age : r.age) CHECK(age == 0.0f);
        a.advance();
    }
    CHECK(a.malformed().total() == 0);
}

TEST_CASE("classify rejects malformed frames by kind", "[codec]") {
    Frame good = encode_traction_speed(0.1f, -0.1f);
    seal(good, spec(Msg::traction_speed), 3);
    REQUIRE(classify(good).valid);

    Frame shorter = good;
    shorter.len = 3;
    CHECK(classify(shorter).why == Malformed::wrong_length);

    Frame unknown = good;
    unknown.id = 0x1AB;
    CHECK(classify(unknown).why == Malformed::unknown_id);

    Frame range = good;
    set_raw(range, sig(Msg::traction_speed, "LeftSpeed"), 6000);  // 0.6 m/s > 0.5
    CHECK(classify(range).why == Malformed::bad_crc);  // changed after sealing
    seal(range, spec(Msg::traction_speed), 3);
    CHECK(classify(range).why == Malformed::out_of_range);

    Frame ext = good;
    ext.extended = true;
    CHECK(classify(ext).why == Malformed::unsupported_format);
    Frame rtr = good;
    rtr.remote = true;
    CHECK(classify(rtr).why == Malformed::unsupported_format);
    Frame long_frame = good;
    long_frame.len = 9;
    CHECK(classify(long_frame).why == Malformed::unsupported_format);

    Frame gripper = empty_frame(Msg::gripper_cmd);
    set_raw(gripper, sig(Msg::gripper_cmd, "GripperCmd"), 3);  // no such gripper command
    seal(gripper, spec(Msg::gripper_cmd), 0);
    CHECK(classify(gripper).why == Malformed::out_of_range);
}

TEST_CASE("angles wrap to -pi up to pi", "[codec]") {
    CHECK(wrap_angle(0.0f) == 0.0f);
    CHECK(wrap_angle(pi) == Approx(-pi));
    CHECK(wrap_angle(3.0f * pi / 2.0f) == Approx(-pi / 2.0f));
    CHECK(wrap_angle(-3.0f * pi / 2.0f) == Approx(pi / 2.0f));
    CHECK(wrap_angle(std::nanf("")) == 0.0f);
    for (float a = -20.0f; a < 20.0f; a += 0.37f) {
        const float w = wrap_angle(a);
        CHECK(w >= -pi);
        CHECK(w < pi);
    }
}

TEST_CASE("bus load from the table matches the frames the codec actually produces", "[codec][bus_load]") {
    Random rng(3);
    SensorSnapshot s = test_data::random_snapshot(rng);
    s.camera.count = max_blobs;
    for (auto& b : s.camera.blobs) b.colour = Colour::red;
    SensorFrames frames{};
    const std::size_t n = encode_sensor_frames(s, 1, BoardStatuses{}, frames);
    const CommandFrames cmd = encode_commands(ActuatorCommands{}, 1, HostState::active);
    std::uint32_t bits = 0;
    for (std::size_t i = 0; i < n; ++i) bits += frame_bits_worst(frames[i].len);
    for (const auto& f : cmd) bits += frame_bits_worst(f.len);
    const BusLoad load = bus_load_per_tick(max_blobs);
    CHECK(load.frames == n + cmd.size());
    CHECK(load.bits_worst == bits);
    CHECK(load.load_worst(can_bitrate_bps, tick_period_s) <= bus_load_goal);
    CHECK(bus_load_per_tick(0).frames == load.frames - max_blob_frames);
    // The codes' bytes: 3 per status frame and in HOST_STATUS, each byte 8 bits and 2 stuff bits
    // in the worst case.
    CHECK(load.bits_worst_mac == (board_count + 1) * 3 * 10);
}

}  // namespace socketcan_test_codec

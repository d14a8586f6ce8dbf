// SPDX-License-Identifier: MIT
// The s-bot's resolution (swarmbot/signal_resolution.hpp) is exactly the CAN codec's round
// trip: what MockHAL delivers (quantise_sensors) is, bit for bit, what SocketCanHAL decodes from
// the board emulator's frames, and what MockHAL applies (quantise_commands) is what the
// emulator decodes from the firmware's. Quantising twice changes nothing, so the emulator may
// re-encode the mock's already quantised readings.
#include <catch2/catch.hpp>

#include <cmath>
#include <cstring>
#include <limits>

#include "swarmbot/hal/socketcan/codec.hpp"
#include "swarmbot/hal/mock/mock.hpp"
#include "swarmbot/hal/socketcan/snapshot_assembler.hpp"
#include "swarmbot/signal_resolution.hpp"
#include "test_data.hpp"

// One namespace per test file: helpers stay distinct in a unity build.
namespace socketcan_test_resolution {

using namespace swarmbot;
using namespace swarmbot::socketcan;

namespace {

bool same_bits(float a, float b) { return std::memcmp(&a, &b, sizeof a) == 0; }

// Every field a controller can read, compared bit for bit (ages excepted: the HALs set them).
void require_same(const SensorSnapshot& a, const SensorSnapshot& b) {
    REQUIRE(a.proximity == b.proximity);
    REQUIRE(a.camera.count == b.camera.count);
    for (std::size_t i = 0; i < max_blobs; ++i) {
        INFO("blob " << i);
        REQUIRE(a.camera.blobs[i].colour == b.camera.blobs[i].colour);
        REQUIRE(same_bits(a.camera.blobs[i].bearing, b.camera.blobs[i].bearing));
        REQUIRE(same_bits(a.camera.blobs[i].distance, b.camera.blobs[i].distance));
    }
    REQUIRE(a.camera.light_visible == b.camera.light_visible);
    REQUIRE(same_bits(a.camera.light_bearing, b.camera.light_bearing));
    for (int i = 0; i < 3; ++i) REQUIRE(same_bits(a.accelerometer[i], b.accelerometer[i]));
    REQUIRE(same_bits(a.gripper.aperture, b.gripper.aperture));
    REQUIRE(a.gripper.object_between_jaws == b.gripper.object_between_jaws);
    REQUIRE(a.gripper.connected == b.gripper.connected);
    REQUIRE(same_bits(a.turret_angle, b.turret_angle));
    REQUIRE(same_bits(a.left_track_speed, b.left_track_speed));
    REQUIRE(same_bits(a.right_track_speed, b.right_track_speed));
}

void require_same(const ActuatorCommands& a, const ActuatorCommands& b) {
    REQUIRE(same_bits(a.left_track_speed, b.left_track_speed));
    REQUIRE(same_bits(a.right_track_speed, b.right_track_speed));
    REQUIRE(same_bits(a.turret_rotation_speed, b.turret_rotation_speed));
    REQUIRE(a.gripper == b.gripper);
    REQUIRE(a.leds == b.leds);
}

// The snapshot the host assembles from the boards' frames of `s`.
SensorSnapshot over_can(const SensorSnapshot& s) {
    SensorFrames frames{};
    const std::size_t n = encode_sensor_frames(s, 7, BoardStatuses{}, frames);
    SnapshotAssembler a;
    for (std::size_t i = 0; i < n; ++i) REQUIRE(a.feed(frames[i]) == FeedResult::accepted);
    SensorSnapshot out;
    a.build(out);
    return out;
}

ActuatorCommands over_can(const ActuatorCommands& c) {
    CommandDecoder d;
    for (const Frame& f : encode_commands(c, 3, HostState::active)) REQUIRE(d.feed(f) != CommandFeed::rejected);
    return d.commands();
}

// Values at and beyond the edges of every range, and the angles around +-pi.
SensorSnapshot edge_snapshot(std::size_t k) {
    constexpr float inf = std::numeric_limits<float>::infinity();
    const float angles[] = {pi, -pi, 3.14158f, -3.14158f, 3.1416f, -3.1416f, 3.14155f, 2.0f * pi, -7.0f, 0.0f, -0.0f,
                            std::nanf(""), inf, -inf, 1e30f};
    const float speeds[] = {0.5f, -0.5f, 0.50004f, 0.7f, -3.0f, 0.00005f, -0.00005f, 0.00015f, std::nanf(""), inf};
    SensorSnapshot s;
    const float a = angles[k % std::size(angles)];
    const float v = speeds[k % std::size(speeds)];
    s.turret_angle = a;
    s.camera.light_bearing = angles[(k + 3) % std::size(angles)];
    s.camera.count = 3;
    s.camera.blobs[0] = Blob{Colour::red, a, 0.61f};
    s.camera.blobs[1] = Blob{Colour::off, 1.0f, 0.2f};  // never reported
    s.camera.blobs[2] = Blob{Colour::blue, angles[(k + 5) % std::size(angles)], v};
    s.camera.blobs[7] = Blob{Colour::green, 0.5f, 0.5f};  // beyond count
    s.left_track_speed = v;
    s.right_track_speed = -v;
    s.accelerometer = Eigen::Vector3f(25.0f * v, -9.81f, v);
    s.gripper.aperture = 1.0f + v;
    s.proximity.fill(static_cast<std::uint16_t>(8191 + k));
    return s;
}

}  // namespace

TEST_CASE("resolution: the mock's readings are exactly what SocketCanHAL decodes from the boards' frames", "[socketcan][resolution]") {
    Random rng(91);
    for (std::size_t k = 0; k < 2000; ++k) {
        SensorSnapshot s = k < 100 ? edge_snapshot(k) : test_data::random_snapshot(rng);
        if (k >= 100 && k % 7 == 0) s.camera.blobs[rng.below(max_blobs)].colour = Colour::off;
        SensorSnapshot q = s;
        resolution::quantise_sensors(q);
        INFO("case " << k);
        require_same(over_can(s), q);      // the codec's round trip is the quantisation
        require_same(over_can(q), q);      // and re-encoding a quantised snapshot changes nothing
        SensorSnapshot qq = q;
        resolution::quantise_sensors(qq);
        require_same(qq, q);               // idempotent
        REQUIRE(q.turret_angle >= -pi);
        REQUIRE(q.turret_angle < pi);
        for (std::size_t b = 0; b < q.camera.count; ++b) REQUIRE(q.camera.blobs[b].colour != Colour::off);
    }
}

TEST_CASE("resolution: the mock applies exactly the commands the emulator decodes from the firmware's frames", "[socketcan][resolution]") {
    Random rng(17);
    const float odd[] = {0.5f, -0.50006f, 3.5f, -3.0f, 0.00005f, std::nanf(""), std::numeric_limits<float>::infinity(), 1e-7f};
    for (std::size_t k = 0; k < 2000; ++k) {
        ActuatorCommands c = test_data::random_commands(rng);
        if (k < std::size(odd)) {
            c.left_track_speed = odd[k];
            c.turret_rotation_speed = odd[k];
            c.gripper = static_cast<GripperCommand>(3 + k);
        }
        const ActuatorCommands q = resolution::quantise_commands(c);
        INFO("case " << k);
        require_same(over_can(c), q);
        require_same(over_can(q), q);
        require_same(resolution::quantise_commands(q), q);
    }
}

TEST_CASE("resolution: steps and ranges are the protocol's", "[socketcan][resolution]") {
    CHECK(resolution::quantise(resolution::track_speed, 0.12345f) == Approx(0.1235f).margin(1e-7));
    CHECK(resolution::quantise(resolution::track_speed, 0.9f) == 0.5f);
    CHECK(resolution::quantise(resolution::acceleration, 9.81f) == Approx(9.81f).margin(1e-6));
    CHECK(resolution::quantise_bearing(resolution::angle, pi) == Approx(-3.1415f).margin(1e-6));
    CHECK(resolution::quantise_bearing(resolution::angle, 3.14158f) == Approx(3.1415f).margin(1e-6));
    CHECK(resolution::quantise(resolution::blob_distance, 0.7f) == Approx(0.6f).margin(1e-6));
    CHECK(raw_max(sig(Msg::turret_angle, "TurretAngle")) == 31415);
    CHECK(raw_max(*find_signal(spec(Msg::camera_blob), "BearingA")) == 3926);
}

TEST_CASE("resolution: MockHAL at the boards' resolution reads and commands what crosses the bus", "[socketcan][resolution][mock]") {
    mock::WorldParams wp;
    wp.robots = 6;
    wp.seed = 5;
    wp.hill.slope_deg = 25.0;
    auto created = mock::World::create(wp);
    REQUIRE(created.ok());
    mock::World& world = created.world();
    Random rng(3);
    for (std::size_t i = 0; i < world.robot_count(); ++i) {
        REQUIRE(world.hal(i).configure().ok());
        REQUIRE(world.hal(i).activate().ok());
    }
    for (int t = 0; t < 60; ++t) {
        for (std::size_t i = 0; i < world.robot_count(); ++i) {
            mock::MockHAL& hal = world.hal(i);
            hal.set_resolution(mock::MockHAL::Resolution::exact);
            SensorSnapshot exact;
            REQUIRE(hal.read(exact).ok());
            hal.set_resolution(mock::MockHAL::Resolution::boards);
            SensorSnapshot boards;
            REQUIRE(hal.read(boards).ok());
            INFO("tick " << t << ", robot " << i);
            require_same(over_can(exact), boards);
            const ActuatorCommands c = test_data::random_commands(rng);
            REQUIRE(hal.write(c).ok());
            require_same(world.state().commands[i], over_can(c));
        }
        world.step();
    }
}

}  // namespace socketcan_test_resolution

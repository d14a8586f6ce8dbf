// SPDX-License-Identifier: MIT
// Hardware-in-the-loop checks on a real kernel CAN stack (vcan0, vcan1; run by
// tools/uml/run-in-uml.sh in user-mode Linux, or natively where the host has vcan).
// All checks share one boot, so they are one binary.
//   1. the codec round trip between two raw sockets, error frames (CAN_ERR_FLAG) included
//   4. (the parts without the emulator) malformed frames injected with cansend are counted
//      and ignored; bus-off latches until "restarted"; the interface taken down gives a clear
//      interface-down error and recovers when up again, also when it was deleted and re-created
#include <catch2/catch.hpp>

#include <cstdio>
#include <cstdlib>
#include <string>

#include "swarmbot/hal/socketcan/socketcan_hal.hpp"
#include "test_data.hpp"

using namespace swarmbot;
using namespace swarmbot::socketcan;

namespace {

int sh(const std::string& cmd) {
    const int rc = std::system(cmd.c_str());
    INFO(cmd);
    return rc;
}

// Receives frames until one that is not an error frame arrives (or `timeout_ms`).
bool receive_data(CanSocket& s, Frame& f, int timeout_ms = 1000) {
    for (int i = 0; i < 100; ++i) {
        const RxResult r = s.receive(f, timeout_ms);
        if (r.kind == RxKind::frame) return true;
        if (r.kind != RxKind::error_frame) return false;
    }
    return false;
}

// One tick of the boards' frames from `snapshot`, sent on `board`.
void send_tick(CanSocket& board, const SensorSnapshot& snapshot, std::uint16_t tick, BoardStatuses st = {}) {
    SensorFrames frames{};
    const std::size_t n = encode_sensor_frames(snapshot, tick, st, frames);
    for (std::size_t i = 0; i < n; ++i) REQUIRE(board.send(frames[i]).ok());
}

SocketCanConfig lockstep_config() {
    SocketCanConfig c;
    c.lockstep = true;  // read() waits (bounded) for a whole tick: no sleeps needed in the test
    c.lockstep_timeout_ms = 500;
    return c;
}

}  // namespace

TEST_CASE("HIL 1: commands and sensor frames round trip between two sockets on vcan0", "[hil]") {
    CanSocket host, board;
    REQUIRE(host.open("vcan0").ok());
    REQUIRE(board.open("vcan0").ok());
    Random rng(2024);
    for (int tick = 0; tick < 20; ++tick) {
        const ActuatorCommands c = test_data::random_commands(rng);
        for (const Frame& f : encode_commands(c, static_cast<std::uint16_t>(tick), HostState::active)) REQUIRE(host.send(f).ok());
        CommandDecoder dec;
        for (std::size_t i = 0; i < command_frame_count; ++i) {
            Frame f;
            REQUIRE(receive_data(board, f));
            CHECK(dec.feed(f) != CommandFeed::rejected);
        }
        CHECK(dec.commands().gripper == c.gripper);
        CHECK(dec.commands().leds == c.leds);
        CHECK(dec.commands().left_track_speed == Approx(c.left_track_speed).margin(speed_factor));
        CHECK(dec.host_tick() == tick);

        const SensorSnapshot s = test_data::random_snapshot(rng);
        SensorFrames frames{};
        const std::size_t n = encode_sensor_frames(s, static_cast<std::uint16_t>(tick), BoardStatuses{}, frames);
        for (std::size_t i = 0; i < n; ++i) REQUIRE(board.send(frames[i]).ok());
        SnapshotAssembler a;
        for (std::size_t i = 0; i < n; ++i) {
            Frame f;
            REQUIRE(receive_data(host, f));
            CHECK(f == frames[i]);  // bit-exact through the kernel, in order
            CHECK(a.feed(f) == FeedResult::accepted);
        }
        SensorSnapshot r;
        a.build(r);
        CHECK(a.health().ok());
        CHECK(r.proximity == s.proximity);
        CHECK(r.camera.count == s.camera.count);
        CHECK(r.camera.complete);
    }
}

TEST_CASE("HIL 1: error frames sent with CAN_ERR_FLAG decode into typed errors", "[hil]") {
    CanSocket rx, tx;
    REQUIRE(rx.open("vcan0").ok());
    REQUIRE(tx.open("vcan0").ok());
    struct Case {
        std::uint32_t cls;
        std::uint8_t crtl;
        CanErrorKind kind;
    };
    const Case cases[] = {
        {CAN_ERR_BUSOFF, 0, CanErrorKind::bus_off},
        {CAN_ERR_CRTL, CAN_ERR_CRTL_TX_PASSIVE, CanErrorKind::error_passive},
        {CAN_ERR_CRTL, CAN_ERR_CRTL_RX_WARNING, CanErrorKind::error_warning},
        {CAN_ERR_ACK, 0, CanErrorKind::no_ack},
        {CAN_ERR_TX_TIMEOUT, 0, CanErrorKind::tx_timeout},
        {CAN_ERR_LOSTARB, 0, CanErrorKind::arbitration_lost},
        {CAN_ERR_PROT, 0, CanErrorKind::protocol_violation},
        {CAN_ERR_CRTL, CAN_ERR_CRTL_RX_OVERFLOW, CanErrorKind::controller_problem},
        {CAN_ERR_RESTARTED, 0, CanErrorKind::restarted},
    };
    for (const auto& c : cases) {
        std::array<std::uint8_t, 8> d{};
        d[1] = c.crtl;
        REQUIRE(tx.send(make_error_frame(c.cls, d)).ok());
        Frame f;
        const RxResult r = rx.receive(f, 1000);
        REQUIRE(r.kind == RxKind::error_frame);
        CHECK(f.error);
        CHECK(r.error.kind == c.kind);
        CHECK(r.error.error_class == c.cls);
    }
    // A receiver whose error mask is not set would not see them; ours does (CAN_RAW_ERR_FILTER).
}

// A frame as cansend writes it: ID#HEXDATA.
std::string cansend_text(const Frame& f) {
    char buf[32];
    int n = std::snprintf(buf, sizeof buf, "%03X#", static_cast<unsigned>(f.id));
    for (std::size_t i = 0; i < f.len; ++i) n += std::snprintf(buf + n, sizeof buf - static_cast<std::size_t>(n), "%02X", f.data[i]);
    return buf;
}

TEST_CASE("HIL 4: malformed frames injected with cansend are counted and ignored, and foreign identifiers never reach the host", "[hil]") {
    SocketCanHAL hal("vcan0", lockstep_config());
    CanSocket board;
    REQUIRE(board.open("vcan0").ok());
    REQUIRE(hal.configure().ok());
    REQUIRE(hal.activate().ok());
    // Activation commands the safe state.
    {
        CommandDecoder dec;
        for (std::size_t i = 0; i < command_frame_count; ++i) {
            Frame f;
            REQUIRE(receive_data(board, f));
            dec.feed(f);
        }
        CHECK(dec.commands().left_track_speed == 0.0f);
        CHECK(dec.commands().right_track_speed == 0.0f);
        CHECK(dec.commands().turret_rotation_speed == 0.0f);
        CHECK(dec.commands().gripper == GripperCommand::hold);
        CHECK(dec.commands().leds == ActuatorCommands::safe().leds);
    }
    Random rng(7);
    SensorSnapshot good = test_data::random_snapshot(rng);
    good.left_track_speed = 0.125f;
    good.camera.count = 4;
    for (std::size_t i = 0; i < 4; ++i) good.camera.blobs[i].colour = Colour::red;
    send_tick(board, good, 0);
    SensorSnapshot s;
    REQUIRE(hal.read(s).ok());
    CHECK(s.left_track_speed == Approx(0.125f).margin(1e-4));

    // Injected from the command line, as a broken or foreign node would send them.
    Frame range = encode_traction_speed(0.0f, 0.0f);
    set_raw(range, sig(Msg::traction_speed, "LeftSpeed"), 0x7FFF);  // 3.2767 m/s > 0.5, with a right CRC
    seal(range, spec(Msg::traction_speed), 1);
    Frame bad_crc = encode_traction_speed(0.1f, 0.1f);
    seal(bad_crc, spec(Msg::traction_speed), 1);
    bad_crc.data[0] ^= 0x01;
    REQUIRE(sh("cansend vcan0 1AB#11223344") == 0);                  // unknown identifier: filtered by the kernel
    REQUIRE(sh("cansend vcan0 00000100#0000000000000000") == 0);     // extended identifier: filtered
    REQUIRE(sh("cansend vcan0 100#R") == 0);                         // remote frame: filtered
    REQUIRE(sh("cansend vcan0 100#0102") == 0);                      // TRACTION_SPEED, 2 bytes instead of 6
    REQUIRE(sh("cansend vcan0 " + cansend_text(range)) == 0);
    REQUIRE(sh("cansend vcan0 " + cansend_text(bad_crc)) == 0);
    REQUIRE(sh("cansend vcan0 161#2102000000000010") == 0);          // a blob frame whose CRC is right nowhere
    // Then the boards' next tick: the read completes without waiting for the timeout.
    send_tick(board, good, 1);
    const HalStatus after = hal.read(s);
    CHECK(hal.malformed()[Malformed::unknown_id] == 0);
    CHECK(hal.malformed()[Malformed::unsupported_format] == 0);
    CHECK(hal.malformed()[Malformed::wrong_length] == 1);
    CHECK(hal.malformed()[Malformed::out_of_range] == 1);
    CHECK(hal.malformed()[Malformed::bad_crc] == 2);
    CHECK(hal.rx_dropped() == 0);
    CHECK((hal.seen_flags() & host_flag_invalid_frames) != 0);
    CHECK(after.ok());
    CHECK(s.left_track_speed == Approx(0.125f).margin(1e-4));
    CHECK(s.age_of(Device::traction) == 0.0f);
    CHECK(s.camera.count == 4);
    CHECK(s.camera.complete);
    CHECK(hal.deactivate().ok());
}

TEST_CASE("HIL 4: bus-off latches until the controller restarts", "[hil]") {
    SocketCanHAL hal("vcan0", lockstep_config());
    CanSocket board;
    REQUIRE(board.open("vcan0").ok());
    REQUIRE(hal.configure().ok());
    REQUIRE(hal.activate().ok());
    Random rng(8);
    const SensorSnapshot good = test_data::random_snapshot(rng);
    send_tick(board, good, 0);
    SensorSnapshot s;
    REQUIRE(hal.read(s).ok());

    REQUIRE(board.send(make_error_frame(CAN_ERR_BUSOFF)).ok());
    send_tick(board, good, 1);
    HalStatus st = hal.read(s);
    CHECK(st.error == HalError::bus_off);
    CHECK(st.is_fault());
    CHECK(hal.write(ActuatorCommands{}).error == HalError::bus_off);  // nothing transmitted
    send_tick(board, good, 2);
    CHECK(hal.read(s).error == HalError::bus_off);  // still latched

    REQUIRE(board.send(make_error_frame(CAN_ERR_RESTARTED)).ok());
    send_tick(board, good, 3);
    CHECK(hal.read(s).ok());
    CHECK(hal.write(ActuatorCommands{}).ok());
    CHECK(hal.error_frame_count() == 2);

    // Error-passive is a degraded bus, not a fault.
    std::array<std::uint8_t, 8> d{};
    d[1] = CAN_ERR_CRTL_TX_PASSIVE;
    REQUIRE(board.send(make_error_frame(CAN_ERR_CRTL, d)).ok());
    send_tick(board, good, 4);
    st = hal.read(s);
    CHECK(st.health == HalHealth::degraded);
    CHECK(st.error == HalError::bus_error);
    CHECK(hal.last_can_error().kind == CanErrorKind::error_passive);
}

TEST_CASE("HIL 4: interface down gives interface_down, no crash, and recovers when up", "[hil]") {
    SocketCanHAL hal("vcan0", lockstep_config());
    CanSocket board;
    REQUIRE(board.open("vcan0").ok());
    REQUIRE(hal.configure().ok());
    REQUIRE(hal.activate().ok());
    Random rng(9);
    const SensorSnapshot good = test_data::random_snapshot(rng);
    send_tick(board, good, 0);
    SensorSnapshot s;
    REQUIRE(hal.read(s).ok());
    REQUIRE(hal.write(ActuatorCommands{}).ok());

    REQUIRE(sh("ip link set down vcan0") == 0);
    HalStatus w = hal.write(ActuatorCommands{});
    CHECK(w.error == HalError::interface_down);
    CHECK(hal.last_can_error().kind == CanErrorKind::interface_down);
    for (int i = 0; i < 3; ++i) {
        const HalStatus r = hal.read(s);
        CHECK(r.error == HalError::interface_down);
        CHECK(r.is_fault());
        CHECK(hal.write(ActuatorCommands{}).error == HalError::interface_down);
    }
    CHECK(s.age_of(Device::traction) == Approx(0.3f));  // the last values, aged

    REQUIRE(sh("ip link set up vcan0") == 0);
    CHECK(hal.write(ActuatorCommands{}).ok());  // the latch clears once the interface is up
    send_tick(board, good, 1);
    CHECK(hal.read(s).ok());
    CHECK(s.age_of(Device::traction) == 0.0f);
    CHECK_FALSE(hal.interface_down());
}

TEST_CASE("HIL 4: an interface deleted and re-created is reopened", "[hil]") {
    SocketCanHAL hal("vcan1", lockstep_config());
    REQUIRE(hal.configure().ok());
    REQUIRE(hal.activate().ok());
    SensorSnapshot s;
    REQUIRE(sh("ip link del dev vcan1") == 0);
    HalStatus r = hal.read(s);
    if (r.error != HalError::interface_down) r = hal.write(ActuatorCommands{});
    CHECK(r.error == HalError::interface_down);
    CHECK(hal.read(s).error == HalError::interface_down);
    REQUIRE(sh("ip link add dev vcan1 type vcan && ip link set up vcan1") == 0);
    CanSocket board;
    REQUIRE(board.open("vcan1").ok());
    CHECK(hal.write(ActuatorCommands{}).ok());
    Random rng(10);
    send_tick(board, test_data::random_snapshot(rng), 5);
    CHECK(hal.read(s).ok());
}

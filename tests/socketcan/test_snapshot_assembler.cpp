// Snapshot assembly: ages, staleness, missing devices, malformed frames counted and ignored,
// camera blob lists that are incomplete or out of order, board error flags.
#include <catch2/catch.hpp>

#include <limits>

#include "swarmbot/hal/socketcan/snapshot_assembler.hpp"
#include "test_data.hpp"

using namespace swarmbot;
using namespace swarmbot::socketcan;

namespace {
SensorSnapshot sample(std::uint64_t seed, std::uint8_t blobs) {
    Random rng(seed);
    SensorSnapshot s = test_data::random_snapshot(rng);
    s.camera.count = blobs;
    for (std::size_t i = 0; i < blobs; ++i) s.camera.blobs[i].colour = Colour::green;
    return s;
}
std::size_t frames_of(const SensorSnapshot& s, std::uint16_t tick, SensorFrames& out, BoardStatuses st = {}) {
    return encode_sensor_frames(s, tick, st, out);
}
void feed_all(SnapshotAssembler& a, const SensorSnapshot& s, std::uint16_t tick) {
    SensorFrames f{};
    const std::size_t n = frames_of(s, tick, f);
    for (std::size_t i = 0; i < n; ++i) REQUIRE(a.feed(f[i]) == FeedResult::accepted);
}
}  // namespace

TEST_CASE("devices that never reported are missing, with infinite age", "[assembler]") {
    SnapshotAssembler a;
    SensorSnapshot s;
    a.build(s);
    CHECK(a.health().error == HalError::device_missing);
    CHECK(a.health().device == Device::traction);
    CHECK(s.age_of(Device::camera) == std::numeric_limits<float>::infinity());
    // Everything but the IMU.
    SensorFrames f{};
    const std::size_t n = frames_of(sample(1, 3), 0, f);
    for (std::size_t i = 0; i < n; ++i)
        if (f[i].id != spec(Msg::imu_accel).id) a.feed(f[i]);
    CHECK(a.health().error == HalError::device_missing);
    CHECK(a.health().device == Device::imu);
    CHECK(a.health().is_fault());
}

TEST_CASE("ages grow per cycle and a device is stale after stale_limit_ticks", "[assembler]") {
    SnapshotAssembler a(AssemblerConfig{0.1f, 3});
    feed_all(a, sample(2, 4), 0);
    SensorSnapshot s;
    for (std::uint32_t k = 0; k < 3; ++k) {
        a.build(s);
        CHECK(s.age_of(Device::traction) == Approx(0.1f * static_cast<float>(k)));
        CHECK(a.health().ok());
        a.advance();
        // Everything keeps coming except the traction board.
        SensorFrames f{};
        const std::size_t n = frames_of(sample(2, 4), static_cast<std::uint16_t>(k + 1), f);
        for (std::size_t i = 0; i < n; ++i)
            if (f[i].id != spec(Msg::traction_speed).id) a.feed(f[i]);
    }
    a.build(s);
    CHECK(s.age_of(Device::traction) == Approx(0.3f));
    CHECK(s.age_of(Device::imu) == 0.0f);
    CHECK(a.health().error == HalError::stale_data);
    CHECK(a.health().device == Device::traction);
    // Fresh data clears it.
    a.feed(encode_traction_speed(0.0f, 0.0f));
    CHECK(a.health().ok());
}

TEST_CASE("the proximity device is as old as its oldest frame", "[assembler]") {
    SnapshotAssembler a;
    const SensorSnapshot s0 = sample(3, 0);
    feed_all(a, s0, 0);
    a.advance();
    a.feed(encode_proximity(s0.proximity, 0));
    a.feed(encode_proximity(s0.proximity, 1));
    a.feed(encode_proximity(s0.proximity, 2));
    SensorSnapshot s;
    a.build(s);
    CHECK(s.age_of(Device::proximity) == Approx(0.1f));
}

TEST_CASE("malformed frames are counted per kind and ignored, values are kept and age", "[assembler]") {
    SnapshotAssembler a;
    const SensorSnapshot s0 = sample(4, 2);
    feed_all(a, s0, 0);
    a.advance();

    Frame wrong_len = encode_traction_speed(0.2f, 0.2f);
    wrong_len.len = 2;
    Frame unknown = encode_traction_speed(0.2f, 0.2f);
    unknown.id = 0x1AB;
    Frame out_of_range = encode_traction_speed(0.2f, 0.2f);
    set_raw(out_of_range, sig(Msg::traction_speed, 0), -32000);
    Frame extended = encode_traction_speed(0.2f, 0.2f);
    extended.extended = true;
    Frame blob = empty_frame(Msg::camera_blob);  // frame 1 of a list that was never announced
    set_raw(blob, sig(Msg::camera_blob, 0), 1);
    set_raw(blob, sig(Msg::camera_blob, 2), 1);
    set_raw(blob, sig(Msg::camera_blob, 8), 2);

    CHECK(a.feed(wrong_len) == FeedResult::malformed);
    CHECK(a.feed(unknown) == FeedResult::malformed);
    CHECK(a.feed(unknown) == FeedResult::malformed);
    CHECK(a.feed(out_of_range) == FeedResult::malformed);
    CHECK(a.feed(extended) == FeedResult::malformed);
    CHECK(a.feed(blob) == FeedResult::malformed);
    CHECK(a.malformed()[Malformed::wrong_length] == 1);
    CHECK(a.malformed()[Malformed::unknown_id] == 2);
    CHECK(a.malformed()[Malformed::out_of_range] == 1);
    CHECK(a.malformed()[Malformed::unsupported_format] == 1);
    CHECK(a.malformed()[Malformed::blob_sequence] == 1);
    CHECK(a.malformed().total() == 6);

    SensorSnapshot s;
    a.build(s);
    CHECK(s.left_track_speed == Approx(s0.left_track_speed).margin(1e-4));
    CHECK(s.age_of(Device::traction) == Approx(0.1f));
    CHECK(s.camera.count == 2);
    CHECK(s.camera.complete);  // the stray blob frame did not start or break a list
}

TEST_CASE("command frames seen by the host are ignored without counting", "[assembler]") {
    SnapshotAssembler a;
    for (const Frame& f : encode_commands(ActuatorCommands{}, 0, HostState::active)) CHECK(a.feed(f) == FeedResult::ignored);
    CHECK(a.malformed().total() == 0);
}

TEST_CASE("an incomplete blob list keeps the last complete list, aged, and says so", "[assembler]") {
    SnapshotAssembler a;
    const SensorSnapshot first = sample(5, 5);
    feed_all(a, first, 0);
    a.advance();

    SensorSnapshot second = sample(6, 7);
    SensorFrames f{};
    const std::size_t n = frames_of(second, 1, f);
    std::size_t dropped = 0;
    for (std::size_t i = 0; i < n; ++i) {
        if (f[i].id == spec(Msg::camera_blob).id && get_raw(f[i], sig(Msg::camera_blob, 0)) == 3) {
            ++dropped;  // lose the last blob frame of the new list
            continue;
        }
        a.feed(f[i]);
    }
    REQUIRE(dropped == 1);
    SensorSnapshot s;
    a.build(s);
    CHECK_FALSE(s.camera.complete);
    CHECK(s.camera.count == 5);
    CHECK(s.camera.blobs[0].bearing == Approx(wrap_angle(first.camera.blobs[0].bearing)).margin(1e-3));
    CHECK(s.age_of(Device::camera) == Approx(0.1f));
    CHECK(a.malformed().total() == 0);  // a lost frame is not a malformed one
    a.advance();

    // The next list arrives whole: complete again, fresh.
    feed_all(a, second, 2);
    a.build(s);
    CHECK(s.camera.complete);
    CHECK(s.camera.count == 7);
    CHECK(s.age_of(Device::camera) == 0.0f);
}

TEST_CASE("blob frames out of order break the list and are counted", "[assembler]") {
    SnapshotAssembler a;
    const SensorSnapshot s0 = sample(7, 6);
    SensorFrames f{};
    const std::size_t n = frames_of(s0, 0, f);
    // Swap blob frames 0 and 1.
    std::size_t first_blob = 0;
    while (f[first_blob].id != spec(Msg::camera_blob).id) ++first_blob;
    std::swap(f[first_blob], f[first_blob + 1]);
    for (std::size_t i = 0; i < n; ++i) a.feed(f[i]);
    // frame 1 too early (breaks the list), then frames 0 and 2 that belong to no open list
    CHECK(a.malformed()[Malformed::blob_sequence] == 3);
    SensorSnapshot s;
    a.build(s);
    CHECK_FALSE(s.camera.complete);
    CHECK(a.health().error == HalError::device_missing);
    CHECK(a.health().device == Device::camera);
}

TEST_CASE("a blob frame of another list is rejected", "[assembler]") {
    SnapshotAssembler a;
    const SensorSnapshot s0 = sample(8, 2);
    SensorFrames f{};
    const std::size_t n = frames_of(s0, 4, f);
    for (std::size_t i = 0; i < n; ++i) {
        if (f[i].id == spec(Msg::camera_blob).id) set_raw(f[i], sig(Msg::camera_blob, 1), 5);  // list 5, not 4
        a.feed(f[i]);
    }
    CHECK(a.malformed()[Malformed::blob_sequence] == 1);
    CHECK_FALSE(a.seen(Device::camera));
}

TEST_CASE("board error flags and a fault state are device errors", "[assembler]") {
    SnapshotAssembler a;
    BoardStatuses st{};
    st[static_cast<std::size_t>(Device::gripper)].error_flags = board_error_over_current;
    SensorFrames f{};
    std::size_t n = frames_of(sample(9, 1), 0, f, st);
    for (std::size_t i = 0; i < n; ++i) a.feed(f[i]);
    CHECK(a.health().error == HalError::device_error);
    CHECK(a.health().device == Device::gripper);
    CHECK(a.board_status(Device::gripper).error_flags == board_error_over_current);

    st = {};
    st[static_cast<std::size_t>(Device::imu)].state = BoardState::fault;
    n = frames_of(sample(9, 1), 1, f, st);
    for (std::size_t i = 0; i < n; ++i) a.feed(f[i]);
    CHECK(a.health().device == Device::imu);
    st = {};
    n = frames_of(sample(9, 1), 2, f, st);
    for (std::size_t i = 0; i < n; ++i) a.feed(f[i]);
    CHECK(a.health().ok());
}

TEST_CASE("a tick is complete when every board's status of that tick arrived", "[assembler]") {
    SnapshotAssembler a;
    SensorFrames f{};
    const std::size_t n = frames_of(sample(10, 0), 9, f);
    for (std::size_t i = 0; i + 1 < n; ++i) a.feed(f[i]);
    CHECK_FALSE(a.tick_complete());  // the camera's status is last
    a.feed(f[n - 1]);
    CHECK(a.tick_complete());
    CHECK(a.board_tick(Device::camera) == 9);
    a.advance();
    CHECK_FALSE(a.tick_complete());
}

TEST_CASE("a tick whose statuses straddle two read cycles still completes, a newer tick restarts the count", "[assembler]") {
    SnapshotAssembler a;
    SensorFrames f{};
    const std::size_t n = frames_of(sample(10, 0), 9, f);
    std::size_t half = n / 2;
    for (std::size_t i = 0; i < half; ++i) a.feed(f[i]);
    CHECK_FALSE(a.tick_complete());
    a.advance();  // a lockstep read timed out midway through tick 9
    for (std::size_t i = half; i < n; ++i) a.feed(f[i]);
    CHECK(a.tick_complete());
    a.advance();  // consumed
    CHECK_FALSE(a.tick_complete());

    // Part of tick 10, then the whole of tick 11: only tick 11 completes, on its own statuses.
    SensorFrames g{};
    const std::size_t m = frames_of(sample(10, 0), 10, g);
    for (std::size_t i = 0; i < m / 2; ++i) a.feed(g[i]);
    SensorFrames h{};
    const std::size_t k = frames_of(sample(10, 0), 11, h);
    for (std::size_t i = 0; i + 1 < k; ++i) a.feed(h[i]);
    CHECK_FALSE(a.tick_complete());  // tick 11's camera status is still missing
    a.feed(h[k - 1]);
    CHECK(a.tick_complete());
    CHECK(a.board_tick(Device::traction) == 11);
}

// SPDX-License-Identifier: MIT
// Snapshot assembly: ages, staleness, missing devices, malformed frames counted and ignored,
// camera blob lists that are incomplete or out of order, board error flags; and the tick rules of
// the end-to-end protection: every rejection class counted, a frame of the wrong tick never
// discards the tick being collected, repeats and restarts, authentication.
#include <catch2/catch.hpp>

#include <limits>
#include <vector>

#include "swarmbot/hal/socketcan/snapshot_assembler.hpp"
#include "test_data.hpp"

// One namespace per test file: helpers stay distinct in a unity build.
namespace socketcan_test_snapshot_assembler {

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
std::vector<Frame> frames_of(const SensorSnapshot& s, std::uint16_t tick, BoardStatuses st = {}, const MacKey* key = nullptr) {
    SensorFrames f{};
    const std::size_t n = encode_sensor_frames(s, tick, st, f, key);
    return {f.begin(), f.begin() + static_cast<std::ptrdiff_t>(n)};
}
void feed_all(SnapshotAssembler& a, const SensorSnapshot& s, std::uint16_t tick) {
    for (const Frame& f : frames_of(s, tick)) REQUIRE(a.feed(f) == FeedResult::accepted);
}
bool is(const Frame& f, Msg m) { return f.id == spec(m).id; }
std::uint32_t fed_total(const SnapshotAssembler& a) { return a.accepted() + a.malformed().total() + a.rejected().total(); }
BoardStatuses booting() {
    BoardStatuses st{};
    for (auto& b : st) b.state = BoardState::booting;
    return st;
}
}  // namespace

TEST_CASE("devices that never reported are missing, with infinite age", "[assembler]") {
    SnapshotAssembler a;
    SensorSnapshot s;
    a.build(s);
    CHECK(a.health().error == HalError::device_missing);
    CHECK(a.health().device == Device::traction);
    CHECK(s.age_of(Device::camera) == std::numeric_limits<float>::infinity());
    // Everything but the IMU's data: its tick never completes.
    for (const Frame& f : frames_of(sample(1, 3), 0))
        if (!is(f, Msg::imu_accel)) a.feed(f);
    CHECK(a.health().error == HalError::device_missing);
    CHECK(a.health().device == Device::imu);
    CHECK(a.health().is_fault());
    CHECK_FALSE(a.tick_complete());
}

TEST_CASE("ages grow per cycle and a device is stale after stale_limit_ticks", "[assembler]") {
    SnapshotAssembler a(AssemblerConfig{0.1f, 3, nullptr});
    feed_all(a, sample(2, 4), 0);
    SensorSnapshot s;
    for (std::uint32_t k = 0; k < 3; ++k) {
        a.build(s);
        CHECK(s.age_of(Device::traction) == Approx(0.1f * static_cast<float>(k)));
        CHECK(a.health().ok());
        a.advance();
        // Everything keeps coming except the traction board's data.
        for (const Frame& f : frames_of(sample(2, 4), static_cast<std::uint16_t>(k + 1)))
            if (!is(f, Msg::traction_speed)) a.feed(f);
    }
    a.build(s);
    CHECK(s.age_of(Device::traction) == Approx(0.3f));
    CHECK(s.age_of(Device::imu) == 0.0f);
    CHECK(a.health().error == HalError::stale_data);
    CHECK(a.health().device == Device::traction);
    // A whole traction tick clears it (the incomplete ones it supersedes are counted as lost).
    for (const Frame& f : frames_of(sample(2, 4), 4))
        if (is(f, Msg::status_traction) || is(f, Msg::traction_speed)) a.feed(f);
    CHECK(a.health().ok());
    CHECK(a.ticks().lost >= 1);
}

TEST_CASE("a board's tick is taken in only whole: the proximity board's four frames together", "[assembler]") {
    SnapshotAssembler a;
    const SensorSnapshot s0 = sample(3, 0);
    feed_all(a, s0, 0);
    a.advance();
    for (const Frame& f : frames_of(sample(4, 0), 1))
        if (!is(f, Msg::proximity_d)) a.feed(f);
    SensorSnapshot s;
    a.build(s);
    CHECK(s.age_of(Device::proximity) == Approx(0.1f));
    CHECK(s.proximity == s0.proximity);  // none of the three parts that came was taken in
    CHECK(s.age_of(Device::traction) == 0.0f);
}

TEST_CASE("malformed frames are counted per kind and ignored, values are kept and age", "[assembler]") {
    SnapshotAssembler a;
    const SensorSnapshot s0 = sample(4, 2);
    feed_all(a, s0, 0);
    a.advance();

    Frame good = encode_traction_speed(0.2f, 0.2f);
    seal(good, spec(Msg::traction_speed), 1);
    Frame wrong_len = good;
    wrong_len.len = 2;
    Frame unknown = good;
    unknown.id = 0x1AB;
    Frame out_of_range = good;
    set_raw(out_of_range, sig(Msg::traction_speed, "LeftSpeed"), -32000);
    seal(out_of_range, spec(Msg::traction_speed), 1);
    Frame corrupted = good;
    corrupted.data[1] ^= 0x10;
    Frame extended = good;
    extended.extended = true;

    CHECK(a.feed(wrong_len) == FeedResult::malformed);
    CHECK(a.feed(unknown) == FeedResult::malformed);
    CHECK(a.feed(unknown) == FeedResult::malformed);
    CHECK(a.feed(out_of_range) == FeedResult::malformed);
    CHECK(a.feed(corrupted) == FeedResult::malformed);
    CHECK(a.feed(extended) == FeedResult::malformed);
    CHECK(a.malformed()[Malformed::wrong_length] == 1);
    CHECK(a.malformed()[Malformed::unknown_id] == 2);
    CHECK(a.malformed()[Malformed::out_of_range] == 1);
    CHECK(a.malformed()[Malformed::bad_crc] == 1);
    CHECK(a.malformed()[Malformed::unsupported_format] == 1);
    CHECK(a.malformed().total() == 6);
    CHECK((a.seen_flags() & host_flag_invalid_frames) != 0);

    SensorSnapshot s;
    a.build(s);
    CHECK(s.left_track_speed == Approx(s0.left_track_speed).margin(1e-4));
    CHECK(s.age_of(Device::traction) == Approx(0.1f));
    CHECK(s.camera.count == 2);
    CHECK(s.camera.complete);
    CHECK(fed_total(a) == a.accepted() + 6);
}

TEST_CASE("every bit flipped in any frame is caught: a CRC failure, never accepted", "[assembler][e2e]") {
    const std::vector<Frame> tick = frames_of(sample(11, 24), 5);
    std::size_t flips = 0, blob_flips_elsewhere = 0;
    for (const Frame& f : tick) {
        for (std::size_t bit = 0; bit < 8u * f.len; ++bit) {
            SnapshotAssembler a;
            for (const Frame& g : tick) {  // the tick up to this frame, then the frame with one bit flipped
                if (&g == &f) break;
                a.feed(g);
            }
            Frame g = f;
            g.data[bit / 8] = static_cast<std::uint8_t>(g.data[bit / 8] ^ (1u << (bit % 8)));
            const std::uint32_t before = fed_total(a);
            const FeedResult r = a.feed(g);
            INFO(messages[message_index(f.id)].name << " bit " << bit);
            CHECK(r != FeedResult::accepted);
            CHECK(fed_total(a) == before + 1);
            // A blob frame's CRC is checked at its place; at another place (the index is not sent)
            // one flipped bit can look right, and is then out of sequence or a conflict.
            if (is(f, Msg::camera_blob) && a.malformed()[Malformed::bad_crc] == 0) ++blob_flips_elsewhere;
            else CHECK(a.malformed()[Malformed::bad_crc] == 1);
            ++flips;
        }
    }
    CHECK(flips > 1000);
    CHECK(blob_flips_elsewhere < flips / 20);
}

TEST_CASE("frames of the host's own messages are another host's: counted, flagged, ignored", "[assembler]") {
    SnapshotAssembler a;
    for (const Frame& f : encode_commands(ActuatorCommands{}, 0, HostState::active)) CHECK(a.feed(f) == FeedResult::rejected);
    CHECK(a.rejected()[TickReject::foreign_host] == command_frame_count);
    CHECK((a.seen_flags() & host_flag_foreign_host) != 0);
    CHECK(a.malformed().total() == 0);
}

TEST_CASE("an incomplete blob list keeps the last complete list, aged, and says so", "[assembler]") {
    SnapshotAssembler a;
    const SensorSnapshot first = sample(5, 5);
    feed_all(a, first, 0);
    a.advance();

    const SensorSnapshot second = sample(6, 7);
    std::size_t blob = 0, dropped = 0;
    for (const Frame& f : frames_of(second, 1)) {
        if (is(f, Msg::camera_blob) && blob++ == 3) {
            ++dropped;  // lose the last blob frame of the new list
            continue;
        }
        a.feed(f);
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

    // The next list arrives whole: complete again, fresh; the incomplete tick is lost.
    feed_all(a, second, 2);
    a.build(s);
    CHECK(s.camera.complete);
    CHECK(s.camera.count == 7);
    CHECK(s.age_of(Device::camera) == 0.0f);
    CHECK(a.ticks().lost == 1);
}

TEST_CASE("blob frames out of order are counted and the list completes when they come in order", "[assembler]") {
    SnapshotAssembler a;
    std::vector<Frame> f = frames_of(sample(7, 6), 0);
    std::size_t first_blob = 0;
    while (!is(f[first_blob], Msg::camera_blob)) ++first_blob;
    std::swap(f[first_blob], f[first_blob + 1]);  // blob frame 1 before frame 0
    for (const Frame& g : f) a.feed(g);
    // frame 1 too early, then frame 0 taken, then frame 2 while frame 1 is awaited
    CHECK(a.malformed()[Malformed::blob_sequence] == 2);
    CHECK_FALSE(a.seen(Device::camera));
    SensorSnapshot s;
    a.build(s);
    CHECK_FALSE(s.camera.complete);
    // A re-send of the tick fills the gap: frame 0 is a repeat, 1 and 2 complete the list.
    for (const Frame& g : frames_of(sample(7, 6), 0)) a.feed(g);
    CHECK(a.seen(Device::camera));
    CHECK(a.tick_complete());
}

TEST_CASE("a blob frame of another tick is rejected, and a blob frame before its list header too", "[assembler]") {
    SnapshotAssembler a;
    std::vector<Frame> t4 = frames_of(sample(8, 2), 4);
    const std::vector<Frame> t5 = frames_of(sample(8, 2), 5);
    for (const Frame& f : t4)
        if (!is(f, Msg::camera_blob)) a.feed(f);
    for (const Frame& f : t5)
        if (is(f, Msg::camera_blob)) CHECK(a.feed(f) == FeedResult::rejected);  // tick 5 was never opened
    CHECK(a.rejected()[TickReject::wrong_tick] == 1);
    CHECK_FALSE(a.seen(Device::camera));

    SnapshotAssembler b;
    for (const Frame& f : t4) {
        if (is(f, Msg::camera_light)) continue;
        b.feed(f);
    }
    CHECK(b.malformed()[Malformed::blob_sequence] == 1);
}

TEST_CASE("board error flags and a fault state are device errors", "[assembler]") {
    SnapshotAssembler a;
    BoardStatuses st{};
    st[static_cast<std::size_t>(Device::gripper)].error_flags = board_error_over_current;
    for (const Frame& f : frames_of(sample(9, 1), 0, st)) a.feed(f);
    CHECK(a.health().error == HalError::device_error);
    CHECK(a.health().device == Device::gripper);
    CHECK(a.board_status(Device::gripper).error_flags == board_error_over_current);

    st = {};
    st[static_cast<std::size_t>(Device::imu)].state = BoardState::fault;
    for (const Frame& f : frames_of(sample(9, 1), 1, st)) a.feed(f);
    CHECK(a.health().device == Device::imu);
    st = {};
    for (const Frame& f : frames_of(sample(9, 1), 2, st)) a.feed(f);
    CHECK(a.health().ok());
}

TEST_CASE("a tick is complete when every board's tick of that number was taken in", "[assembler]") {
    SnapshotAssembler a;
    const std::vector<Frame> f = frames_of(sample(10, 0), 9);
    for (std::size_t i = 0; i + 1 < f.size(); ++i) a.feed(f[i]);
    CHECK_FALSE(a.tick_complete());  // the camera's light is last
    a.feed(f.back());
    CHECK(a.tick_complete());
    CHECK(a.complete_tick() == 9);
    CHECK(a.board_tick(Device::camera) == 9);
    a.advance();
    CHECK_FALSE(a.tick_complete());
}

TEST_CASE("a tick whose frames straddle two read cycles still completes", "[assembler]") {
    SnapshotAssembler a;
    const std::vector<Frame> f = frames_of(sample(10, 0), 9);
    for (std::size_t i = 0; i < f.size() / 2; ++i) a.feed(f[i]);
    CHECK_FALSE(a.tick_complete());
    a.advance();  // a read that timed out midway through tick 9
    for (std::size_t i = f.size() / 2; i < f.size(); ++i) a.feed(f[i]);
    CHECK(a.tick_complete());
}

TEST_CASE("stale STATUS frames inside a tick are rejected and never discard the tick being collected", "[assembler][e2e]") {
    SnapshotAssembler a;
    feed_all(a, sample(12, 4), 100);
    a.advance();
    const std::vector<Frame> t101 = frames_of(sample(13, 4), 101);
    for (std::size_t i = 0; i < t101.size(); ++i) {
        a.feed(t101[i]);
        if (i == t101.size() / 2)  // a burst of statuses of earlier ticks, of every board, mid-tick
            for (std::uint16_t old = 90; old <= 100; ++old)
                for (std::size_t d = 0; d < board_count; ++d) a.feed(encode_status(static_cast<Device>(d), old, BoardStatus{}));
    }
    CHECK(a.tick_complete());
    CHECK(a.complete_tick() == 101);
    // Ticks 90..99 are older than every board's last: wrong_tick. Tick 100 repeats the last tick
    // of the boards still at 100 (identical statuses), and is older than the last of those that
    // already reached 101.
    const std::uint32_t repeated = a.rejected()[TickReject::repeated];
    CHECK(repeated >= 1);
    CHECK(repeated < board_count);
    CHECK(a.rejected()[TickReject::wrong_tick] == 11 * board_count - repeated);
    CHECK(a.rejected()[TickReject::conflicting] == 0);
    CHECK(fed_total(a) == a.accepted() + 11 * board_count);
}

TEST_CASE("data frames of another tick, late or early, are rejected without touching the tick being collected", "[assembler][e2e]") {
    SnapshotAssembler a;
    const SensorSnapshot s = sample(14, 6);
    feed_all(a, s, 200);
    a.advance();
    const std::vector<Frame> t199 = frames_of(sample(15, 6), 199), t201 = frames_of(s, 201), t203 = frames_of(sample(16, 6), 203);
    for (const Frame& f : t201) {
        for (const Frame& g : t199)
            if (g.id == f.id && !is(g, Msg::status_traction)) a.feed(g);  // late frames, interleaved
        for (const Frame& g : t203)
            if (g.id == f.id && g.id < status_id_base) a.feed(g);  // early data, its tick never opened
        a.feed(f);
    }
    CHECK(a.tick_complete());
    CHECK(a.complete_tick() == 201);
    CHECK(a.rejected()[TickReject::conflicting] == 0);
    CHECK(a.rejected()[TickReject::wrong_tick] > 20);
    SensorSnapshot out;
    a.build(out);
    CHECK(out.proximity == s.proximity);
}

TEST_CASE("a second, different copy of a frame within one tick is a conflict: a second sender", "[assembler][e2e]") {
    SnapshotAssembler a;
    const std::vector<Frame> t = frames_of(sample(17, 2), 7);
    Frame forged = encode_imu(Eigen::Vector3f(3.0f, 0.0f, 9.0f));
    seal(forged, spec(Msg::imu_accel), 7);
    for (const Frame& f : t) {
        a.feed(f);
        if (is(f, Msg::status_imu)) CHECK(a.feed(forged) == FeedResult::accepted);  // first come
    }
    CHECK(a.rejected()[TickReject::conflicting] == 1);  // the board's own frame came second
    CHECK((a.seen_flags() & host_flag_board_conflict) != 0);
    // After the tick was taken in, a different copy is a conflict too; an identical one a repeat.
    Frame other = encode_imu(Eigen::Vector3f(0.0f, 3.0f, 9.0f));
    seal(other, spec(Msg::imu_accel), 7);
    CHECK(a.feed(other) == FeedResult::rejected);
    CHECK(a.rejected()[TickReject::conflicting] == 2);
    CHECK(a.feed(forged) == FeedResult::rejected);
    CHECK(a.rejected()[TickReject::repeated] == 1);
}

TEST_CASE("the boards sending the answered tick again, whole, is reported once", "[assembler][e2e]") {
    SnapshotAssembler a;
    const std::vector<Frame> t = frames_of(sample(18, 5), 30);
    for (const Frame& f : t) a.feed(f);
    REQUIRE(a.tick_complete());
    CHECK_FALSE(a.take_repeat());
    for (std::size_t i = 0; i + 1 < t.size(); ++i) a.feed(t[i]);
    CHECK_FALSE(a.take_repeat());  // not whole yet
    a.feed(t.back());
    CHECK(a.take_repeat());
    CHECK_FALSE(a.take_repeat());
    CHECK(a.rejected()[TickReject::repeated] == t.size());
}

TEST_CASE("a newer tick that completes first supersedes an incomplete older one", "[assembler][e2e]") {
    SnapshotAssembler a;
    feed_all(a, sample(19, 0), 40);
    a.advance();
    for (const Frame& f : frames_of(sample(20, 0), 41))
        if (!is(f, Msg::imu_accel)) a.feed(f);  // tick 41 never completes for the IMU
    feed_all(a, sample(21, 0), 42);
    CHECK(a.tick_complete());
    CHECK(a.complete_tick() == 42);
    CHECK(a.ticks().lost == 1);
}

TEST_CASE("a board that restarts (booting) is followed from its new tick count, and without booting it is not", "[assembler][e2e]") {
    SnapshotAssembler a;
    feed_all(a, sample(22, 1), 500);
    a.advance();
    for (const Frame& f : frames_of(sample(23, 1), 0)) CHECK(a.feed(f) != FeedResult::accepted);  // tick 0 < 500
    CHECK_FALSE(a.tick_complete());
    for (const Frame& f : frames_of(sample(23, 1), 0, booting())) a.feed(f);
    CHECK(a.tick_complete());
    CHECK(a.complete_tick() == 0);
    CHECK(a.ticks().restarts == board_count);
    CHECK((a.seen_flags() & host_flag_board_restart) == 0);  // the restart began the boards' new run
    a.advance();
    for (const Frame& f : frames_of(sample(23, 1), 1)) a.feed(f);
    a.advance();
    // A booting status replayed later discards nothing: tick 2 is collected on.
    const std::vector<Frame> t2 = frames_of(sample(23, 1), 2), t0 = frames_of(sample(23, 1), 0, booting());
    for (const Frame& f : t2) {
        if (is(f, Msg::camera_light))
            for (const Frame& g : t0)
                if (is(g, Msg::status_camera)) a.feed(g);
        a.feed(f);
    }
    CHECK(a.tick_complete());
    CHECK(a.complete_tick() == 2);
    CHECK((a.seen_flags() & host_flag_board_restart) == 0);
    // The camera board's whole booting tick replayed restarts it once more: reported.
    for (const Frame& g : t0)
        if (is(g, Msg::status_camera) || is(g, Msg::camera_light) || is(g, Msg::camera_blob)) a.feed(g);
    CHECK((a.seen_flags() & host_flag_board_restart) != 0);
    CHECK(a.board_tick(Device::camera) == 0);
}

TEST_CASE("what the host reports is what it saw since the boards' run began (a tick with every board booting)", "[assembler][e2e]") {
    SnapshotAssembler a;
    for (const Frame& f : encode_commands(ActuatorCommands{}, 0, HostState::active)) a.feed(f);  // another host, before the run
    Frame broken = encode_traction_speed(0.0f, 0.0f);
    a.feed(broken);  // no CRC
    CHECK(a.seen_flags() == (host_flag_foreign_host | host_flag_invalid_frames));
    for (const Frame& f : frames_of(sample(28, 2), 0, booting())) a.feed(f);
    CHECK(a.take_run_start());
    CHECK_FALSE(a.take_run_start());
    CHECK(a.seen_flags() == 0);
    a.advance();
    for (const Frame& f : frames_of(sample(29, 2), 1)) a.feed(f);
    CHECK_FALSE(a.take_run_start());
    a.feed(encode_commands(ActuatorCommands{}, 1, HostState::active)[0]);
    CHECK(a.seen_flags() == host_flag_foreign_host);
    CHECK(a.rejected()[TickReject::foreign_host] == command_frame_count + 1);  // the counts stay
}

TEST_CASE("with a key, a board tick is taken in only with its code, and a forged frame loses to the genuine one", "[assembler][auth]") {
    MacKey key;
    REQUIRE(parse_key("000102030405060708090a0b0c0d0e0f", key));
    AssemblerConfig cfg;
    cfg.key = &key;
    SnapshotAssembler a(cfg);
    const SensorSnapshot s = sample(24, 8);
    for (const Frame& f : frames_of(s, 3, {}, &key)) REQUIRE(a.feed(f) == FeedResult::accepted);
    REQUIRE(a.tick_complete());
    a.advance();

    // Without the key: every board tick fails its code.
    SnapshotAssembler b(cfg);
    for (const Frame& f : frames_of(s, 3)) b.feed(f);
    CHECK_FALSE(b.tick_complete());
    CHECK(b.ticks().forged == board_count);
    CHECK((b.seen_flags() & host_flag_forged) != 0);

    // A forged IMU frame (right CRC and counter) arriving before the board's own: the code picks
    // the genuine one.
    const SensorSnapshot s4 = sample(25, 8);
    Frame forged = encode_imu(Eigen::Vector3f(3.0f, 0.0f, 9.0f));
    seal(forged, spec(Msg::imu_accel), 4);
    for (const Frame& f : frames_of(s4, 4, {}, &key)) {
        if (is(f, Msg::imu_accel)) a.feed(forged);
        a.feed(f);
    }
    CHECK(a.tick_complete());
    CHECK(a.ticks().forged == 1);  // the IMU's tick, whole with the forged frame, failed once
    CHECK(a.rejected()[TickReject::conflicting] == 1);
    SensorSnapshot out;
    a.build(out);
    CHECK(out.accelerometer[0] == Approx(s4.accelerometer[0]).margin(1e-3));
}

TEST_CASE("every frame fed is counted exactly once: accepted, malformed or rejected", "[assembler]") {
    SnapshotAssembler a;
    Random rng(26);
    std::uint32_t fed = 0;
    for (std::uint16_t t = 0; t < 40; ++t) {
        std::vector<Frame> f = frames_of(sample(27 + t, static_cast<std::uint8_t>(rng.below(25))), t);
        for (Frame& g : f) {
            if (rng.chance(0.05f)) g.data[rng.below(g.len)] ^= 0x04;
            if (rng.chance(0.05f)) continue;
            a.feed(g);
            ++fed;
            if (rng.chance(0.05f)) {
                a.feed(g);
                ++fed;
            }
        }
        a.advance();
    }
    CHECK(fed_total(a) == fed);
    CHECK(a.malformed()[Malformed::bad_crc] > 0);
    CHECK(a.rejected()[TickReject::repeated] > 0);
}

}  // namespace socketcan_test_snapshot_assembler

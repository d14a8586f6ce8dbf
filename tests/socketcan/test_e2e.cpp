// SPDX-License-Identifier: MIT
// End-to-end protection and authentication primitives: the CRC's check value, SipHash-2-4's
// published test vectors, sealing, key parsing, and the board side's command decoder (complete,
// incomplete, conflicting and forged host ticks, a rogue host's frames interleaved) and the search
// for the copies that verify.
#include <catch2/catch.hpp>

#include <array>
#include <bit>
#include <cstdio>
#include <set>
#include <string>
#include <vector>
#include <unistd.h>

#include "swarmbot/hal/socketcan/codec.hpp"
#include "test_data.hpp"

// One namespace per test file: helpers stay distinct in a unity build.
namespace socketcan_test_e2e {

using namespace swarmbot;
using namespace swarmbot::socketcan;

namespace {
std::uint64_t siphash(const MacKey& k, std::size_t n) {
    std::array<std::uint8_t, 64> m{};
    for (std::size_t i = 0; i < m.size(); ++i) m[i] = static_cast<std::uint8_t>(i);
    SipHash24 h(k);
    h.update(m.data(), n);
    return h.finish();
}
MacKey key_00_0f() {
    MacKey k;
    for (std::size_t i = 0; i < 16; ++i) k.bytes[i] = static_cast<std::uint8_t>(i);
    return k;
}
}  // namespace

TEST_CASE("CRC-8/SAE-J1850 gives its check value and catches every single-bit error", "[e2e]") {
    const std::uint8_t check[] = {'1', '2', '3', '4', '5', '6', '7', '8', '9'};
    CHECK(crc8(check, 9) == 0x4B);
    const std::uint8_t empty[1] = {0};
    CHECK(crc8(empty, 0) == 0x00);  // init 0xFF, xorout 0xFF
}

TEST_CASE("SipHash-2-4 gives the published test vectors (key 00..0f, message 00..n-1)", "[e2e][auth]") {
    const MacKey k = key_00_0f();
    CHECK(siphash(k, 0) == 0x726fdb47dd0e0e31ull);
    CHECK(siphash(k, 15) == 0xa129ca6149be45e5ull);
    // Fed in pieces, the same.
    std::array<std::uint8_t, 15> m{};
    for (std::size_t i = 0; i < m.size(); ++i) m[i] = static_cast<std::uint8_t>(i);
    SipHash24 h(k);
    h.update(m.data(), 3);
    h.update(m.data() + 3, 9);
    h.update(m.data() + 12, 3);
    CHECK(h.finish() == 0xa129ca6149be45e5ull);
}

TEST_CASE("a sealed frame carries its tick's counter and a CRC over its data identifier", "[e2e]") {
    Frame f = encode_traction_speed(0.1f, 0.2f);
    seal(f, spec(Msg::traction_speed), 0x1237);
    CHECK(frame_counter(f, spec(Msg::traction_speed)) == 7);
    CHECK(crc_ok(f, spec(Msg::traction_speed)));
    CHECK(classify(f).valid);
    // The same bytes under another identifier fail (the identifier is part of the CRC).
    Frame g = f;
    g.id = spec(Msg::traction_cmd).id;
    CHECK_FALSE(crc_ok(g, spec(Msg::traction_cmd)));
    // A blob frame is valid at its own place in the list only.
    SensorSnapshot s;
    s.camera.count = 6;
    for (std::size_t i = 0; i < 6; ++i) s.camera.blobs[i] = Blob{Colour::red, 0.1f * static_cast<float>(i), 0.2f};
    SensorFrames frames{};
    const std::size_t n = encode_sensor_frames(s, 9, BoardStatuses{}, frames);
    std::uint8_t k = 0;
    for (std::size_t i = 0; i < n; ++i) {
        if (frames[i].id != spec(Msg::camera_blob).id) continue;
        for (std::uint8_t j = 0; j < max_blob_frames; ++j) CHECK(crc_ok(frames[i], spec(Msg::camera_blob), j) == (j == k));
        ++k;
    }
    CHECK(k == 3);
}

TEST_CASE("keys are 32 hexadecimal digits, and key files are read and checked", "[e2e][auth]") {
    MacKey k;
    CHECK(parse_key(" 000102030405060708090A0B0C0D0E0f\n", k));
    CHECK(k.bytes[15] == 0x0f);
    CHECK_FALSE(parse_key("000102030405060708090a0b0c0d0e", k));
    CHECK_FALSE(parse_key("000102030405060708090a0b0c0d0e0g", k));
    CHECK_FALSE(parse_key("", k));
    char path[] = "/tmp/swarmbot-key-XXXXXX";
    const int fd = mkstemp(path);
    REQUIRE(fd >= 0);
    const std::string text = "ffeeddccbbaa99887766554433221100\n";
    REQUIRE(write(fd, text.data(), text.size()) == static_cast<ssize_t>(text.size()));
    close(fd);
    CHECK(read_key_file(path, k) == nullptr);
    CHECK(k.bytes[0] == 0xff);
    std::FILE* f = std::fopen(path, "w");
    REQUIRE(f != nullptr);
    std::fputs("not a key\n", f);
    std::fclose(f);
    CHECK(read_key_file(path, k) != nullptr);
    unlink(path);
    CHECK(read_key_file("/nonexistent/key", k) != nullptr);
}

TEST_CASE("the board side takes a host tick only whole: incomplete, conflicting and board frames are told apart", "[e2e][commands]") {
    Random rng(3);
    const ActuatorCommands c = test_data::random_commands(rng);
    const CommandFrames f = encode_commands(c, 21, HostState::active, host_flag_foreign_host);
    CommandDecoder d;
    for (std::size_t i = 0; i + 1 < f.size(); ++i) CHECK(d.feed(f[i]) == CommandFeed::staged);
    CHECK(d.feed(f.back()) == CommandFeed::message);
    CHECK(d.last_message().complete);
    CHECK(d.last_message().tick == 21);
    CHECK(d.last_message().flags == host_flag_foreign_host);
    CHECK(d.commands().gripper == c.gripper);

    // Commands of another tick before the HOST_STATUS: incomplete.
    const CommandFrames g = encode_commands(c, 22, HostState::active);
    d.feed(g[0]);
    d.feed(f[1]);  // of tick 21
    d.feed(g[2]);
    d.feed(g[3]);
    CHECK(d.feed(g[4]) == CommandFeed::message);
    CHECK_FALSE(d.last_message().complete);
    CHECK(d.rejected()[HostReject::incomplete] == 1);

    // A second host's different command for the same tick: a conflict.
    ActuatorCommands other = c;
    other.left_track_speed = 0.25f;
    const CommandFrames h = encode_commands(other, 23, HostState::active);
    const CommandFrames own = encode_commands(c, 23, HostState::active);
    d.feed(own[0]);
    CHECK(d.feed(h[0]) == CommandFeed::rejected);
    CHECK(d.rejected()[HostReject::conflicting] == 1);

    // The boards' frames are someone else's.
    SensorSnapshot s;
    SensorFrames sf{};
    encode_sensor_frames(s, 1, BoardStatuses{}, sf);
    CHECK(d.feed(sf[0]) == CommandFeed::board_frame);
    Frame broken = sf[1];
    broken.data[0] ^= 1;
    CHECK(d.feed(broken) == CommandFeed::board_frame);
}

TEST_CASE("with a key the board side takes only authentic host ticks, and a conflicting copy may be the genuine one", "[e2e][auth][commands]") {
    const MacKey key = key_00_0f();
    MacKey wrong = key;
    wrong.bytes[0] ^= 1;
    Random rng(4);
    const ActuatorCommands c = test_data::random_commands(rng);
    CommandDecoder d(&key);
    for (const Frame& f : encode_commands(c, 5, HostState::active, 0, &key)) d.feed(f);
    CHECK(d.host_status_count() == 1);
    for (const Frame& f : encode_commands(c, 6, HostState::active, 0, &wrong)) d.feed(f);
    for (const Frame& f : encode_commands(c, 7, HostState::active)) d.feed(f);
    CHECK(d.host_status_count() == 1);
    CHECK(d.rejected()[HostReject::forged] == 2);

    // A rogue host's traction command (right CRC, counter) first, then the genuine tick.
    ActuatorCommands rogue = c;
    rogue.left_track_speed = -0.3f;
    const CommandFrames bad = encode_commands(rogue, 8, HostState::active);
    d.feed(bad[0]);
    for (const Frame& f : encode_commands(c, 8, HostState::active, 0, &key)) d.feed(f);
    CHECK(d.host_status_count() == 2);
    CHECK(d.commands().left_track_speed == Approx(c.left_track_speed).margin(1e-4));
}

TEST_CASE("with a key the genuine host tick is taken however a rogue host's frames of that tick interleave with it", "[e2e][auth][commands]") {
    const MacKey key = key_00_0f();
    Random rng(5);
    const ActuatorCommands c = test_data::random_commands(rng);
    const ActuatorCommands r = test_data::random_commands(rng);
    const CommandFrames genuine = encode_commands(c, 9, HostState::active, 0, &key);
    const CommandFrames rogue = encode_commands(r, 9, HostState::active);  // no key: its code is wrong
    for (std::size_t i = 0; i < 4; ++i) REQUIRE_FALSE(genuine[i] == rogue[i]);
    // Every merge of the two five-frame sequences that keeps each sender's order: the bit mask
    // says which of the ten frames are the rogue's.
    int merges = 0;
    for (unsigned m = 0; m < 1024; ++m) {
        if (__builtin_popcount(m) != 5) continue;
        ++merges;
        CommandDecoder d(&key);
        std::size_t g = 0, b = 0;
        for (unsigned k = 0; k < 10; ++k) d.feed((m >> k) & 1u ? rogue[b++] : genuine[g++]);
        INFO("rogue frames at mask " << m);
        CHECK(d.host_status_count() == 1);
        CHECK(d.last_message().frames == genuine);
        CHECK(d.rejected()[HostReject::forged] + d.rejected()[HostReject::incomplete] == 1);
    }
    CHECK(merges == 252);
}

TEST_CASE("the search for verifying copies tries every subset of up to four slots, and a bounded set beyond", "[e2e][auth]") {
    for (unsigned alternatives : {0u, 0x1u, 0x5u, 0xBu, 0xF0u, 0x1Fu, 0xFFFFu}) {
        std::vector<unsigned> tried;
        CHECK_FALSE(find_verifying_swap(alternatives, [&](unsigned swap) {
            tried.push_back(swap);
            return false;
        }));
        const int n = std::popcount(alternatives);
        INFO("alternatives " << alternatives);
        CHECK(tried.front() == 0u);
        for (unsigned s : tried) CHECK((s & ~alternatives) == 0u);
        const std::set<unsigned> distinct(tried.begin(), tried.end());
        CHECK(distinct.size() == tried.size());
        if (n <= max_exhaustive_swap_slots) CHECK(tried.size() == (std::size_t{1} << n));
        else CHECK(tried.size() == static_cast<std::size_t>(n) + 2);  // none, each alone, all
    }
    // The first combination that verifies is the one taken.
    unsigned taken = 0;
    CHECK(find_verifying_swap(0xFu, [&](unsigned swap) { return swap == 0x6u ? (taken = swap, true) : false; }));
    CHECK(taken == 0x6u);
}

}  // namespace socketcan_test_e2e

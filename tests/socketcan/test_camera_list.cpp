// SPDX-License-Identifier: MIT
// CameraList on its own: a camera list's header announces its blob count and so the blob frames
// expected; blob frames are placed by the index their CRC was sealed with and taken in order;
// repeats, missing, misplaced and surplus frames are told apart; a whole list reads back as the
// CameraReading that was sent.
#include <catch2/catch.hpp>

#include <cmath>
#include <vector>

#include "swarmbot/hal/socketcan/camera_list.hpp"
#include "swarmbot/hal/socketcan/codec.hpp"
#include "swarmbot/random.hpp"

// One namespace per test file: helpers stay distinct in a unity build.
namespace socketcan_test_camera_list {

using namespace swarmbot;
using namespace swarmbot::socketcan;

namespace {

CameraReading camera_with(std::size_t blobs, std::uint64_t seed) {
    Random rng(seed);
    CameraReading c{};
    c.count = static_cast<std::uint8_t>(blobs);
    for (std::size_t i = 0; i < blobs; ++i) c.blobs[i] = Blob{static_cast<Colour>(1 + rng.below(3)), rng.uniform(-pi, pi), rng.uniform(0.0f, 0.6f)};
    c.light_bearing = rng.uniform(-pi, pi);
    c.light_visible = rng.chance(0.5f);
    return c;
}

// The camera's frames of one tick as the board sends them: the light, then blob frame k sealed with index k.
std::vector<Frame> camera_frames(const CameraReading& c, std::uint16_t tick = 3) {
    std::array<Frame, 1 + max_blob_frames> out{};
    const std::size_t n = encode_camera(c, out);
    for (std::size_t i = 0; i < n; ++i) {
        const Msg m = i == 0 ? Msg::camera_light : Msg::camera_blob;
        seal(out[i], spec(m), tick, static_cast<std::uint8_t>(i == 0 ? 0 : i - 1));
    }
    return {out.begin(), out.begin() + static_cast<std::ptrdiff_t>(n)};
}

// Feeds the blob frames to `list` in the given order as the assembler does; returns the fits.
std::vector<CameraList::Fit> feed(CameraList& list, const std::vector<Frame>& blobs) {
    std::vector<CameraList::Fit> fits;
    for (const Frame& f : blobs) {
        const int k = CameraList::index_of(f, list.next_index());
        REQUIRE(k >= 0);
        fits.push_back(list.fit(f, k));
        if (fits.back() == CameraList::Fit::next) list.take();
    }
    return fits;
}

}  // namespace

TEST_CASE("camera list: the header's blob count gives the blob frames expected", "[camera_list]") {
    for (std::size_t blobs = 0; blobs <= max_blobs; ++blobs) {
        const std::vector<Frame> f = camera_frames(camera_with(blobs, blobs));
        REQUIRE(f.size() == 1 + (blobs + 1) / 2);
        CameraList list;
        CHECK_FALSE(list.announced());
        CHECK(list.frames_expected() == 0);
        list.announce(f[0]);
        CHECK(list.announced());
        CHECK(list.blob_count() == blobs);
        CHECK(list.frames_expected() == (blobs + 1) / 2);
        CHECK(list.whole() == (blobs == 0));  // an empty list is whole with its header
    }
}

TEST_CASE("camera list: blob frames in order are taken, and the whole list reads back", "[camera_list]") {
    for (std::size_t blobs : {std::size_t{1}, std::size_t{2}, std::size_t{5}, max_blobs}) {
        const CameraReading sent = camera_with(blobs, 100 + blobs);
        const std::vector<Frame> f = camera_frames(sent);
        CameraList list;
        list.announce(f[0]);
        const std::vector<Frame> blob_frames(f.begin() + 1, f.end());
        for (CameraList::Fit fit : feed(list, blob_frames)) CHECK(fit == CameraList::Fit::next);
        CHECK(list.whole());
        CHECK(list.frames_taken() == blob_frames.size());
        const CameraReading r = CameraList::reading(f[0], blob_frames);
        CHECK(r.complete);
        CHECK(r.light_visible == sent.light_visible);
        CHECK(std::abs(wrap_angle(r.light_bearing - sent.light_bearing)) <= angle_factor / 2 + 1e-5);
        REQUIRE(r.count == blobs);
        for (std::size_t i = 0; i < blobs; ++i) {
            CHECK(r.blobs[i].colour == sent.blobs[i].colour);
            CHECK(std::abs(wrap_angle(r.blobs[i].bearing - sent.blobs[i].bearing)) <= blob_bearing_factor / 2 + 1e-5);
            CHECK(std::abs(r.blobs[i].distance - sent.blobs[i].distance) <= blob_distance_factor / 2 + 1e-6);
        }
    }
}

TEST_CASE("camera list: a blob frame's place is the index its CRC was sealed with", "[camera_list]") {
    const std::vector<Frame> f = camera_frames(camera_with(max_blobs, 7));
    for (std::size_t k = 0; k < max_blob_frames; ++k) {
        CHECK(CameraList::index_of(f[1 + k], static_cast<int>(k)) == static_cast<int>(k));  // the hint right
        CHECK(CameraList::index_of(f[1 + k], 0) == static_cast<int>(k));                    // the hint wrong
        CHECK(CameraList::index_of(f[1 + k], -1) == static_cast<int>(k));                   // no hint
    }
    Frame corrupted = f[3];
    corrupted.data[2] ^= 0x04;
    CHECK(CameraList::index_of(corrupted, 2) == -1);
}

TEST_CASE("camera list: a repeat of a frame taken is 'taken', and a missing frame makes the next out of sequence", "[camera_list]") {
    const std::vector<Frame> f = camera_frames(camera_with(7, 8));  // 4 blob frames
    CameraList list;
    list.announce(f[0]);
    // frames 0, 0 again, 2 (1 missing), 1, 1 again, 3
    const std::vector<CameraList::Fit> fits = feed(list, {f[1], f[1], f[3], f[2], f[2], f[4]});
    using F = CameraList::Fit;
    CHECK(fits == std::vector<F>{F::next, F::taken, F::out_of_sequence, F::next, F::taken, F::out_of_sequence});
    CHECK_FALSE(list.whole());  // frame 2 was refused when it came early, so 3 cannot follow yet
    CHECK(list.frames_taken() == 2);
    CHECK(feed(list, {f[3], f[4]}) == std::vector<F>{F::next, F::next});
    CHECK(list.whole());
}

TEST_CASE("camera list: blob frames before the header, or beyond its count, are out of sequence", "[camera_list]") {
    const std::vector<Frame> six = camera_frames(camera_with(6, 9));  // 3 blob frames
    CameraList early;
    CHECK(feed(early, {six[1]}) == std::vector<CameraList::Fit>{CameraList::Fit::out_of_sequence});
    CHECK(early.frames_taken() == 0);

    // A header announcing 2 blobs: the first frame fits, a second (from the 6-blob list) does not.
    const std::vector<Frame> two = camera_frames(camera_with(2, 9));
    CameraList list;
    list.announce(two[0]);
    CHECK(feed(list, {six[1], six[2]}) == std::vector<CameraList::Fit>{CameraList::Fit::next, CameraList::Fit::out_of_sequence});
    CHECK(list.whole());
}

TEST_CASE("camera list: a blob frame's colours must match its place (B off only at the end of an odd count)", "[camera_list]") {
    const std::vector<Frame> odd = camera_frames(camera_with(3, 10));   // frames: A+B, A only
    const std::vector<Frame> even = camera_frames(camera_with(4, 10));  // frames: A+B, A+B
    CameraList list;
    list.announce(odd[0]);
    // The last frame of the even list has a blob B that a 3-blob list must not have.
    CHECK(feed(list, {odd[1], even[2]}) == std::vector<CameraList::Fit>{CameraList::Fit::next, CameraList::Fit::out_of_sequence});
    CHECK(feed(list, {odd[2]}) == std::vector<CameraList::Fit>{CameraList::Fit::next});
    CHECK(list.whole());

    CameraList four;
    four.announce(even[0]);
    // With four blobs the second frame needs its blob B: the odd list's last frame lacks it.
    CHECK(feed(four, {even[1], odd[2]}) == std::vector<CameraList::Fit>{CameraList::Fit::next, CameraList::Fit::out_of_sequence});
    CHECK_FALSE(four.whole());
}

TEST_CASE("camera list: unlit blobs are not sent and at most max_blobs are", "[camera_list]") {
    CameraReading c = camera_with(max_blobs, 11);
    c.blobs[0].colour = Colour::off;
    c.blobs[5].colour = Colour::off;
    const std::vector<Frame> f = camera_frames(c);
    CameraList list;
    list.announce(f[0]);
    CHECK(list.blob_count() == max_blobs - 2);
    const std::vector<Frame> blob_frames(f.begin() + 1, f.end());
    for (CameraList::Fit fit : feed(list, blob_frames)) CHECK(fit == CameraList::Fit::next);
    const CameraReading r = CameraList::reading(f[0], blob_frames);
    REQUIRE(r.count == max_blobs - 2);
    CHECK(std::abs(wrap_angle(r.blobs[0].bearing - c.blobs[1].bearing)) <= blob_bearing_factor / 2 + 1e-5);  // blob 0 was skipped
    CHECK(std::abs(wrap_angle(r.blobs[4].bearing - c.blobs[6].bearing)) <= blob_bearing_factor / 2 + 1e-5);  // and blob 5
}

}  // namespace socketcan_test_camera_list

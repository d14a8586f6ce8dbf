// SPDX-License-Identifier: MIT
#pragma once
// The camera's list of one tick, both ways: encode_camera() sends a CameraReading as CAMERA_LIGHT
// and ceil(BlobCount / 2) CAMERA_BLOB frames; CameraList follows such a list as it arrives (the
// header's blob count, the blob frames expected, each blob frame's place found by its CRC, in
// order, repeats told from missing or misplaced frames) and reading() gives the CameraReading
// back. No allocation, no exceptions.

#include <array>
#include <cstddef>
#include <cstdint>
#include <span>

#include "swarmbot/hal.hpp"
#include "swarmbot/hal/socketcan/camera_messages.hpp"
#include "swarmbot/hal/socketcan/e2e.hpp"
#include "swarmbot/hal/socketcan/frame.hpp"
#include "swarmbot/hal/socketcan/protocol.hpp"

namespace swarmbot::socketcan {

static_assert(max_blob_frames * blobs_per_frame == max_blobs);

// The number of CAMERA_BLOB frames a list of `blobs` blobs takes.
constexpr std::size_t blob_frames_for(std::size_t blobs) { return (blobs + blobs_per_frame - 1) / blobs_per_frame; }

// The camera's frames: CAMERA_LIGHT, then the blob frames in order, unsealed (seal_board_tick
// seals blob frame k with its index k). Blobs with colour `off` are not sent (the camera never
// reports an unlit LED); at most max_blobs are sent. Returns the number of frames written to
// `out` (1 + ceil(blobs / 2)).
inline std::size_t encode_camera(const CameraReading& cam, std::span<Frame, 1 + max_blob_frames> out) {
    std::array<const Blob*, max_blobs> lit{};
    std::size_t n = 0;
    for (std::size_t i = 0; i < cam.count && i < max_blobs; ++i)
        if (cam.blobs[i].colour != Colour::off) lit[n++] = &cam.blobs[i];
    out[0] = encode_camera_light({cam.light_bearing, cam.light_visible, static_cast<std::uint8_t>(n)});
    const std::size_t frames = blob_frames_for(n);
    for (std::size_t k = 0; k < frames; ++k) {
        Frame& f = out[1 + k] = empty_frame(Msg::camera_blob);
        for (std::size_t j = 0; j < blobs_per_frame && blobs_per_frame * k + j < n; ++j) encode_blob(f, j, *lit[blobs_per_frame * k + j]);
    }
    return 1 + frames;
}

// One tick's list as it arrives: its header first, then blob frames 0, 1, ... in order.
class CameraList {
public:
    // Takes the list's header (CAMERA_LIGHT, valid): the list then needs its blob frames.
    void announce(const Frame& light) {
        announced_ = true;
        blob_count_ = decode_blob_count(light);
    }
    bool announced() const { return announced_; }
    std::uint8_t blob_count() const { return blob_count_; }
    // Blob frames the header announced (0 before it arrived), and those taken in order so far.
    std::size_t frames_expected() const { return blob_frames_for(blob_count_); }
    std::size_t frames_taken() const { return next_; }
    bool whole() const { return announced_ && next_ == frames_expected(); }

    // The index in its list a blob frame's CRC was computed with (`hint` tried first), or -1
    // when there is none: the frame is corrupted, or not written by the camera.
    static int index_of(const Frame& blob, int hint) {
        const MessageSpec& m = spec(Msg::camera_blob);
        constexpr int frames = static_cast<int>(max_blob_frames);
        if (hint >= 0 && hint < frames && crc_ok(blob, m, static_cast<std::uint8_t>(hint))) return hint;
        for (int k = 0; k < frames; ++k)
            if (k != hint && crc_ok(blob, m, static_cast<std::uint8_t>(k))) return k;
        return -1;
    }
    int next_index() const { return next_; }

    // Where blob frame k of this list fits.
    enum class Fit : std::uint8_t {
        next,             // the next one: take() it
        taken,            // a place already taken: a repeat, or a second, different copy
        out_of_sequence,  // before the header, not the next, beyond the count, or the wrong colours for its place
    };
    Fit fit(const Frame& blob, int k) const {
        if (k < next_) return Fit::taken;
        if (!announced_ || k != next_ || static_cast<std::size_t>(k) >= frames_expected() || !shape_ok(blob, k)) return Fit::out_of_sequence;
        return Fit::next;
    }
    void take() { ++next_; }

    // The reading of a whole list: its header and its blob frames in order.
    static CameraReading reading(const Frame& light, std::span<const Frame> blob_frames) {
        const CameraLight l = decode_camera_light(light);
        CameraReading cam{};
        cam.light_bearing = l.bearing;
        cam.light_visible = l.visible;
        cam.count = l.blob_count;
        for (std::size_t i = 0; i < cam.count; ++i) cam.blobs[i] = decode_blob(blob_frames[i / blobs_per_frame], i % blobs_per_frame);
        cam.complete = true;
        return cam;
    }

private:
    // Blob A is always lit; blob B is lit unless it lies beyond the count (the last frame of an odd count).
    bool shape_ok(const Frame& blob, int k) const {
        const bool b_expected = blobs_per_frame * static_cast<std::size_t>(k) + 1 < blob_count_;
        return decode_blob_colour(blob, 0) != Colour::off && (decode_blob_colour(blob, 1) != Colour::off) == b_expected;
    }

    bool announced_ = false;
    std::uint8_t blob_count_ = 0;
    std::uint8_t next_ = 0;
};

}  // namespace swarmbot::socketcan

// SPDX-License-Identifier: MIT
#pragma once
// The camera's two messages, each frame's encode beside its decode: CAMERA_LIGHT (the target
// light and the header of a blob list) and CAMERA_BLOB (two blobs of the list). How a list is
// built from them is camera_list.hpp's. Signals addressed by name (protocol.hpp). The encoders
// leave the counter and the CRC to seal(). No allocation, no exceptions.

#include <array>
#include <cstddef>
#include <cstdint>
#include <string_view>

#include "swarmbot/hal.hpp"
#include "swarmbot/hal/socketcan/frame.hpp"
#include "swarmbot/hal/socketcan/protocol.hpp"
#include "swarmbot/hal/socketcan/signal_codec.hpp"
#include "swarmbot/signal_resolution.hpp"

namespace swarmbot::socketcan {

// ---- CAMERA_LIGHT ----------------------------------------------------------------------------------
static_assert(detail::scaled_as(Msg::camera_light, "LightBearing", resolution::angle));
struct CameraLight {
    float bearing = 0.0f;  // rad, turret frame, [-pi, pi)
    bool visible = false;
    std::uint8_t blob_count = 0;  // blobs in the list this frame heads
};
// The bearing is wrapped to [-pi, pi) before it is sent.
inline Frame encode_camera_light(const CameraLight& l) {
    Frame f = empty_frame(Msg::camera_light);
    set_physical(f, sig(Msg::camera_light, "LightBearing"), wrap_angle(l.bearing));
    set_raw(f, sig(Msg::camera_light, "LightVisible"), l.visible ? 1 : 0);
    set_raw(f, sig(Msg::camera_light, "BlobCount"), l.blob_count);
    return f;
}
inline std::uint8_t decode_blob_count(const Frame& f) { return static_cast<std::uint8_t>(get_raw(f, sig(Msg::camera_light, "BlobCount"))); }
inline CameraLight decode_camera_light(const Frame& f) {
    return {decoded_bearing(get_physical(f, sig(Msg::camera_light, "LightBearing"))), get_raw(f, sig(Msg::camera_light, "LightVisible")) != 0,
            decode_blob_count(f)};
}

// ---- CAMERA_BLOB -----------------------------------------------------------------------------------
// Blob j (0: A, 1: B) of a frame; a blob B that is `off` is absent (the last frame of a list with
// an odd count).
inline constexpr std::size_t blobs_per_frame = 2;
static_assert(detail::scaled_as(Msg::camera_blob, "BearingA", resolution::blob_bearing) &&
              detail::scaled_as(Msg::camera_blob, "DistanceA", resolution::blob_distance) &&
              detail::scaled_as(Msg::camera_blob, "BearingB", resolution::blob_bearing) &&
              detail::scaled_as(Msg::camera_blob, "DistanceB", resolution::blob_distance));
namespace detail {
// Blob j's colour, bearing and distance are rows blob_first + blob_stride * j + 0, 1, 2.
inline constexpr std::size_t blob_first = signal_run(Msg::camera_blob, std::array<std::string_view, 6>{
    "ColourA", "BearingA", "DistanceA", "ColourB", "BearingB", "DistanceB"});
inline constexpr std::size_t blob_stride = 3;
inline const SignalSpec& blob_signal(std::size_t j, std::size_t field) { return sig_at(Msg::camera_blob, blob_first + blob_stride * j + field); }
}  // namespace detail

// Sets blob j of a CAMERA_BLOB frame (the bearing wrapped to [-pi, pi)).
inline void encode_blob(Frame& f, std::size_t j, const Blob& b) {
    set_raw(f, detail::blob_signal(j, 0), static_cast<std::int64_t>(b.colour) & 3);
    set_physical(f, detail::blob_signal(j, 1), wrap_angle(b.bearing));
    set_physical(f, detail::blob_signal(j, 2), b.distance);
}
inline Colour decode_blob_colour(const Frame& f, std::size_t j) { return static_cast<Colour>(get_raw(f, detail::blob_signal(j, 0))); }
inline Blob decode_blob(const Frame& f, std::size_t j) {
    Blob b;
    b.colour = decode_blob_colour(f, j);
    b.bearing = decoded_bearing(get_physical(f, detail::blob_signal(j, 1)));
    b.distance = static_cast<float>(get_physical(f, detail::blob_signal(j, 2)));
    return b;
}

}  // namespace swarmbot::socketcan

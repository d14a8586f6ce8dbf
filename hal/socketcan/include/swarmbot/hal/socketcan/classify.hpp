// SPDX-License-Identifier: MIT
#pragma once
// Checking a received frame against the message table (format, identifier, length, E2E CRC,
// every signal's range), and counting the frames refused per kind. No allocation, no exceptions.

#include <array>
#include <cstddef>
#include <cstdint>

#include "swarmbot/hal/socketcan/e2e.hpp"
#include "swarmbot/hal/socketcan/frame.hpp"
#include "swarmbot/hal/socketcan/protocol.hpp"
#include "swarmbot/hal/socketcan/signal_codec.hpp"

namespace swarmbot::socketcan {

// ---- validation ---------------------------------------------------------------------------------
// Why a received frame was ignored. Counted per kind by the receivers.
enum class Malformed : std::uint8_t {
    unsupported_format = 0,  // extended identifier, remote frame, or length above 8
    unknown_id,              // identifier not in the protocol (or not meant for this receiver)
    wrong_length,            // data length differs from the message's DLC
    out_of_range,            // a signal's value lies outside its documented range
    blob_sequence,           // camera blob frame out of order, before its list's header, or inconsistent
    bad_crc,                 // the E2E CRC does not match: corrupted, or not written by the protocol's sender
};
inline constexpr std::size_t malformed_kind_count = 6;

constexpr const char* malformed_name(Malformed m) {
    switch (m) {
        case Malformed::unsupported_format: return "unsupported_format";
        case Malformed::unknown_id: return "unknown_id";
        case Malformed::wrong_length: return "wrong_length";
        case Malformed::out_of_range: return "out_of_range";
        case Malformed::blob_sequence: return "blob_sequence";
        case Malformed::bad_crc: return "bad_crc";
    }
    return "?";
}

// Counts per kind of an enum class whose values are 0..N-1.
template <class Kind, std::size_t N>
struct KindCounts {
    std::array<std::uint32_t, N> count{};

    constexpr void add(Kind k) { ++count[static_cast<std::size_t>(k)]; }
    constexpr std::uint32_t operator[](Kind k) const { return count[static_cast<std::size_t>(k)]; }
    constexpr std::uint32_t total() const {
        std::uint32_t t = 0;
        for (auto c : count) t += c;
        return t;
    }
};
using MalformedCounts = KindCounts<Malformed, malformed_kind_count>;

// Result of checking one frame against the table.
struct Classified {
    std::size_t index = message_count;  // index into `messages` when valid
    bool valid = false;
    Malformed why = Malformed::unknown_id;
};

// Checks format, identifier, length, the E2E CRC and the range of every signal. A CAMERA_BLOB
// frame's CRC depends on its place in the list, which only the receiver's list knows: its CRC is
// checked there (CameraList), not here.
inline Classified classify(const Frame& f) {
    if (f.extended || f.remote || f.error || f.len > max_frame_len) return {message_count, false, Malformed::unsupported_format};
    const std::size_t i = message_index(f.id);
    if (i == message_count) return {i, false, Malformed::unknown_id};
    const MessageSpec& m = messages[i];
    if (f.len != m.dlc) return {i, false, Malformed::wrong_length};
    if (i != static_cast<std::size_t>(Msg::camera_blob) && !crc_ok(f, m)) return {i, false, Malformed::bad_crc};
    for (const auto& s : m.signals)
        if (!raw_in_range(s, get_raw(f, s))) return {i, false, Malformed::out_of_range};
    return {i, true, Malformed::unknown_id};
}

}  // namespace swarmbot::socketcan

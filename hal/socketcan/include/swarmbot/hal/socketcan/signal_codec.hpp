// SPDX-License-Identifier: MIT
#pragma once
// Generic signal packing driven by the message table: raw bits <-> physical values.
// No allocation, no exceptions; constexpr where the language allows.

#include <cmath>
#include <cstdint>
#include <span>
#include <string_view>

#include "swarmbot/hal/socketcan/frame.hpp"
#include "swarmbot/hal/socketcan/protocol.hpp"
#include "swarmbot/signal_resolution.hpp"

namespace swarmbot::socketcan {

// The frame's data as one little-endian 64-bit word (Intel byte order).
constexpr std::uint64_t frame_word(const Frame& f) {
    std::uint64_t w = 0;
    for (std::size_t i = 0; i < max_frame_len; ++i) w |= static_cast<std::uint64_t>(f.data[i]) << (8 * i);
    return w;
}
constexpr void set_frame_word(Frame& f, std::uint64_t w) {
    for (std::size_t i = 0; i < max_frame_len; ++i) f.data[i] = static_cast<std::uint8_t>(w >> (8 * i));
}

constexpr std::uint64_t signal_mask(const SignalSpec& s) { return (std::uint64_t{1} << s.length) - 1; }

// Raw value of a signal, sign-extended when the signal is signed.
constexpr std::int64_t get_raw(const Frame& f, const SignalSpec& s) {
    const std::uint64_t bits = (frame_word(f) >> s.start) & signal_mask(s);
    if (s.is_signed && (bits >> (s.length - 1)) & 1u) return static_cast<std::int64_t>(bits | ~signal_mask(s));
    return static_cast<std::int64_t>(bits);
}
constexpr void set_raw(Frame& f, const SignalSpec& s, std::int64_t raw) {
    const std::uint64_t mask = signal_mask(s) << s.start;
    const std::uint64_t w = (frame_word(f) & ~mask) | ((static_cast<std::uint64_t>(raw) << s.start) & mask);
    set_frame_word(f, w);
}

// The signal's scaling; the conversions are the ones the mock uses too (signal_resolution.hpp).
constexpr resolution::FixedPoint scaling(const SignalSpec& s) { return {s.factor, s.offset, s.min, s.max}; }

// Smallest and largest raw values whose physical value lies in [min, max].
constexpr std::int64_t raw_min(const SignalSpec& s) { return scaling(s).raw_min(); }
constexpr std::int64_t raw_max(const SignalSpec& s) { return scaling(s).raw_max(); }

constexpr bool raw_in_range(const SignalSpec& s, std::int64_t raw) { return raw >= raw_min(s) && raw <= raw_max(s); }

constexpr double physical_from_raw(const SignalSpec& s, std::int64_t raw) { return scaling(s).to_physical(raw); }

// Physical -> raw: rounded to the nearest step and saturated to the signal's range (a command
// beyond the range is limited, not wrapped). NaN encodes as the raw value nearest to 0.
inline std::int64_t raw_from_physical(const SignalSpec& s, double physical) { return scaling(s).to_raw(physical); }

inline void set_physical(Frame& f, const SignalSpec& s, double physical) { set_raw(f, s, raw_from_physical(s, physical)); }
constexpr double get_physical(const Frame& f, const SignalSpec& s) { return physical_from_raw(s, get_raw(f, s)); }

// ---- signals by name ------------------------------------------------------------------------------
// The signal of message m called `name` (looked up when the program is compiled).
consteval const SignalSpec& sig(Msg m, std::string_view name) { return spec(m).signals[detail::checked_signal_no(m, name)]; }
// Message m's signal at index i: for the families of signal_run(), first + k.
inline const SignalSpec& sig_at(Msg m, std::size_t i) { return spec(m).signals[i]; }

// A frame of message m with its identifier and length, every signal 0.
constexpr Frame empty_frame(Msg m) {
    Frame f{};
    f.id = spec(m).id;
    f.len = spec(m).dlc;
    return f;
}

// Angles are wrapped before encoding and decoded bearings folded back into [-pi, pi) as the
// mock quantises them (swarmbot/signal_resolution.hpp: board_angle, decoded_bearing).
inline float wrap_angle(float a) { return resolution::board_angle(a); }
using resolution::decoded_bearing;

// Every physical signal is packed with the scaling of the quantity it carries, the one the mock
// quantises its readings and commands with: the values a controller sees over CAN are those it
// sees in-process, bit for bit. Each message's header checks its signals with scaled_as().
namespace detail {
consteval bool scaled_as(Msg m, std::string_view name, const resolution::FixedPoint& fp) {
    return scaling(spec(m).signals[checked_signal_no(m, name)]) == fp;
}
}  // namespace detail

// ---- the table is checked when this header is compiled ---------------------------------------
namespace detail {
constexpr bool signal_fits(const MessageSpec& m, const SignalSpec& s) {
    if (s.length == 0 || s.length > 32 || s.start + s.length > m.dlc * 8u) return false;
    if (!(s.factor > 0.0) || !(s.min <= s.max)) return false;
    const std::int64_t lo = s.is_signed ? -(std::int64_t{1} << (s.length - 1)) : 0;
    const std::int64_t hi = s.is_signed ? (std::int64_t{1} << (s.length - 1)) - 1 : (std::int64_t{1} << s.length) - 1;
    return raw_min(s) >= lo && raw_max(s) <= hi && raw_min(s) <= raw_max(s);
}
}  // namespace detail
// Whether a message table can be encoded: identifiers 11-bit, sorted and unique; every signal
// within its frame and its bit width, no two overlapping. A user's table (docs/extending.md) is
// checked the same way.
constexpr bool table_is_consistent(std::span<const MessageSpec> table = messages) {
    for (std::size_t i = 0; i < table.size(); ++i) {
        const auto& m = table[i];
        if (m.id > 0x7FF || m.dlc > max_frame_len) return false;
        if (i > 0 && !(table[i - 1].id < m.id)) return false;  // sorted, unique
        std::uint64_t used = 0;
        for (const auto& s : m.signals) {
            if (!detail::signal_fits(m, s)) return false;
            const std::uint64_t mask = signal_mask(s) << s.start;
            if (used & mask) return false;  // overlapping signals
            used |= mask;
        }
    }
    return true;
}
static_assert(table_is_consistent(), "s-bot CAN message table: a signal overflows its frame, its bit width, or overlaps another");
static_assert(spec(Msg::status_camera).id == status_id_base + static_cast<unsigned>(Node::camera));
static_assert(spec(Msg::status_traction).id == status_id_base + static_cast<unsigned>(Node::traction));

}  // namespace swarmbot::socketcan

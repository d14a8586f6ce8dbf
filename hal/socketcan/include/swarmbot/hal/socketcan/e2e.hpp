// SPDX-License-Identifier: MIT
#pragma once
// End-to-end protection of the s-bot protocol's frames (as AUTOSAR's E2E profile 11 does for
// classic CAN): every message carries a CRC-8 over its data identifier and its other bytes, and
// the data frames a 4-bit counter, the tick modulo 16 (status frames and HOST_STATUS carry the
// whole tick). The data identifier is the CAN identifier, and for CAMERA_BLOB also the frame's
// index in its camera list, which is not sent (an implicit data identifier): a blob frame is
// only valid at its own place in the list. No allocation, no exceptions.

#include <array>
#include <cstddef>
#include <cstdint>

#include "swarmbot/hal/socketcan/frame.hpp"
#include "swarmbot/hal/socketcan/protocol.hpp"
#include "swarmbot/hal/socketcan/signal_codec.hpp"

namespace swarmbot::socketcan {

// CRC-8/SAE-J1850: polynomial 0x1D, initial value 0xFF, final XOR 0xFF, not reflected (the CRC
// of AUTOSAR's E2E profiles 1 and 11). Check value: crc8 of "123456789" is 0x4B.
namespace detail {
constexpr std::array<std::uint8_t, 256> crc8_table() {
    std::array<std::uint8_t, 256> t{};
    for (unsigned i = 0; i < 256; ++i) {
        unsigned c = i;
        for (int b = 0; b < 8; ++b) c = (c & 0x80u) ? ((c << 1) ^ 0x1Du) : (c << 1);
        t[i] = static_cast<std::uint8_t>(c);
    }
    return t;
}
inline constexpr std::array<std::uint8_t, 256> crc8_lookup = crc8_table();
}  // namespace detail

// Continues a CRC-8/SAE-J1850 register over `n` bytes (start with 0xFF, finish with ^ 0xFF).
constexpr std::uint8_t crc8_update(std::uint8_t reg, const std::uint8_t* bytes, std::size_t n) {
    for (std::size_t i = 0; i < n; ++i) reg = detail::crc8_lookup[static_cast<std::uint8_t>(reg ^ bytes[i])];
    return reg;
}
constexpr std::uint8_t crc8(const std::uint8_t* bytes, std::size_t n) { return static_cast<std::uint8_t>(crc8_update(0xFF, bytes, n) ^ 0xFF); }

// The frame's data identifier: its 11-bit CAN identifier, and for CAMERA_BLOB the frame's index
// in its list in bits 11..14.
constexpr std::uint16_t data_id(std::uint32_t can_id, std::uint8_t blob_index) {
    return static_cast<std::uint16_t>((can_id & 0x7FFu) | (static_cast<unsigned>(blob_index & 0x0Fu) << 11));
}

// Where each message's E2E fields lie, from the table (found by name once, at compile time).
struct E2eLayout {
    std::size_t counter = no_signal;  // no_signal: the message carries the whole tick first
    std::size_t crc = no_signal;
    std::size_t mac = no_signal;
    std::uint8_t crc_byte = 0;
};
inline constexpr std::array<E2eLayout, message_count> e2e_layouts = [] {
    std::array<E2eLayout, message_count> l{};
    for (std::size_t i = 0; i < message_count; ++i) {
        l[i].counter = signal_index(messages[i], "Counter");
        l[i].crc = signal_index(messages[i], "Crc");
        l[i].mac = signal_index(messages[i], "AuthMac");
        l[i].crc_byte = l[i].crc != no_signal ? static_cast<std::uint8_t>(messages[i].signals[l[i].crc].start / 8u) : 0;
    }
    return l;
}();
inline std::size_t index_of(const MessageSpec& m) { return static_cast<std::size_t>(&m - messages.data()); }
inline const E2eLayout& e2e_layout(const MessageSpec& m) { return e2e_layouts[index_of(m)]; }

// The E2E CRC of a frame of message `m`: over the data identifier (low byte, high byte) and every
// byte of the frame but the CRC's own. Every message's Crc is one whole byte (checked below).
inline std::uint8_t e2e_crc(const Frame& f, const MessageSpec& m, std::uint8_t blob_index = 0) {
    const std::uint16_t id = data_id(f.id, blob_index);
    const std::uint8_t head[2] = {static_cast<std::uint8_t>(id & 0xFF), static_cast<std::uint8_t>(id >> 8)};
    std::uint8_t reg = crc8_update(0xFF, head, 2);
    const std::size_t crc_byte = e2e_layout(m).crc_byte;
    reg = crc8_update(reg, f.data.data(), crc_byte);
    if (crc_byte + 1u < m.dlc) reg = crc8_update(reg, f.data.data() + crc_byte + 1, m.dlc - crc_byte - 1u);
    return static_cast<std::uint8_t>(reg ^ 0xFF);
}

// Sets the frame's counter (data frames: `tick` modulo 16) and then its CRC. The authentication
// code, where the message has one, must be set before (authentication.hpp).
inline void seal(Frame& f, const MessageSpec& m, std::uint16_t tick, std::uint8_t blob_index = 0) {
    if (const std::size_t c = e2e_layout(m).counter; c != no_signal) set_raw(f, m.signals[c], tick & 0x0F);
    f.data[e2e_layout(m).crc_byte] = e2e_crc(f, m, blob_index);
}

inline bool crc_ok(const Frame& f, const MessageSpec& m, std::uint8_t blob_index = 0) {
    return f.data[e2e_layout(m).crc_byte] == e2e_crc(f, m, blob_index);
}

// The frame's tick modulo 16: its counter, or the low bits of the tick it carries.
inline std::uint8_t frame_counter(const Frame& f, const MessageSpec& m) {
    if (const std::size_t c = e2e_layout(m).counter; c != no_signal) return static_cast<std::uint8_t>(get_raw(f, m.signals[c]));
    return static_cast<std::uint8_t>(f.data[0] & 0x0F);
}

// ---- the table is checked when this header is compiled ---------------------------------------
namespace detail {
constexpr bool e2e_fields_consistent() {
    for (const auto& m : messages) {
        const std::size_t crc = signal_index(m, "Crc"), counter = signal_index(m, "Counter"), mac = signal_index(m, "AuthMac");
        if (crc == no_signal || m.signals[crc].length != 8 || m.signals[crc].start % 8 != 0) return false;
        const bool carries_tick = m.signals[0].name == "Tick" || m.signals[0].name == "HostTick";
        if (carries_tick == (counter != no_signal)) return false;  // a counter or the whole tick, not both
        if (carries_tick && (m.signals[0].start != 0 || m.signals[0].length != 16)) return false;
        if (counter != no_signal && m.signals[counter].length != 4) return false;
        if (mac != no_signal && (m.signals[mac].length != 24 || m.signals[mac].start % 8 != 0)) return false;
    }
    return true;
}
}  // namespace detail
static_assert(detail::e2e_fields_consistent(), "every message needs a byte-aligned Crc and either a 4-bit Counter or a 16-bit tick first");
namespace detail {
inline constexpr std::uint8_t crc8_check_input[9] = {'1', '2', '3', '4', '5', '6', '7', '8', '9'};
}
static_assert(crc8(detail::crc8_check_input, 9) == 0x4B, "CRC-8/SAE-J1850 check value");

}  // namespace swarmbot::socketcan

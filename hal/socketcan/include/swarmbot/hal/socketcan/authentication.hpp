// SPDX-License-Identifier: MIT
#pragma once
// Authentication of the s-bot protocol (as AUTOSAR's secure onboard communication does): each
// sender's frames of one tick are covered by one 24-bit message authentication code, carried in
// the frame that opens (boards: their status) or closes (host: HOST_STATUS) the sender's tick.
// The code is SipHash-2-4 with the robot's 128-bit key over a domain byte (boards or host), the
// tick (the freshness value) and every frame's identifier, length and data, truncated to its
// low 24 bits. Without the key nobody can produce a tick the receiver accepts; with the tick in
// the code a recorded tick is only accepted again 65,536 ticks later (so keys are made per run).
//
// SipHash-2-4 (Aumasson and Bernstein, "SipHash: a fast short-input PRF", 2012) was chosen for
// its size: a few dozen lines, no tables, a 128-bit key, built for short messages.
// No allocation, no exceptions in the code path; read_key_file is for program start-up.

#include <array>
#include <bit>
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <span>
#include <string_view>

#include "swarmbot/hal/socketcan/frame.hpp"
#include "swarmbot/hal/socketcan/protocol.hpp"
#include "swarmbot/hal/socketcan/signal_codec.hpp"

namespace swarmbot::socketcan {

struct MacKey {
    std::array<std::uint8_t, 16> bytes{};
};

// SipHash-2-4 over a byte stream, fed in pieces.
class SipHash24 {
public:
    explicit SipHash24(const MacKey& key) {
        const std::uint64_t k0 = load(key.bytes.data()), k1 = load(key.bytes.data() + 8);
        v_ = {k0 ^ 0x736f6d6570736575ull, k1 ^ 0x646f72616e646f6dull, k0 ^ 0x6c7967656e657261ull, k1 ^ 0x7465646279746573ull};
    }

    void update(const std::uint8_t* bytes, std::size_t n) {
        for (std::size_t i = 0; i < n; ++i) {
            block_[fill_++] = bytes[i];
            ++length_;
            if (fill_ == 8) {
                absorb(load(block_.data()));
                fill_ = 0;
            }
        }
    }

    std::uint64_t finish() {
        std::uint64_t last = static_cast<std::uint64_t>(length_ & 0xFF) << 56;
        for (std::size_t i = 0; i < fill_; ++i) last |= static_cast<std::uint64_t>(block_[i]) << (8 * i);
        absorb(last);
        v_[2] ^= 0xFF;
        for (int r = 0; r < 4; ++r) round();
        return v_[0] ^ v_[1] ^ v_[2] ^ v_[3];
    }

private:
    static std::uint64_t load(const std::uint8_t* p) {
        std::uint64_t w = 0;
        for (int i = 0; i < 8; ++i) w |= static_cast<std::uint64_t>(p[i]) << (8 * i);
        return w;
    }
    static std::uint64_t rotl(std::uint64_t x, int b) { return (x << b) | (x >> (64 - b)); }
    void round() {
        auto& v = v_;
        v[0] += v[1]; v[1] = rotl(v[1], 13); v[1] ^= v[0]; v[0] = rotl(v[0], 32);
        v[2] += v[3]; v[3] = rotl(v[3], 16); v[3] ^= v[2];
        v[0] += v[3]; v[3] = rotl(v[3], 21); v[3] ^= v[0];
        v[2] += v[1]; v[1] = rotl(v[1], 17); v[1] ^= v[2]; v[2] = rotl(v[2], 32);
    }
    void absorb(std::uint64_t m) {
        v_[3] ^= m;
        round();
        round();
        v_[0] ^= m;
    }

    std::array<std::uint64_t, 4> v_{};
    std::array<std::uint8_t, 8> block_{};
    std::size_t fill_ = 0;
    std::uint64_t length_ = 0;
};

enum class MacDomain : std::uint8_t { boards = 'B', host = 'H' };

inline constexpr std::uint32_t mac_mask = 0xFFFFFF;

// The authentication code of one sender's frames of one tick, in the protocol's order (boards:
// status, then data in table order, blobs by index; host: commands in table order, then
// HOST_STATUS). The AuthMac and Crc fields of the frame that carries the code count as 0.
inline std::uint32_t tick_mac(const MacKey& key, MacDomain domain, std::uint16_t tick, std::span<const Frame* const> frames) {
    SipHash24 h(key);
    const std::uint8_t head[3] = {static_cast<std::uint8_t>(domain), static_cast<std::uint8_t>(tick & 0xFF), static_cast<std::uint8_t>(tick >> 8)};
    h.update(head, 3);
    for (const Frame* f : frames) {
        Frame g = *f;
        const std::size_t i = message_index(g.id);
        if (i < message_count) {
            if (const SignalSpec* mac = mac_signal(messages[i])) {
                set_raw(g, *mac, 0);
                set_raw(g, *crc_signal(messages[i]), 0);
            }
        }
        const std::uint8_t meta[3] = {static_cast<std::uint8_t>(g.id & 0xFF), static_cast<std::uint8_t>((g.id >> 8) & 0x07), g.len};
        h.update(meta, 3);
        h.update(g.data.data(), g.len <= max_frame_len ? g.len : max_frame_len);
    }
    return static_cast<std::uint32_t>(h.finish() & mac_mask);
}

// The search a receiver makes for the frames of a tick that verify, where a second, conflicting
// copy arrived for the slots in `alternatives`: `verifies_with(swap)` tries the tick with the
// copies of the slots in `swap`. Every subset is tried (the empty one first) when there are at
// most max_exhaustive_swap_slots, as two senders' frames of one tick may interleave in any order;
// beyond that none, each one alone, then all, so a flood of copies costs a bounded search.
inline constexpr int max_exhaustive_swap_slots = 4;
template <class Verifies>
bool find_verifying_swap(unsigned alternatives, Verifies&& verifies_with) {
    if (std::popcount(alternatives) <= max_exhaustive_swap_slots) {
        unsigned swap = 0;
        do {
            if (verifies_with(swap)) return true;
            swap = (swap - alternatives) & alternatives;  // the next subset
        } while (swap != 0);
        return false;
    }
    if (verifies_with(0u)) return true;
    for (unsigned slot = 1; slot != 0 && slot <= alternatives; slot <<= 1)
        if ((alternatives & slot) && verifies_with(slot)) return true;
    return verifies_with(alternatives);
}

// A key as text: 32 hexadecimal digits (either case), surrounding white space allowed.
inline bool parse_key(std::string_view text, MacKey& out) {
    auto space = [](char c) { return c == ' ' || c == '\t' || c == '\n' || c == '\r'; };
    while (!text.empty() && space(text.front())) text.remove_prefix(1);
    while (!text.empty() && space(text.back())) text.remove_suffix(1);
    if (text.size() != 32) return false;
    auto nibble = [](char c) -> int {
        if (c >= '0' && c <= '9') return c - '0';
        if (c >= 'a' && c <= 'f') return c - 'a' + 10;
        if (c >= 'A' && c <= 'F') return c - 'A' + 10;
        return -1;
    };
    MacKey k;
    for (std::size_t i = 0; i < 16; ++i) {
        const int hi = nibble(text[2 * i]), lo = nibble(text[2 * i + 1]);
        if (hi < 0 || lo < 0) return false;
        k.bytes[i] = static_cast<std::uint8_t>(hi * 16 + lo);
    }
    out = k;
    return true;
}

// Reads a key file (one key, parse_key's format). Returns nullptr on success, else why not.
inline const char* read_key_file(const char* path, MacKey& out) {
    std::FILE* f = std::fopen(path, "rb");
    if (f == nullptr) return "cannot be read";
    char buf[128];
    const std::size_t n = std::fread(buf, 1, sizeof buf, f);
    const bool err = std::ferror(f) != 0;
    std::fclose(f);
    if (err) return "cannot be read";
    if (n == sizeof buf) return "is too long for a key (expected 32 hexadecimal digits)";
    if (!parse_key(std::string_view(buf, n), out)) return "does not hold a key (expected 32 hexadecimal digits)";
    return nullptr;
}

}  // namespace swarmbot::socketcan

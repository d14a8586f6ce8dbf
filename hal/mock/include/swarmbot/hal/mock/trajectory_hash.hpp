// SPDX-License-Identifier: MIT
#pragma once
// FNV-1a (64-bit) over quantised poses: a compact fingerprint of a whole run. Positions are
// quantised to 0.1 mm and angles to 0.001 rad, so equal hashes mean equal trajectories at that
// resolution, and a bit-for-bit deterministic mock gives equal hashes for equal seeds and commands.

#include <cmath>
#include <cstdint>

#include "swarmbot/rounding.hpp"

namespace swarmbot::mock {

class Fnv1a {
public:
    static constexpr std::uint64_t offset_basis = 0xcbf29ce484222325ull;
    static constexpr std::uint64_t prime = 0x100000001b3ull;

    constexpr void add_byte(std::uint8_t b) {
        hash_ ^= b;
        hash_ *= prime;
    }
    constexpr void add(std::uint64_t v) {
        for (int k = 0; k < 8; ++k) add_byte(static_cast<std::uint8_t>(v >> (8 * k)));  // little-endian order
    }
    constexpr void add_signed(std::int64_t v) { add(static_cast<std::uint64_t>(v)); }
    constexpr std::uint64_t value() const { return hash_; }

private:
    std::uint64_t hash_ = offset_basis;
};

// llround(v / step), inline (this runs 4 times per robot per tick).
inline std::int64_t quantise(double v, double step) { return llround_inline(v / step); }
inline constexpr double hash_position_step = 1e-4;  // m
inline constexpr double hash_angle_step = 1e-3;     // rad

}  // namespace swarmbot::mock

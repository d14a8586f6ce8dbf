// SPDX-License-Identifier: MIT
#pragma once
// A small, fast, seedable random number generator with platform-independent results.
//
// The controller owns one (p = 0.04 seeding, random walk) and the mock world owns its own, so a
// run is a pure function of its seeds. Standard-library distributions are not used because
// their output may differ between standard library versions; everything here is spelled out.
// Generator: SplitMix64 to expand the seed, xoshiro128** for the stream (32-bit state words,
// cheap on the s-bot's 32-bit XScale and on a Cortex-M4).

#include <cstdint>

namespace swarmbot {

class Random {
public:
    constexpr explicit Random(std::uint64_t seed = 0) { reseed(seed); }

    constexpr void reseed(std::uint64_t seed) {
        for (auto& word : s_) {
            seed += 0x9E3779B97F4A7C15ull;
            std::uint64_t z = seed;
            z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
            z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
            word = static_cast<std::uint32_t>((z ^ (z >> 31)) >> 16);
        }
        if ((s_[0] | s_[1] | s_[2] | s_[3]) == 0) s_[0] = 1;  // the all-zero state is a fixed point
    }

    // Next 32 uniformly distributed bits.
    constexpr std::uint32_t next_u32() {
        const std::uint32_t result = rotl(s_[1] * 5u, 7) * 9u;
        const std::uint32_t t = s_[1] << 9;
        s_[2] ^= s_[0];
        s_[3] ^= s_[1];
        s_[1] ^= s_[2];
        s_[0] ^= s_[3];
        s_[2] ^= t;
        s_[3] = rotl(s_[3], 11);
        return result;
    }

    // Uniform in [0, 1).
    constexpr float uniform() { return static_cast<float>(next_u32() >> 8) * (1.0f / 16777216.0f); }
    // Uniform in [lo, hi).
    constexpr float uniform(float lo, float hi) { return lo + (hi - lo) * uniform(); }
    // Uniform integer in [0, n) for n > 0 (multiply-shift, bias below 2^-32 * n).
    constexpr std::uint32_t below(std::uint32_t n) {
        return static_cast<std::uint32_t>((static_cast<std::uint64_t>(next_u32()) * n) >> 32);
    }
    // True with probability p.
    constexpr bool chance(float p) { return uniform() < p; }
    // Approximately standard normal (sum of 4 uniforms, variance-corrected): cheap and bounded,
    // good enough for sensor noise models.
    constexpr float normal() {
        float sum = uniform() + uniform() + uniform() + uniform();
        return (sum - 2.0f) * 1.7320508f;  // var of sum = 4/12 -> scale by sqrt(3)
    }

private:
    static constexpr std::uint32_t rotl(std::uint32_t x, int k) { return (x << k) | (x >> (32 - k)); }
    std::uint32_t s_[4]{};
};

}  // namespace swarmbot

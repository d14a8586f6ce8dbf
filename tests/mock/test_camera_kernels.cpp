// SPDX-License-Identifier: MIT
// camera_kernels.hpp: each vector kernel against its scalar twin, bit for bit, on random input
// (the camera test checks the whole camera on both SIMD paths; this checks each kernel alone,
// including the scalar twins a build without SSE2 runs).
#include <catch2/catch.hpp>

#include <array>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <limits>

#include "swarmbot/hal/mock/camera_kernels.hpp"
#include "swarmbot/random.hpp"

// One namespace per test file: helpers stay distinct in a unity build.
namespace mock_test_camera_kernels {

using namespace swarmbot;
using namespace swarmbot::mock;

namespace {

double uniform(Random& rng, double lo, double hi) { return lo + (hi - lo) * static_cast<double>(rng.uniform()); }

bool same_bits(float a, float b) { return std::memcmp(&a, &b, sizeof a) == 0; }

// Candidate columns with room for one robot's LEDs (and the kernels' write past the last taken).
struct Columns {
    double d2[led_count + 1], x[led_count + 1], y[led_count + 1];
    Colour colour[led_count + 1];
    CandidateColumns view() { return {d2, x, y, colour}; }
};

}  // namespace

TEST_CASE("camera kernels: the lit LEDs in range are those of the scalar twin", "[mock][camera]") {
#if defined(__SSE2__)
    Random rng(7);
    std::size_t taken = 0;
    for (int trial = 0; trial < 2000; ++trial) {
        std::array<Vec2, led_count> led{};
        std::array<Colour, led_count> colour{};
        for (std::size_t k = 0; k < led_count; ++k) {
            led[k] = {uniform(rng, -1.0, 1.0), uniform(rng, -1.0, 1.0)};
            colour[k] = static_cast<Colour>(rng.next_u32() % 4);
        }
        const Vec2 o{uniform(rng, -0.2, 0.2), uniform(rng, -0.2, 0.2)};
        const double range2 = uniform(rng, 0.1, 1.5);
        Columns a, b;
        std::size_t na = 0, nb = 0;
        const double max_a = append_lit_leds_sse2(led.data(), colour.data(), o, range2, a.view(), na);
        const double max_b = append_lit_leds_scalar(led.data(), colour.data(), o, range2, nullptr, Vec2{1.0, 0.0},
                                                    b.view(), nb);
        REQUIRE(na == nb);
        for (std::size_t c = 0; c < na; ++c) {
            CHECK(a.d2[c] == b.d2[c]);
            CHECK(a.x[c] == b.x[c]);
            CHECK(a.y[c] == b.y[c]);
            CHECK(a.colour[c] == b.colour[c]);
        }
        CHECK(max_a >= max_b);  // a bound on the taken candidates' squared distances, as the twin's
        taken += na;
    }
    CHECK(taken > 2000);  // the input took some LEDs and left others
    CHECK(taken < 2000 * led_count);
#else
    SUCCEED("no SSE2 in this build: only the scalar twin exists");
#endif
}

TEST_CASE("camera kernels: the possible occluders are those of the scalar twin", "[mock][camera]") {
#if defined(__SSE2__)
    Random rng(11);
    std::size_t listed = 0;
    constexpr std::size_t cap = 40;
    for (int trial = 0; trial < 500; ++trial) {
        const std::size_t count = 1 + rng.next_u32() % (cap - 1);
        double x[cap + 1], y[cap + 1], d2[cap + 1], gap[cap + 1];
        for (std::size_t k = 0; k < count; ++k) {
            x[k] = uniform(rng, -0.7, 0.7);
            y[k] = uniform(rng, -0.7, 0.7);
            d2[k] = x[k] * x[k] + y[k] * y[k];
            gap[k] = std::sqrt(d2[k]) - 0.058;
        }
        x[count] = y[count] = d2[count] = 0.0;  // the padding
        gap[count] = std::numeric_limits<double>::infinity();
        const double lim = 4.0 * 0.058 * 0.058 * (1.0 + 1e-6);
        for (std::size_t a = 0; a < count; ++a) {
            const double reach = std::sqrt(d2[a]) + 0.058;
            std::uint32_t oa[cap + 1], ob[cap + 1];
            const std::size_t na = possible_occluders_sse2(x, y, d2, gap, count, a, reach, lim, oa);
            const std::size_t nb = possible_occluders_scalar(x, y, d2, gap, count, a, reach, lim, ob);
            REQUIRE(na == nb);
            for (std::size_t k = 0; k < na; ++k) CHECK(oa[k] == ob[k]);
            listed += na;
        }
    }
    CHECK(listed > 1000);
#else
    SUCCEED("no SSE2 in this build: only the scalar twin exists");
#endif
}

TEST_CASE("camera kernels: blob bearings and distances are those of the scalar twin, bit for bit", "[mock][camera]") {
    Random rng(13);
    constexpr std::size_t n = 24;
    for (int trial = 0; trial < 2000; ++trial) {
        double x[n], y[n], d2[n];
        std::uint16_t index[n];
        for (std::size_t k = 0; k < n; ++k) {
            // Some exactly on an axis (the quadrant selects) and some at the origin (atan2(0, 0)).
            const std::uint32_t kind = rng.next_u32() % 8;
            x[k] = kind == 0 ? 0.0 : uniform(rng, -0.6, 0.6);
            y[k] = kind == 1 || kind == 0 ? 0.0 : uniform(rng, -0.6, 0.6);
            d2[k] = x[k] * x[k] + y[k] * y[k];
            index[k] = static_cast<std::uint16_t>(rng.next_u32() % n);
        }
        // Headings in [-pi, pi) mostly; some several turns out (the kernels' scalar fallback).
        const bool far = trial % 10 == 0;
        const double heading = far ? uniform(rng, -40.0, 40.0) : uniform(rng, -pi_d, pi_d);
        const std::size_t m = rng.next_u32() % (n + 1);
        float bs[n], ds[n];
        blob_geometry_scalar(x, y, d2, index, m, heading, bs, ds);
        float bv[n], dv[n];
#if defined(__SSE2__)
        blob_geometry_sse2(x, y, d2, index, m, heading, bv, dv);
        for (std::size_t k = 0; k < m; ++k) {
            CHECK(same_bits(bv[k], bs[k]));
            CHECK(same_bits(dv[k], ds[k]));
        }
#endif
        if (camera_uses_avx2()) {  // the dispatcher's path on this CPU
            blob_geometry(x, y, d2, index, m, heading, bv, dv);
            for (std::size_t k = 0; k < m; ++k) {
                CHECK(same_bits(bv[k], bs[k]));
                CHECK(same_bits(dv[k], ds[k]));
            }
        }
        for (std::size_t k = 0; k < m; ++k) CHECK((bs[k] >= -pi && bs[k] < pi));
    }
}

TEST_CASE("camera kernels: the rank counts are those of a direct count", "[mock][camera]") {
    Random rng(17);
    for (int trial = 0; trial < 500; ++trial) {
        const std::size_t m = 1 + rng.next_u32() % 48;
        std::int32_t keys[48];
        for (std::size_t j = 0; j < m; ++j) keys[j] = static_cast<std::int32_t>(rng.next_u32() >> 1);
        std::int32_t rank[24];
        rank_block<24>(keys, m, keys, rank);
        for (std::size_t l = 0; l < 24 && l < m; ++l) {
            std::int32_t below = 0;
            for (std::size_t j = 0; j < m; ++j) below += keys[j] < keys[l] ? 1 : 0;
            CHECK(rank[l] == below);
        }
    }
}

}  // namespace mock_test_camera_kernels

// SPDX-License-Identifier: MIT
// units.hpp: pi, the one angle wrap and its edge rule, the control period; rounding.hpp.
#include <catch2/catch.hpp>

#include <cmath>
#include <cstdint>
#include <limits>

#include "swarmbot/rounding.hpp"
#include "swarmbot/random.hpp"
#include "swarmbot/units.hpp"

// One namespace per test file: helpers stay distinct in a unity build.
namespace unit_test_units {

using namespace swarmbot;

namespace {

// Every value the wrap returns lies in the half-open range of its type.
template <class T>
bool in_range(T w) {
    return w >= -pi_of<T> && w < pi_of<T>;
}

}  // namespace

TEST_CASE("pi in float and double is pi correctly rounded", "[units]") {
    CHECK(pi_d == 3.14159265358979323846);
    CHECK(pi == 3.14159265358979323846f);
    CHECK(static_cast<double>(pi) > pi_d);  // float pi lies above pi: +pi of float is outside [-pi, pi)
    CHECK(two_pi_d == 2.0 * pi_d);
}

TEST_CASE("wrap_angle: an angle already in range", "[units]") {
    SECTION("a double comes back unchanged") {
        for (double a : {0.0, -0.0, 1e-300, -1e-20, 1e-5, 0.5, -2.0, 3.0, -pi_d, std::nextafter(pi_d, 0.0)})
            CHECK(wrap_angle(a) == a);
    }
    SECTION("a float comes back rounded to the float resolution of a + pi; reduced in double, unchanged") {
        bool near = true, same = true;
        for (int k = -1000; k < 1000; ++k) {
            const float a = static_cast<float>(k) * 0.0031415f;
            near = near && std::abs(wrap_angle(a) - a) <= 4.8e-7f;  // one float step of 2 pi
            same = same && wrap_angle_as<float>(static_cast<double>(a)) == a;
        }
        CHECK(near);
        CHECK(same);
        CHECK(wrap_angle_as<float>(static_cast<double>(1e-30f)) == 1e-30f);
    }
}

TEST_CASE("wrap_angle: the edge rule at +pi and -pi", "[units]") {
    SECTION("double: +pi is -pi, -pi stays, just below pi stays") {
        CHECK(wrap_angle(pi_d) == -pi_d);
        CHECK(wrap_angle(-pi_d) == -pi_d);
        CHECK(wrap_angle(std::nextafter(pi_d, 0.0)) == std::nextafter(pi_d, 0.0));
        // Just below -pi: one turn up is pi - 4.4e-16, which rounds (a + pi + 2 pi) to +pi: -pi.
        CHECK(wrap_angle(std::nextafter(-pi_d, -4.0)) == -pi_d);
        CHECK(wrap_angle(-pi_d - 1e-9) == Approx(pi_d - 1e-9).margin(1e-15));
    }
    SECTION("float: pi and -pi of float are -pi of float") {
        CHECK(wrap_angle(pi) == -pi);
        CHECK(wrap_angle(-pi) == -pi);
        CHECK(wrap_angle(std::nextafter(pi, 0.0f)) < pi);
        CHECK(wrap_angle(std::nextafter(-pi, -4.0f)) < pi);
    }
    SECTION("a double just below pi rounds to float pi: it is returned as -pi, never +pi") {
        const double below = std::nextafter(pi_d, 0.0);
        REQUIRE(static_cast<float>(below) == pi);
        CHECK(wrap_angle_as<float>(below) == -pi);
        CHECK(wrap_angle_as<float>(pi_d) == -pi);
        CHECK(wrap_angle_as<float>(pi_d - 1e-8) == -pi);  // within half a float step of pi
        CHECK(wrap_angle_as<float>(-pi_d) == -pi);
    }
}

TEST_CASE("wrap_angle: many turns out", "[units]") {
    for (int turns : {1, -1, 2, -2, 7, -13, 1000, -100000}) {
        for (double base : {0.25, -0.25, 3.0, -3.1}) {
            const double a = base + turns * two_pi_d;
            const double w = wrap_angle(a);
            CHECK(in_range(w));
            CHECK(w == Approx(base).margin(1e-9 * std::abs(turns)));
            // In float: a rounded to float, then reduced by turns of 2 pi of float.
            const float f = wrap_angle(static_cast<float>(a));
            CHECK(in_range(f));
            CHECK(f == Approx(static_cast<float>(base)).margin(2e-6f * static_cast<float>(1 + std::abs(turns))));
            // Reduced in double and rounded once.
            const float g = wrap_angle_as<float>(a);
            CHECK(in_range(g));
            CHECK(g == static_cast<float>(w));
        }
    }
    // An odd number of half turns is -pi or, rounded, just below +pi: never +pi.
    for (int k : {1, 3, 5, 101, -1, -7}) {
        const double w = wrap_angle(k * pi_d);
        CHECK(in_range(w));
        CHECK(std::abs(w) == Approx(pi_d).margin(1e-12));
    }
}

TEST_CASE("wrap_angle: every result is in the half-open range, near the edges too", "[units]") {
    bool all_d = true, all_f = true, all_as = true;
    for (int turns = -3; turns <= 3; ++turns) {
        for (int step = -2000; step <= 2000; ++step) {
            const double a = (2 * turns + 1) * pi_d + step * 1e-9;  // around every +-pi
            all_d = all_d && in_range(wrap_angle(a));
            all_f = all_f && in_range(wrap_angle(static_cast<float>(a)));
            all_as = all_as && in_range(wrap_angle_as<float>(a));
        }
    }
    CHECK(all_d);
    CHECK(all_f);
    CHECK(all_as);
}

TEST_CASE("wrap_angle: non-finite angles give 0", "[units]") {
    for (double a : {std::numeric_limits<double>::quiet_NaN(), std::numeric_limits<double>::infinity(),
                     -std::numeric_limits<double>::infinity()}) {
        CHECK(wrap_angle(a) == 0.0);
        CHECK(wrap_angle(static_cast<float>(a)) == 0.0f);
        CHECK(wrap_angle_as<float>(a) == 0.0f);
    }
}

TEST_CASE("the control period: 10 Hz, and its seconds", "[units]") {
    CHECK(control_period == 0.1);
    CHECK(control_rate * control_period == 1.0);
    CHECK(control_period_ns == 100000000L);
    CHECK(seconds_of(23) == 2.3);  // ticks / 10, not ticks * 0.1 (2.3000000000000003)
    CHECK(seconds_of(0) == 0.0);
}

TEST_CASE("round_half_away is std::llround: ties, near-ties and random values in float and double", "[units]") {
    for (double base = -40.0; base <= 40.0; base += 1.0) {
        for (double d : {0.0, 0.5, -0.5, 0.25, 0.75}) {
            const double x = base + d;
            CHECK(round_half_away(x) == std::llround(x));
            CHECK(round_half_away(std::nextafter(x, 1e9)) == std::llround(std::nextafter(x, 1e9)));
            CHECK(round_half_away(std::nextafter(x, -1e9)) == std::llround(std::nextafter(x, -1e9)));
            const auto f = static_cast<float>(x);
            CHECK(round_half_away(f) == std::llround(f));
            CHECK(round_half_away(std::nextafter(f, 1e9f)) == std::llround(std::nextafter(f, 1e9f)));
            CHECK(round_half_away(std::nextafter(f, -1e9f)) == std::llround(std::nextafter(f, -1e9f)));
        }
    }
    Random rng(7);
    for (int i = 0; i < 100000; ++i) {
        // Multiples of 1/4096 up to 2^19 (exact halves among them), and a little noise.
        const double x = static_cast<std::int32_t>(rng.next_u32()) / 4096.0 + (i % 2 ? rng.uniform() * 1e-3 : 0.0);
        REQUIRE(round_half_away(x) == std::llround(x));
        const auto f = static_cast<float>(static_cast<std::int32_t>(rng.next_u32()) / 1048576.0);
        REQUIRE(round_half_away(f) == std::llround(f));
    }
    // Up to the edge of exact truncation, and the library beyond it.
    for (double x : {4503599627370495.5, -4503599627370495.5, 3.9e15 + 0.5, 1e17, -1e17, 9.0e18})
        CHECK(llround_inline(x) == std::llround(x));
    CHECK(round_half_away(8388607.5f) == std::llround(8388607.5f));
}

}  // namespace unit_test_units

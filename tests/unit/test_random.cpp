// SPDX-License-Identifier: MIT
#include <catch2/catch.hpp>

#include <cmath>

#include "swarmbot/random.hpp"

// One namespace per test file: helpers stay distinct in a unity build.
namespace unit_test_random {

using swarmbot::Random;

TEST_CASE("Random: same seed, same stream, and different seeds differ") {
    Random a(42), b(42), c(43);
    int differ = 0;
    for (int i = 0; i < 100; ++i) {
        auto x = a.next_u32();
        CHECK(x == b.next_u32());
        differ += x != c.next_u32();
    }
    CHECK(differ > 95);
}

TEST_CASE("Random: uniform, below and chance have the right moments") {
    Random r(7);
    const int n = 200000;
    double sum = 0;
    int hits = 0;
    int buckets[10] = {};
    for (int i = 0; i < n; ++i) {
        float u = r.uniform();
        REQUIRE(u >= 0.0f);
        REQUIRE(u < 1.0f);
        sum += u;
        hits += r.chance(0.04f);
        buckets[r.below(10)]++;
    }
    CHECK(sum / n == Approx(0.5).margin(0.005));
    // Binomial(n, 0.04): within 4 standard deviations.
    const double sd = std::sqrt(n * 0.04 * 0.96);
    CHECK(std::abs(hits - n * 0.04) < 4 * sd);
    for (int b : buckets) CHECK(std::abs(b - n / 10) < 4 * std::sqrt(n * 0.1 * 0.9));
}

TEST_CASE("Random: normal has zero mean and unit variance") {
    Random r(9);
    double s = 0, s2 = 0;
    const int n = 100000;
    for (int i = 0; i < n; ++i) {
        double x = r.normal();
        s += x;
        s2 += x * x;
    }
    CHECK(s / n == Approx(0.0).margin(0.02));
    CHECK(s2 / n == Approx(1.0).margin(0.03));
}

}  // namespace unit_test_random

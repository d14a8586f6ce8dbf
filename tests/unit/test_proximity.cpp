// SPDX-License-Identifier: MIT
#include <catch2/catch.hpp>

#include <cmath>

#include "swarmbot/proximity.hpp"

// One namespace per test file: helpers stay distinct in a unity build.
namespace unit_test_proximity {

using namespace swarmbot;

TEST_CASE("proximity calibration passes through IRIDIA's points") {
    CHECK(proximity_raw_from_distance(0.15f) == 20);
    CHECK(proximity_raw_from_distance(0.05f) == 50);
    CHECK(proximity_raw_from_distance(0.01f) == 1000);
    CHECK(proximity_raw_from_distance(0.005f) == 3700);
    CHECK(proximity_raw_from_distance(0.0f) == proximity_raw_max);
    CHECK(proximity_raw_from_distance(0.25f) == 0);
    CHECK(proximity_raw_from_distance(std::nanf("")) == 0);
}

TEST_CASE("proximity calibration is monotonic and inverts") {
    std::uint16_t previous = proximity_raw_max + 1;
    for (float d = 0.0f; d < 0.2f; d += 0.001f) {
        auto raw = proximity_raw_from_distance(d);
        CHECK(raw <= previous);
        previous = raw;
        if (raw > 25) CHECK(proximity_distance_from_raw(raw) == Approx(d).margin(0.002).epsilon(0.05));
    }
    CHECK(proximity_normalised(8191) == 1.0f);
    CHECK(proximity_normalised(60000) == 1.0f);
    CHECK(proximity_distance_from_raw(0) == proximity_range);
}

}  // namespace unit_test_proximity

// SPDX-License-Identifier: MIT
// Start configuration: random, non-overlapping, inside the start zone, reproducible by seed.
#include <cmath>

#include "support.hpp"

// One namespace per test file: helpers stay distinct in a unity build.
namespace mock_test_placement {

using namespace mock_test;

TEST_CASE("robots start in the start zone, apart, with random headings", "[mock][placement]") {
    WorldParams p;
    p.robots = 12;
    p.seed = 7;
    World w = make_world(p);
    const Zone& z = p.start_zone;
    double heading_spread = 0.0;
    for (std::size_t i = 0; i < w.robot_count(); ++i) {
        const RobotView a = w.robot(i);
        CHECK(a.x - p.sbot.radius >= z.centre.x - 0.5 * z.length);
        CHECK(a.x + p.sbot.radius <= z.centre.x + 0.5 * z.length);
        CHECK(a.y - p.sbot.radius >= z.centre.y - 0.5 * z.width);
        CHECK(a.y + p.sbot.radius <= z.centre.y + 0.5 * z.width);
        CHECK(a.heading >= -pi_d);
        CHECK(a.heading < pi_d);
        heading_spread += std::abs(a.heading - w.robot(0).heading);
        for (std::size_t j = i + 1; j < w.robot_count(); ++j) CHECK(dist(a, w.robot(j)) >= 2.0 * p.sbot.radius);
        CHECK(a.swarmbot_size == 1);
        CHECK(a.aperture == p.sbot.aperture_open);
    }
    CHECK(heading_spread > 1.0);
}

TEST_CASE("placement is a function of the seed", "[mock][placement]") {
    WorldParams p;
    p.robots = 8;
    p.seed = 11;
    World a = make_world(p), b = make_world(p);
    p.seed = 12;
    World c = make_world(p);
    bool differs = false;
    for (std::size_t i = 0; i < 8; ++i) {
        CHECK(a.robot(i).x == b.robot(i).x);
        CHECK(a.robot(i).y == b.robot(i).y);
        CHECK(a.robot(i).heading == b.robot(i).heading);
        differs |= a.robot(i).x != c.robot(i).x || a.robot(i).heading != c.robot(i).heading;
    }
    CHECK(differs);
}

TEST_CASE("place_robots = false parks robots apart for set_pose", "[mock][placement]") {
    World w = make_world(bare_params(30));
    for (std::size_t i = 0; i < 30; ++i)
        for (std::size_t j = i + 1; j < 30; ++j) CHECK(dist(w.robot(i), w.robot(j)) >= 0.116);
    REQUIRE(w.set_pose(3, 1.0, 1.0, 0.5, -0.25).ok());
    CHECK(w.robot(3).x == 1.0);
    CHECK(w.robot(3).heading == 0.5);
    CHECK(w.robot(3).track_angle == -0.25);
    CHECK(w.set_pose(3, 0.01, 1.0, 0.0, 0.0).failed());     // through the wall
    CHECK(w.set_pose(99, 1.0, 1.0, 0.0, 0.0).failed());     // no such robot
    CHECK(w.set_pose(3, std::nan(""), 1.0, 0.0, 0.0).failed());
}

}  // namespace mock_test_placement

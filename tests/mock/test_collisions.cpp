// SPDX-License-Identifier: MIT
// Bodies never overlap each other or the walls (beyond 1 mm), whatever they are told.
#include <cmath>

#include "support.hpp"

// One namespace per test file: helpers stay distinct in a unity build.
namespace mock_test_collisions {

using namespace mock_test;

TEST_CASE("10,000 ticks of driving into each other and the walls: no overlap beyond 1 mm", "[mock][collisions]") {
    WorldParams p = bare_params(20);
    p.arena_length = 1.6;
    p.arena_width = 1.2;
    p.light = {1.5, 0.6};
    p.start_zone = Zone{{0.3, 0.6}, 0.5, 0.8};
    World w = make_world(p);
    // One swarm-bot of 3 among 17 lone robots.
    REQUIRE(w.set_pose(0, 0.8, 0.6, 0.0, 0.0).ok());
    REQUIRE(w.set_pose(1, 0.3, 0.2, 0.0, 0.0).ok());
    REQUIRE(w.connect(1, 0, true).ok());
    REQUIRE(w.set_pose(2, 0.3, 1.0, 0.0, 0.0).ok());
    REQUIRE(w.connect(2, 1, true).ok());
    Random rng(5);
    double worst = 0.0;
    std::uint64_t worst_tick = 0;
    for (int t = 0; t < 10000; ++t) {
        const int phase = (t / 200) % 3;
        for (std::size_t i = 0; i < w.robot_count(); ++i) {
            const RobotView r = w.robot(i);
            double l, rt;
            if (phase == 0) {  // random driving
                l = rng.uniform(-0.15f, 0.15f);
                rt = rng.uniform(-0.15f, 0.15f);
            } else {  // everyone heads for one corner at full speed
                const double cx = phase == 1 ? 0.0 : p.arena_length, cy = phase == 1 ? 0.0 : p.arena_width;
                const double err = wrap_angle(std::atan2(cy - r.y, cx - r.x) - r.track_heading);
                l = 0.15 - 0.2 * err;
                rt = 0.15 + 0.2 * err;
            }
            drive(w, i, l, rt, rng.uniform(-1.0f, 1.0f));
        }
        w.step();
        const double o = w.max_overlap();
        if (o > worst) {
            worst = o;
            worst_tick = w.tick();
        }
    }
    INFO("worst overlap " << worst << " m at tick " << worst_tick);
    CHECK(worst <= 0.001);
    CHECK(w.robot(0).swarmbot_size == 3);
}

TEST_CASE("overlapping placements are separated by the next step", "[mock][collisions]") {
    World w = make_world(bare_params(3));
    REQUIRE(w.set_pose(0, 1.0, 1.0, 0.0, 0.0).ok());
    REQUIRE(w.set_pose(1, 1.05, 1.0, 0.0, 0.0).ok());
    REQUIRE(w.set_pose(2, 1.0, 1.0, 0.0, 0.0).ok());  // coincident
    CHECK(w.max_overlap() > 0.05);
    w.step();
    CHECK(w.max_overlap() <= 0.001);
}

TEST_CASE("a push is shared in inverse proportion to the bodies' masses", "[mock][collisions]") {
    const WorldParams p = bare_params(4);
    World w = make_world(p);
    const double r = p.sbot.radius;
    // A swarm-bot of two along x (robot 1 grips robot 0 from the left), and a lone robot 2
    // overlapping robot 0 by 3 cm from the right. Robot 3 stands far away.
    REQUIRE(w.set_pose(0, 1.0, 1.0, 0.0, 0.0).ok());
    REQUIRE(w.set_pose(1, 0.5, 1.0, 0.0, 0.0).ok());
    REQUIRE(w.connect(1, 0, true).ok());
    REQUIRE(w.set_pose(2, 1.0 + 2.0 * r - 0.03, 1.0, 0.0, 0.0).ok());
    REQUIRE(w.set_pose(3, 2.5, 1.8, 0.0, 0.0).ok());
    const double pair_x = w.robot(0).x, lone_x = w.robot(2).x, other_x = w.robot(1).x;
    w.step();
    CHECK(w.max_overlap() <= 0.001);
    // The lone robot takes two thirds of the 3 cm, the swarm-bot one third, as one rigid body.
    CHECK(w.robot(2).x - lone_x == Approx(0.02).margin(0.001));
    CHECK(pair_x - w.robot(0).x == Approx(0.01).margin(0.001));
    CHECK(other_x - w.robot(1).x == Approx(0.01).margin(0.001));
    // Two lone robots: half each.
    REQUIRE(w.release(1).ok());
    REQUIRE(w.set_pose(0, 1.0, 1.0, 0.0, 0.0).ok());
    REQUIRE(w.set_pose(1, 0.5, 1.0, 0.0, 0.0).ok());
    REQUIRE(w.set_pose(2, 1.0 + 2.0 * r - 0.03, 1.0, 0.0, 0.0).ok());
    w.step();
    CHECK(w.robot(2).x - (1.0 + 2.0 * r - 0.03) == Approx(0.015).margin(0.001));
    CHECK(1.0 - w.robot(0).x == Approx(0.015).margin(0.001));
}

}  // namespace mock_test_collisions

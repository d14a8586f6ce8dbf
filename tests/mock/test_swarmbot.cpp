// SPDX-License-Identifier: MIT
// Rigid swarm-bots: least-squares twist, turret/track rotation in a swarm-bot, exact rigidity.
#include <cmath>
#include <vector>

#include "support.hpp"

// One namespace per test file: helpers stay distinct in a unity build.
namespace mock_test_swarmbot {

using namespace mock_test;

namespace {
// What a swarm-bot member's tracks achieve of their command (parameters.hpp).
const double efficiency = WorldParams{}.sbot.connected_drive_efficiency;

// A line of `n` robots along +x, each gripping the one in front (robot 0 at the front).
World line(std::size_t n, double heading = 0.0, double drive_efficiency = efficiency) {
    WorldParams p = bare_params(n);
    p.sbot.connected_drive_efficiency = drive_efficiency;
    World w = make_world(p);
    REQUIRE(w.set_pose(0, 1.5, 1.0, heading, 0.0).ok());
    for (std::size_t i = 1; i < n; ++i) {
        REQUIRE(w.set_pose(i, 0.3 + 0.2 * static_cast<double>(i), 0.3, heading, 0.0).ok());
        REQUIRE(w.connect(i, i - 1, true).ok());
    }
    return w;
}
}  // namespace

TEST_CASE("members pulling the same way move the swarm-bot as one", "[mock][swarmbot]") {
    World w = line(3);
    const double x0 = w.robot(0).x;
    for (int t = 0; t < 10; ++t) {
        for (std::size_t i = 0; i < 3; ++i) drive(w, i, 0.1, 0.1);
        w.step();
    }
    for (std::size_t i = 0; i < 3; ++i) CHECK(w.robot(i).heading == Approx(0.0).margin(1e-12));
    CHECK(w.robot(0).x - x0 == Approx(0.1 * efficiency));
}

TEST_CASE("a swarm-bot member's tracks achieve connected_drive_efficiency of their command", "[mock][swarmbot]") {
    REQUIRE(efficiency < 1.0);
    for (const double e : {efficiency, 1.0, 0.5}) {
        World w = line(3, 0.0, e);
        // Robot 2 lets go of the pair 0-1 and drives beside it, alone: it achieves the whole
        // command, the pair's members only the share.
        REQUIRE(w.release(2).ok());
        REQUIRE(w.set_pose(2, 1.0, 1.6, 0.0, 0.0).ok());
        const double line_x0 = w.robot(0).x, lone_x0 = w.robot(2).x;
        for (int t = 0; t < 10; ++t) {
            for (std::size_t i = 0; i < 3; ++i) drive(w, i, 0.1, 0.1);
            w.step();
        }
        CHECK(w.robot(0).x - line_x0 == Approx(0.1 * e));
        CHECK(w.robot(2).x - lone_x0 == Approx(0.1));
        // The track sensors measure what the tracks achieve.
        CHECK(read(w, 0).left_track_speed == Approx(0.1 * e).epsilon(0.01));
        CHECK(read(w, 1).right_track_speed == Approx(0.1 * e).epsilon(0.01));
        CHECK(read(w, 2).left_track_speed == Approx(0.1).epsilon(0.01));
    }
}

TEST_CASE("the twist is the least-squares fit of the members' demands", "[mock][swarmbot]") {
    World w = line(2);
    // Robot 0 pulls forward, robot 1 does nothing: the pair moves at half speed (each member's
    // two track points ask for 0.1 or 0 along +x).
    drive(w, 0, 0.1, 0.1);
    drive(w, 1, 0.0, 0.0);
    const double x0 = w.robot(0).x;
    w.step();
    CHECK(w.robot(0).x - x0 == Approx(0.005 * efficiency));
    CHECK(w.robot(0).heading == Approx(0.0).margin(1e-12));
    // Opposite pulls along the line cancel.
    drive(w, 0, 0.1, 0.1);
    drive(w, 1, -0.1, -0.1);
    const double x1 = w.robot(0).x;
    w.step();
    CHECK(w.robot(0).x == Approx(x1).margin(1e-12));
    // Sideways pulls at the two ends turn the pair about its centre.
    REQUIRE(w.set_turret_angle(0, pi_d / 2.0).ok());
    REQUIRE(w.set_turret_angle(1, -pi_d / 2.0).ok());
    drive(w, 0, 0.05, 0.05);
    drive(w, 1, 0.05, 0.05);
    const double cx = 0.5 * (w.robot(0).x + w.robot(1).x), cy = 0.5 * (w.robot(0).y + w.robot(1).y);
    w.step();
    CHECK(w.robot(0).heading > 0.0);
    CHECK(0.5 * (w.robot(0).x + w.robot(1).x) == Approx(cx).margin(1e-9));
    CHECK(0.5 * (w.robot(0).y + w.robot(1).y) == Approx(cy).margin(1e-9));
}

TEST_CASE("in a swarm-bot, turret rotation turns the tracks and the turret stays", "[mock][swarmbot]") {
    World w = line(2);
    for (int t = 0; t < 5; ++t) {
        drive(w, 1, 0.0, 0.0, 0.4);
        w.step();
    }
    CHECK(w.robot(1).track_angle == Approx(0.2));
    CHECK(w.robot(1).heading == Approx(0.0).margin(1e-12));
    CHECK(read(w, 1).turret_angle == Approx(0.2f));
}

TEST_CASE("1,000 ticks of arbitrary commands keep every pairwise distance to 1e-6 m", "[mock][swarmbot]") {
    WorldParams p = bare_params(5);
    p.arena_length = 6.0;
    p.arena_width = 6.0;
    p.light = {5.9, 3.0};
    World w = make_world(p);
    // A T-shaped swarm-bot of 5 near the arena centre.
    REQUIRE(w.set_pose(0, 3.0, 3.0, 0.0, 0.0).ok());
    REQUIRE(w.set_pose(1, 1.0, 1.0, 0.0, 0.0).ok());
    REQUIRE(w.connect(1, 0, true).ok());
    REQUIRE(w.set_pose(2, 1.0, 2.0, 0.0, 0.0).ok());
    REQUIRE(w.connect(2, 1, true).ok());
    REQUIRE(w.set_pose(3, 4.0, 1.0, pi_d / 2.0, 0.0).ok());
    REQUIRE(w.connect(3, 1, true).ok());  // from below, 90 deg to the line
    REQUIRE(w.set_pose(4, 4.0, 5.0, -pi_d / 2.0, 0.0).ok());
    REQUIRE(w.connect(4, 1, true).ok());  // from above
    REQUIRE(w.robot(0).swarmbot_size == 5);
    std::vector<double> d0;
    for (std::size_t i = 0; i < 5; ++i)
        for (std::size_t j = i + 1; j < 5; ++j) d0.push_back(dist(w.robot(i), w.robot(j)));
    Random rng(99);
    for (int t = 0; t < 1000; ++t) {
        for (std::size_t i = 0; i < 5; ++i)
            drive(w, i, rng.uniform(-0.2f, 0.2f), rng.uniform(-0.2f, 0.2f), rng.uniform(-2.0f, 2.0f));
        w.step();
    }
    std::size_t k = 0;
    double worst = 0.0;
    for (std::size_t i = 0; i < 5; ++i)
        for (std::size_t j = i + 1; j < 5; ++j) worst = std::max(worst, std::abs(dist(w.robot(i), w.robot(j)) - d0[k++]));
    CHECK(worst < 1e-6);
    CHECK(w.robot(0).swarmbot_size == 5);
}

}  // namespace mock_test_swarmbot

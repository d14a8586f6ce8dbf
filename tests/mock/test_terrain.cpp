// SPDX-License-Identifier: MIT
// Terrain: the Hill primitive's profile, inclination and slope direction.
#include <cmath>

#include "support.hpp"

// One namespace per test file: helpers stay distinct in a unity build.
namespace mock_test_terrain {

using namespace mock_test;

namespace {
WorldParams hill_params(double slope, double angle) {
    WorldParams p = bare_params(0);
    p.hill.slope_deg = slope;
    p.hill.angle_deg = angle;
    p.hill.height = 0.09;
    p.hill.plateau_width = 0.2;
    p.hill.position = 1.2;  // centre at x = 0.35 + 1.2 = 1.55 on the default axis (+x)
    return p;
}
}  // namespace

TEST_CASE("slope 0 is flat ground everywhere", "[mock][terrain]") {
    World w = make_world(hill_params(0.0, 0.0));
    for (double x = 0.1; x < 3.0; x += 0.1) {
        CHECK(w.height(x, 1.0) == 0.0);
        CHECK(w.inclination(x, 1.0) == 0.0);
    }
}

TEST_CASE("a hill met straight on: plateau, slopes, foot", "[mock][terrain]") {
    World w = make_world(hill_params(30.0, 0.0));
    const double c = 1.55, run = 0.09 / std::tan(deg_to_rad(30.0));
    CHECK(w.height(c, 0.5) == Approx(0.09));
    CHECK(w.height(c + 0.099, 1.7) == Approx(0.09));
    CHECK(w.inclination(c, 1.0) == 0.0);
    // Rising side (towards the start): uphill is +x.
    const double up_x = c - 0.1 - 0.5 * run;
    CHECK(w.height(up_x, 1.0) == Approx(0.045));
    CHECK(w.inclination(up_x, 1.0) == Approx(deg_to_rad(30.0)));
    CHECK(w.slope_direction(up_x, 1.0) == Approx(0.0).margin(1e-12));
    // Falling side: uphill is -x.
    const double down_x = c + 0.1 + 0.5 * run;
    CHECK(w.inclination(down_x, 0.3) == Approx(deg_to_rad(30.0)));
    CHECK(std::abs(w.slope_direction(down_x, 0.3)) == Approx(pi_d));
    // Beyond the foot: flat.
    CHECK(w.height(c - 0.1 - run - 0.01, 1.0) == 0.0);
    CHECK(w.height(c + 0.1 + run + 0.01, 1.0) == 0.0);
    // The ridge runs across the whole arena (independent of y).
    CHECK(w.height(up_x, 0.01) == Approx(w.height(up_x, 1.99)));
}

TEST_CASE("hill_angle rotates the ridge about its centre on the axis", "[mock][terrain]") {
    World w90 = make_world(hill_params(20.0, 90.0));
    // Ridge parallel to the axis (y = 1.0): height varies with y, not with x.
    CHECK(w90.height(0.5, 1.0) == Approx(0.09));
    CHECK(w90.height(2.5, 1.0) == Approx(0.09));
    CHECK(w90.height(1.0, 1.0 + 0.1 + 0.05) == Approx(0.09 - 0.05 * std::tan(deg_to_rad(20.0))));
    CHECK(w90.slope_direction(1.0, 1.2) == Approx(-0.5 * pi_d));  // uphill towards the ridge line

    World w45 = make_world(hill_params(20.0, 45.0));
    // Uphill on the near side is along the rotated normal (45 deg).
    const double s = 0.15;  // along the normal from the centre, on the slope (beyond the plateau)
    const double x = 1.55 - s * std::cos(deg_to_rad(45.0)), y = 1.0 - s * std::sin(deg_to_rad(45.0));
    CHECK(w45.inclination(x, y) == Approx(deg_to_rad(20.0)));
    CHECK(w45.slope_direction(x, y) == Approx(deg_to_rad(45.0)));
}

TEST_CASE("footprint gradient averages the ground under a body", "[mock][terrain]") {
    World w = make_world(hill_params(30.0, 0.0));
    const Terrain& t = w.terrain();
    const double foot = 1.55 - 0.1 - 0.09 / std::tan(deg_to_rad(30.0));
    // Centred on the foot line: half of the support is on the slope.
    CHECK(t.footprint_gradient({foot, 1.0}, 0.058).x == Approx(0.5 * std::tan(deg_to_rad(30.0))));
    CHECK(t.footprint_gradient({foot - 0.06, 1.0}, 0.058).x == 0.0);
}

}  // namespace mock_test_terrain

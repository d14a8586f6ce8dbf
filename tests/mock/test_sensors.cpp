// SPDX-License-Identifier: MIT
// Sensor models: proximity, camera, accelerometer, light bearing.
#include <cmath>

#include "support.hpp"

// One namespace per test file: helpers stay distinct in a unity build.
namespace mock_test_sensors {

using namespace mock_test;

namespace {
World two_robots(double dx, double dy, double heading0 = 0.0) {
    World w = make_world(bare_params(2));
    REQUIRE(w.set_pose(0, 1.5, 1.0, heading0, 0.0).ok());
    REQUIRE(w.set_pose(1, 1.5 + dx, 1.0 + dy, 0.0, 0.0).ok());
    return w;
}
void light_all(World& w, std::size_t i, Colour c) {
    ActuatorCommands cmd;
    cmd.leds.fill(c);
    REQUIRE(w.hal(i).write(cmd).ok());
}
}  // namespace

TEST_CASE("proximity: a robot straight ahead reads through the calibration curve", "[mock][proximity]") {
    for (double gap : {0.004, 0.01, 0.03, 0.05, 0.1, 0.15}) {
        World w = two_robots(0.116 + gap, 0.0);
        const auto d = proximity_distances(w.state(), 0);
        CHECK(d[0] == Approx(gap).margin(1e-6));
        const SensorSnapshot s = read(w, 0);
        CHECK(s.proximity[0] == proximity_raw_from_distance(static_cast<float>(gap)));
        CHECK(proximity_normalised(s.proximity[0]) == Approx(s.proximity[0] / 8191.0f));
        // The sensors facing away see nothing (the arena walls are > 20 cm away).
        CHECK(s.proximity[7] == 0);
        CHECK(s.proximity[8] == 0);
    }
}

TEST_CASE("proximity: sensor i looks at i * 24 deg counter-clockwise from the gripper", "[mock][proximity]") {
    for (std::size_t k = 0; k < proximity_sensor_count; ++k) {
        const double a = static_cast<double>(k) * deg_to_rad(24.0) + 0.4;  // turret heading 0.4
        World w = make_world(bare_params(2));
        REQUIRE(w.set_pose(0, 1.5, 1.0, 0.4, 0.0).ok());
        REQUIRE(w.set_pose(1, 1.5 + 0.15 * std::cos(a), 1.0 + 0.15 * std::sin(a), 0.0, 0.0).ok());
        const auto d = proximity_distances(w.state(), 0);
        CHECK(d[k] == Approx(0.15 - 0.116).margin(1e-6));
        std::size_t nearest = 0;
        for (std::size_t j = 1; j < proximity_sensor_count; ++j)
            if (d[j] < d[nearest]) nearest = j;
        CHECK(nearest == k);
    }
}

TEST_CASE("proximity: walls are seen within the cone, nothing reads 0", "[mock][proximity]") {
    World w = make_world(bare_params(1));
    REQUIRE(w.set_pose(0, 0.158, 1.0, pi_d, 0.0).ok());  // facing the x = 0 wall
    auto d = proximity_distances(w.state(), 0);
    CHECK(d[0] == Approx(0.1).margin(1e-9));
    // Sensor 1 sits 24 deg round the ring and looks 24 deg off the wall normal; its cone edge
    // (12 deg off the normal) is nearest.
    CHECK(d[1] == Approx((0.158 - 0.058 * std::cos(deg_to_rad(24.0))) / std::cos(deg_to_rad(12.0))).margin(1e-6));
    REQUIRE(w.set_pose(0, 1.5, 1.0, 0.0, 0.0).ok());
    for (std::uint16_t raw : read(w, 0).proximity) CHECK(raw == 0);
}

TEST_CASE("proximity noise is off by default and seeded when on", "[mock][proximity][faults]") {
    WorldParams p = bare_params(2);
    p.faults.proximity_noise = 0.2;
    World a = make_world(p), b = make_world(p);
    for (World* w : {&a, &b}) {
        REQUIRE(w->set_pose(0, 1.5, 1.0, 0.0, 0.0).ok());
        REQUIRE(w->set_pose(1, 1.5 + 0.14, 1.0, 0.0, 0.0).ok());
    }
    const std::uint16_t exact = proximity_raw_from_distance(0.024f);
    bool varied = false;
    for (int t = 0; t < 20; ++t) {
        const auto sa = read(a, 0), sb = read(b, 0);
        CHECK(sa.proximity[0] == sb.proximity[0]);
        varied |= sa.proximity[0] != exact;
    }
    CHECK(varied);
}

TEST_CASE("camera: lit LEDs within 0.5 m become blobs with bearing and distance", "[mock][camera]") {
    World w = two_robots(0.3, 0.0, 0.5);  // observer turret heading 0.5 rad
    ActuatorCommands cmd;
    cmd.leds[4] = Colour::red;    // the group at 180 deg on robot 1 (heading 0): faces the observer
    cmd.leds[0] = Colour::green;  // far side
    REQUIRE(w.hal(1).write(cmd).ok());
    const SensorSnapshot s = read(w, 0);
    REQUIRE(s.camera.count == 2);
    CHECK(s.camera.blobs[0].colour == Colour::red);
    CHECK(s.camera.blobs[0].distance == Approx(0.3 - 0.058));
    CHECK(s.camera.blobs[0].bearing == Approx(-0.5).margin(1e-4));
    CHECK(s.camera.blobs[1].colour == Colour::green);
    CHECK(s.camera.blobs[1].distance == Approx(0.3 + 0.058));
    CHECK(s.camera.complete);
    CHECK(s.camera.light_visible);
    for (float age : s.age) CHECK(age == 0.0f);
    // Unlit robots, and the observer's own LEDs, are not seen.
    CHECK(read(w, 1).camera.count == 0);
}

TEST_CASE("camera: range is 0.5 m from the observer's centre to the LED", "[mock][camera]") {
    World w = two_robots(0.5 + 0.058 - 0.001, 0.0);
    light_all(w, 1, Colour::blue);
    SensorSnapshot s = read(w, 0);
    REQUIRE(s.camera.count == 1);  // only the group facing the observer is within 0.5 m
    CHECK(s.camera.blobs[0].distance <= 0.5f);
    REQUIRE(w.set_pose(1, 1.5 + 0.5 + 0.058 + 0.001, 1.0, 0.0, 0.0).ok());
    CHECK(read(w, 0).camera.count == 0);
}

TEST_CASE("camera: a robot in between hides the LEDs behind it", "[mock][camera]") {
    World w = make_world(bare_params(3));
    REQUIRE(w.set_pose(0, 1.0, 1.0, 0.0, 0.0).ok());
    REQUIRE(w.set_pose(1, 1.4, 1.0, 0.0, 0.0).ok());  // target
    REQUIRE(w.set_pose(2, 1.2, 1.0, 0.0, 0.0).ok());  // occluder, unlit
    ActuatorCommands cmd;
    cmd.leds[4] = Colour::red;
    REQUIRE(w.hal(1).write(cmd).ok());
    CHECK(read(w, 0).camera.count == 0);
    REQUIRE(w.set_pose(2, 1.2, 1.2, 0.0, 0.0).ok());  // out of the line of sight
    CHECK(read(w, 0).camera.count == 1);
}

TEST_CASE("camera: blobs are capped at max_blobs, nearest first", "[mock][camera]") {
    World w = make_world(bare_params(6));
    REQUIRE(w.set_pose(0, 1.5, 1.0, 0.0, 0.0).ok());
    const double ring[5][2] = {{0.2, 0.0}, {0.0, 0.25}, {-0.3, 0.0}, {0.0, -0.35}, {0.28, 0.28}};
    for (std::size_t j = 1; j < 6; ++j) {
        REQUIRE(w.set_pose(j, 1.5 + ring[j - 1][0], 1.0 + ring[j - 1][1], 0.3 * static_cast<double>(j), 0.0).ok());
        light_all(w, j, Colour::green);
    }
    const SensorSnapshot s = read(w, 0);
    CHECK(s.camera.count == max_blobs);
    for (std::size_t k = 1; k < s.camera.count; ++k) CHECK(s.camera.blobs[k - 1].distance <= s.camera.blobs[k].distance);
    for (std::size_t k = 0; k < s.camera.count; ++k) {
        CHECK(s.camera.blobs[k].bearing >= -pi);
        CHECK(s.camera.blobs[k].bearing < pi);
    }
}

TEST_CASE("camera: the light's bearing is in the turret frame", "[mock][camera]") {
    WorldParams p = bare_params(1);
    World w = make_world(p);
    REQUIRE(w.set_pose(0, 1.0, 1.0, 0.0, 0.0).ok());
    CHECK(read(w, 0).camera.light_bearing == Approx(0.0f).margin(1e-5));
    REQUIRE(w.set_pose(0, 1.0, 1.0, pi_d / 2.0, 0.0).ok());
    CHECK(read(w, 0).camera.light_bearing == Approx(-pi / 2.0f).margin(1e-5));
    REQUIRE(w.set_pose(0, 1.0, 0.5, pi_d, 0.0).ok());
    const double expect = wrap_angle(std::atan2(0.5, 1.9) - pi_d);
    CHECK(read(w, 0).camera.light_bearing == Approx(expect).margin(1e-4));
}

TEST_CASE("camera misses are seeded and drop blobs", "[mock][camera][faults]") {
    WorldParams p = bare_params(2);
    p.faults.camera_miss_probability = 0.5;
    World w = make_world(p);
    REQUIRE(w.set_pose(0, 1.0, 1.0, 0.0, 0.0).ok());
    REQUIRE(w.set_pose(1, 1.2, 1.0, 0.0, 0.0).ok());
    light_all(w, 1, Colour::red);
    int total = 0;
    for (int t = 0; t < 50; ++t) total += read(w, 0).camera.count;
    CHECK(total > 50);    // 8 visible per read without misses: about 200 expected
    CHECK(total < 350);
}

TEST_CASE("accelerometer: (0, 0, g) on flat ground", "[mock][accelerometer]") {
    World w = make_world(bare_params(1));
    const SensorSnapshot s = read(w, 0);
    CHECK(s.accelerometer.x() == Approx(0.0f).margin(1e-6));
    CHECK(s.accelerometer.y() == Approx(0.0f).margin(1e-6));
    CHECK(s.accelerometer.z() == Approx(9.81f));
}

TEST_CASE("accelerometer: inclination and the uphill direction are recoverable", "[mock][accelerometer]") {
    WorldParams p = bare_params(1);
    p.hill.slope_deg = 12.0;
    p.hill.height = 0.3;
    World w = make_world(p);
    const double x = p.start_zone.centre.x + p.hill.position - 0.1 - 0.6;  // on the rising slope: uphill +x
    const double t = std::tan(deg_to_rad(12.0));
    for (double heading : {0.0, 0.7, pi_d / 2.0, 2.5, pi_d - 1e-9, -2.0, -pi_d / 2.0, -0.4}) {
        REQUIRE(w.set_pose(0, x, 1.0, heading, 0.0).ok());
        const Eigen::Vector3f a = read(w, 0).accelerometer;
        const double incl = std::atan2(std::hypot(a.x(), a.y()), a.z());
        const double uphill = std::atan2(a.y(), a.x());  // in the turret frame
        CHECK(incl == Approx(deg_to_rad(12.0)).margin(1e-5));
        CHECK(a.norm() == Approx(9.81f));
        CHECK(std::abs(wrap_angle(uphill + heading)) < 0.02);  // uphill azimuth is 0
        // Pitch (gripper up) from the grade along the heading.
        CHECK(std::asin(a.x() / 9.81) == Approx(std::atan(t * std::cos(heading))).margin(1e-5));
    }
    // Facing along or across the slope the bearing is exact.
    const double exact[4][2] = {{0.0, 0.0}, {pi_d / 2.0, -pi_d / 2.0}, {-pi_d / 2.0, pi_d / 2.0}, {pi_d - 1e-9, pi_d}};
    for (const auto& e : exact) {
        REQUIRE(w.set_pose(0, x, 1.0, e[0], 0.0).ok());
        const Eigen::Vector3f a = read(w, 0).accelerometer;
        CHECK(std::abs(wrap_angle(std::atan2(a.y(), a.x()) - e[1])) < 1e-5);
    }
}

TEST_CASE("accelerometer noise tilts the reading, seeded", "[mock][accelerometer][faults]") {
    WorldParams p = bare_params(1);
    p.faults.accelerometer_noise_deg = 2.0;
    World a = make_world(p), b = make_world(p);
    double spread = 0.0;
    for (int t = 0; t < 20; ++t) {
        const Eigen::Vector3f ra = read(a, 0).accelerometer, rb = read(b, 0).accelerometer;
        CHECK(ra == rb);
        spread += std::abs(ra.x()) + std::abs(ra.y());
    }
    CHECK(spread > 0.01);
}

}  // namespace mock_test_sensors

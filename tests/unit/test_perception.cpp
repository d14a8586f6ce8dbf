// SPDX-License-Identifier: MIT
// perceive(): SensorSnapshot -> Percepts.
#include <catch2/catch.hpp>

#include <cmath>

#include "swarmbot/accelerometer_noise.hpp"
#include "swarmbot/perception.hpp"
#include "swarmbot/random.hpp"

// One namespace per test file: helpers stay distinct in a unity build.
namespace unit_test_perception {

using namespace swarmbot;

namespace {
void blob(SensorSnapshot& s, Colour c, float bearing_deg, float distance) {
    s.camera.blobs[s.camera.count++] = Blob{c, deg_to_rad(bearing_deg), distance};
}
}  // namespace

TEST_CASE("perception: closest object per colour, close within 8 cm, front-left and front-right sectors") {
    SensorSnapshot s;
    blob(s, Colour::red, 30, 0.30f);
    blob(s, Colour::red, -40, 0.075f);
    blob(s, Colour::green, 120, 0.2f);
    blob(s, Colour::green, 170, 0.09f);
    const Parameters prm;
    const Percepts p = perceive(s, prm);
    CHECK(p.red.seen);
    CHECK(p.red.distance == Approx(0.075f));
    CHECK(p.red.bearing == Approx(deg_to_rad(-40)));
    CHECK(p.red.close);
    CHECK(p.red.front_left);
    CHECK(p.red.front_right);
    CHECK(p.red.front_left_closeness == Approx(1.0f - 0.30f / 0.5f));
    CHECK(p.green.seen);
    CHECK_FALSE(p.green.close);  // 9 cm
    CHECK(p.green.far());
    CHECK_FALSE(p.green.front_left);  // 120 deg is beyond the front sector
    CHECK_FALSE(p.blue.seen);
    CHECK(p.front_colour == Colour::red);  // the 30 deg one: -40 deg is beyond the 35 deg grasp sector
    CHECK(p.front_distance == Approx(0.30f));
}

TEST_CASE("perception: the gripped neighbour's LEDs, the nearest LED in front, neighbour bearing") {
    SensorSnapshot s;
    blob(s, Colour::green, 20, 0.07f);
    blob(s, Colour::red, -20, 0.07f);
    blob(s, Colour::blue, 10, 0.4f);  // far: not the gripped one's
    const Percepts p = perceive(s, Parameters{});
    CHECK(p.green.gripped_left);
    CHECK_FALSE(p.green.gripped_right);
    CHECK(p.red.gripped_right);
    CHECK_FALSE(p.blue.gripped_seen);
    CHECK(p.front_colour != Colour::blue);
    CHECK(p.front_distance == Approx(0.07f));
    CHECK(p.neighbours_seen);
    CHECK(p.neighbour_bearing == Approx(0.0f).margin(1e-5));  // centroid of the two near LEDs
}

TEST_CASE("perception: inclination and uphill bearing from the accelerometer, danger of toppling") {
    const Parameters prm;
    SensorSnapshot s;
    const float g = 9.81f;
    for (float deg : {0.0f, 5.0f, 10.0f, 20.0f}) {
        for (float bearing_deg : {0.0f, 90.0f, -135.0f}) {
            const float inc = deg_to_rad(deg), b = deg_to_rad(bearing_deg);
            s.accelerometer = {g * std::sin(inc) * std::cos(b), g * std::sin(inc) * std::sin(b), g * std::cos(inc)};
            const Percepts p = perceive(s, prm);
            CHECK(p.inclination == Approx(inc).margin(1e-4));
            if (deg > 0) CHECK(wrap_angle(p.uphill_bearing - b) == Approx(0.0f).margin(1e-4));
            CHECK(p.topple_danger == (inc > prm.topple_danger_inclination));
            CHECK(p.hill_detected == (inc > prm.hill_detection_inclination));
        }
    }
    s.accelerometer = {std::nanf(""), 0.0f, 9.81f};
    CHECK(perceive(s, prm).inclination == 0.0f);  // a broken reading is not a hill
}

TEST_CASE("perception: obstacles from the proximity sensors, their direction and the path ahead") {
    const Parameters prm;
    SensorSnapshot s;
    CHECK_FALSE(perceive(s, prm).obstacle);
    s.proximity[4] = 900;  // 96 deg, left
    s.proximity[5] = 300;  // 120 deg
    const Percepts p = perceive(s, prm);
    CHECK(p.obstacle);
    CHECK(p.obstacle_bearing > deg_to_rad(96.0f));
    CHECK(p.obstacle_bearing < deg_to_rad(120.0f));
    CHECK(p.obstacle_towards(deg_to_rad(100.0f), prm.path_half_width));
    CHECK_FALSE(p.obstacle_towards(0.0f, prm.path_half_width));
    CHECK(p.proximity[4] == Approx(900.0f / 8191.0f));
    s = SensorSnapshot{};
    s.proximity[0] = static_cast<std::uint16_t>(prm.obstacle_threshold_raw);  // at the threshold: not over it
    CHECK_FALSE(perceive(s, prm).obstacle);
}

TEST_CASE("perception: malformed blobs are ignored, counts are capped") {
    SensorSnapshot s;
    blob(s, Colour::red, 0, std::nanf(""));
    blob(s, Colour::green, 0, -1.0f);
    s.camera.count = 200;  // corrupt count
    const Percepts p = perceive(s, Parameters{});
    CHECK_FALSE(p.red.seen);
    CHECK_FALSE(p.green.seen);
}

TEST_CASE("perception: a red LED on our ring is an s-bot gripping us, unless it is on the ring we hold") {
    Parameters prm;
    {
        SensorSnapshot s{};
        blob(s, Colour::red, 120, 0.07f);  // beside us, touching
        CHECK(perceive(s, prm).red_attached());
    }
    {
        SensorSnapshot s{};
        blob(s, Colour::red, 120, 0.12f);  // a ring further away: not touching
        CHECK_FALSE(perceive(s, prm).red_attached());
    }
    {
        SensorSnapshot s{};
        s.gripper.connected = true;
        blob(s, Colour::red, 30, 0.07f);  // the held s-bot's own LED
        CHECK_FALSE(perceive(s, prm).red_attached());
        s.gripper.connected = false;  // not gripping: the same LED is someone touching us
        CHECK(perceive(s, prm).red_attached());
    }
    {
        SensorSnapshot s{};
        blob(s, Colour::green, 120, 0.07f);  // green: an s-bot still assembling, not a grip
        CHECK_FALSE(perceive(s, prm).red_attached());
    }
}

TEST_CASE("perception: attached red LEDs are listed once per touching ring, nearest first") {
    Parameters prm;
    SensorSnapshot s{};
    blob(s, Colour::red, 100, 0.062f);   // one gripper's LED
    blob(s, Colour::red, -80, 0.064f);   // another's, 180 deg round
    blob(s, Colour::red, 120, 0.070f);   // 20 deg from the first: the same ring
    blob(s, Colour::red, 10, 0.20f);     // too far to touch
    const Percepts p = perceive(s, prm);
    REQUIRE(p.attached_count == 2);
    CHECK(p.attached_bearings[0] == Approx(deg_to_rad(100.0f)).margin(1e-3));
    CHECK(p.attached_bearings[1] == Approx(deg_to_rad(-80.0f)).margin(1e-3));
}

TEST_CASE("perception: the held ring's colour is its nearest lit LED in front, while gripping") {
    Parameters prm;
    SensorSnapshot s{};
    blob(s, Colour::green, 5, 0.066f);  // facing LED
    blob(s, Colour::blue, 35, 0.085f);
    CHECK(perceive(s, prm).held_ring_colour == Colour::off);  // not gripping
    s.gripper.connected = true;
    CHECK(perceive(s, prm).held_ring_colour == Colour::green);
    SensorSnapshot far{};
    far.gripper.connected = true;
    blob(far, Colour::green, 5, 0.13f);  // beyond a touching ring's LEDs
    blob(far, Colour::red, 80, 0.07f);   // beside, not in front
    CHECK(perceive(far, prm).held_ring_colour == Colour::off);
}

TEST_CASE("perception: one red LED where the held s-bot is, on the left, is another s-bot gripping it beside us") {
    Parameters prm;
    SensorSnapshot s{};
    s.gripper.connected = true;
    blob(s, Colour::red, 25, 0.14f);
    CHECK(perceive(s, prm).gripped_ring_shared_left);
    SensorSnapshot right = s;
    right.camera.blobs[0].bearing = deg_to_rad(-25.0f);
    CHECK_FALSE(perceive(right, prm).gripped_ring_shared_left);
    SensorSnapshot lit = s;  // the held s-bot still lit: several red LEDs there, no signal
    blob(lit, Colour::red, -10, 0.07f);
    CHECK_FALSE(perceive(lit, prm).gripped_ring_shared_left);
    SensorSnapshot free = s;
    free.gripper.connected = false;
    CHECK_FALSE(perceive(free, prm).gripped_ring_shared_left);
    // That gripper's rear invitation LEDs lie further round (measured in the mock, two s-bots
    // holding one seed 55 deg apart): they do not hide its signal.
    SensorSnapshot beside{};
    beside.gripper.connected = true;
    blob(beside, Colour::red, 20, 0.09f);
    blob(beside, Colour::red, 65, 0.159f);
    blob(beside, Colour::red, 77, 0.125f);
    CHECK(perceive(beside, prm).gripped_ring_shared_left);
}

TEST_CASE("accelerometer noise: the estimate follows the readings' scatter and raises the hill threshold") {
    Parameters prm;
    auto reading = [](float x_rad, float y_rad) {  // a tilt of (x, y) rad about the turret axes
        Percepts p;
        p.inclination = std::hypot(x_rad, y_rad);
        p.uphill_bearing = std::atan2(y_rad, x_rad);
        return p;
    };
    SECTION("no noise on flat ground: the nominal threshold") {
        AccelerometerNoise n;
        for (int t = 0; t < 500; ++t) n.observe(reading(0.0f, 0.0f), prm);
        CHECK(n.sigma() == 0.0f);
        CHECK(n.hill_threshold(prm) == prm.hill_detection_inclination);
    }
    SECTION("5 deg of noise per axis: estimated within 20%, threshold 2.5 deviations") {
        AccelerometerNoise n;
        Random rng(7);
        const float sigma = deg_to_rad(5.0f);
        for (int t = 0; t < 2000; ++t) n.observe(reading(sigma * rng.normal(), sigma * rng.normal()), prm);
        CHECK(n.sigma() == Approx(sigma).epsilon(0.2));
        CHECK(n.hill_threshold(prm) == Approx(prm.hill_noise_multiple * n.sigma()));
        CHECK(n.hill_threshold(prm) > deg_to_rad(10.0f));
    }
    SECTION("2 deg of noise leaves the nominal 6 deg") {
        AccelerometerNoise n;
        Random rng(8);
        const float sigma = deg_to_rad(2.0f);
        for (int t = 0; t < 2000; ++t) n.observe(reading(sigma * rng.normal(), sigma * rng.normal()), prm);
        CHECK(n.hill_threshold(prm) == prm.hill_detection_inclination);
    }
    SECTION("driving onto a 30 deg slope and turning on it is not noise") {
        AccelerometerNoise n;
        for (int t = 0; t < 200; ++t) n.observe(reading(0.0f, 0.0f), prm);
        for (int t = 0; t <= 10; ++t) n.observe(reading(deg_to_rad(3.0f * static_cast<float>(t)), 0.0f), prm);
        for (int t = 0; t < 100; ++t) {
            const float b = 0.1f * static_cast<float>(t);  // turning at 1 rad/s
            n.observe(reading(deg_to_rad(30.0f) * std::cos(b), deg_to_rad(30.0f) * std::sin(b)), prm);
        }
        CHECK(n.sigma() < deg_to_rad(2.0f));
        CHECK(n.hill_threshold(prm) == prm.hill_detection_inclination);
    }
    SECTION("non-finite readings are skipped") {
        AccelerometerNoise n;
        n.observe(reading(std::nanf(""), 0.0f), prm);
        CHECK(n.tilt_count == 0);
        CHECK(n.sigma() == 0.0f);
    }
}

TEST_CASE("accelerometer noise: a lone s-bot's danger test reads the mean of the last readings under noise") {
    Parameters prm;
    // A tilt of (x, y) rad about the turret axes, as perceive() digests it.
    auto reading = [&prm](float x_rad, float y_rad) {
        Percepts p;
        p.inclination = std::hypot(x_rad, y_rad);
        p.uphill_bearing = std::atan2(y_rad, x_rad);
        p.topple_danger = p.inclination > prm.topple_danger_inclination;
        p.hill_detected = p.inclination > prm.hill_detection_inclination;
        return p;
    };
    const float sigma = deg_to_rad(5.0f);
    SECTION("nothing observed (strategies that do not estimate the noise): the percept decides") {
        const AccelerometerNoise n;
        CHECK(n.topple_risk(reading(deg_to_rad(12.0f), 0.0f), prm) == ToppleRisk::danger);
        CHECK(n.topple_risk(reading(deg_to_rad(10.0f), 0.0f), prm) == ToppleRisk::clear);
        CHECK(n.on_slope(reading(deg_to_rad(7.0f), 0.0f), prm));
        CHECK(n.uphill_bearing(reading(0.0f, deg_to_rad(12.0f)), prm) == Approx(pi / 2));
    }
    SECTION("no noise: one reading, as before") {
        AccelerometerNoise n;
        for (int t = 0; t < 200; ++t) n.observe(reading(0.0f, 0.0f), prm);
        const Percepts steep = reading(deg_to_rad(11.5f), 0.0f);
        n.observe(steep, prm);
        CHECK(n.danger_readings(prm) == 1);
        CHECK(n.topple_risk(steep, prm) == ToppleRisk::danger);
        const Percepts gentle = reading(deg_to_rad(10.5f), 0.0f);
        n.observe(gentle, prm);
        CHECK(n.topple_risk(gentle, prm) == ToppleRisk::clear);
        CHECK(n.on_slope(gentle, prm));
    }
    SECTION("the first reading alone, beyond the threshold, is uncertain: no step yet tells noise from tilt") {
        AccelerometerNoise n;
        const Percepts p = reading(deg_to_rad(12.0f), 0.0f);
        n.observe(p, prm);
        CHECK(n.topple_risk(p, prm) == ToppleRisk::uncertain);
    }
    SECTION("5 deg of noise on flat ground: single readings pass 11 deg on about 9% of ticks, the mean almost never") {
        AccelerometerNoise n;
        Random rng(11);
        int single = 0, danger = 0, uncertain = 0, slope_single = 0, slope_mean = 0;
        const int ticks = 4000;
        for (int t = 0; t < ticks; ++t) {
            const Percepts p = reading(sigma * rng.normal(), sigma * rng.normal());
            n.observe(p, prm);
            if (t < 100) continue;  // let the estimate settle
            single += p.topple_danger ? 1 : 0;
            const ToppleRisk r = n.topple_risk(p, prm);
            danger += r == ToppleRisk::danger ? 1 : 0;
            uncertain += r == ToppleRisk::uncertain ? 1 : 0;
            slope_single += p.hill_detected ? 1 : 0;
            slope_mean += n.on_slope(p, prm) ? 1 : 0;
        }
        CHECK(n.danger_readings(prm) == AccelerometerNoise::tilt_capacity);
        CHECK(single > 200);     // about 8.9% of 3,900
        CHECK(danger <= 4);      // exp(-4.4^2 / 2), about 6e-5 a tick
        CHECK(uncertain < 400);  // about 5.6%
        CHECK(slope_single > 1500);  // about 49%
        CHECK(slope_mean < 400);     // about 4.4%
    }
    SECTION("5 deg of noise at 13 deg of tilt: danger on most ticks, clear on almost none") {
        AccelerometerNoise n;
        Random rng(12);
        for (int t = 0; t < 200; ++t) n.observe(reading(sigma * rng.normal(), sigma * rng.normal()), prm);
        int danger = 0, clear = 0;
        const int ticks = 1000;
        for (int t = 0; t < ticks; ++t) {
            const Percepts p = reading(deg_to_rad(13.0f) + sigma * rng.normal(), sigma * rng.normal());
            n.observe(p, prm);
            const ToppleRisk r = n.topple_risk(p, prm);
            danger += r == ToppleRisk::danger ? 1 : 0;
            clear += r == ToppleRisk::clear ? 1 : 0;
        }
        CHECK(danger > 650);  // the mean passes 11 deg with probability about 0.79
        CHECK(clear < 20);    // and stays below 6 deg with about 0.003
    }
    SECTION("in between, the mean is uncertain; its bearing is the backing-off direction") {
        AccelerometerNoise n;
        // sigma = 5 deg exactly: every step is 10 deg
        for (int t = 0; t < 500; ++t) n.observe(reading(t % 2 == 0 ? sigma : -sigma, 0.0f), prm);
        CHECK(n.sigma() == Approx(sigma).epsilon(0.01));
        Percepts p;
        for (int t = 0; t < 4; ++t) {
            // mean 9 deg towards +y; the last reading alone is danger
            p = reading(0.0f, deg_to_rad(t == 3 ? 12.0f : 8.0f));
            n.observe(p, prm);
        }
        CHECK(p.topple_danger);
        CHECK(n.topple_risk(p, prm) == ToppleRisk::uncertain);
        CHECK(n.uphill_bearing(p, prm) == Approx(pi / 2));
    }
    SECTION("a young estimate is not trusted") {
        AccelerometerNoise n;
        n.observe(reading(deg_to_rad(2.0f), 0.0f), prm);
        n.observe(reading(-deg_to_rad(2.0f), 0.0f), prm);  // one step: 2 deg of noise, taken at face value
        CHECK(n.sigma() == Approx(deg_to_rad(2.0f)).epsilon(0.01));
        CHECK(n.sigma_upper() > 10.0f * n.sigma());
        CHECK(n.danger_readings(prm) == 2);  // all it holds
        Random rng(13);
        for (int t = 0; t < 2000; ++t) n.observe(reading(sigma * rng.normal(), sigma * rng.normal()), prm);
        CHECK(n.effective_steps() == Approx(2.0f / prm.noise_estimate_rate - 1.0f).epsilon(0.02));
        CHECK(n.sigma_upper() < 1.5f * n.sigma());
        CHECK(n.sigma_upper() > n.sigma());
    }
    SECTION("the estimate is the plain mean of its first steps (not an average still rising from 0)") {
        AccelerometerNoise n;
        const float a = deg_to_rad(3.0f);
        for (int t = 0; t < 11; ++t) n.observe(reading(t % 2 == 0 ? a : -a, 0.0f), prm);  // 10 steps of 2a
        CHECK(n.sigma() == Approx(a).epsilon(0.01));  // undivided: sqrt(1 - 0.98^10) a = 0.43 a
    }
    SECTION("no noise seen at all: the bound is 0 too") {
        AccelerometerNoise n;
        for (int t = 0; t < 3; ++t) n.observe(reading(0.0f, 0.0f), prm);
        CHECK(n.sigma_upper() == 0.0f);
        CHECK(n.danger_readings(prm) == 1);
    }
}

}  // namespace unit_test_perception

// SPDX-License-Identifier: MIT
// The camera against a direct evaluation of its specification (camera_sensor.hpp's header):
// every lit LED of every other robot within range, hidden when the sight line passes through a
// third robot's disc, nearest first (squared distances equal to within the sort key's 1e-5
// relative in generation order), at most max_blobs. camera_reading() gets the same answer by a
// faster route (owners gathered once, occluders pre-filtered per owner, SIMD and branch-free
// passes); this checks, bit for bit, that the route changes nothing, over dense random scenes.
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <utility>
#include <vector>

#include "support.hpp"

// One namespace per test file: helpers stay distinct in a unity build.
namespace mock_test_camera_reference {

using namespace mock_test;

namespace {

struct Candidate {
    Colour colour;
    double dx, dy, d2;
    std::int32_t quantised;  // the float of d2 with its 6 low mantissa bits cleared
};

struct Expected {
    std::vector<Blob> blobs;
    std::size_t hidden = 0;  // candidates hidden by a third robot
};

// What the camera of robot i should see, from the world's robots and commands only.
Expected reference_blobs(const WorldState& w, std::size_t i) {
    Expected out;
    const RobotState& self = w.robots[i];
    const Vec2 o = self.position;
    const double r = w.radius(), range2 = w.params.sbot.camera_range * w.params.sbot.camera_range;
    std::vector<Candidate> visible;
    // Generation order: owners as the grid visits them (documented: rows upwards, cells left to
    // right, each cell's robots in index order), then LED groups 0..7.
    w.grid.for_each_near(o, [&](const GridEntry& e) {
        const std::size_t j = e.index;
        if (j == i) return;
        const RobotState& owner = w.robots[j];
        for (std::size_t k = 0; k < led_count; ++k) {
            const Colour c = w.commands[j].leds[k];
            if (c == Colour::off) continue;
            const Vec2 dir = rotate(w.led_dirs[k], owner.heading_dir.x, owner.heading_dir.y);
            const Vec2 led{owner.position.x + dir.x * r, owner.position.y + dir.y * r};
            const double dx = led.x - o.x, dy = led.y - o.y, d2 = dx * dx + dy * dy;
            if (d2 > range2) continue;
            if (w.params.sbot.camera_self_occlusion && dx * dir.x + dy * dir.y >= 0.0) continue;
            bool hidden = false;
            for (std::size_t b = 0; b < w.size() && !hidden; ++b)
                if (b != i && b != j) hidden = segment_hits_disc(o, {dx, dy}, w.robots[b].position, r);
            if (hidden) {
                ++out.hidden;
                continue;
            }
            const float f = static_cast<float>(d2);
            std::int32_t bits;
            std::memcpy(&bits, &f, sizeof bits);
            visible.push_back({c, dx, dy, d2, bits & ~std::int32_t{63}});
        }
    });
    std::stable_sort(visible.begin(), visible.end(),
                     [](const Candidate& a, const Candidate& b) { return a.quantised < b.quantised; });
    for (std::size_t k = 0; k < visible.size() && k < max_blobs; ++k) {
        const Candidate& c = visible[k];
        out.blobs.push_back({c.colour, wrap_angle_as<float>(fast_atan2(c.dy, c.dx) - self.heading),
                       static_cast<float>(std::sqrt(c.d2))});
    }
    return out;
}

bool same_bits(float a, float b) { return std::memcmp(&a, &b, sizeof a) == 0; }

// Robots scattered without overlap over a square of `side` metres, random headings, each LED
// group lit in a random colour or off.
World random_scene(std::size_t robots, double side, std::uint64_t seed, bool self_occlusion) {
    WorldParams p = bare_params(robots);
    p.sbot.camera_self_occlusion = self_occlusion;
    World w = make_world(p);
    Random rng(seed);
    std::vector<Vec2> placed;
    for (std::size_t i = 0; i < robots; ++i) {
        Vec2 q{};
        for (int attempt = 0; attempt < 1000; ++attempt) {
            q = {0.3 + rng.uniform(0.0f, static_cast<float>(side)), 0.3 + rng.uniform(0.0f, static_cast<float>(side))};
            bool clear = true;
            for (const Vec2& other : placed) clear = clear && (q - other).norm2() > (2.0 * 0.058 + 0.002) * (2.0 * 0.058 + 0.002);
            if (clear) break;
        }
        placed.push_back(q);
        REQUIRE(w.set_pose(i, q.x, q.y, rng.uniform(-3.14f, 3.14f), 0.0).ok());
        ActuatorCommands cmd;
        for (Colour& c : cmd.leds) c = static_cast<Colour>(rng.below(4));
        REQUIRE(w.hal(i).write(cmd).ok());
    }
    return w;
}

// Compares every robot's camera with the reference; returns how many observers were capped at
// max_blobs and how many candidates were hidden, so that the caller can see what was exercised.
std::pair<std::size_t, std::size_t> check_scene(World& w) {
    std::size_t capped = 0, hidden = 0;
    for (std::size_t i = 0; i < w.robot_count(); ++i) {
        const SensorSnapshot s = read(w, i);  // also brings the grid up to date
        const Expected e = reference_blobs(w.state(), i);
        const std::vector<Blob>& expected = e.blobs;
        capped += expected.size() == max_blobs ? 1 : 0;
        hidden += e.hidden;
        REQUIRE(s.camera.count == expected.size());
        for (std::size_t k = 0; k < expected.size(); ++k) {
            INFO("observer " << i << " blob " << k);
            CHECK(s.camera.blobs[k].colour == expected[k].colour);
            CHECK(same_bits(s.camera.blobs[k].bearing, expected[k].bearing));
            CHECK(same_bits(s.camera.blobs[k].distance, expected[k].distance));
        }
        for (std::size_t k = expected.size(); k < max_blobs; ++k) CHECK(s.camera.blobs[k].colour == Colour::off);
    }
    return {capped, hidden};
}

}  // namespace

// Restores the camera's choice of SIMD path when a test section ends, passed or not.
struct CameraPathGuard {
    bool saved = camera_uses_avx2();
    ~CameraPathGuard() { camera_uses_avx2() = saved; }
};

TEST_CASE("camera: equals a direct evaluation of its specification, bit for bit", "[mock][camera]") {
    // Dense enough that owners straddle the range, hide each other and exceed max_blobs; every
    // fourth scene with the LED owner's own body occluding too.
    // Both SIMD paths: SSE2 (every x86-64) and, where the CPU has it, AVX2.
    CameraPathGuard guard;
    const bool avx2 = GENERATE(false, true);
    if (avx2 && !guard.saved) {
        WARN("this CPU (or build) has no AVX2: only the SSE2 path is checked");
        return;
    }
    camera_uses_avx2() = avx2;
    std::size_t capped = 0, hidden = 0;
    for (std::uint64_t seed = 1; seed <= 60; ++seed) {
        World w = random_scene(30, 1.4, seed, seed % 4 == 0);
        const auto [c, h] = check_scene(w);
        capped += c;
        hidden += h;
    }
    CHECK(capped > 100);
    CHECK(hidden > 1000);
}

}  // namespace mock_test_camera_reference

#pragma once
// Omnidirectional camera model.
//
// Every lit LED group of every other robot becomes a blob when the LED (on that robot's ring,
// radius sbot.radius, at its group's bearing) is within sbot.camera_range of the observer's
// centre and the straight line from the observer's centre to the LED does not pass through the
// body (disc) of a third robot. The observer's own body never occludes (the camera looks down
// from above its turret). The LED owner's own body occludes only with
// sbot.camera_self_occlusion (off by default). Blobs are kept nearest first, at most max_blobs;
// bearings are in the observer's turret frame in [-pi, pi). The target light is always visible.
// Fault: faults.camera_miss_probability drops each visible blob independently before the cap.

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstring>

#include "swarmbot/hal.hpp"
#include "swarmbot/random.hpp"
#include "swarmbot/hal/mock/geometry.hpp"
#include "swarmbot/hal/mock/world_state.hpp"

namespace swarmbot::mock {

// Robots considered by one observer (more cannot be within camera range without overlapping).
inline constexpr std::size_t camera_neighbour_capacity = 128;  // about 84 fit

// Whether the segment from o to o + d passes through the disc of radius r at q (touching does
// not count). Division-free: this runs for every LED against every nearer robot.
inline bool segment_hits_disc(Vec2 o, Vec2 d, Vec2 q, double r) {
    const Vec2 oq = q - o;
    const double r2 = r * r * (1.0 - 1e-9);
    const double proj = oq.dot(d), len2 = d.norm2();
    if (proj <= 0.0) return oq.norm2() < r2;
    if (proj >= len2) return (oq - d).norm2() < r2;
    // Squared distance from q to the line, times len2.
    return oq.norm2() * len2 - proj * proj < r2 * len2;
}

inline float light_bearing(const WorldState& w, std::size_t i) {
    const RobotState& self = w.robots[i];
    const Vec2 d = w.light - self.position;
    return wrap_angle_f(fast_atan2(d.y, d.x) - self.heading);
}

inline void camera_reading(const WorldState& w, std::size_t i, CameraReading& out, Random& noise) {
    const RobotState& self = w.robots[i];
    const Vec2 o = self.position;
    const double r = w.radius();
    const double range = w.params.sbot.camera_range;
    const double range2 = range * range;
    const double centre_range = range + r;
    const double miss = w.params.faults.camera_miss_probability;
    const bool self_occlusion = w.params.sbot.camera_self_occlusion;

    // Robots whose ring reaches into camera range (uninitialised scratch: filled before use).
    std::uint32_t near[camera_neighbour_capacity];
    double near_x[camera_neighbour_capacity], near_y[camera_neighbour_capacity];
    double near_hx[camera_neighbour_capacity], near_hy[camera_neighbour_capacity];  // heading
    double near_gap[camera_neighbour_capacity];  // centre distance - radius
    std::size_t near_count = 0;
    w.grid.for_each_near(o, [&](const GridEntry& e) {
        if (e.index == i || near_count == camera_neighbour_capacity) return;
        const Vec2 q = e.position;
        const double d2 = (q - o).norm2();
        if (d2 >= centre_range * centre_range) return;
        near[near_count] = e.index;
        near_hx[near_count] = e.heading_dir.x;
        near_hy[near_count] = e.heading_dir.y;
        near_x[near_count] = q.x;
        near_y[near_count] = q.y;
        near_gap[near_count] = std::sqrt(d2) - r;
        ++near_count;
    });

    // Every lit LED in range: squared distance, offset from the observer, owner and group.
    constexpr std::size_t cap = camera_neighbour_capacity * led_count;
    double cand_d2[cap], led_x[cap], led_y[cap];
    std::uint16_t cand_owner[cap];
    std::uint8_t cand_group[cap];
    std::size_t n = 0;
    for (std::size_t a = 0; a < near_count; ++a) {
        if (near_gap[a] > range) continue;  // its ring is beyond range everywhere
        const ActuatorCommands& cmd = w.commands[near[a]];
        const double c = near_hx[a], s = near_hy[a];
        for (std::size_t k = 0; k < led_count; ++k) {
            if (cmd.leds[k] == Colour::off) continue;
            const Vec2 out_dir = rotate(w.led_dirs[k], c, s);
            const double dx = near_x[a] + out_dir.x * r - o.x, dy = near_y[a] + out_dir.y * r - o.y;
            const double dist2 = dx * dx + dy * dy;
            if (dist2 > range2) continue;
            if (self_occlusion && (dx * out_dir.x + dy * out_dir.y) >= 0.0) continue;  // faces away
            cand_d2[n] = dist2;
            led_x[n] = dx;
            led_y[n] = dy;
            cand_owner[n] = static_cast<std::uint16_t>(a);
            cand_group[n] = static_cast<std::uint8_t>(k);
            ++n;
        }
    }
    // Nearest first. The sort key is the squared distance as a float with its 6 low mantissa
    // bits replaced by the generation index (so distances equal to within 1e-5 relative come in
    // generation order); positive floats order like their bit patterns, so keys are compared as
    // integers. It is a total order, so the result does not depend on how it is computed: for the
    // usual few dozen candidates each rank is counted branch-free (a comparison sort's branches
    // are unpredictable and cost more), beyond that a sort is used.
    std::uint16_t order[cap];
    if (n <= 64) {
        std::int32_t key[64];
        for (std::size_t c = 0; c < n; ++c) {
            const float f = static_cast<float>(cand_d2[c]);
            std::int32_t bits;
            std::memcpy(&bits, &f, sizeof bits);
            key[c] = (bits & ~std::int32_t{63}) | static_cast<std::int32_t>(c);
        }
        for (std::size_t c = 0; c < n; ++c) {
            std::int32_t rank = 0;
            const std::int32_t kc = key[c];
            for (std::size_t j = 0; j < n; ++j) rank += key[j] < kc ? 1 : 0;
            order[rank] = static_cast<std::uint16_t>(c);
        }
    } else {
        // Same order with a wider index field.
        std::uint64_t key[cap];
        for (std::size_t c = 0; c < n; ++c) {
            const float f = static_cast<float>(cand_d2[c]);
            std::uint32_t bits;
            std::memcpy(&bits, &f, sizeof bits);
            key[c] = (static_cast<std::uint64_t>(bits & ~std::uint32_t{63}) << 32) | c;
        }
        std::sort(key, key + n);
        for (std::size_t c = 0; c < n; ++c) order[c] = static_cast<std::uint16_t>(key[c] & 0xFFFFu);
    }

    std::size_t kept = 0;
    for (std::size_t rank = 0; rank < n && kept < max_blobs; ++rank) {
        const std::size_t c = order[rank];
        const std::size_t a = cand_owner[c];
        const Vec2 d{led_x[c], led_y[c]};
        const double dist = std::sqrt(cand_d2[c]);
        // Occluded by a nearer robot other than the owner? Evaluated branch-free for every
        // neighbour (the outcomes are unpredictable; arithmetic is cheaper than mispredictions).
        const double len2 = cand_d2[c];
        const double rr = r * r * (1.0 - 1e-9);
        int hidden = 0;
        for (std::size_t b = 0; b < near_count; ++b) {
            const double qx = near_x[b] - o.x, qy = near_y[b] - o.y;
            const double proj = qx * d.x + qy * d.y;
            const double q2 = qx * qx + qy * qy;
            const double ex = qx - d.x, ey = qy - d.y;
            // Closest point of the segment: the LED end, or the interior (proj in (0, len2)).
            // (proj <= 0 would put the observer inside that robot: overlap, not occlusion.)
            const bool beyond = proj >= len2;
            const bool hit = beyond ? (ex * ex + ey * ey < rr) : (q2 * len2 - proj * proj < rr * len2);
            hidden |= static_cast<int>((b != a) & (near_gap[b] < dist) & (proj > 0.0) & hit);
        }
        if (hidden != 0) continue;
        if (miss > 0.0 && noise.chance(static_cast<float>(miss))) continue;
        Blob& blob = out.blobs[kept++];
        blob.colour = w.commands[near[a]].leds[cand_group[c]];
        blob.bearing = wrap_angle_f(fast_atan2(d.y, d.x) - self.heading);
        blob.distance = static_cast<float>(dist);
    }
    out.count = static_cast<std::uint8_t>(kept);
    for (std::size_t k = kept; k < max_blobs; ++k) out.blobs[k] = Blob{};
    out.complete = true;
    out.light_visible = true;
    out.light_bearing = light_bearing(w, i);
}

}  // namespace swarmbot::mock

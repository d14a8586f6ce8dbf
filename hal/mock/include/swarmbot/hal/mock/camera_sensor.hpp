// SPDX-License-Identifier: MIT
#pragma once
// Omnidirectional camera model.
//
// Every lit LED group of every other robot (lit as WorldState::leds_seen() gives them: as last
// written, or as of the last step, by sim.sensing) becomes a blob when the LED (on that robot's ring,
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
#include <limits>

#include "swarmbot/hal.hpp"
#include "swarmbot/random.hpp"
#include "swarmbot/hal/mock/camera_kernels.hpp"
#include "swarmbot/hal/mock/geometry.hpp"
#include "swarmbot/hal/mock/world_state.hpp"

namespace swarmbot::mock {

// Robots considered by one observer (more cannot be within camera range without overlapping).
inline constexpr std::size_t camera_neighbour_capacity = 128;  // about 84 fit

// Whether the segment from o to o + d passes through the disc of radius r at q (touching does
// not count). Division-free. mark_hidden() applies the same test inline, to the candidates
// that possible_occluders() leaves.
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
    return wrap_angle_as<float>(fast_atan2(d.y, d.x) - self.heading);
}

// ---- camera_reading's phases -----------------------------------------------------------------------
// Cost: the observer's neighbours are gathered once; every lit LED in range becomes a candidate;
// occlusion is decided per candidate only against the few neighbours that may_occlude() its
// owner (per-pair rejection before any per-LED work); then the visible candidates are ranked
// nearest first and only the kept ones pay for a bearing. The result (which blobs, their order,
// the noise draws) is exactly that of testing every candidate against every neighbour in rank
// order: occlusion does not depend on the order, and dropping hidden candidates keeps the
// relative order of the others.
// Each phase is always inlined into camera_reading(), whose locals its scratch types are, so the
// compiler knows that their arrays alias nothing (uninitialised scratch: filled before use).

// The robots whose ring reaches into camera range, relative to the observer at o. The columns
// x, y, d2 and gap have one entry more, a padding that can hide nothing (the occluder kernels
// read pairs).
struct CameraNeighbours {
    static constexpr std::size_t capacity = camera_neighbour_capacity;
    std::uint32_t index[capacity], slot[capacity];  // robot, and its grid position (led_positions)
    double x[capacity + 1], y[capacity + 1];        // centre - o
    double d2[capacity + 1];                        // squared centre distance
    double hx[capacity], hy[capacity];              // heading direction
    double gap[capacity + 1];                       // centre distance - radius
    std::size_t count = 0;
};

// Every lit LED in range, grouped by owner (owner a's are [begin[a], begin[a + 1])): offset from
// the observer, squared distance, colour; max2[a] bounds the squared distances of owner a's
// candidates; hidden[c] once the occlusion pass has run.
struct CameraCandidates {
    static constexpr std::size_t capacity = camera_neighbour_capacity * led_count;
    double d2[capacity], x[capacity], y[capacity];
    Colour colour[capacity];
    std::uint16_t begin[camera_neighbour_capacity + 1];
    double max2[camera_neighbour_capacity];
    bool hidden[capacity];
    double dist[capacity];  // sqrt(d2), filled for an owner once it has a possible occluder
    std::size_t count = 0;
};

// The visible candidates in generation order, their sort keys, and the nearest first.
struct CameraRanking {
    std::uint16_t visible[CameraCandidates::capacity];
    std::int32_t key[72];  // the keys for at most 64, rounded up to whole blocks of 24 (rank_counted)
    std::size_t count = 0;  // visible candidates
    std::uint16_t order[CameraCandidates::capacity];  // order[rank] = candidate, for ranks below `need`
};

// Phase 1: the neighbours of robot i. `near_entries`, when given, holds the entries within
// WorldState::sensor_range() of robot i (MockHAL::read gathers them once for all sensors).
[[gnu::always_inline]] inline void gather_neighbours(const WorldState& w, std::size_t i, const NearbyEntries* near_entries,
                                                     CameraNeighbours& nb) {
    const Vec2 o = w.robots[i].position;
    const double r = w.radius();
    const double centre_range = w.params.sbot.camera_range + r;
    std::size_t count = 0;
    w.grid.for_each_nearby(near_entries, o, [&](const GridEntry& e) {
        if (e.index == i || count == CameraNeighbours::capacity) return;
        const Vec2 q = e.position;
        const double qx = q.x - o.x, qy = q.y - o.y;
        const double d2 = qx * qx + qy * qy;
        if (d2 >= centre_range * centre_range) return;
        nb.index[count] = e.index;
        nb.slot[count] = static_cast<std::uint32_t>(w.grid.position_of(e));
        nb.hx[count] = e.heading_dir.x;
        nb.hy[count] = e.heading_dir.y;
        nb.x[count] = qx;
        nb.y[count] = qy;
        nb.d2[count] = d2;
        nb.gap[count] = std::sqrt(d2) - r;
        ++count;
    });
    nb.x[count] = nb.y[count] = nb.d2[count] = 0.0;
    nb.gap[count] = std::numeric_limits<double>::infinity();
    nb.count = count;
}

// Phase 2: the lit LEDs in range of the observer at o, owner by owner.
[[gnu::always_inline]] inline void gather_candidates(const WorldState& w, Vec2 o, const CameraNeighbours& nb,
                                                     CameraCandidates& cand) {
    const double range = w.params.sbot.camera_range;
    const double range2 = range * range;
    const Vec2* facing = w.params.sbot.camera_self_occlusion ? w.led_dirs.data() : nullptr;
    const CandidateColumns out{cand.d2, cand.x, cand.y, cand.colour};
    std::size_t n = 0;
    for (std::size_t a = 0; a < nb.count; ++a) {
        cand.begin[a] = static_cast<std::uint16_t>(n);
        double max2 = 0.0;
        if (!(nb.gap[a] > range)) {  // else its ring is beyond range everywhere
            const std::array<Colour, led_count>& lit = w.leds_seen(nb.index[a]);
            // led[k] = centre + out_dir * r, as WorldState::rebuild_grid() computes it.
            const std::array<Vec2, led_count>& led = w.led_positions[nb.slot[a]];
            max2 = append_lit_leds(led.data(), lit.data(), o, range2, facing, Vec2{nb.hx[a], nb.hy[a]}, out, n);
        }
        cand.max2[a] = max2;
    }
    cand.begin[nb.count] = static_cast<std::uint16_t>(n);
    cand.count = n;
}

// Phase 3: hidden[c] = candidate c is hidden by a nearer robot other than its owner.
[[gnu::always_inline]] inline void mark_hidden(double r, const CameraNeighbours& nb, CameraCandidates& cand) {
    for (std::size_t c = 0; c < cand.count; ++c) cand.hidden[c] = false;
    const double rr = r * r * (1.0 - 1e-9);
    const double lim = 4.0 * r * r * (1.0 + 1e-6);
    for (std::size_t a = 0; a < nb.count; ++a) {
        const std::size_t cb = cand.begin[a], ce = cand.begin[a + 1];
        if (cb == ce) continue;
        const double max_dist = std::sqrt(cand.max2[a]);  // = the largest candidate distance (sqrt is monotone)
        std::uint32_t occluder[camera_neighbour_capacity + 1];  // + 1: written past the last taken
        const std::size_t occluders = possible_occluders(nb.x, nb.y, nb.d2, nb.gap, nb.count, a, max_dist, lim, occluder);
        if (occluders == 0) continue;
        for (std::size_t c = cb; c < ce; ++c) cand.dist[c] = std::sqrt(cand.d2[c]);
        for (std::size_t occ = 0; occ < occluders; ++occ) {
            const std::size_t b = occluder[occ];
            const double qx = nb.x[b], qy = nb.y[b], q2 = nb.d2[b];
            for (std::size_t c = cb; c < ce; ++c) {
                const double dx = cand.x[c], dy = cand.y[c], len2 = cand.d2[c];
                const double proj = qx * dx + qy * dy;
                const double ex = qx - dx, ey = qy - dy;
                // Closest point of the segment: the LED end, or the interior (proj in (0, len2)).
                // (proj <= 0 would put the observer inside that robot: overlap, not occlusion.)
                const bool beyond = proj >= len2;
                const bool hit = beyond ? (ex * ex + ey * ey < rr) : (q2 * len2 - proj * proj < rr * len2);
                cand.hidden[c] |= (nb.gap[b] < cand.dist[c]) & (proj > 0.0) & hit;
            }
        }
    }
}

// The sort key of the v-th visible candidate, at squared distance d2: d2 as a float with its 6 low
// mantissa bits replaced by v (so distances equal to within 1e-5 relative come in generation
// order); positive floats order like their bit patterns, so keys are compared as integers.
inline std::int32_t camera_sort_key(double d2, std::size_t v) {
    const float f = static_cast<float>(d2);
    std::int32_t bits;
    std::memcpy(&bits, &f, sizeof bits);
    return (bits & ~std::int32_t{63}) | static_cast<std::int32_t>(v);
}

// Phase 4: the visible candidates in generation order. With at most 64 candidates (the usual
// case) their keys are made in the same pass (a hidden one's is overwritten by the next).
[[gnu::always_inline]] inline void list_visible(const CameraCandidates& cand, CameraRanking& rk) {
    std::size_t m = 0;
    if (cand.count <= 64) {
        for (std::size_t c = 0; c < cand.count; ++c) {
            rk.visible[m] = static_cast<std::uint16_t>(c);
            rk.key[m] = camera_sort_key(cand.d2[c], m);
            m += cand.hidden[c] ? 0 : 1;
        }
    } else {
        for (std::size_t c = 0; c < cand.count; ++c) {
            rk.visible[m] = static_cast<std::uint16_t>(c);
            m += cand.hidden[c] ? 0 : 1;
        }
    }
    rk.count = m;
}

// Phase 5, for at most 64 visible: order[rank] for the ranks below `need`. Each rank is counted
// branch-free (a comparison sort's branches are unpredictable and cost more), a block of 24
// candidates at a time (the usual count fits one block): each key[j] is compared with the whole
// block at once and the counts stay in vector registers (no per-candidate horizontal sum). The
// block is padded with keys above any real one (squared distances are far below float bit
// pattern 0x7fffffff); the padding's counts are not used.
[[gnu::always_inline]] inline void rank_counted(const CameraCandidates& cand, std::size_t need, CameraRanking& rk) {
    constexpr std::size_t block = 24;
    const std::size_t m = rk.count;
    const std::size_t padded = (m + block - 1) / block * block;
    if (cand.count > 64)  // keys not made by list_visible()
        for (std::size_t v = 0; v < m; ++v) rk.key[v] = camera_sort_key(cand.d2[rk.visible[v]], v);
    for (std::size_t v = m; v < padded; ++v) rk.key[v] = std::numeric_limits<std::int32_t>::max();
    for (std::size_t v0 = 0; v0 < padded; v0 += block) {
        std::int32_t rank[block];
        rank_block<block>(rk.key, m, rk.key + v0, rank);
        const std::size_t lanes = m - v0 < block ? m - v0 : block;
        for (std::size_t l = 0; l < lanes; ++l)
            if (static_cast<std::size_t>(rank[l]) < need) rk.order[rank[l]] = rk.visible[v0 + l];
    }
}

// Phase 5, for more than 64 visible: the same order by a partial sort, with a wider index field.
[[gnu::always_inline]] inline void rank_sorted(const CameraCandidates& cand, std::size_t need, CameraRanking& rk) {
    std::uint64_t wide_key[CameraCandidates::capacity];
    const std::size_t m = rk.count;
    for (std::size_t v = 0; v < m; ++v) {
        const float f = static_cast<float>(cand.d2[rk.visible[v]]);
        std::uint32_t bits;
        std::memcpy(&bits, &f, sizeof bits);
        wide_key[v] = (static_cast<std::uint64_t>(bits & ~std::uint32_t{63}) << 32) | v;
    }
    std::partial_sort(wide_key, wide_key + need, wide_key + m);
    for (std::size_t v = 0; v < need; ++v) rk.order[v] = rk.visible[wide_key[v] & 0xFFFFu];
}

// Phase 6: the kept candidates in rank order, the first `need` without misses, else those the
// noise spares (drawn in rank order, up to max_blobs kept); then their bearings and distances.
[[gnu::always_inline]] inline void keep_blobs(const WorldState& w, std::size_t i, const CameraCandidates& cand,
                                              const CameraRanking& rk, std::size_t need, Random& noise,
                                              CameraReading& out) {
    const double miss = w.params.faults.camera_miss_probability;
    const std::uint16_t* kept_c = rk.order;
    std::uint16_t spared[max_blobs];
    std::size_t kept = need;
    if (miss > 0.0) {
        kept = 0;
        for (std::size_t rank = 0; rank < need && kept < max_blobs; ++rank) {
            if (noise.chance(static_cast<float>(miss))) continue;
            spared[kept++] = rk.order[rank];
        }
        kept_c = spared;
    }
    float bearing[max_blobs], distance[max_blobs];
    blob_geometry(cand.x, cand.y, cand.d2, kept_c, kept, w.robots[i].heading, bearing, distance);
    for (std::size_t k = 0; k < kept; ++k) {
        Blob& blob = out.blobs[k];
        blob.colour = cand.colour[kept_c[k]];
        blob.bearing = bearing[k];
        blob.distance = distance[k];
    }
    out.count = static_cast<std::uint8_t>(kept);
    for (std::size_t k = kept; k < max_blobs; ++k) out.blobs[k] = Blob{};
}

// What robot i's camera sees (the model of this header's opening comment). `near_entries`, when
// given, holds the entries within WorldState::sensor_range() of robot i.
inline void camera_reading(const WorldState& w, std::size_t i, CameraReading& out, Random& noise,
                           const NearbyEntries* near_entries = nullptr) {
    CameraNeighbours nb;
    gather_neighbours(w, i, near_entries, nb);
    CameraCandidates cand;
    gather_candidates(w, w.robots[i].position, nb, cand);
    mark_hidden(w.radius(), nb, cand);
    CameraRanking rk;
    list_visible(cand, rk);
    // Nearest first: the sort key is a total order, so the result does not depend on how it is
    // computed. Only ranks below `need` are used when no blob can be missed.
    const std::size_t m = rk.count;
    const std::size_t need = w.params.faults.camera_miss_probability > 0.0 ? m : (m < max_blobs ? m : max_blobs);
    rk.order[0] = 0;  // GCC cannot see that ranks [0, need) are all written (-Wmaybe-uninitialized)
    if (m <= 64) rank_counted(cand, need, rk);
    else rank_sorted(cand, need, rk);
    keep_blobs(w, i, cand, rk, need, noise, out);
    out.complete = true;
    out.light_visible = true;
    out.light_bearing = light_bearing(w, i);
}

}  // namespace swarmbot::mock

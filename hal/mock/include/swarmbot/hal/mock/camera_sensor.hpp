// SPDX-License-Identifier: MIT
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
#include <limits>

#if defined(__SSE2__)
#include <emmintrin.h>
#endif
// x86-64 with GCC or Clang: an AVX2 variant of the two hottest loops is compiled too (function
// target attributes; the rest of the build stays baseline x86-64) and chosen at run time.
#if defined(__x86_64__) && defined(__GNUC__)
#define SWARMBOT_MOCK_AVX2 1
#include <immintrin.h>
#endif

#include "swarmbot/hal.hpp"
#include "swarmbot/random.hpp"
#include "swarmbot/hal/mock/geometry.hpp"
#include "swarmbot/hal/mock/world_state.hpp"

namespace swarmbot::mock {

// Robots considered by one observer (more cannot be within camera range without overlapping).
inline constexpr std::size_t camera_neighbour_capacity = 128;  // about 84 fit

// Whether the segment from o to o + d passes through the disc of radius r at q (touching does
// not count). Division-free. camera_reading() applies the same test inline, to the candidates
// that may_occlude() leaves.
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

// Whether robot b (relative centre (bx, by), |.|^2 = b2) can hide any point of the ring of radius
// r around a (relative centre (ax, ay), |.|^2 = a2) from the observer at the origin: a sight line
// to a ring point passes within r of the segment from the origin to a's centre, so an occluding
// disc (radius <= r) has its centre within 2r of that segment. `lim` is (2r)^2 with a relative
// margin far above rounding, so this never rejects a pair the exact per-LED test would accept.
inline bool may_occlude(double ax, double ay, double a2, double bx, double by, double b2, double lim) {
    const double p = ax * bx + ay * by;
    const double ex = bx - ax, ey = by - ay;
    // All three cases are computed and one is selected (which applies is unpredictable).
    const bool before = b2 < lim, after = ex * ex + ey * ey < lim, beside = b2 * a2 - p * p < lim * a2;
    const bool at_start = p <= 0.0, at_end = p >= a2;
    return (at_start & before) | (!at_start & at_end & after) | (!at_start & !at_end & beside);
}

// For the candidates c = index[k], k in [0, n): bearing[k] = wrap_angle_f(fast_atan2(y[c], x[c]) -
// heading) and distance[k] = float(sqrt(d2[c])) (d2 >= 0), the arithmetic of every kept blob.
// With SSE2 (every x86-64) pairs are computed in the two lanes of a vector: each lane does the
// same IEEE operations as the scalar functions, in the same order, so the results are the same
// bit for bit, and masks replace the branches (the quadrant of a blob is unpredictable, so
// they were mispredicted often). The selects are exact: max/min return the operand the scalar
// comparisons pick; v - (mask & c) and v + (mask & c) are v where the mask is clear (adding
// +0.0 is exact but for v = -0.0, which cannot occur where it is used); negation is an exclusive
// or of the sign bit. A pair with an angle more than one turn out (wrap_angle's fmod case,
// which a difference of two wrapped angles never reaches) and an odd last one go through the
// scalar functions.
inline void blob_geometry(const double* x, const double* y, const double* d2, const std::uint16_t* index,
                          std::size_t n, double heading, float* bearing, float* distance) {
    std::size_t k = 0;
#if defined(__SSE2__)
    const __m128d sign = _mm_set1_pd(-0.0), zero = _mm_setzero_pd();
    const __m128d half_pi = _mm_set1_pd(0.5 * pi_d), pi = _mm_set1_pd(pi_d), minus_pi = _mm_set1_pd(-pi_d);
    const __m128d two_pi = _mm_set1_pd(two_pi_d), four_pi = _mm_set1_pd(2.0 * two_pi_d);
    const __m128d minus_two_pi = _mm_set1_pd(-two_pi_d), h = _mm_set1_pd(heading);
    const __m128 pi_f = _mm_set1_ps(3.14159265358979323846f), two_pi_f = _mm_set1_ps(2.0f * 3.14159265358979323846f);
    for (; k + 2 <= n; k += 2) {
        const std::size_t c0 = index[k], c1 = index[k + 1];
        const __m128d vx = _mm_loadh_pd(_mm_load_sd(x + c0), x + c1);
        const __m128d vy = _mm_loadh_pd(_mm_load_sd(y + c0), y + c1);
        const __m128d vd = _mm_loadh_pd(_mm_load_sd(d2 + c0), d2 + c1);
        // fast_atan2: hi = ax > ay ? ax : ay is max(ax, ay), lo = ax > ay ? ay : ax is min(ay, ax);
        // r >= +0 before the quadrant is applied.
        const __m128d ax = _mm_andnot_pd(sign, vx), ay = _mm_andnot_pd(sign, vy);
        const __m128d hi = _mm_max_pd(ax, ay), lo = _mm_min_pd(ay, ax);
        const __m128d a = _mm_div_pd(lo, hi), s = _mm_mul_pd(a, a);
        __m128d p = _mm_add_pd(_mm_set1_pd(fast_atan2_c3), _mm_mul_pd(s, _mm_set1_pd(fast_atan2_c4)));
        p = _mm_add_pd(_mm_set1_pd(fast_atan2_c2), _mm_mul_pd(s, p));
        p = _mm_add_pd(_mm_set1_pd(fast_atan2_c1), _mm_mul_pd(s, p));
        p = _mm_add_pd(_mm_set1_pd(fast_atan2_c0), _mm_mul_pd(s, p));
        __m128d r = _mm_mul_pd(a, p);
        const __m128d steep = _mm_cmpgt_pd(ay, ax);
        r = _mm_or_pd(_mm_and_pd(steep, _mm_sub_pd(half_pi, r)), _mm_andnot_pd(steep, r));
        const __m128d west = _mm_cmplt_pd(vx, zero);
        r = _mm_or_pd(_mm_and_pd(west, _mm_sub_pd(pi, r)), _mm_andnot_pd(west, r));
        r = _mm_xor_pd(r, _mm_and_pd(_mm_cmplt_pd(vy, zero), sign));
        r = _mm_andnot_pd(_mm_cmpeq_pd(hi, zero), r);  // fast_atan2(0, 0) = +0.0
        const __m128d b = _mm_sub_pd(r, h);
        // wrap_angle: b when in [-pi, pi); else t = b + pi is >= 2 pi or < 0 (rounding is
        // monotone), and within one turn of [0, 2 pi) (checked) it is t - 2 pi or t + 2 pi, - pi.
        const __m128d in_range = _mm_and_pd(_mm_cmpge_pd(b, minus_pi), _mm_cmplt_pd(b, pi));
        const __m128d t = _mm_add_pd(b, pi);
        if (_mm_movemask_pd(_mm_and_pd(_mm_cmpgt_pd(t, minus_two_pi), _mm_cmplt_pd(t, four_pi))) != 3) {
            for (std::size_t l = k; l < k + 2; ++l)
                bearing[l] = wrap_angle_f(fast_atan2(y[index[l]], x[index[l]]) - heading);
        } else {
            __m128d w = _mm_sub_pd(t, _mm_and_pd(_mm_cmpge_pd(t, two_pi), two_pi));  // t - 2 pi (>= +0), or t
            w = _mm_add_pd(w, _mm_and_pd(_mm_cmplt_pd(w, zero), two_pi));         // w < 0: w + 2 pi
            w = _mm_sub_pd(w, pi);
            w = _mm_sub_pd(w, _mm_and_pd(_mm_cmpge_pd(w, pi), two_pi));  // w >= pi: -pi (pi - 2 pi is exact)
            w = _mm_or_pd(_mm_and_pd(in_range, b), _mm_andnot_pd(in_range, w));
            // wrap_angle_f: round to float, keep the half-open range (pi_f - 2 pi_f = -pi_f exactly).
            __m128 f = _mm_cvtpd_ps(w);
            f = _mm_sub_ps(f, _mm_and_ps(_mm_cmpge_ps(f, pi_f), two_pi_f));
            _mm_storel_pi(reinterpret_cast<__m64*>(bearing + k), f);
        }
        // sqrtpd is the same correctly rounded square root as std::sqrt (whose argument is >= 0).
        _mm_storel_pi(reinterpret_cast<__m64*>(distance + k), _mm_cvtpd_ps(_mm_sqrt_pd(vd)));
    }
#endif
    for (; k < n; ++k) {
        const std::size_t c = index[k];
        bearing[k] = wrap_angle_f(fast_atan2(y[c], x[c]) - heading);
        distance[k] = static_cast<float>(std::sqrt(d2[c]));
    }
}

#if defined(SWARMBOT_MOCK_AVX2)
// blob_geometry() four lanes at a time, for CPUs with AVX2 (chosen at run time, see
// camera_uses_avx2()): the same operations lane by lane as the SSE2 pairs above, with blends for
// the masked selects (a blend returns one operand exactly), so the results are the same bit for
// bit. The last n % 4 go through blob_geometry().
__attribute__((target("avx2"))) inline void blob_geometry_avx2(const double* x, const double* y, const double* d2,
                                                               const std::uint16_t* index, std::size_t n,
                                                               double heading, float* bearing, float* distance) {
    std::size_t k = 0;
    const __m256d sign = _mm256_set1_pd(-0.0), zero = _mm256_setzero_pd();
    const __m256d half_pi = _mm256_set1_pd(0.5 * pi_d), pi = _mm256_set1_pd(pi_d), minus_pi = _mm256_set1_pd(-pi_d);
    const __m256d two_pi = _mm256_set1_pd(two_pi_d), four_pi = _mm256_set1_pd(2.0 * two_pi_d);
    const __m256d minus_two_pi = _mm256_set1_pd(-two_pi_d), h = _mm256_set1_pd(heading);
    const __m128 pi_f = _mm_set1_ps(3.14159265358979323846f), two_pi_f = _mm_set1_ps(2.0f * 3.14159265358979323846f);
    for (; k + 4 <= n; k += 4) {
        const std::size_t c0 = index[k], c1 = index[k + 1], c2 = index[k + 2], c3 = index[k + 3];
        const __m256d vx = _mm256_set_pd(x[c3], x[c2], x[c1], x[c0]);
        const __m256d vy = _mm256_set_pd(y[c3], y[c2], y[c1], y[c0]);
        const __m256d vd = _mm256_set_pd(d2[c3], d2[c2], d2[c1], d2[c0]);
        const __m256d ax = _mm256_andnot_pd(sign, vx), ay = _mm256_andnot_pd(sign, vy);
        const __m256d hi = _mm256_max_pd(ax, ay), lo = _mm256_min_pd(ay, ax);
        const __m256d a = _mm256_div_pd(lo, hi), s = _mm256_mul_pd(a, a);
        __m256d p = _mm256_add_pd(_mm256_set1_pd(fast_atan2_c3), _mm256_mul_pd(s, _mm256_set1_pd(fast_atan2_c4)));
        p = _mm256_add_pd(_mm256_set1_pd(fast_atan2_c2), _mm256_mul_pd(s, p));
        p = _mm256_add_pd(_mm256_set1_pd(fast_atan2_c1), _mm256_mul_pd(s, p));
        p = _mm256_add_pd(_mm256_set1_pd(fast_atan2_c0), _mm256_mul_pd(s, p));
        __m256d r = _mm256_mul_pd(a, p);
        r = _mm256_blendv_pd(r, _mm256_sub_pd(half_pi, r), _mm256_cmp_pd(ay, ax, _CMP_GT_OQ));
        r = _mm256_blendv_pd(r, _mm256_sub_pd(pi, r), _mm256_cmp_pd(vx, zero, _CMP_LT_OQ));
        r = _mm256_xor_pd(r, _mm256_and_pd(_mm256_cmp_pd(vy, zero, _CMP_LT_OQ), sign));
        r = _mm256_andnot_pd(_mm256_cmp_pd(hi, zero, _CMP_EQ_OQ), r);  // fast_atan2(0, 0) = +0.0
        const __m256d b = _mm256_sub_pd(r, h);
        const __m256d in_range = _mm256_and_pd(_mm256_cmp_pd(b, minus_pi, _CMP_GE_OQ), _mm256_cmp_pd(b, pi, _CMP_LT_OQ));
        const __m256d t = _mm256_add_pd(b, pi);
        const __m256d near_turn = _mm256_and_pd(_mm256_cmp_pd(t, minus_two_pi, _CMP_GT_OQ), _mm256_cmp_pd(t, four_pi, _CMP_LT_OQ));
        if (_mm256_movemask_pd(near_turn) != 15) {
            for (std::size_t l = k; l < k + 4; ++l)
                bearing[l] = wrap_angle_f(fast_atan2(y[index[l]], x[index[l]]) - heading);
        } else {
            __m256d w = _mm256_sub_pd(t, _mm256_and_pd(_mm256_cmp_pd(t, two_pi, _CMP_GE_OQ), two_pi));
            w = _mm256_add_pd(w, _mm256_and_pd(_mm256_cmp_pd(w, zero, _CMP_LT_OQ), two_pi));
            w = _mm256_sub_pd(w, pi);
            w = _mm256_sub_pd(w, _mm256_and_pd(_mm256_cmp_pd(w, pi, _CMP_GE_OQ), two_pi));
            w = _mm256_blendv_pd(w, b, in_range);
            __m128 f = _mm256_cvtpd_ps(w);
            f = _mm_sub_ps(f, _mm_and_ps(_mm_cmpge_ps(f, pi_f), two_pi_f));
            _mm_storeu_ps(bearing + k, f);
        }
        _mm_storeu_ps(distance + k, _mm256_cvtpd_ps(_mm256_sqrt_pd(vd)));
    }
    blob_geometry(x, y, d2, index + k, n - k, heading, bearing + k, distance + k);
}
#endif

// rank[l] = the number of keys[0, m) below block_keys[l], for l in [0, Block). Always inlined,
// so that count_ranks_avx2() compiles this same body for AVX2.
template <std::size_t Block>
[[gnu::always_inline]] inline void count_ranks(const std::int32_t* keys, std::size_t m, const std::int32_t* block_keys,
                                               std::int32_t* rank) {
    std::int32_t count[Block] = {};  // local, so that the counts stay in vector registers
    for (std::size_t j = 0; j < m; ++j) {
        const std::int32_t kj = keys[j];
        for (std::size_t l = 0; l < Block; ++l) count[l] += kj < block_keys[l] ? 1 : 0;
    }
    for (std::size_t l = 0; l < Block; ++l) rank[l] = count[l];
}
#if defined(SWARMBOT_MOCK_AVX2)
// The same, compiled for AVX2 (eight lanes per comparison instead of four).
template <std::size_t Block>
__attribute__((target("avx2"))) inline void count_ranks_avx2(const std::int32_t* keys, std::size_t m,
                                                             const std::int32_t* block_keys, std::int32_t* rank) {
    count_ranks<Block>(keys, m, block_keys, rank);
}
#endif

// Whether the camera computes blob geometry with blob_geometry_avx2() (x86-64 CPUs with AVX2) or
// blob_geometry(). Both give the same results; tests clear it to check the SSE2 path too.
inline bool& camera_uses_avx2() {
#if defined(SWARMBOT_MOCK_AVX2)
    static bool use = (__builtin_cpu_init(), __builtin_cpu_supports("avx2") != 0);
#else
    static bool use = false;
#endif
    return use;
}

// Cost: the observer's neighbours are gathered once; every lit LED in range becomes a candidate;
// occlusion is decided per candidate only against the few neighbours that may_occlude() its
// owner (per-pair rejection before any per-LED work); then the visible candidates are ranked
// nearest first and only the kept ones pay for a bearing. The result (which blobs, their order,
// the noise draws) is exactly that of testing every candidate against every neighbour in rank
// order: occlusion does not depend on the order, and dropping hidden candidates keeps the
// relative order of the others.
// `near_entries`, when given, holds the entries within WorldState::sensor_range() of robot i
// (MockHAL::read gathers them once for all sensors).
inline void camera_reading(const WorldState& w, std::size_t i, CameraReading& out, Random& noise,
                           const NearbyEntries* near_entries = nullptr) {
    const RobotState& self = w.robots[i];
    const Vec2 o = self.position;
    const double r = w.radius();
    const double range = w.params.sbot.camera_range;
    const double range2 = range * range;
    const double centre_range = range + r;
    const double miss = w.params.faults.camera_miss_probability;
    const bool self_occlusion = w.params.sbot.camera_self_occlusion;

    // Robots whose ring reaches into camera range (uninitialised scratch: filled before use).
    std::uint32_t near[camera_neighbour_capacity], near_slot[camera_neighbour_capacity];
    // (near_x, near_y, near_d2, near_gap: one more, for the occluder test's padding below)
    double near_x[camera_neighbour_capacity + 1], near_y[camera_neighbour_capacity + 1];    // centre - o
    double near_d2[camera_neighbour_capacity + 1];  // squared centre distance
    double near_hx[camera_neighbour_capacity], near_hy[camera_neighbour_capacity];  // heading
    double near_gap[camera_neighbour_capacity + 1];  // centre distance - radius
    std::size_t near_count = 0;
    w.grid.for_each_nearby(near_entries, o, [&](const GridEntry& e) {
        if (e.index == i || near_count == camera_neighbour_capacity) return;
        const Vec2 q = e.position;
        const double qx = q.x - o.x, qy = q.y - o.y;
        const double d2 = qx * qx + qy * qy;
        if (d2 >= centre_range * centre_range) return;
        near[near_count] = e.index;
        near_slot[near_count] = static_cast<std::uint32_t>(w.grid.position_of(e));
        near_hx[near_count] = e.heading_dir.x;
        near_hy[near_count] = e.heading_dir.y;
        near_x[near_count] = qx;
        near_y[near_count] = qy;
        near_d2[near_count] = d2;
        near_gap[near_count] = std::sqrt(d2) - r;
        ++near_count;
    });
    // A neighbour that can hide nothing after the last (the occluder test reads pairs).
    near_x[near_count] = near_y[near_count] = near_d2[near_count] = 0.0;
    near_gap[near_count] = std::numeric_limits<double>::infinity();

    // Every lit LED in range, grouped by owner (owner a's are [cand_begin[a], cand_begin[a + 1])):
    // offset from the observer, squared distance, colour; cand_max2[a] bounds the squared
    // distances of owner a's candidates (the largest of them, or with SSE2 of its LEDs in range).
    constexpr std::size_t cap = camera_neighbour_capacity * led_count;
    double cand_d2[cap], led_x[cap], led_y[cap];
    Colour cand_colour[cap];
    std::uint16_t cand_begin[camera_neighbour_capacity + 1];
    double cand_max2[camera_neighbour_capacity];
    std::size_t n = 0;
    for (std::size_t a = 0; a < near_count; ++a) {
        cand_begin[a] = static_cast<std::uint16_t>(n);
        double max2 = 0.0;
        if (!(near_gap[a] > range)) {  // else its ring is beyond range everywhere
            const ActuatorCommands& cmd = w.commands[near[a]];
            const std::array<Vec2, led_count>& led = w.led_positions[near_slot[a]];
            // Branch-free: every LED is written at n, and n advances past the ones taken
            // (whether an LED is in range is unpredictable; a mispredicted branch costs more).
            // led[k] = centre + out_dir * r, as WorldState::rebuild_grid() computes it.
            std::size_t k = 0;
#if defined(__SSE2__)
            if (!self_occlusion) {
                // Two LEDs per vector: the same IEEE operations as the scalar loop below.
                const __m128d origin = _mm_set_pd(o.y, o.x), limit = _mm_set1_pd(range2);
                const unsigned lit = static_cast<unsigned>(_mm_movemask_epi8(_mm_cmpeq_epi8(
                                         _mm_loadl_epi64(reinterpret_cast<const __m128i*>(cmd.leds.data())),
                                         _mm_setzero_si128()))) ^ 0xffffu;  // bit k: LED k is lit
                __m128d maxv = _mm_setzero_pd();
                for (; k < led_count; k += 2) {
                    const __m128d p0 = _mm_sub_pd(_mm_loadu_pd(&led[k].x), origin);      // dx0, dy0
                    const __m128d p1 = _mm_sub_pd(_mm_loadu_pd(&led[k + 1].x), origin);  // dx1, dy1
                    const __m128d vx = _mm_unpacklo_pd(p0, p1), vy = _mm_unpackhi_pd(p0, p1);
                    const __m128d d2v = _mm_add_pd(_mm_mul_pd(vx, vx), _mm_mul_pd(vy, vy));
                    const __m128d in_range = _mm_cmpngt_pd(d2v, limit);  // !(d2 > range2)
                    const unsigned take = static_cast<unsigned>(_mm_movemask_pd(in_range)) & (lit >> k);
                    // max2 over the LEDs in range, lit or not (d2 >= +0, so masking the others
                    // to +0 leaves the largest): a bound on the candidates' distances, which is
                    // all the occlusion pass below needs of it.
                    maxv = _mm_max_pd(maxv, _mm_and_pd(d2v, in_range));
                    _mm_storel_pd(cand_d2 + n, d2v);
                    _mm_storel_pd(led_x + n, vx);
                    _mm_storel_pd(led_y + n, vy);
                    cand_colour[n] = cmd.leds[k];
                    n += take & 1u;
                    _mm_storeh_pd(cand_d2 + n, d2v);
                    _mm_storeh_pd(led_x + n, vx);
                    _mm_storeh_pd(led_y + n, vy);
                    cand_colour[n] = cmd.leds[k + 1];
                    n += (take >> 1) & 1u;
                }
                max2 = _mm_cvtsd_f64(_mm_max_sd(maxv, _mm_unpackhi_pd(maxv, maxv)));
            }
#endif
            for (; k < led_count; ++k) {
                const double dx = led[k].x - o.x, dy = led[k].y - o.y;
                const double dist2 = dx * dx + dy * dy;
                bool take = cmd.leds[k] != Colour::off && !(dist2 > range2);
                if (self_occlusion) {
                    const Vec2 out_dir = rotate(w.led_dirs[k], near_hx[a], near_hy[a]);
                    take = take && !((dx * out_dir.x + dy * out_dir.y) >= 0.0);  // else faces away
                }
                cand_d2[n] = dist2;
                led_x[n] = dx;
                led_y[n] = dy;
                cand_colour[n] = cmd.leds[k];
                max2 = take && dist2 > max2 ? dist2 : max2;
                n += take ? 1 : 0;
            }
        }
        cand_max2[a] = max2;
    }
    cand_begin[near_count] = static_cast<std::uint16_t>(n);

    // Occlusion: hidden by a nearer robot other than the owner.
    bool hidden[cap];
    for (std::size_t c = 0; c < n; ++c) hidden[c] = false;
    double cand_dist[cap];  // sqrt(cand_d2), filled for an owner once it has a possible occluder
    const double rr = r * r * (1.0 - 1e-9);
    const double lim = 4.0 * r * r * (1.0 + 1e-6);
    for (std::size_t a = 0; a < near_count; ++a) {
        const std::size_t cb = cand_begin[a], ce = cand_begin[a + 1];
        if (cb == ce) continue;
        const double max_dist = std::sqrt(cand_max2[a]);  // = the largest candidate distance (sqrt is monotone)
        // The neighbours that may hide one of a's candidates, listed without a branch per
        // neighbour (whether one may is unpredictable).
        std::uint32_t occluder[camera_neighbour_capacity + 1];  // + 1: written past the last taken
        std::size_t occluders = 0;
        std::size_t nb = 0;
#if defined(__SSE2__)
        {
            // Two neighbours per vector, the same IEEE operations as may_occlude(); a pair past
            // the last neighbour reads the padding, whose gap passes no test.
            const __m128d ax = _mm_set1_pd(near_x[a]), ay = _mm_set1_pd(near_y[a]), a2 = _mm_set1_pd(near_d2[a]);
            const __m128d limit = _mm_set1_pd(lim), limit_a2 = _mm_set1_pd(lim * near_d2[a]);
            const __m128d reach = _mm_set1_pd(max_dist), zero = _mm_setzero_pd();
            for (; nb < near_count; nb += 2) {
                const __m128d bx = _mm_loadu_pd(near_x + nb), by = _mm_loadu_pd(near_y + nb);
                const __m128d b2 = _mm_loadu_pd(near_d2 + nb);
                const __m128d p = _mm_add_pd(_mm_mul_pd(ax, bx), _mm_mul_pd(ay, by));
                const __m128d ex = _mm_sub_pd(bx, ax), ey = _mm_sub_pd(by, ay);
                const __m128d before = _mm_cmplt_pd(b2, limit);
                const __m128d after = _mm_cmplt_pd(_mm_add_pd(_mm_mul_pd(ex, ex), _mm_mul_pd(ey, ey)), limit);
                const __m128d beside = _mm_cmplt_pd(_mm_sub_pd(_mm_mul_pd(b2, a2), _mm_mul_pd(p, p)), limit_a2);
                const __m128d at_start = _mm_cmple_pd(p, zero), at_end = _mm_cmpge_pd(p, a2);
                const __m128d past_start = _mm_andnot_pd(at_start, _mm_or_pd(_mm_and_pd(at_end, after),
                                                                             _mm_andnot_pd(at_end, beside)));
                const __m128d may = _mm_and_pd(_mm_cmplt_pd(_mm_loadu_pd(near_gap + nb), reach),
                                               _mm_or_pd(_mm_and_pd(at_start, before), past_start));
                const auto bits = static_cast<unsigned>(_mm_movemask_pd(may));
                occluder[occluders] = static_cast<std::uint32_t>(nb);
                occluders += (bits & 1u) & (nb != a ? 1u : 0u);
                occluder[occluders] = static_cast<std::uint32_t>(nb + 1);
                occluders += (bits >> 1) & (nb + 1 != a ? 1u : 0u);
            }
        }
#endif
        for (; nb < near_count; ++nb) {
            occluder[occluders] = static_cast<std::uint32_t>(nb);
            const bool may = (nb != a) & (near_gap[nb] < max_dist) &
                             may_occlude(near_x[a], near_y[a], near_d2[a], near_x[nb], near_y[nb], near_d2[nb], lim);
            occluders += may ? 1 : 0;
        }
        if (occluders == 0) continue;
        for (std::size_t c = cb; c < ce; ++c) cand_dist[c] = std::sqrt(cand_d2[c]);
        for (std::size_t occ = 0; occ < occluders; ++occ) {
            const std::size_t b = occluder[occ];
            const double qx = near_x[b], qy = near_y[b], q2 = near_d2[b];
            for (std::size_t c = cb; c < ce; ++c) {
                const double dx = led_x[c], dy = led_y[c], len2 = cand_d2[c];
                const double proj = qx * dx + qy * dy;
                const double ex = qx - dx, ey = qy - dy;
                // Closest point of the segment: the LED end, or the interior (proj in (0, len2)).
                // (proj <= 0 would put the observer inside that robot: overlap, not occlusion.)
                const bool beyond = proj >= len2;
                const bool hit = beyond ? (ex * ex + ey * ey < rr) : (q2 * len2 - proj * proj < rr * len2);
                hidden[c] |= (near_gap[b] < cand_dist[c]) & (proj > 0.0) & hit;
            }
        }
    }
    // The sort key of the v-th visible candidate (see below).
    auto sort_key = [&](std::size_t c, std::size_t v) {
        const float f = static_cast<float>(cand_d2[c]);
        std::int32_t bits;
        std::memcpy(&bits, &f, sizeof bits);
        return (bits & ~std::int32_t{63}) | static_cast<std::int32_t>(v);
    };
    // The visible candidates in generation order. With at most 64 candidates (the usual case)
    // their keys are made in the same pass (a hidden one's is overwritten by the next).
    std::uint16_t visible[cap];
    std::int32_t key[72];  // the keys for at most 64, rounded up to whole blocks of 24 (below)
    const bool keyed = n <= 64;
    std::size_t m = 0;
    if (keyed) {
        for (std::size_t c = 0; c < n; ++c) {
            visible[m] = static_cast<std::uint16_t>(c);
            key[m] = sort_key(c, m);
            m += hidden[c] ? 0 : 1;
        }
    } else {
        for (std::size_t c = 0; c < n; ++c) {
            visible[m] = static_cast<std::uint16_t>(c);
            m += hidden[c] ? 0 : 1;
        }
    }

    // Nearest first. The sort key is the squared distance as a float with its 6 low mantissa
    // bits replaced by the candidate's position in generation order (so distances equal to within
    // 1e-5 relative come in generation order); positive floats order like their bit patterns, so
    // keys are compared as integers. It is a total order, so the result does not depend on how
    // it is computed: for the usual few dozen candidates each rank is counted branch-free (a
    // comparison sort's branches are unpredictable and cost more), beyond that a sort is used.
    // Only ranks below `need` are used when no blob can be missed.
    const std::size_t need = miss > 0.0 ? m : (m < max_blobs ? m : max_blobs);
    std::uint16_t order[cap];
    order[0] = 0;  // GCC cannot see that ranks [0, need) are all written below (-Wmaybe-uninitialized)
    if (m <= 64) {
        // Ranks are counted a block of 24 candidates at a time (the usual count fits one
        // block): each key[j] is compared with the whole block at once and the counts stay in
        // vector registers (no per-candidate horizontal sum). The block is padded with keys
        // above any real one (squared distances are far below float bit pattern 0x7fffffff);
        // the padding's counts are not used.
        constexpr std::size_t block = 24;
        const std::size_t padded = (m + block - 1) / block * block;
        if (!keyed)
            for (std::size_t v = 0; v < m; ++v) key[v] = sort_key(visible[v], v);
        for (std::size_t v = m; v < padded; ++v) key[v] = std::numeric_limits<std::int32_t>::max();
        for (std::size_t v0 = 0; v0 < padded; v0 += block) {
            std::int32_t rank[block];
#if defined(SWARMBOT_MOCK_AVX2)
            if (camera_uses_avx2())
                count_ranks_avx2<block>(key, m, key + v0, rank);
            else
#endif
                count_ranks<block>(key, m, key + v0, rank);
            const std::size_t lanes = m - v0 < block ? m - v0 : block;
            for (std::size_t l = 0; l < lanes; ++l)
                if (static_cast<std::size_t>(rank[l]) < need) order[rank[l]] = visible[v0 + l];
        }
    } else {
        // Same order with a wider index field.
        std::uint64_t wide_key[cap];
        for (std::size_t v = 0; v < m; ++v) {
            const float f = static_cast<float>(cand_d2[visible[v]]);
            std::uint32_t bits;
            std::memcpy(&bits, &f, sizeof bits);
            wide_key[v] = (static_cast<std::uint64_t>(bits & ~std::uint32_t{63}) << 32) | v;
        }
        std::partial_sort(wide_key, wide_key + need, wide_key + m);
        for (std::size_t v = 0; v < need; ++v) order[v] = visible[wide_key[v] & 0xFFFFu];
    }

    // The kept candidates in rank order: the first `need` without misses, else those the noise
    // spares (drawn in rank order, up to max_blobs kept); then their bearings and distances.
    const std::uint16_t* kept_c = order;
    std::uint16_t spared[max_blobs];
    std::size_t kept = need;
    if (miss > 0.0) {
        kept = 0;
        for (std::size_t rank = 0; rank < need && kept < max_blobs; ++rank) {
            if (noise.chance(static_cast<float>(miss))) continue;
            spared[kept++] = order[rank];
        }
        kept_c = spared;
    }
    float bearing[max_blobs], distance[max_blobs];
#if defined(SWARMBOT_MOCK_AVX2)
    if (camera_uses_avx2())
        blob_geometry_avx2(led_x, led_y, cand_d2, kept_c, kept, self.heading, bearing, distance);
    else
#endif
        blob_geometry(led_x, led_y, cand_d2, kept_c, kept, self.heading, bearing, distance);
    for (std::size_t k = 0; k < kept; ++k) {
        Blob& blob = out.blobs[k];
        blob.colour = cand_colour[kept_c[k]];
        blob.bearing = bearing[k];
        blob.distance = distance[k];
    }
    out.count = static_cast<std::uint8_t>(kept);
    for (std::size_t k = kept; k < max_blobs; ++k) out.blobs[k] = Blob{};
    out.complete = true;
    out.light_visible = true;
    out.light_bearing = light_bearing(w, i);
}

}  // namespace swarmbot::mock

#undef SWARMBOT_MOCK_AVX2  // this header's own switch: not left defined for the files that include it

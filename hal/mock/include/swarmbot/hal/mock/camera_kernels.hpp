// SPDX-License-Identifier: MIT
#pragma once
// The camera's inner loops (camera_sensor.hpp), each behind a scalar-shaped signature (arrays
// and scalars in, arrays out) with its scalar twin beside it. The vector kernels do the same
// IEEE operations as their twins, lane by lane and in the same order, so every path gives the
// same results bit for bit (tests/mock/test_camera_reference.cpp checks the camera on both).

#include <array>
#include <cmath>
#include <cstddef>
#include <cstdint>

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
#include "swarmbot/hal/mock/geometry.hpp"

namespace swarmbot::mock {

// Whether the camera computes blob geometry and ranks with the AVX2 kernels (x86-64 CPUs with
// AVX2) or the SSE2 ones. Both give the same results; tests clear it to check the SSE2 path too.
inline bool& camera_uses_avx2() {
#if defined(SWARMBOT_MOCK_AVX2)
    static bool use = (__builtin_cpu_init(), __builtin_cpu_supports("avx2") != 0);
#else
    static bool use = false;
#endif
    return use;
}

// ---- lit LEDs in range ---------------------------------------------------------------------------
// Where a robot's candidate LEDs are appended: offset from the observer, squared distance, colour.
struct CandidateColumns {
    double* d2;
    double* x;
    double* y;
    Colour* colour;
};

// Appends at n the LEDs k of one robot (world positions led[k], colours colour[k]) that are lit
// and within range2 of the observer at o, and returns a bound on their squared distances (the
// largest of them, 0 if none). With `facing` (the LEDs' outward directions in the turret frame,
// rotated by the owner's heading_dir) an LED facing away from the observer is not taken
// (sbot.camera_self_occlusion). Branch-free: every LED is written at n, and n advances past the
// ones taken (whether an LED is in range is unpredictable; a mispredicted branch costs more).
inline double append_lit_leds_scalar(const Vec2* led, const Colour* colour, Vec2 o, double range2,
                                     const Vec2* facing, Vec2 heading_dir, CandidateColumns out, std::size_t& n) {
    double max2 = 0.0;
    for (std::size_t k = 0; k < led_count; ++k) {
        const double dx = led[k].x - o.x, dy = led[k].y - o.y;
        const double dist2 = dx * dx + dy * dy;
        bool take = colour[k] != Colour::off && !(dist2 > range2);
        if (facing != nullptr) {
            const Vec2 out_dir = rotate(facing[k], heading_dir.x, heading_dir.y);
            take = take && !((dx * out_dir.x + dy * out_dir.y) >= 0.0);  // else faces away
        }
        out.d2[n] = dist2;
        out.x[n] = dx;
        out.y[n] = dy;
        out.colour[n] = colour[k];
        max2 = take && dist2 > max2 ? dist2 : max2;
        n += take ? 1 : 0;
    }
    return max2;
}

#if defined(__SSE2__)
// append_lit_leds_scalar() without `facing`, two LEDs per vector: the same IEEE operations. The
// bound returned is the largest squared distance of the LEDs in range, lit or not (d2 >= +0, so
// masking the others to +0 leaves the largest): all the occlusion pass needs of it.
inline double append_lit_leds_sse2(const Vec2* led, const Colour* colour, Vec2 o, double range2, CandidateColumns out,
                                   std::size_t& n) {
    const __m128d origin = _mm_set_pd(o.y, o.x), limit = _mm_set1_pd(range2);
    const unsigned lit = static_cast<unsigned>(_mm_movemask_epi8(_mm_cmpeq_epi8(
                             _mm_loadl_epi64(reinterpret_cast<const __m128i*>(colour)), _mm_setzero_si128()))) ^
                         0xffffu;  // bit k: LED k is lit
    __m128d maxv = _mm_setzero_pd();
    for (std::size_t k = 0; k < led_count; k += 2) {
        const __m128d p0 = _mm_sub_pd(_mm_loadu_pd(&led[k].x), origin);      // dx0, dy0
        const __m128d p1 = _mm_sub_pd(_mm_loadu_pd(&led[k + 1].x), origin);  // dx1, dy1
        const __m128d vx = _mm_unpacklo_pd(p0, p1), vy = _mm_unpackhi_pd(p0, p1);
        const __m128d d2v = _mm_add_pd(_mm_mul_pd(vx, vx), _mm_mul_pd(vy, vy));
        const __m128d in_range = _mm_cmpngt_pd(d2v, limit);  // !(d2 > range2)
        const unsigned take = static_cast<unsigned>(_mm_movemask_pd(in_range)) & (lit >> k);
        maxv = _mm_max_pd(maxv, _mm_and_pd(d2v, in_range));
        _mm_storel_pd(out.d2 + n, d2v);
        _mm_storel_pd(out.x + n, vx);
        _mm_storel_pd(out.y + n, vy);
        out.colour[n] = colour[k];
        n += take & 1u;
        _mm_storeh_pd(out.d2 + n, d2v);
        _mm_storeh_pd(out.x + n, vx);
        _mm_storeh_pd(out.y + n, vy);
        out.colour[n] = colour[k + 1];
        n += (take >> 1) & 1u;
    }
    return _mm_cvtsd_f64(_mm_max_sd(maxv, _mm_unpackhi_pd(maxv, maxv)));
}
#endif

// The kernel for this build: SSE2 pairs where there is no `facing` test, else the scalar twin.
[[gnu::always_inline]] inline double append_lit_leds(const Vec2* led, const Colour* colour, Vec2 o, double range2,
                                                     const Vec2* facing, Vec2 heading_dir, CandidateColumns out,
                                                     std::size_t& n) {
#if defined(__SSE2__)
    if (facing == nullptr) return append_lit_leds_sse2(led, colour, o, range2, out, n);
#endif
    return append_lit_leds_scalar(led, colour, o, range2, facing, heading_dir, out, n);
}

// ---- possible occluders ----------------------------------------------------------------------------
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

// The neighbours nb != a, nb in [0, count), that may hide one of neighbour a's candidates
// (gap[nb] < reach, the largest candidate distance, and may_occlude()), listed in occluder[]
// (count + 1 slots: one is written past the last taken); returns how many. The columns x, y, d2,
// gap (relative centre, its squared distance, centre distance - radius) have count + 1 entries,
// the last a padding that passes no test (gap +infinity). Listed without a branch per neighbour
// (whether one may occlude is unpredictable).
inline std::size_t possible_occluders_scalar(const double* x, const double* y, const double* d2, const double* gap,
                                             std::size_t count, std::size_t a, double reach, double lim,
                                             std::uint32_t* occluder) {
    std::size_t occluders = 0;
    for (std::size_t nb = 0; nb < count; ++nb) {
        occluder[occluders] = static_cast<std::uint32_t>(nb);
        const bool may = (nb != a) & (gap[nb] < reach) & may_occlude(x[a], y[a], d2[a], x[nb], y[nb], d2[nb], lim);
        occluders += may ? 1 : 0;
    }
    return occluders;
}

#if defined(__SSE2__)
// possible_occluders_scalar(), two neighbours per vector, the same IEEE operations as
// may_occlude(); a pair past the last neighbour reads the padding.
inline std::size_t possible_occluders_sse2(const double* x, const double* y, const double* d2, const double* gap,
                                           std::size_t count, std::size_t a, double reach, double lim,
                                           std::uint32_t* occluder) {
    std::size_t occluders = 0;
    const __m128d ax = _mm_set1_pd(x[a]), ay = _mm_set1_pd(y[a]), a2 = _mm_set1_pd(d2[a]);
    const __m128d limit = _mm_set1_pd(lim), limit_a2 = _mm_set1_pd(lim * d2[a]);
    const __m128d reach_v = _mm_set1_pd(reach), zero = _mm_setzero_pd();
    for (std::size_t nb = 0; nb < count; nb += 2) {
        const __m128d bx = _mm_loadu_pd(x + nb), by = _mm_loadu_pd(y + nb);
        const __m128d b2 = _mm_loadu_pd(d2 + nb);
        const __m128d p = _mm_add_pd(_mm_mul_pd(ax, bx), _mm_mul_pd(ay, by));
        const __m128d ex = _mm_sub_pd(bx, ax), ey = _mm_sub_pd(by, ay);
        const __m128d before = _mm_cmplt_pd(b2, limit);
        const __m128d after = _mm_cmplt_pd(_mm_add_pd(_mm_mul_pd(ex, ex), _mm_mul_pd(ey, ey)), limit);
        const __m128d beside = _mm_cmplt_pd(_mm_sub_pd(_mm_mul_pd(b2, a2), _mm_mul_pd(p, p)), limit_a2);
        const __m128d at_start = _mm_cmple_pd(p, zero), at_end = _mm_cmpge_pd(p, a2);
        const __m128d past_start = _mm_andnot_pd(at_start, _mm_or_pd(_mm_and_pd(at_end, after),
                                                                     _mm_andnot_pd(at_end, beside)));
        const __m128d may = _mm_and_pd(_mm_cmplt_pd(_mm_loadu_pd(gap + nb), reach_v),
                                       _mm_or_pd(_mm_and_pd(at_start, before), past_start));
        const auto bits = static_cast<unsigned>(_mm_movemask_pd(may));
        occluder[occluders] = static_cast<std::uint32_t>(nb);
        occluders += (bits & 1u) & (nb != a ? 1u : 0u);
        occluder[occluders] = static_cast<std::uint32_t>(nb + 1);
        occluders += (bits >> 1) & (nb + 1 != a ? 1u : 0u);
    }
    return occluders;
}
#endif

// The kernel for this build.
[[gnu::always_inline]] inline std::size_t possible_occluders(const double* x, const double* y, const double* d2,
                                                             const double* gap, std::size_t count, std::size_t a,
                                                             double reach, double lim, std::uint32_t* occluder) {
#if defined(__SSE2__)
    return possible_occluders_sse2(x, y, d2, gap, count, a, reach, lim, occluder);
#else
    return possible_occluders_scalar(x, y, d2, gap, count, a, reach, lim, occluder);
#endif
}

// ---- bearings and distances of the kept blobs ------------------------------------------------------
// For the candidates c = index[k], k in [0, n): bearing[k] = wrap_angle_as<float>(fast_atan2(y[c],
// x[c]) - heading) and distance[k] = float(sqrt(d2[c])) (d2 >= 0), the arithmetic of every kept
// blob. This is the scalar twin, the reference the vector kernels match.
inline void blob_geometry_scalar(const double* x, const double* y, const double* d2, const std::uint16_t* index,
                                 std::size_t n, double heading, float* bearing, float* distance) {
    for (std::size_t k = 0; k < n; ++k) {
        const std::size_t c = index[k];
        bearing[k] = wrap_angle_as<float>(fast_atan2(y[c], x[c]) - heading);
        distance[k] = static_cast<float>(std::sqrt(d2[c]));
    }
}

#if defined(__SSE2__)
// blob_geometry_scalar() with SSE2 (every x86-64): pairs are computed in the two lanes of a
// vector: each lane does the same IEEE operations as the scalar functions, in the same order, so the results are the same
// bit for bit, and masks replace the branches (the quadrant of a blob is unpredictable, so
// they were mispredicted often). The selects are exact: max/min return the operand the scalar
// comparisons pick; v - (mask & c) and v + (mask & c) are v where the mask is clear (adding
// +0.0 is exact but for v = -0.0, which cannot occur where it is used); negation is an exclusive
// or of the sign bit. A pair with an angle more than one turn out (wrap_angle's fmod case,
// which a difference of two wrapped angles never reaches) and an odd last one go through the
// scalar twin.
inline void blob_geometry_sse2(const double* x, const double* y, const double* d2, const std::uint16_t* index,
                               std::size_t n, double heading, float* bearing, float* distance) {
    std::size_t k = 0;
    const __m128d sign = _mm_set1_pd(-0.0), zero = _mm_setzero_pd();
    const __m128d half_pi = _mm_set1_pd(0.5 * pi_d), pi = _mm_set1_pd(pi_d), minus_pi = _mm_set1_pd(-pi_d);
    const __m128d two_pi = _mm_set1_pd(two_pi_d), four_pi = _mm_set1_pd(2.0 * two_pi_d);
    const __m128d minus_two_pi = _mm_set1_pd(-two_pi_d), h = _mm_set1_pd(heading);
    const __m128 pi_f = _mm_set1_ps(swarmbot::pi), two_pi_f = _mm_set1_ps(2.0f * swarmbot::pi);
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
                bearing[l] = wrap_angle_as<float>(fast_atan2(y[index[l]], x[index[l]]) - heading);
        } else {
            __m128d w = _mm_sub_pd(t, _mm_and_pd(_mm_cmpge_pd(t, two_pi), two_pi));  // t - 2 pi (>= +0), or t
            w = _mm_add_pd(w, _mm_and_pd(_mm_cmplt_pd(w, zero), two_pi));         // w < 0: w + 2 pi
            w = _mm_sub_pd(w, pi);
            w = _mm_sub_pd(w, _mm_and_pd(_mm_cmpge_pd(w, pi), two_pi));  // w >= pi: -pi (pi - 2 pi is exact)
            w = _mm_or_pd(_mm_and_pd(in_range, b), _mm_andnot_pd(in_range, w));
            // wrap_angle_as<float>: round to float, keep the half-open range (pi_f - 2 pi_f = -pi_f exactly).
            __m128 f = _mm_cvtpd_ps(w);
            f = _mm_sub_ps(f, _mm_and_ps(_mm_cmpge_ps(f, pi_f), two_pi_f));
            _mm_storel_pi(reinterpret_cast<__m64*>(bearing + k), f);
        }
        // sqrtpd is the same correctly rounded square root as std::sqrt (whose argument is >= 0).
        _mm_storel_pi(reinterpret_cast<__m64*>(distance + k), _mm_cvtpd_ps(_mm_sqrt_pd(vd)));
    }
    blob_geometry_scalar(x, y, d2, index + k, n - k, heading, bearing + k, distance + k);
}
#endif


#if defined(SWARMBOT_MOCK_AVX2)
// blob_geometry_sse2() four lanes at a time, for CPUs with AVX2 (chosen at run time, see
// camera_uses_avx2()): the same operations lane by lane as the SSE2 pairs above, with blends for
// the masked selects (a blend returns one operand exactly), so the results are the same bit for
// bit. The last n % 4 go through blob_geometry_sse2().
__attribute__((target("avx2"))) inline void blob_geometry_avx2(const double* x, const double* y, const double* d2,
                                                               const std::uint16_t* index, std::size_t n,
                                                               double heading, float* bearing, float* distance) {
    std::size_t k = 0;
    const __m256d sign = _mm256_set1_pd(-0.0), zero = _mm256_setzero_pd();
    const __m256d half_pi = _mm256_set1_pd(0.5 * pi_d), pi = _mm256_set1_pd(pi_d), minus_pi = _mm256_set1_pd(-pi_d);
    const __m256d two_pi = _mm256_set1_pd(two_pi_d), four_pi = _mm256_set1_pd(2.0 * two_pi_d);
    const __m256d minus_two_pi = _mm256_set1_pd(-two_pi_d), h = _mm256_set1_pd(heading);
    const __m128 pi_f = _mm_set1_ps(swarmbot::pi), two_pi_f = _mm_set1_ps(2.0f * swarmbot::pi);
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
                bearing[l] = wrap_angle_as<float>(fast_atan2(y[index[l]], x[index[l]]) - heading);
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
    blob_geometry_sse2(x, y, d2, index + k, n - k, heading, bearing + k, distance + k);
}
#endif


// The kernel for this CPU.
inline void blob_geometry(const double* x, const double* y, const double* d2, const std::uint16_t* index,
                          std::size_t n, double heading, float* bearing, float* distance) {
#if defined(SWARMBOT_MOCK_AVX2)
    if (camera_uses_avx2()) return blob_geometry_avx2(x, y, d2, index, n, heading, bearing, distance);
#endif
#if defined(__SSE2__)
    blob_geometry_sse2(x, y, d2, index, n, heading, bearing, distance);
#else
    blob_geometry_scalar(x, y, d2, index, n, heading, bearing, distance);
#endif
}

// ---- ranks ---------------------------------------------------------------------------------------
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


// The kernel for this CPU.
template <std::size_t Block>
[[gnu::always_inline]] inline void rank_block(const std::int32_t* keys, std::size_t m, const std::int32_t* block_keys,
                                              std::int32_t* rank) {
#if defined(SWARMBOT_MOCK_AVX2)
    if (camera_uses_avx2()) return count_ranks_avx2<Block>(keys, m, block_keys, rank);
#endif
    count_ranks<Block>(keys, m, block_keys, rank);
}

}  // namespace swarmbot::mock

#undef SWARMBOT_MOCK_AVX2  // this header's own switch: not left defined for the files that include it

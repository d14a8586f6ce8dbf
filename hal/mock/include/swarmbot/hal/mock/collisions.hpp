#pragma once
// Non-overlap of bodies and walls, resolved by projection.
//
// After each motion substep, every pair of robots of different bodies that overlap (centre
// distance < 2 radius) is pushed apart along the line of centres by the penetration depth:
// half each when both bodies can move, all of it by the movable one when the other has toppled
// (toppled bodies are fixed); a push that would cross a wall stops at the wall and the other
// body takes the rest. A push translates the whole body, never rotates it, so swarm-bots stay
// exactly rigid. Then each body is translated back inside the walls. These two passes are
// repeated sim.collision_iterations times (Gauss-Seidel style: each push is applied at once, so
// a later pair sees it) until no pair overlapped by more than sim.collision_tolerance, at most
// sim.collision_iterations times. Robots of one swarm-bot never collide with each other.

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstdint>

#include "swarmbot/hal/mock/geometry.hpp"
#include "swarmbot/hal/mock/world_state.hpp"

namespace swarmbot::mock {

inline void translate_body(WorldState& w, std::size_t b, Vec2 d) {
    for (std::uint32_t k = w.body_start[b]; k < w.body_start[b + 1]; ++k) {
        RobotState& r = w.robots[w.body_members[k]];
        r.position = r.position + d;
    }
}

inline bool body_fixed(const WorldState& w, std::size_t b) { return w.robots[w.body_members[w.body_start[b]]].toppled; }

// Translate body b by d, then back inside the walls if that pushed it through one. Returns the
// displacement actually made. Used by the pair pass so that walls are immovable there too: a
// robot squeezed against a wall stays put and its neighbour takes the whole push, which makes
// pile-ups against walls converge in a few passes instead of creeping.
inline Vec2 wall_shift(const WorldState& w, std::size_t b) {
    const double r = w.radius();
    const double x_max = w.params.arena_length - r, y_max = w.params.arena_width - r;
    double lo_x = 0.0, hi_x = 0.0, lo_y = 0.0, hi_y = 0.0;  // needed shifts
    for (std::uint32_t k = w.body_start[b]; k < w.body_start[b + 1]; ++k) {
        const Vec2 p = w.robots[w.body_members[k]].position;
        lo_x = std::max(lo_x, r - p.x);
        hi_x = std::max(hi_x, p.x - x_max);
        lo_y = std::max(lo_y, r - p.y);
        hi_y = std::max(hi_y, p.y - y_max);
    }
    return {lo_x > 0.0 ? lo_x : -hi_x, lo_y > 0.0 ? lo_y : -hi_y};
}

inline Vec2 translate_within_walls(WorldState& w, std::size_t b, Vec2 d) {
    translate_body(w, b, d);
    const Vec2 back = wall_shift(w, b);
    if (back.x != 0.0 || back.y != 0.0) translate_body(w, b, back);
    return d + back;
}

// One pass over robot pairs (in cell order, for cache locality). Returns the largest
// penetration found (m).
inline double separate_pairs(WorldState& w) {
    const double r2 = 2.0 * w.radius();
    const double r2sq = r2 * r2;
    const double cand = w.contact_range(), cand_sq = cand * cand;  // stale-entry reject distance
    double worst = 0.0;
    const GridEntry* entries = w.contact_grid.entries().data();
    for (std::size_t k = 0; k < w.contact_grid.size(); ++k) {
        const GridEntry& ei = entries[k];
        const std::size_t i = ei.index;
        const std::uint32_t bi = ei.body;
        w.contact_grid.for_each_near(ei.position, [&](const GridEntry& ej) {
            const std::size_t j = ej.index;
            if (j <= i || ej.body == bi) return;
            if ((ej.position - ei.position).norm2() >= cand_sq) return;
            const std::uint32_t bj = ej.body;
            Vec2 d = w.robots[j].position - w.robots[i].position;
            const double dist2 = d.norm2();
            if (dist2 >= r2sq) return;
            const bool fi = body_fixed(w, bi), fj = body_fixed(w, bj);
            if (fi && fj) return;
            double dist = std::sqrt(dist2);
            Vec2 n;
            if (dist > 1e-12) {
                n = d * (1.0 / dist);
            } else {
                n = unit(0.5 + 0.1 * static_cast<double>(j - i));  // coincident: any fixed direction
                dist = 0.0;
            }
            const double pen = r2 - dist;
            if (pen > worst) worst = pen;
            // Each movable body takes its share; what a wall stops one body from taking, the
            // other takes (and then the first again, if the second is stopped too).
            double rest = pen;
            if (!fi) rest += translate_within_walls(w, bi, n * (-pen * (fj ? 1.0 : 0.5))).dot(n);
            if (!fj && rest > 0.0) rest -= translate_within_walls(w, bj, n * rest).dot(n);
            if (!fi && rest > 0.0) translate_within_walls(w, bi, n * (-rest));
        });
    }
    return worst;
}

// Translate each movable body back inside the arena walls.
inline void keep_inside_walls(WorldState& w) {
    const double r = w.radius();
    const double x_max = w.params.arena_length - r, y_max = w.params.arena_width - r;
    for (std::size_t b = 0; b < w.body_count; ++b) {
        if (body_fixed(w, b)) continue;
        if (w.body_size(b) == 1) {
            // A lone robot clear of every wall: wall_shift() would return zero (it shifts only
            // where one of these differences is positive), so skip it.
            const Vec2 p = w.robots[w.body_members[w.body_start[b]]].position;
            if (!(r - p.x > 0.0) && !(p.x - x_max > 0.0) && !(r - p.y > 0.0) && !(p.y - y_max > 0.0)) continue;
        }
        const Vec2 d = wall_shift(w, b);
        if (d.x != 0.0 || d.y != 0.0) translate_body(w, b, d);
    }
}

// Needs a current contact_grid.
inline void resolve_collisions(WorldState& w) {
    for (int it = 0; it < w.params.sim.collision_iterations; ++it) {
        // In a pile-up robots can be pushed further than the candidate margin over several
        // passes: refresh the grid entries before every pass after the first.
        if (it > 0) w.rebuild_contact_grid();
        const double worst = separate_pairs(w);
        keep_inside_walls(w);
        if (worst <= w.params.sim.collision_tolerance) break;
    }
}

// Largest overlap between robots of different bodies, or of a robot with a wall (m); O(n) via
// the grid (which must be current: entries within one cell of the true positions). For tests
// and diagnostics.
inline double max_overlap(const WorldState& w) {
    const double r = w.radius(), r2 = 2.0 * r;
    double worst = 0.0;
    for (std::size_t i = 0; i < w.size(); ++i) {
        const Vec2 p = w.robots[i].position;
        worst = std::max({worst, r - p.x, p.x - (w.params.arena_length - r), r - p.y, p.y - (w.params.arena_width - r)});
        w.grid.for_each_near(p, [&](const GridEntry& e) {
            const std::size_t j = e.index;
            if (j <= i || w.body_of[j] == w.body_of[i]) return;
            worst = std::max(worst, r2 - (w.robots[j].position - p).norm());
        });
    }
    return worst;
}

}  // namespace swarmbot::mock

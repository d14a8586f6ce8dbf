// SPDX-License-Identifier: MIT
#pragma once
// Non-overlap of bodies and walls, resolved by projection.
//
// After each motion substep, every pair of robots of different bodies that overlap (centre
// distance < 2 radius) is pushed apart along the line of centres by the penetration depth,
// shared in inverse proportion to the bodies' masses when both can move (equal s-bots: a body
// of n s-bots takes n_other / (n + n_other) of it, so two lone s-bots take half each and a lone
// s-bot pushing a swarm-bot of two moves it a third as far as a lone one; before, every body
// took half, and a lone s-bot pushed a waiting swarm-bot of any size as easily as a lone
// s-bot), all of it by the movable one when the other has toppled (toppled bodies are fixed);
// a push that would cross a wall stops at the wall and the other body takes the rest. A push
// translates the whole body, never rotates it, so swarm-bots stay exactly rigid. Then each body is translated back inside the walls. These two passes are
// repeated sim.collision_iterations times (Gauss-Seidel style: each push is applied at once, so
// a later pair sees it) until no pair overlapped by more than sim.collision_tolerance, at most
// sim.collision_iterations times. Robots of one swarm-bot never collide with each other.
//
// Cost: a pass after the first visits only the robots near those that moved since the previous
// pass began (a few dozen in a swarm of thousands), with the same result as a pass over every
// robot: see separate_pairs_after_moves().

#include <algorithm>
#include <bit>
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
        w.collision.note_moved(w.body_members[k]);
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

// The pairs of the robot at position k of the contact grid with the robots of higher index
// around it (the 3 x 3 cells), in grid order: each pair that overlaps is pushed apart. Returns
// the largest penetration found (m; 0 when none).
inline double separate_entry(WorldState& w, std::size_t k) {
    const double r2 = 2.0 * w.radius();
    const double r2sq = r2 * r2;
    const double cand = w.contact_range(), cand_sq = cand * cand;  // stale-entry reject distance
    double worst = 0.0;
    const GridEntry& ei = w.contact_grid.entries()[k];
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
        const double size_i = static_cast<double>(w.body_size(bi)), size_j = static_cast<double>(w.body_size(bj));
        const double share_i = fj ? 1.0 : size_j / (size_i + size_j);  // inverse mass (equal s-bots)
        if (!fi) rest += translate_within_walls(w, bi, n * (-pen * share_i)).dot(n);
        if (!fj && rest > 0.0) rest -= translate_within_walls(w, bj, n * rest).dot(n);
        if (!fi && rest > 0.0) translate_within_walls(w, bi, n * (-rest));
    });
    return worst;
}

// One pass over robot pairs (in cell order, for cache locality). Returns the largest
// penetration found (m).
inline double separate_pairs(WorldState& w) {
    double worst = 0.0;
    for (std::size_t k = 0; k < w.contact_grid.size(); ++k) worst = std::max(worst, separate_entry(w, k));
    return worst;
}

// Marks for a visit the contact-grid positions in the 3 x 3 cells around robot's entry.
inline void mark_around(WorldState& w, std::uint32_t robot) {
    const SpatialGrid& g = w.contact_grid;
    CollisionScratch& s = w.collision;
    g.for_each_near(g.entries()[g.slot_of(robot)].position, [&](const GridEntry& e) {
        const std::size_t slot = g.position_of(e);
        s.visit[slot >> 6] |= std::uint64_t{1} << (slot & 63);
    });
}

// Visits, in grid order, the positions marked in collision.visit and those around every robot
// the visits move (after the current position); returns the largest penetration found (m).
inline double separate_marked_pairs(WorldState& w) {
    CollisionScratch& s = w.collision;
    double worst = 0.0;
    std::size_t marked = s.moved_now_count;  // robots moved by this pass whose cells are marked
    for (std::size_t word = 0; word < s.visit.size(); ++word) {
        while (s.visit[word] != 0) {
            const std::uint64_t bits = s.visit[word];
            const std::size_t bit = static_cast<std::size_t>(std::countr_zero(bits));
            worst = std::max(worst, separate_entry(w, word * 64 + bit));
            for (; marked < s.moved_now_count; ++marked) mark_around(w, s.moved_now[marked]);
            // Positions up to this one are behind: only later ones are still to visit.
            s.visit[word] &= ~((std::uint64_t{2} << bit) - 1);
        }
    }
    return worst;
}

// The same pass, for a pass after the first, visiting only the grid positions where a pair may
// overlap. A pair of robots that neither the previous pass nor this one (so far) moved cannot:
// both stood still through the previous pass, whose grid entries were their positions then, so
// if they overlapped (centre distance < 2 radius, less than the candidate distance and the cell
// size) that pass met them and pushed them apart, moving them (toppled pairs, which it leaves
// overlapping, are left here too). A pair is met at the position of its lower-index robot, in the
// 3 x 3 cells around it; so this pass visits, in grid order, the positions in the 3 x 3 cells
// around every robot the previous pass moved, and around every robot this pass moves (those after
// the current position). Every other position's pairs are left alone by a full pass too, so the
// pushes, their order and the largest penetration are those of separate_pairs().
inline double separate_pairs_after_moves(WorldState& w) {
    CollisionScratch& s = w.collision;
    std::fill(s.visit.begin(), s.visit.end(), std::uint64_t{0});
    for (std::size_t m = 0; m < s.moved_before_count; ++m) mark_around(w, s.moved_before[m]);
    return separate_marked_pairs(w);
}

// Whether some pair of the robot at contact-grid position k with a robot of higher index passes
// the tests before separate_entry(k)'s push (other body, entry within the candidate distance,
// centres nearer than 2 radius). Reads only.
inline bool entry_overlaps(const WorldState& w, std::size_t k) {
    const double r2 = 2.0 * w.radius(), r2sq = r2 * r2;
    const double cand = w.contact_range(), cand_sq = cand * cand;
    const GridEntry& ei = w.contact_grid.entries()[k];
    const Vec2 pi = w.robots[ei.index].position;
    bool any = false;
    w.contact_grid.for_each_near(ei.position, [&](const GridEntry& ej) {
        if (any || ej.index <= ei.index || ej.body == ei.body) return;
        if ((ej.position - ei.position).norm2() >= cand_sq) return;
        any = (w.robots[ej.index].position - pi).norm2() < r2sq;
    });
    return any;
}

// The visit words [first, last) of the first pass, for separate_marked_pairs(): bit p set when
// entry_overlaps(p). Each word is written whole, so ranges of words can be marked on different
// threads.
inline void mark_overlapping(WorldState& w, std::size_t first, std::size_t last) {
    const std::size_t n = w.contact_grid.size();
    for (std::size_t word = first; word < last; ++word) {
        std::uint64_t bits = 0;
        const std::size_t end = std::min(n, word * 64 + 64);
        for (std::size_t p = word * 64; p < end; ++p) bits |= static_cast<std::uint64_t>(entry_overlaps(w, p)) << (p & 63);
        w.collision.visit[word] = bits;
    }
}
inline std::size_t visit_words(const WorldState& w) { return w.collision.visit.size(); }

// Translate body b back inside the arena walls if it is movable and crosses one. Returns how
// far it moved (m; 0 when it did not).
inline double keep_body_inside_walls(WorldState& w, std::size_t b) {
    if (body_fixed(w, b)) return 0.0;
    if (w.body_size(b) == 1) {
        // A lone robot clear of every wall: wall_shift() would return zero (it shifts only
        // where one of these differences is positive), so skip it.
        const double r = w.radius();
        const double x_max = w.params.arena_length - r, y_max = w.params.arena_width - r;
        const Vec2 p = w.robots[w.body_members[w.body_start[b]]].position;
        if (!(r - p.x > 0.0) && !(p.x - x_max > 0.0) && !(r - p.y > 0.0) && !(p.y - y_max > 0.0)) return 0.0;
    }
    const Vec2 d = wall_shift(w, b);
    if (d.x == 0.0 && d.y == 0.0) return 0.0;
    translate_body(w, b, d);
    return d.norm();
}

// Translate each movable body back inside the arena walls. Returns the largest move (m).
inline double keep_inside_walls(WorldState& w) {
    double moved = 0.0;
    for (std::size_t b = 0; b < w.body_count; ++b) moved = std::max(moved, keep_body_inside_walls(w, b));
    return moved;
}

// The same after a pass after the first, for the bodies of the robots this pass or the previous
// one moved: any other body stood still since the previous pass found it inside the walls (a
// body that pass translated back is among those it moved, and is checked again: rounding may
// leave it a hair outside). Each body's translation depends on its own members only, so the
// order does not matter. Returns the largest move (m).
inline double keep_moved_inside_walls(WorldState& w) {
    double moved = 0.0;
    CollisionScratch& s = w.collision;
    auto check = [&w, &s, &moved](std::uint32_t robot) {
        const std::uint32_t b = w.body_of[robot];
        if (s.body_mark[b] != 0) return;
        s.body_mark[b] = 1;
        moved = std::max(moved, keep_body_inside_walls(w, b));
    };
    for (std::size_t m = 0; m < s.moved_before_count; ++m) check(s.moved_before[m]);
    for (std::size_t m = 0; m < s.moved_now_count; ++m) check(s.moved_now[m]);  // grows as bodies move
    for (std::size_t m = 0; m < s.moved_before_count; ++m) s.body_mark[w.body_of[s.moved_before[m]]] = 0;
    for (std::size_t m = 0; m < s.moved_now_count; ++m) s.body_mark[w.body_of[s.moved_now[m]]] = 0;
    return moved;
}

// How resolve_collisions() makes its first pair pass: over every position (full), or over
// those the caller marked with mark_overlapping() (every visit word) and those around the robots
// it moves (marked: the same pushes in the same order, since a position whose robots stood still
// and did not overlap at the start of the pass has nothing to push; the marking reads only, so
// it can run on several threads).
enum class FirstPass : std::uint8_t { full, marked };

// Needs a current contact_grid.
inline void resolve_collisions(WorldState& w, FirstPass first = FirstPass::full) {
    w.collision.start_pass();  // the first pass: every robot may have moved (move_bodies)
    for (int it = 0; it < w.params.sim.collision_iterations; ++it) {
        // A pass is done when no pair overlapped and no body had to be moved back inside the
        // walls: a body the motion took through a wall is moved back by the wall pass, after the
        // pair pass, and may land on a neighbour the pair pass did not see it touch.
        double worst = 0.0;
        if (it == 0) {
            worst = first == FirstPass::marked ? separate_marked_pairs(w) : separate_pairs(w);
            worst = std::max(worst, keep_inside_walls(w));
        } else {
            w.collision.start_pass();
            // In a pile-up robots can be pushed further than the candidate margin over several
            // passes: refresh the grid entries before every pass after the first (those of the
            // robots the previous pass moved: the others are unchanged).
            w.refresh_contact_grid(w.collision.moved_before.data(), w.collision.moved_before_count);
            worst = separate_pairs_after_moves(w);
            worst = std::max(worst, keep_moved_inside_walls(w));
        }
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

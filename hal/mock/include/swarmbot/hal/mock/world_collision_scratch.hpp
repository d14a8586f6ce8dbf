// SPDX-License-Identifier: MIT
#pragma once
// Scratch space of the collision passes (collisions.hpp), part of WorldState but no part of the
// world: which robots the current pass and the previous one moved, a flag per body, and one bit
// per contact-grid position still to visit. Sized once by World::create; nothing allocates after.

#include <cstddef>
#include <cstdint>
#include <vector>

namespace swarmbot::mock {

struct CollisionScratch {
    // The robots the current pass and the previous one moved, each listed once (moved_mark flags
    // those of the current pass).
    std::vector<std::uint32_t> moved_now, moved_before;
    std::size_t moved_now_count = 0, moved_before_count = 0;
    std::vector<std::uint8_t> moved_mark, body_mark;  // per robot; per body (indexed by body id < robots)
    std::vector<std::uint64_t> visit;                 // bit p: contact-grid position p is to visit

    void resize(std::size_t robots) {
        moved_now.assign(robots, 0);
        moved_before.assign(robots, 0);
        moved_now_count = moved_before_count = 0;
        moved_mark.assign(robots, 0);
        body_mark.assign(robots, 0);
        visit.assign((robots + 63) / 64, 0);
    }

    // Lists robot i among those the current pass moved (once).
    void note_moved(std::uint32_t i) {
        if (moved_mark[i] != 0) return;
        moved_mark[i] = 1;
        moved_now[moved_now_count++] = i;
    }

    // Forgets the robots the current pass moved after making them those of the previous pass.
    void start_pass() {
        for (std::size_t m = 0; m < moved_now_count; ++m) moved_mark[moved_now[m]] = 0;
        moved_now.swap(moved_before);
        moved_before_count = moved_now_count;
        moved_now_count = 0;
    }
};

}  // namespace swarmbot::mock

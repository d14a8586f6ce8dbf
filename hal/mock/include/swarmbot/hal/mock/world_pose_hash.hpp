// SPDX-License-Identifier: MIT
#pragma once
// The trajectory hash of a world (World::trajectory_hash()), fed a step late and robot by robot.
// Each step records every robot's quantised pose (x, y, heading, track angle); the poses are
// absorbed later, always in robot order, so the value does not depend on when or in which order
// robots are read. Why pipelined: FNV-1a is a serial chain of 32 multiplies per robot; absorbed
// all at once at the end of a step it is most of the loop's time, absorbed robot by robot as each
// robot is read (MockHAL::read) it overlaps the sensors' work.

#include <array>
#include <cstddef>
#include <cstdint>
#include <vector>

#include "swarmbot/hal/mock/trajectory_hash.hpp"

namespace swarmbot::mock {

class PoseHash {
public:
    // Room for `robots` poses, none pending. Sized once by World::create.
    void resize(std::size_t robots) {
        pending_.assign(robots, {});
        from_ = robots;
    }

    // Robot i's pose at the end of a step; once every robot's is recorded, pend_recorded().
    // Call absorb_all() before recording over poses still pending.
    void record(std::size_t i, double x, double y, double heading, double track_angle) {
        pending_[i] = {quantise(x, hash_position_step), quantise(y, hash_position_step),
                       quantise(heading, hash_angle_step), quantise(track_angle, hash_angle_step)};
    }
    // The recorded poses are pending, to be absorbed from robot 0 on.
    void pend_recorded() { from_ = 0; }

    // Absorbs the pending poses of robots up to and including `last` (all of them for last >= size).
    void absorb_through(std::size_t last) {
        const std::size_t end = last < pending_.size() ? last + 1 : pending_.size();
        for (; from_ < end; ++from_)
            for (std::int64_t v : pending_[from_]) hash_.add_signed(v);
    }
    void absorb_all() { absorb_through(pending_.size()); }

    // The hash of every step so far (absorbs what is pending).
    std::uint64_t value() {
        absorb_all();
        return hash_.value();
    }

private:
    Fnv1a hash_{};
    std::vector<std::array<std::int64_t, 4>> pending_;  // robots [from_, size) are pending
    std::size_t from_ = 0;
};

}  // namespace swarmbot::mock

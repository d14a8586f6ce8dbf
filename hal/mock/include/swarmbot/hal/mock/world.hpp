// SPDX-License-Identifier: MIT
#pragma once
// The kinematic mock world: arena, terrain, light, s-bot bodies, rigid swarm-bots, and one
// MockHAL per robot.
//
// World::create(params) validates the parameters and either builds a world (all storage sized
// here) or returns the WorldError that says which parameter is wrong and why. step() advances
// one 100 ms control period using the commands each MockHAL last accepted:
//   1. grippers act (gripper.hpp), bodies are re-formed if a grip was made or released;
//   2. sim.substeps times: bodies move (swarmbot.hpp), then collisions are resolved
//      (collisions.hpp);
//   3. every robot's quantised pose is kept for the trajectory hash (absorbed in robot order
//      by the next MockHAL reads, the next step or trajectory_hash(): see world_pose_hash.hpp)
//      and, with sim.sensing previous_tick, its commanded LEDs are shown (what cameras see
//      until the next step: parameters.hpp, SensingModel);
//   4. the tick counter advances and toppling is evaluated (toppling.hpp), which changes no
//      pose.
// step() does not allocate and is deterministic bit for bit. With set_threads(n > 1) the parts
// that touch each robot or body on its own (LEDs, motion, headings, LED positions, the search for
// overlapping pairs) run on n threads, the rest (grippers, grids, collision pushes, toppling) in
// index order on one; each_robot()
// runs a controller's read/decide/write for every robot on the same threads. Results do not
// depend on the thread count.
//
// Frame conventions are those of swarmbot/hal.hpp: angles counter-clockwise seen from above;
// the arena spans [0, arena_length] x [0, arena_width].

#include <cmath>
#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <memory>
#include <utility>
#include <variant>
#include <vector>

#include "swarmbot/hal.hpp"
#include "swarmbot/random.hpp"
#include "swarmbot/hal/mock/collisions.hpp"
#include "swarmbot/hal/mock/geometry.hpp"
#include "swarmbot/hal/mock/gripper.hpp"
#include "swarmbot/hal/mock/mock_hal.hpp"
#include "swarmbot/hal/mock/parameters.hpp"
#include "swarmbot/hal/mock/swarmbot.hpp"
#include "swarmbot/hal/mock/terrain.hpp"
#include "swarmbot/hal/mock/toppling.hpp"
#include "swarmbot/hal/mock/trajectory_hash.hpp"
#include "swarmbot/hal/mock/validation.hpp"
#include "swarmbot/hal/mock/worker_pool.hpp"
#include "swarmbot/hal/mock/world_state.hpp"

namespace swarmbot::mock {

// What World::robot(i) reports.
struct RobotView {
    double x = 0.0, y = 0.0;
    double heading = 0.0;      // turret heading (gripper direction), rad, [-pi, pi)
    double track_angle = 0.0;  // tracks' heading relative to the turret, rad, [-pi, pi)
    double track_heading = 0.0;  // tracks' world heading, rad, [-pi, pi)
    std::array<Colour, led_count> leds{};
    double aperture = 1.0;
    bool gripper_closed = false;
    bool connected = false;
    std::int32_t grips = -1;          // robot whose ring this one holds, or -1
    std::uint32_t swarmbot_id = 0;    // smallest robot index of its swarm-bot (itself when alone)
    std::size_t swarmbot_size = 1;
    bool toppled = false;
    std::uint64_t topple_tick = 0;    // valid when toppled
    bool in_target_zone = false;
    bool frozen = false;              // faults.frozen_robot
};

// What a test-setup hook returns: ok, or the error that refused it (the world is then unchanged).
// It has no conversion to bool, so a caller says which it tests: `if (w.set_pose(...).failed())`.
class [[nodiscard]] HookResult {
public:
    HookResult() = default;  // ok
    HookResult(WorldError e) : error_(e), failed_(true) {}  // implicit: a hook returns WorldError{...}
    bool ok() const { return !failed_; }
    bool failed() const { return failed_; }
    // The reason it failed (valid when failed()).
    const WorldError& error() const { return error_; }

private:
    WorldError error_{"", ""};
    bool failed_ = false;
};

class WorldResult;

class World {
public:
    static WorldResult create(const WorldParams& params);

    World(World&&) noexcept = default;
    World& operator=(World&&) noexcept = default;
    World(const World&) = delete;
    World& operator=(const World&) = delete;

    std::size_t robot_count() const { return s_->size(); }
    MockHAL& hal(std::size_t i) { return hals_[i]; }
    const MockHAL& hal(std::size_t i) const { return hals_[i]; }

    void step() {
        WorldState& w = *s_;
        w.ensure_grid();
        bool regroup = false;
        for (std::size_t i = 0; i < w.size(); ++i) regroup |= apply_gripper_command(w, i);
        if (regroup) rebuild_bodies(w);
        const double h = control_period / static_cast<double>(w.params.sim.substeps);
        auto split = [this](std::size_t n, auto&& f) { in_parts(n, min_part_, f); };  // grids' entry copies
        for (int k = 0; k < w.params.sim.substeps; ++k) {
            in_parts(w.body_count, min_part_, [&w, h](std::size_t b, std::size_t e) { move_bodies(w, h, b, e); });
            w.rebuild_contact_grid(split);
            if (pool_) {
                in_parts(visit_words(w), std::max<std::size_t>(1, min_part_ / 64), [&w](std::size_t b, std::size_t e) { mark_overlapping(w, b, e); });
                resolve_collisions(w, FirstPass::marked);
            } else {
                resolve_collisions(w);
            }
        }
        // The headings' unit vectors (WorldState::refresh_directions()) and every robot's pose
        // for the trajectory hash, which absorbs them later, in robot order (world_pose_hash.hpp).
        // Poses are not changed by the grid rebuild or toppling, so they are taken before them.
        w.pose_hash.absorb_all();  // what the previous step left, before this step's
        const bool show = w.params.sim.sensing == SensingModel::previous_tick;
        in_parts(w.size(), min_part_, [&w, show](std::size_t b, std::size_t e) {
            if (show) w.show_leds(b, e);  // what cameras see until the next step
            for (std::size_t i = b; i < e; ++i) {
                RobotState& r = w.robots[i];
                r.heading_dir = unit(r.heading);
                w.pose_hash.record(i, r.position.x, r.position.y, r.heading, r.track_angle);
            }
        });
        w.pose_hash.pend_recorded();
        w.sort_grid(split);
        in_parts(w.size(), min_part_, [&w](std::size_t b, std::size_t e) { w.place_leds(b, e); });
        ++w.tick;
        apply_toppling(w);
    }

    // Threads that step() and each_robot() use, in [1, WorkerPool::max_threads] (default 1).
    // More than one needs sim.sensing previous_tick. Results are the same bit for bit for every
    // count: the parts that run in parallel each write only their own robots or bodies, and
    // everything that depends on order (grippers, collisions, the hash) stays serial.
    // `min_part`: the fewest robots or bodies a thread takes in step()'s per-robot loops (below
    // that a loop stays on one thread, where a hand-off would cost more than it saves); 1 splits
    // every loop (the tests use it to run every parallel path on a small world).
    static constexpr std::size_t default_min_part = 2048;  // docs/mock.md: measured with bench_mock --min-part
    HookResult set_threads(std::size_t threads, std::size_t min_part = default_min_part) {
        if (threads < 1 || threads > WorkerPool::max_threads) return WorldError{"threads", "must be in [1, 64]"};
        if (min_part < 1) return WorldError{"min_part", "must be at least 1"};
        if (threads > 1 && s_->params.sim.sensing != SensingModel::previous_tick)
            return WorldError{"threads", "more than one thread needs sim.sensing previous_tick (1)"};
        min_part_ = min_part;
        pool_.reset();
        if (threads > 1) pool_ = std::make_unique<WorkerPool>(threads);
        return {};
    }
    std::size_t threads() const { return pool_ ? pool_->threads() : 1; }

    // Calls f(i) once for every robot i, on threads() threads: robots are split into threads()
    // fixed contiguous ranges (worker_pool.hpp). f may use hal(i) (read, write) and what it
    // keeps per robot; it must not call step() or a test hook. With more than one thread nothing
    // that sensing reads is written meanwhile (sim.sensing previous_tick, set_threads()).
    template <class F>
    void each_robot(F&& f) {
        s_->ensure_grid();  // before the threads: read() then finds it current
        in_parts(s_->size(), 16, [&f](std::size_t b, std::size_t e) {
            for (std::size_t i = b; i < e; ++i) f(i);
        });
    }

    std::uint64_t tick() const { return s_->tick; }
    // Seconds since the start (seconds_of the tick count).
    double time() const { return seconds_of(s_->tick); }
    std::uint64_t trajectory_hash() const { return s_->pose_hash.value(); }

    RobotView robot(std::size_t i) const {
        const WorldState& w = *s_;
        const RobotState& r = w.robots[i];
        RobotView v;
        v.x = r.position.x;
        v.y = r.position.y;
        v.heading = r.heading;
        v.track_angle = r.track_angle;
        v.track_heading = wrap_angle(r.heading + r.track_angle);
        v.leds = w.commands[i].leds;
        v.aperture = r.aperture;
        v.gripper_closed = r.gripper_closed;
        v.connected = r.grips >= 0;
        v.grips = r.grips;
        v.swarmbot_id = w.swarmbot_id(i);
        v.swarmbot_size = w.body_size(w.body_of[i]);
        v.toppled = r.toppled;
        v.topple_tick = r.topple_tick;
        v.in_target_zone = w.in_target_zone(i);
        v.frozen = static_cast<int>(i) == w.params.faults.frozen_robot;
        return v;
    }

    bool all_in_target_zone() const {
        for (std::size_t i = 0; i < s_->size(); ++i)
            if (!s_->in_target_zone(i)) return false;
        return true;
    }
    std::size_t in_target_zone_count() const {
        std::size_t n = 0;
        for (std::size_t i = 0; i < s_->size(); ++i) n += s_->in_target_zone(i) ? 1 : 0;
        return n;
    }
    std::size_t toppled_count() const {
        std::size_t n = 0;
        for (const RobotState& r : s_->robots) n += r.toppled ? 1 : 0;
        return n;
    }
    std::size_t swarmbot_count() const { return s_->body_count; }

    // Terrain at a point: height (m), inclination (rad), direction of steepest ascent (rad,
    // counter-clockwise from +x; 0 on flat ground; downhill is this + pi).
    double height(double x, double y) const { return s_->terrain.height({x, y}); }
    double inclination(double x, double y) const { return s_->terrain.inclination({x, y}); }
    double slope_direction(double x, double y) const { return s_->terrain.uphill_direction({x, y}); }
    const Terrain& terrain() const { return s_->terrain; }

    Point light() const { return {s_->light.x, s_->light.y}; }
    double target_zone_radius() const { return s_->params.target_zone_radius; }
    // Direction (rad) of the start->light axis.
    double axis_angle() const { return std::atan2(s_->axis.y, s_->axis.x); }
    const WorldParams& params() const { return s_->params; }
    // The state the sensor models read (grid brought up to date after any test hook).
    const WorldState& state() const {
        s_->ensure_grid();
        return *s_;
    }
    // The lone tipping angle in effect (rad).
    double lone_tipping_angle() const { return mock::lone_tipping_angle(s_->params.sbot); }
    // Largest overlap of bodies with each other or the walls right now (m).
    double max_overlap() const {
        s_->ensure_grid();
        return mock::max_overlap(*s_);
    }
    // Current toppling margin of robot i's body (see toppling.hpp).
    ToppleCheck topple_check(std::size_t i) const { return evaluate_topple(*s_, s_->body_of[i]); }

    // ---- test-setup hooks ---------------------------------------------------------------
    // Place robot i (turret centre x, y; turret heading; tracks' heading relative to the
    // turret). Refused for a member of a swarm-bot of more than one robot (its pose is not its
    // own to change), for toppled robots, for non-finite values and for positions whose body
    // would cross a wall. Overlaps with other robots are allowed here; step() resolves them.
    HookResult set_pose(std::size_t i, double x, double y, double heading, double turret_angle) {
        WorldState& w = *s_;
        if (i >= w.size()) return WorldError{"robot", "no robot with this index"};
        if (!std::isfinite(x) || !std::isfinite(y) || !std::isfinite(heading) || !std::isfinite(turret_angle))
            return WorldError{"pose", "must be finite"};
        if (w.body_size(w.body_of[i]) > 1) return WorldError{"robot", "belongs to a swarm-bot; release it first"};
        if (w.robots[i].toppled) return WorldError{"robot", "has toppled"};
        const double r = w.radius();
        if (x < r || y < r || x > w.params.arena_length - r || y > w.params.arena_width - r)
            return WorldError{"pose", "the body would cross an arena wall"};
        RobotState& rs = w.robots[i];
        rs.position = {x, y};
        rs.heading = wrap_angle(heading);
        rs.track_angle = wrap_angle(turret_angle);
        rs.heading_dir = unit(rs.heading);
        w.grid_dirty = true;
        return {};
    }

    // Turn robot i's tracks relative to its turret (allowed in a swarm-bot: the turret stays).
    HookResult set_turret_angle(std::size_t i, double turret_angle) {
        WorldState& w = *s_;
        if (i >= w.size()) return WorldError{"robot", "no robot with this index"};
        if (!std::isfinite(turret_angle)) return WorldError{"turret_angle", "must be finite"};
        w.robots[i].track_angle = wrap_angle(turret_angle);
        return {};
    }

    // Connect robot a's gripper to robot b's ring. Refused when b grips a (no mutual grips,
    // gripper.hpp). Without force, succeeds only when b's ring is between a's jaws (gripper.hpp)
    // and a's gripper is not already gripping. With force, robot a (which must be alone: in no
    // swarm-bot) is first moved, keeping its heading, so that its gripper faces b's centre at
    // ring gap sbot.grip_gap: a = b - (2 radius + grip_gap) * heading.
    HookResult connect(std::size_t a, std::size_t b, bool force = false) {
        WorldState& w = *s_;
        if (a >= w.size() || b >= w.size()) return WorldError{"robot", "no robot with this index"};
        if (a == b) return WorldError{"robot", "cannot grip itself"};
        if (w.robots[a].grips >= 0) return WorldError{"robot", "is already gripping"};
        if (w.robots[a].toppled || w.robots[b].toppled) return WorldError{"robot", "has toppled"};
        if (w.robots[b].grips == static_cast<std::int32_t>(a))
            return WorldError{"robot", "the other robot grips this one; mutual grips are impossible"};
        w.ensure_grid();
        if (force) {
            if (w.body_size(w.body_of[a]) > 1) return WorldError{"robot", "belongs to a swarm-bot; cannot be moved"};
            RobotState& ra = w.robots[a];
            ra.position = w.robots[b].position - unit(ra.heading) * (2.0 * w.radius() + w.params.sbot.grip_gap);
            w.grid_dirty = true;
        }
        if (!ring_between_jaws(w, a, b)) return WorldError{"robot", "the other robot's ring is not between the jaws"};
        RobotState& ra = w.robots[a];
        ra.grips = static_cast<std::int32_t>(b);
        ra.gripper_closed = true;
        ra.jaws = JawMotion::still;
        ra.aperture = w.params.sbot.aperture_gripped;
        rebuild_bodies(w);
        w.grid_dirty = true;  // entries carry body ids
        return {};
    }

    // Release robot a's grip (as if its gripper were opened).
    HookResult release(std::size_t a) {
        WorldState& w = *s_;
        if (a >= w.size()) return WorldError{"robot", "no robot with this index"};
        RobotState& ra = w.robots[a];
        ra.grips = -1;
        ra.gripper_closed = false;
        ra.jaws = JawMotion::still;
        ra.aperture = w.params.sbot.aperture_open;
        rebuild_bodies(w);
        w.grid_dirty = true;
        return {};
    }

private:
    World() = default;

    // f(begin, end) over [0, n), split over the pool's threads when there is one and each part
    // would have at least min_per_thread items (WorkerPool::for_ranges).
    template <class F>
    void in_parts(std::size_t n, std::size_t min_per_thread, F&& f) {
        if (pool_) pool_->for_ranges(n, f, min_per_thread);
        else f(std::size_t{0}, n);
    }
    std::size_t min_part_ = default_min_part;  // set_threads()

    std::unique_ptr<WorldState> s_;  // on the heap: MockHALs keep a stable pointer across moves
    std::vector<MockHAL> hals_;
    std::unique_ptr<WorkerPool> pool_;  // set_threads(n > 1)
};

// Either a World or the reason it could not be made.
class WorldResult {
public:
    WorldResult(World&& w) : v_(std::move(w)) {}
    WorldResult(WorldError e) : v_(e) {}

    bool ok() const { return std::holds_alternative<World>(v_); }
    explicit operator bool() const { return ok(); }
    World& world() & { return std::get<World>(v_); }
    World&& world() && { return std::get<World>(std::move(v_)); }
    const WorldError& error() const { return std::get<WorldError>(v_); }

private:
    std::variant<World, WorldError> v_;
};

inline WorldResult World::create(const WorldParams& params) {
    if (auto e = validate(params)) return *e;
    World world;
    world.s_ = std::make_unique<WorldState>();
    WorldState& w = *world.s_;
    w.params = params;
    w.rng.reseed(params.seed);
    const std::size_t n = params.robots;
    const SbotParams& sb = params.sbot;

    // Axis, light and hill.
    const Vec2 start{params.start_zone.centre.x, params.start_zone.centre.y};
    w.light = {params.light.x, params.light.y};
    const Vec2 to_light = w.light - start;
    w.axis = to_light * (1.0 / to_light.norm());
    const double axis_angle = std::atan2(w.axis.y, w.axis.x);
    if (params.hill.slope_deg > 0.0) w.terrain.add(Hill(params.hill, start + w.axis * params.hill.position, axis_angle));

    w.derive_constants();

    w.robots.assign(n, RobotState{});
    w.commands.assign(n, ActuatorCommands::safe());
    w.shown_leds.assign(n, ActuatorCommands::safe().leds);
    w.body_of.assign(n, 0);
    w.body_start.assign(n + 1, 0);
    w.body_members.assign(n, 0);
    w.scratch.assign(n + 1, 0);
    w.pose_hash.resize(n);
    w.collision.resize(n);
    for (RobotState& r : w.robots) r.aperture = sb.aperture_open;

    // Placement on a lattice of pitch 2 radius + clearance.
    const double pitch = placement_pitch(params);
    if (params.place_robots) {
        const Zone& z = params.start_zone;
        const auto nx = static_cast<std::size_t>(std::floor(z.length / pitch));
        const auto ny = static_cast<std::size_t>(std::floor(z.width / pitch));
        const double x0 = z.centre.x - 0.5 * static_cast<double>(nx) * pitch + 0.5 * pitch;
        const double y0 = z.centre.y - 0.5 * static_cast<double>(ny) * pitch + 0.5 * pitch;
        std::vector<std::uint32_t> slots(nx * ny);
        for (std::size_t k = 0; k < slots.size(); ++k) slots[k] = static_cast<std::uint32_t>(k);
        // Jitter keeps neighbours apart: |offset| <= 0.45 clearance per axis.
        const double jitter = 0.45 * params.placement_clearance;
        for (std::size_t i = 0; i < n; ++i) {
            // Partial Fisher-Yates: robot i takes a uniformly chosen remaining slot.
            const std::size_t k = i + w.rng.below(static_cast<std::uint32_t>(slots.size() - i));
            std::swap(slots[i], slots[k]);
            const std::size_t sx = slots[i] % nx, sy = slots[i] / nx;
            RobotState& r = w.robots[i];
            r.position = {x0 + static_cast<double>(sx) * pitch + static_cast<double>(w.rng.uniform(-1.0f, 1.0f)) * jitter,
                          y0 + static_cast<double>(sy) * pitch + static_cast<double>(w.rng.uniform(-1.0f, 1.0f)) * jitter};
            r.heading = wrap_angle(static_cast<double>(w.rng.uniform(-pi, pi)));
            r.track_angle = 0.0;
        }
    } else {
        const auto nx = static_cast<std::size_t>(std::floor(params.arena_length / pitch));
        for (std::size_t i = 0; i < n; ++i) {
            w.robots[i].position = {0.5 * pitch + static_cast<double>(i % nx) * pitch,
                                    0.5 * pitch + static_cast<double>(i / nx) * pitch};
        }
    }

    rebuild_bodies(w);
    w.grid.configure(params.arena_length, params.arena_width, w.interaction_range(), n);
    w.contact_grid.configure(params.arena_length, params.arena_width, w.contact_range(), n);
    w.grid_dirty = true;
    w.ensure_grid();

    world.hals_.reserve(n);
    for (std::size_t i = 0; i < n; ++i) world.hals_.emplace_back(&w, i);
    return WorldResult(std::move(world));
}

}  // namespace swarmbot::mock

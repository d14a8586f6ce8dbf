// SPDX-License-Identifier: MIT
#pragma once
// The mock world's state: parameters, terrain, every robot's body, the rigid bodies
// (swarm-bots) they form, the commands each robot last wrote, and the spatial grid.
//
// It is plain data plus a few queries. The sensor models read it (const), the dynamics
// (swarmbot.hpp, collisions.hpp, toppling.hpp, gripper.hpp) update it, World owns it and
// MockHAL is one robot's window on it. All vectors are sized once by the World at creation.

#include <array>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <vector>

#include "swarmbot/hal.hpp"
#include "swarmbot/proximity.hpp"
#include "swarmbot/random.hpp"
#include "swarmbot/hal/mock/geometry.hpp"
#include "swarmbot/hal/mock/parameters.hpp"
#include "swarmbot/hal/mock/spatial_grid.hpp"
#include "swarmbot/hal/mock/terrain.hpp"
#include "swarmbot/hal/mock/world_collision_scratch.hpp"
#include "swarmbot/hal/mock/world_pose_hash.hpp"

namespace swarmbot::mock {

// The s-bot's 10 Hz control step (swarmbot/units.hpp). World::time() and the record checks
// convert ticks to seconds with seconds_of.
using swarmbot::control_period;
using swarmbot::control_rate;
using swarmbot::seconds_of;
inline constexpr double gravity = 9.81;        // m/s^2

// Where a gripper's jaws are moving: they take time to close and to open (sbot.gripper_jaw_speed).
enum class JawMotion : std::uint8_t { still, closing, opening };

// One s-bot's body.
struct RobotState {
    Vec2 position{};           // turret centre, m
    double heading = 0.0;      // turret heading (gripper direction), rad, [-pi, pi)
    double track_angle = 0.0;  // tracks' heading relative to the turret, rad, [-pi, pi)
    Vec2 heading_dir{1.0, 0.0};  // unit(heading), refreshed by WorldState::refresh_directions()
    double aperture = 1.0;     // gripper aperture, rad
    bool gripper_closed = false;  // the jaws finished a close (on a ring or on nothing); open to grip again
    JawMotion jaws = JawMotion::still;  // where the jaws are moving (gripper.hpp)
    std::int32_t grips = -1;   // index of the robot whose ring this one holds, or -1
    bool toppled = false;
    std::uint64_t topple_tick = 0;  // tick at whose end it toppled (valid when toppled)
    float measured_left = 0.0f;     // track speeds achieved in the last tick, m/s
    float measured_right = 0.0f;
};

struct WorldState {
    WorldParams params{};
    Terrain terrain{};
    Vec2 light{};
    Vec2 axis{1.0, 0.0};  // unit vector from the start zone centre towards the light
    std::vector<RobotState> robots;
    std::vector<ActuatorCommands> commands;  // what each robot's MockHAL last accepted
    // Each robot's LEDs as of the last step (sim.sensing previous_tick: what cameras see).
    std::vector<std::array<Colour, led_count>> shown_leds;

    // Rigid bodies: a lone robot is a body of one. Members of body b are
    // body_members[body_start[b] .. body_start[b + 1]), ascending; bodies are ordered by their
    // smallest member, which is also the swarm-bot id reported to users.
    std::size_t body_count = 0;
    std::vector<std::uint32_t> body_of;
    std::vector<std::uint32_t> body_start;
    std::vector<std::uint32_t> body_members;
    std::vector<std::uint32_t> scratch;  // union-find parents / counters

    SpatialGrid grid{};          // sensors and grippers: cells of interaction_range()
    SpatialGrid contact_grid{};  // collisions: cells of contact_range(), ~10x fewer candidates
    // LED positions (world frame) of grid entry k (grid order), refreshed by rebuild_grid().
    std::vector<std::array<Vec2, led_count>> led_positions;
    bool grid_dirty = true;  // robots were moved outside step() (test hooks)
    CollisionScratch collision{};  // scratch of the collision passes (collisions.hpp)
    std::uint64_t tick = 0;
    Random rng{};  // world events (placement, gripper failures)
    PoseHash pose_hash{};  // the trajectory hash, fed a step late robot by robot (world_pose_hash.hpp)

    // Unit vectors of the sensor and LED bearings in the turret frame (precomputed).
    std::array<Vec2, proximity_sensor_count> proximity_dirs{};
    std::array<Vec2, led_count> led_dirs{};
    // Derived constants of the parameters (computed once by World::create).
    double cos_gripper_tolerance = 1.0;
    double sin_stall = 1.0;
    double cone_cos = 1.0, cone_sin = 0.0;  // IR cone half-angle

    void derive_constants() {
        cos_gripper_tolerance = std::cos(deg_to_rad(params.sbot.gripper_tolerance_deg));
        sin_stall = std::sin(deg_to_rad(params.sbot.stall_angle_deg));
        cone_cos = std::cos(deg_to_rad(params.sbot.proximity_half_angle_deg));
        cone_sin = std::sin(deg_to_rad(params.sbot.proximity_half_angle_deg));
        for (std::size_t k = 0; k < proximity_sensor_count; ++k)
            proximity_dirs[k] = unit(static_cast<double>(k) * two_pi_d / static_cast<double>(proximity_sensor_count));
        for (std::size_t k = 0; k < led_count; ++k)
            led_dirs[k] = unit(static_cast<double>(k) * two_pi_d / static_cast<double>(led_count));
    }

    std::size_t size() const { return robots.size(); }

    // The LEDs of robot i that cameras see now (parameters.hpp, SensingModel).
    const std::array<Colour, led_count>& leds_seen(std::size_t i) const {
        return params.sim.sensing == SensingModel::previous_tick ? shown_leds[i] : commands[i].leds;
    }
    // The LEDs the robots' commands light, shown from now on (World::step, previous_tick).
    void show_leds(std::size_t begin, std::size_t end) {
        for (std::size_t i = begin; i < end; ++i) shown_leds[i] = commands[i].leds;
    }
    double radius() const { return params.sbot.radius; }

    // Largest centre-to-centre distance any neighbour query needs (camera: LED on the far
    // robot's ring at camera_range).
    double interaction_range() const {
        double prox = 2.0 * params.sbot.radius + static_cast<double>(proximity_range);
        double cam = params.sbot.camera_range + params.sbot.radius;
        return (prox > cam ? prox : cam) + 0.02;  // margin: bodies move a little within a step
    }

    // Range of the neighbours any sensor reads (camera, proximity, gripper's optical barrier):
    // the largest of the ranges they test, each computed as they compute it, so that every
    // entry a sensor accepts is within it.
    double sensor_range() const {
        const double r = params.sbot.radius;
        const double cam = params.sbot.camera_range + r;
        const double prox = 2.0 * r + static_cast<double>(proximity_range);
        const double jaws = 2.0 * r + params.sbot.gripper_reach;
        const double m = cam > prox ? cam : prox;
        return m > jaws ? m : jaws;
    }

    // Grid entries for the collision passes keep positions from the start of a pass; pushes
    // within one pass move robots by millimetres, so this margin over 2 radius is ample.
    static constexpr double contact_margin = 0.03;  // m
    double contact_range() const { return 2.0 * params.sbot.radius + contact_margin; }

    GridEntry contact_entry(std::size_t i) const {
        return GridEntry{robots[i].position, robots[i].heading_dir, static_cast<std::uint32_t>(i), body_of[i]};
    }
    // `split` as for SpatialGrid::rebuild (the entries' copies on several threads).
    template <class Split = SpatialGrid::InOnePiece>
    void rebuild_contact_grid(Split&& split = Split{}) {
        contact_grid.rebuild(robots.size(), [this](std::size_t i) { return contact_entry(i); }, split);
    }
    // The same when only the `count` robots listed in `moved` have moved since the last rebuild.
    void refresh_contact_grid(const std::uint32_t* moved, std::size_t count) {
        auto entry = [this](std::size_t i) { return contact_entry(i); };
        if (!contact_grid.refresh(robots.size(), moved, count, entry)) contact_grid.rebuild(robots.size(), entry);
    }

    void rebuild_grid() {
        sort_grid();
        place_leds(0, robots.size());
    }
    // rebuild_grid() in two parts: the entries in cell order, then the LED positions of entries
    // [begin, end) (each entry's own: ranges can be placed on different threads).
    template <class Split = SpatialGrid::InOnePiece>
    void sort_grid(Split&& split = Split{}) {
        grid.rebuild(robots.size(), [this](std::size_t i) {
            return GridEntry{robots[i].position, robots[i].heading_dir, static_cast<std::uint32_t>(i), body_of[i]};
        }, split);
        // Sized on the first rebuild, in World::create.
        if (led_positions.size() != robots.size()) led_positions.assign(robots.size(), {});
        grid_dirty = false;
    }
    // Every robot's LED positions as of the grid's entries, once per rebuild rather than once
    // per observer that sees them.
    void place_leds(std::size_t begin, std::size_t end) {
        const double r = radius();
        const GridEntry* e = grid.entries().data();
        for (std::size_t k = begin; k < end; ++k) {
            const double c = e[k].heading_dir.x, s = e[k].heading_dir.y;
            for (std::size_t l = 0; l < led_count; ++l) {
                const Vec2 out_dir = rotate(led_dirs[l], c, s);
                led_positions[k][l] = {e[k].position.x + out_dir.x * r, e[k].position.y + out_dir.y * r};
            }
        }
    }
    void refresh_directions() {
        for (RobotState& r : robots) r.heading_dir = unit(r.heading);
    }
    // Grid and cached headings current (after test hooks moved robots).
    void ensure_grid() {
        if (grid_dirty) {
            refresh_directions();
            rebuild_grid();
        }
    }

    std::size_t body_size(std::size_t b) const { return body_start[b + 1] - body_start[b]; }
    std::uint32_t swarmbot_id(std::size_t robot) const { return body_members[body_start[body_of[robot]]]; }

    bool in_target_zone(std::size_t i) const {
        Vec2 d = robots[i].position - light;
        return d.norm2() <= params.target_zone_radius * params.target_zone_radius;
    }

    // World direction of robot i's tracks.
    double track_heading(std::size_t i) const { return robots[i].heading + robots[i].track_angle; }
};

}  // namespace swarmbot::mock

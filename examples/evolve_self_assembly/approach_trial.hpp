// SPDX-License-Identifier: MIT
#pragma once
// One approach trial of the self-assembly perceptron in the kinematic mock.
//
// An approach configuration is a red structure (1 to 3 already-connected s-bots lighting all
// their LEDs red, standing still) and one assembling s-bot in Self Assemble placed at a random
// distance (up to 0.5 m, centre to centre, so the nearest red LED is within camera range) and
// random bearing from one of the red s-bots, with a random heading. The trial runs the real
// Controller<Basic, MockHAL> started in Self Assemble with the candidate weights swapped in,
// until the controller leaves Self Assemble (a grip: it enters Wait) or the time limit.
//
// A configuration is a pure function of its 64-bit id, so the evolution, the held-out
// evaluation and the tests all rebuild exactly the same worlds. Ids are split into disjoint
// ranges by their top two bits (training, validation, held-out), so held-out configurations
// are never seen while evolving or selecting.

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <optional>

#include "swarmbot/controller.hpp"
#include "swarmbot/hal/mock/world.hpp"
#include "swarmbot/perceptron.hpp"
#include "swarmbot/random.hpp"
#include "swarmbot/states/self_assemble.hpp"
#include "swarmbot/states/wait.hpp"
#include "swarmbot/strategies.hpp"

namespace swarmbot::evolution {

inline constexpr std::size_t max_red = 3;
inline constexpr double trial_time_limit = 60.0;  // s of simulated time per approach
inline constexpr double max_start_distance = 0.5;  // m, centre to centre (camera range)
inline constexpr double start_clearance = 0.03;    // m, at least this ring gap to every red s-bot
inline constexpr double structure_x = 1.5, structure_y = 1.0;  // centre of the default 3 m x 2 m arena
inline constexpr double max_chain_bend = 40.0 * pi_d / 180.0;  // rad between links

// Disjoint id ranges (top two bits).
enum class ConfigSet : std::uint64_t { training = 0, validation = 1, held_out = 2 };

inline std::uint64_t mix64(std::uint64_t z) {
    z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
    z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
    return z ^ (z >> 31);
}

inline constexpr std::uint64_t config_set_shift = 62;
inline constexpr std::uint64_t config_index_mask = (std::uint64_t{1} << config_set_shift) - 1;

// Id of configuration `index` of a fixed set (held-out, validation): set bits, then the index.
inline std::uint64_t config_id(ConfigSet set, std::uint64_t index) {
    return (static_cast<std::uint64_t>(set) << config_set_shift) | (index & config_index_mask);
}

// Id of training configuration `k` of generation `generation` of an evolution run with `seed`:
// a hash kept inside the training range.
inline std::uint64_t training_config_id(std::uint64_t seed, std::uint64_t generation, std::uint64_t k) {
    const std::uint64_t h = mix64(mix64(mix64(seed + 0x9E3779B97F4A7C15ull) ^ (generation * 0xD1B54A32D192ED03ull)) ^
                                  (k * 0xA24BAED4963EE407ull));
    return config_id(ConfigSet::training, h);
}

struct Pose {
    double x = 0.0, y = 0.0, heading = 0.0;
};

struct ApproachConfig {
    std::uint64_t id = 0;
    std::size_t red_count = 1;
    double red_heading[max_red]{};  // headings of the red s-bots; s-bot k > 0 grips s-bot k - 1
    Pose assembler{};               // the assembling s-bot
    std::size_t reference = 0;      // red s-bot its distance and bearing are measured from
    double distance = 0.0;          // m, centre to centre from the reference
    // How the structure invites grips (behaviours::set_invitation_leds): any = every s-bot all
    // red; linear = a lone seed all red, otherwise only the chain's last s-bot, at its rear.
    behaviours::Morphology targets = behaviours::Morphology::any;
};

// Centres of the red s-bots of a configuration: s-bot k > 0 sits behind s-bot k - 1 along its
// own heading, as World::connect(k, k - 1, force = true) places it.
inline std::array<mock::Vec2, max_red> red_centres(const ApproachConfig& c, const mock::WorldParams& wp) {
    std::array<mock::Vec2, max_red> p{};
    p[0] = {structure_x, structure_y};
    const double link = 2.0 * wp.sbot.radius + wp.sbot.grip_gap;
    for (std::size_t k = 1; k < c.red_count; ++k) p[k] = p[k - 1] - mock::unit(c.red_heading[k]) * link;
    return p;
}

inline mock::WorldParams trial_world_params(std::size_t robots, std::uint64_t seed) {
    mock::WorldParams wp;
    wp.robots = robots;
    wp.seed = seed;
    wp.place_robots = false;
    return wp;
}

inline ApproachConfig make_config(std::uint64_t id, behaviours::Morphology targets = behaviours::Morphology::any) {
    Random rng(id);
    ApproachConfig c;
    c.id = id;
    c.targets = targets;
    c.red_count = 1 + rng.below(static_cast<std::uint32_t>(max_red));
    c.red_heading[0] = static_cast<double>(rng.uniform(-pi, pi));
    // A straight line one time in three, otherwise a chain bent by up to max_chain_bend per link.
    const bool straight = rng.below(3) == 0;
    for (std::size_t k = 1; k < c.red_count; ++k) {
        const double bend = straight ? 0.0 : static_cast<double>(rng.uniform(-1.0f, 1.0f)) * max_chain_bend;
        c.red_heading[k] = mock::wrap_angle(c.red_heading[k - 1] + bend);
    }
    const mock::WorldParams wp = trial_world_params(c.red_count + 1, 1);
    const auto centres = red_centres(c, wp);
    const double min_centre = 2.0 * wp.sbot.radius + start_clearance;
    // Rejection sampling: a uniform distance and bearing from a random red s-bot, clear of all.
    for (;;) {
        c.reference = rng.below(static_cast<std::uint32_t>(c.red_count));
        c.distance = static_cast<double>(rng.uniform(static_cast<float>(min_centre), static_cast<float>(max_start_distance)));
        const double bearing = static_cast<double>(rng.uniform(-pi, pi));
        const mock::Vec2 q = centres[c.reference] + mock::unit(bearing) * c.distance;
        bool clear = true;
        for (std::size_t k = 0; k < c.red_count; ++k) clear &= (q - centres[k]).norm() >= min_centre;
        if (!clear) continue;
        c.assembler = {q.x, q.y, static_cast<double>(rng.uniform(-pi, pi))};
        return c;
    }
}

struct TrialResult {
    bool success = false;   // gripped a red s-bot: the controller went from Self Assemble to Wait
    double time = 0.0;      // s, simulated time to the grip (the time limit when unsuccessful)
    double final_gap = 0.0;  // m, ring gap to the nearest red s-bot at the end
    double final_bearing = 0.0;  // rad, of that s-bot's centre from the gripper axis
    int failed_grips = 0;
    double fitness = 0.0;
};

// Fitness of one trial, in [0, 1]: a grip scores 0.5 to 1 (quicker is better); a miss scores
// at most 0.4 for ending near a red s-bot with the gripper towards it (shaping for the early
// generations, which grip nothing).
inline double trial_fitness(const TrialResult& r) {
    if (r.success) return 1.0 - 0.5 * (r.time / trial_time_limit);
    const double closeness = std::clamp(1.0 - r.final_gap / max_start_distance, 0.0, 1.0);
    const double facing = 0.5 + 0.5 * std::cos(r.final_bearing);
    return 0.4 * closeness * facing;
}

using TrialController = Controller<strategies::Basic, mock::MockHAL>;

inline TrialResult run_trial(const PerceptronWeights& weights, const ApproachConfig& c) {
    const std::size_t a = c.red_count;  // the assembling s-bot's index
    auto made = mock::World::create(trial_world_params(c.red_count + 1, mix64(c.id ^ 0x5DEECE66Dull)));
    TrialResult r;
    if (!made) return r;  // cannot happen with the fixed parameters; scores 0
    mock::World& w = made.world();
    const auto centres = red_centres(c, w.params());
    for (std::size_t k = 0; k < c.red_count; ++k) {
        if (w.set_pose(k, centres[k].x, centres[k].y, c.red_heading[k], 0.0).failed()) return r;
    }
    for (std::size_t k = 1; k < c.red_count; ++k) {
        if (w.connect(k, k - 1, true).failed()) return r;
    }
    if (w.set_pose(a, c.assembler.x, c.assembler.y, c.assembler.heading, 0.0).failed()) return r;

    // The structure's LEDs, as Wait and Assembly Seed light them (steady state: no grip signal).
    std::array<ActuatorCommands, max_red> red_cmd{};
    for (std::size_t k = 0; k < c.red_count; ++k) {
        Percepts structure{};
        structure.gripper.connected = k > 0;              // s-bot k > 0 grips s-bot k - 1
        const bool gripped = k + 1 < c.red_count;         // s-bot k + 1 grips it
        behaviours::set_invitation_leds(red_cmd[k], c.targets, structure, gripped);
    }
    for (std::size_t k = 0; k < c.red_count; ++k) {
        w.hal(k).configure();
        w.hal(k).activate();
    }
    mock::MockHAL& hal = w.hal(a);
    TrialController ctl(hal, controller_seed(c.id, a));
    hal.configure();
    hal.activate();
    ctl.template start_in<SelfAssemble<strategies::Basic>>();
    ctl.machine().template state<SelfAssemble<strategies::Basic>>().weights = &weights;

    const auto limit = static_cast<std::uint64_t>(std::llround(trial_time_limit / mock::control_period));
    for (std::uint64_t t = 0; t < limit; ++t) {
        for (std::size_t k = 0; k < c.red_count; ++k) w.hal(k).write(red_cmd[k]);
        ctl.tick();
        if (!ctl.machine().template is<SelfAssemble<strategies::Basic>>()) {
            // Wait after a grip; Self Assemble's give-up also ends in Wait, gripping nothing.
            r.success = ctl.machine().template is<Wait<strategies::Basic>>() && w.robot(a).connected;
            r.time = static_cast<double>(t + 1) * mock::control_period;
            break;
        }
        w.step();
    }
    if (!r.success) r.time = trial_time_limit;
    r.failed_grips = ctl.machine().template state<SelfAssemble<strategies::Basic>>().failed_grips;

    const mock::RobotView me = w.robot(a);
    double best = -1.0;
    for (std::size_t k = 0; k < c.red_count; ++k) {
        const mock::RobotView o = w.robot(k);
        const double dx = o.x - me.x, dy = o.y - me.y;
        const double gap = std::hypot(dx, dy) - 2.0 * w.params().sbot.radius;
        if (best < 0.0 || gap < best) {
            best = gap;
            r.final_bearing = mock::wrap_angle(std::atan2(dy, dx) - me.heading);
        }
    }
    r.final_gap = std::max(0.0, best);
    r.fitness = trial_fitness(r);
    return r;
}

}  // namespace swarmbot::evolution

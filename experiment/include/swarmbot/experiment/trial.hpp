// SPDX-License-Identifier: MIT
#pragma once
// Run one hill-crossing trial: N controllers of one strategy on the kinematic mock.

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <functional>
#include <memory>
#include <optional>
#include <vector>

#include "swarmbot/controller.hpp"
#include "swarmbot/experiment/scenario.hpp"
#include "swarmbot/experiment/validity.hpp"
#include "swarmbot/hal/mock/mock.hpp"
#include "swarmbot/parameter_table.hpp"
#include "swarmbot/units.hpp"

namespace swarmbot::experiment {

enum class Failure : std::uint8_t { none, toppled, timeout, invalid };

constexpr const char* failure_name(Failure f) {
    switch (f) {
        case Failure::none: return "none";
        case Failure::toppled: return "toppled";
        case Failure::timeout: return "timeout";
        case Failure::invalid: return "invalid";
    }
    return "?";
}

struct TrialRecord {
    StrategyId strategy = StrategyId::basic;
    Family controller = Family::refined;
    Refinements refinements = Refinements::all();  // those that ran (ControllerSpec::effective)
    Scenario scenario{};
    std::uint64_t seed = 0;
    bool success = false;
    std::optional<double> completion_time_s;  // every s-bot in the target zone; none on failure
    Failure failure = Failure::none;
    std::size_t toppled = 0;          // s-bots toppled
    bool assembled = false;           // some swarm-bot of >= 2 s-bots formed
    std::size_t swarmbot_size = 1;    // largest swarm-bot size reached
    std::optional<double> time_to_assemble_s;  // when the largest swarm-bot reached that size
    std::uint64_t ticks = 0;
    std::uint64_t trajectory_hash = 0;
    int retreat_cycles = 0;           // connected coordination: the lead's retreat-and-rotate cycles
    const char* error = nullptr;      // invalid scenario: which world parameter and why
    bool valid = true;                // the record describes the trial (validity.hpp): in-process always
    std::uint32_t invalid = 0;        // why not: Invalidity bits
};

// One frame of a replay: everything drawn for one s-bot at one tick.
struct RobotFrame {
    float x, y, heading, track_angle;
    std::array<Colour, led_count> leds;
    std::int32_t grips;
    bool toppled;
    std::uint8_t state;  // index into ReplayLog::state_names
};

// What --replay records of a trial (heap-backed: the experiment is host-side tooling).
struct ReplayLog {
    std::vector<const char*> state_names;  // the strategy's state names, by state id
    std::size_t robots = 0;
    std::vector<RobotFrame> frames;  // tick-major: frames[t * robots + i]
    std::uint64_t ticks() const { return robots == 0 ? 0 : frames.size() / robots; }
};

// The bookkeeping of one trial, apart from who computes the commands: run_trial (controllers
// in-process) and sbot_board_emulator (controllers on the CAN bus) both create the world, and
// after every World::step() call observe(); finish() gives the record. Same world, same steps:
// same record, whoever drives it.
// A trial's robots read and command at the s-bot boards' resolution (MockHAL::Resolution::boards),
// in-process as over CAN, so that both give the same record.
class TrialTracker {
public:
    explicit TrialTracker(const TrialSpec& spec)
        : limit_(tick_limit(spec.scenario)), done_(limit_ == 0) {
        rec_.strategy = spec.strategy;
        rec_.controller = spec.controller.family;
        rec_.refinements = spec.controller.effective(spec.strategy);
        rec_.scenario = spec.scenario;
        rec_.seed = spec.seed;
        rec_.failure = Failure::timeout;  // until the trial ends otherwise
    }

    // Ticks a trial may last: its time limit at 10 Hz.
    static std::uint64_t tick_limit(const Scenario& sc) {
        return static_cast<std::uint64_t>(std::ceil(sc.time_limit_s / control_period - 1e-9));
    }

    // The record of a trial whose world could not be created.
    static TrialRecord invalid(const TrialSpec& spec, const char* parameter) {
        TrialRecord rec;
        rec.strategy = spec.strategy;
        rec.controller = spec.controller.family;
        rec.refinements = spec.controller.effective(spec.strategy);
        rec.scenario = spec.scenario;
        rec.seed = spec.seed;
        rec.failure = Failure::invalid;
        rec.error = parameter;
        return rec;
    }

    // Called after each World::step(). Returns true when the trial ended: every s-bot in the
    // target zone (success), an s-bot toppled, or the time limit reached. Ends once.
    bool observe(const mock::World& world) {
        if (done_) return true;
        ++observed_;
        std::size_t largest = 1;
        for (std::size_t i = 0; i < world.robot_count(); ++i) largest = std::max(largest, world.robot(i).swarmbot_size);
        if (largest > rec_.swarmbot_size) {
            rec_.swarmbot_size = largest;
            rec_.time_to_assemble_s = world.time();
        }
        if (world.toppled_count() > 0) {
            rec_.failure = Failure::toppled;
            done_ = true;
        } else if (world.all_in_target_zone()) {
            rec_.failure = Failure::none;
            rec_.success = true;
            rec_.completion_time_s = world.time();
            done_ = true;
        } else if (observed_ >= limit_) {
            done_ = true;  // timeout
        }
        return done_;
    }

    bool done() const { return done_; }
    std::uint64_t tick_limit() const { return limit_; }

    // The record, from the world as it is now. `retreat_cycles` comes from the controllers
    // (their memory), which only an in-process run can read.
    TrialRecord finish(const mock::World& world, int retreat_cycles = 0) const {
        TrialRecord rec = rec_;
        rec.assembled = rec.swarmbot_size >= 2;
        rec.toppled = world.toppled_count();
        rec.ticks = world.tick();
        rec.trajectory_hash = world.trajectory_hash();
        rec.retreat_cycles = retreat_cycles;
        return rec;
    }

private:
    TrialRecord rec_{};
    std::uint64_t limit_ = 0;
    std::uint64_t observed_ = 0;
    bool done_ = false;
};

// What an in-process trial shows an observer of one robot after each tick: that controller's
// view (the snapshot it read, its percepts, the command it wrote) and its machine's state.
// The robot's pose is world.robot(robot).
struct RobotTick {
    std::size_t robot = 0;
    const SensorSnapshot& snapshot;
    const Percepts& percepts;
    const ActuatorCommands& command;
    hsm::StateId state = hsm::no_state;  // the machine's active state
    std::size_t state_count = 0;         // states of the strategy's machine
    bool state_is_leaf = false;          // false too when `state` is out of range
    bool transition_chain_overflowed = false;
    bool safe_stopped = false;           // in the fault state (Safe Stop)
};

// Reads a trial as it runs, for checks (fault_sweep's invariants). run_trial calls observe()
// for every robot after every World::step(), before the trial's end is decided. An observer
// only reads, so a trial's record is the same with or without one.
class TrialObserver {
public:
    virtual ~TrialObserver() = default;
    virtual void observe(const mock::World& world, const RobotTick& tick) = 0;

protected:
    TrialObserver() = default;
    TrialObserver(const TrialObserver&) = default;
    TrialObserver& operator=(const TrialObserver&) = default;
};

// Changes a trial's world parameters after world_params() made them: for sweeps over a model
// parameter that no scenario flag names (bench_model_parameter's gripper jaw speeds). Empty: none.
using WorldAdjustment = std::function<void(mock::WorldParams&)>;

// Changes the controller parameters of one robot of a trial (robot index, robot count) after
// they were copied from Settings::controller. Empty: every robot runs Settings::controller.
using RobotParameters = std::function<void(std::size_t robot, std::size_t robots, Parameters&)>;

// What a run sets beyond its trial specs: the controller's parameters (every robot's, unless
// per_robot changes them) and the mock's parameters that world_params() starts from (parameter
// tables, --set, --params).
struct Settings {
    Parameters controller{};
    mock::WorldParams world{};
    RobotParameters per_robot{};
    Settings() = default;
    Settings(const Parameters& p) : controller(p) {}  // NOLINT(google-explicit-constructor): a Parameters is a Settings
};

// Run one trial of the strategy configuration Strategy (a library strategy or a user's): the
// spec gives the scenario and the seed, and labels the record (spec.strategy, spec.controller);
// the controller parameters are settings.controller (their refinements as given), changed per
// robot by settings.per_robot. A robot's parameters outside the parameter table's ranges make
// the record invalid, its error naming the parameter. Deterministic, as run_trial(spec).
template <StrategyConfiguration Strategy>
TrialRecord run_trial(const TrialSpec& spec, ReplayLog* replay = nullptr, const Settings& settings = Settings{},
                      TrialObserver* observer = nullptr, const WorldAdjustment& adjust = {}) {
    mock::WorldParams wp = world_params(spec.scenario, spec.seed, settings.world);
    if (adjust) adjust(wp);
    auto created = mock::World::create(wp);
    if (!created.ok()) return TrialTracker::invalid(spec, created.error().parameter);
    mock::World& world = created.world();
    using C = Controller<Strategy, mock::MockHAL>;
    using M = typename C::machine_type;
    const std::size_t n = world.robot_count();
    std::vector<std::unique_ptr<C>> controllers;
    controllers.reserve(n);
    for (std::size_t i = 0; i < n; ++i) {
        Parameters params = settings.controller;
        if (settings.per_robot) {
            settings.per_robot(i, n, params);
            if (const auto* bad = invalid_parameter(params)) return TrialTracker::invalid(spec, bad->name);
        }
        world.hal(i).set_resolution(mock::MockHAL::Resolution::boards);  // what the boards deliver over CAN
        controllers.push_back(std::make_unique<C>(world.hal(i), controller_seed(spec.seed, i), params));
        controllers.back()->start();
    }
    if (replay != nullptr) {
        replay->robots = n;
        replay->state_names.clear();
        for (hsm::StateId s = 0; s < M::state_count; ++s) replay->state_names.push_back(M::state_name(s));
    }
    TrialTracker tracker(spec);
    while (!tracker.done()) {
        for (auto& c : controllers) c->tick();
        world.step();
        if (replay != nullptr) {
            for (std::size_t i = 0; i < n; ++i) {
                const mock::RobotView v = world.robot(i);
                replay->frames.push_back(RobotFrame{static_cast<float>(v.x), static_cast<float>(v.y),
                                                    static_cast<float>(v.heading), static_cast<float>(v.track_angle),
                                                    v.leds, v.grips, v.toppled, controllers[i]->machine().active()});
            }
        }
        if (observer != nullptr) {
            for (std::size_t i = 0; i < n; ++i) {
                const C& c = *controllers[i];
                const hsm::StateId s = c.machine().active();
                const bool in_range = s < M::state_count;
                observer->observe(world, RobotTick{i, c.snapshot(), c.percepts(), c.command(), s, M::state_count,
                                                   in_range && M::is_leaf(s), c.machine().transition_chain_overflowed(),
                                                   c.safe_stopped()});
            }
        }
        tracker.observe(world);
    }
    int retreat_cycles = 0;
    for (auto& c : controllers) retreat_cycles = std::max(retreat_cycles, c->memory().lead.retreat_cycles);
    return tracker.finish(world, retreat_cycles);
}

// Run one trial of spec.controller's family with spec.controller's refinements (params'
// refinements are replaced by them). Deterministic: the same spec gives the same record, bit for
// bit, with or without a replay log or an observer.
inline TrialRecord run_trial(const TrialSpec& spec, ReplayLog* replay = nullptr, const Settings& settings = Settings{},
                             TrialObserver* observer = nullptr, const WorldAdjustment& adjust = {}) {
    Settings p = settings;
    p.controller.refinements = spec.controller.effective(spec.strategy);
    TrialRecord record;
    const auto run = [&]<class S>() { record = run_trial<S>(spec, replay, p, observer, adjust); };
    with_family(spec.controller.family, [&]<class Set>() { Set::with_index(strategy_index(spec.strategy), run); });
    return record;
}

}  // namespace swarmbot::experiment

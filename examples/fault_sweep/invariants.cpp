// SPDX-License-Identifier: MIT
#include "invariants.hpp"

#include <cmath>
#include <initializer_list>

namespace swarmbot::fault_sweep {

namespace {

// The name of the first non-finite value among (name, value) pairs, if any.
template <class T>
std::optional<std::string> first_nonfinite(std::initializer_list<std::pair<const char*, T>> values) {
    for (const auto& [name, v] : values)
        if (!std::isfinite(v)) return std::string(name) + " is " + (std::isnan(v) ? "NaN" : "infinite");
    return std::nullopt;
}

std::optional<std::string> check_colour(const char* colour, const ColourPercept& c) {
    auto e = first_nonfinite<float>({{"bearing", c.bearing},
                                     {"distance", c.distance},
                                     {"front_left_closeness", c.front_left_closeness},
                                     {"front_right_closeness", c.front_right_closeness}});
    if (e) return std::string(colour) + "." + *e;
    return std::nullopt;
}

}  // namespace

std::optional<std::string> check_pose(const mock::RobotView& p) {
    return first_nonfinite<double>({{"x", p.x},
                                    {"y", p.y},
                                    {"heading", p.heading},
                                    {"track_angle", p.track_angle},
                                    {"track_heading", p.track_heading},
                                    {"aperture", p.aperture}});
}

std::optional<std::string> check_snapshot(const SensorSnapshot& s) {
    if (auto e = first_nonfinite<float>({{"accelerometer.x", s.accelerometer.x()},
                                         {"accelerometer.y", s.accelerometer.y()},
                                         {"accelerometer.z", s.accelerometer.z()},
                                         {"gripper.aperture", s.gripper.aperture},
                                         {"turret_angle", s.turret_angle},
                                         {"left_track_speed", s.left_track_speed},
                                         {"right_track_speed", s.right_track_speed},
                                         {"camera.light_bearing", s.camera.light_bearing}}))
        return e;
    if (s.camera.count > max_blobs) return std::string("camera.count ") + std::to_string(s.camera.count) + " > capacity";
    for (std::size_t b = 0; b < s.camera.count; ++b) {
        const Blob& blob = s.camera.blobs[b];
        if (auto e = first_nonfinite<float>({{"bearing", blob.bearing}, {"distance", blob.distance}}))
            return "camera.blobs[" + std::to_string(b) + "]." + *e;
    }
    for (std::size_t d = 0; d < device_count; ++d)
        if (!std::isfinite(s.age[d])) return std::string("age of ") + device_name(static_cast<Device>(d)) + " not finite";
    return std::nullopt;
}

std::optional<std::string> check_percepts(const Percepts& p) {
    if (auto e = check_colour("red", p.red)) return e;
    if (auto e = check_colour("green", p.green)) return e;
    if (auto e = check_colour("blue", p.blue)) return e;
    if (auto e = first_nonfinite<float>({{"light_bearing", p.light_bearing},
                                         {"inclination", p.inclination},
                                         {"uphill_bearing", p.uphill_bearing},
                                         {"obstacle_bearing", p.obstacle_bearing},
                                         {"neighbour_bearing", p.neighbour_bearing},
                                         {"front_distance", p.front_distance},
                                         {"gripper.aperture", p.gripper.aperture},
                                         {"turret_angle", p.turret_angle}}))
        return e;
    for (std::size_t i = 0; i < p.proximity.size(); ++i)
        // Appended, not "literal" + string: GCC 12 reports a false -Wrestrict on that for 32-bit ARM (GCC bug 105651).
        if (!std::isfinite(p.proximity[i])) return std::string("proximity[").append(std::to_string(i)).append("] not finite");
    return std::nullopt;
}

std::optional<std::string> check_command(const ActuatorCommands& c) {
    return first_nonfinite<float>({{"left_track_speed", c.left_track_speed},
                                   {"right_track_speed", c.right_track_speed},
                                   {"turret_rotation_speed", c.turret_rotation_speed}});
}

std::optional<std::string> check_state(const ex::RobotTick& t) {
    if (t.state == hsm::no_state) return std::string("machine not started");
    if (t.state >= t.state_count)
        return "state id " + std::to_string(t.state) + " out of range (" + std::to_string(t.state_count) + " states)";
    if (!t.state_is_leaf) return "state id " + std::to_string(t.state) + " is not a leaf state";
    if (t.transition_chain_overflowed) return std::string("transition chain overflowed (machine cut short)");
    return std::nullopt;
}

std::optional<std::string> check_trial_end(const ex::TrialRecord& r, std::uint64_t tick_limit) {
    switch (r.failure) {
        case ex::Failure::none:
            if (!r.success || !r.completion_time_s) return std::string("no failure but no success");
            break;
        case ex::Failure::toppled:
            if (r.success || r.completion_time_s || r.toppled == 0) return std::string("toppled but inconsistent");
            break;
        case ex::Failure::timeout:
            if (r.success || r.completion_time_s) return std::string("timeout but inconsistent");
            if (r.ticks != tick_limit) return "timeout after " + std::to_string(r.ticks) + " ticks, not the limit";
            break;
        case ex::Failure::invalid:
            return std::string("invalid trial: ") + (r.error != nullptr ? r.error : "?");
    }
    if (r.ticks == 0 || r.ticks > tick_limit)
        return "ended after " + std::to_string(r.ticks) + " ticks (limit " + std::to_string(tick_limit) + ")";
    return std::nullopt;
}

void InvariantCounts::add(const InvariantCounts& o) {
    trials += o.trials;
    robot_ticks += o.robot_ticks;
    nonfinite_pose += o.nonfinite_pose;
    nonfinite_snapshot += o.nonfinite_snapshot;
    nonfinite_percepts += o.nonfinite_percepts;
    nonfinite_command += o.nonfinite_command;
    undefined_state += o.undefined_state;
    unended_trials += o.unended_trials;
    safe_stop_ticks += o.safe_stop_ticks;
    refused_worlds += o.refused_worlds;
    if (first_violation.empty()) first_violation = o.first_violation;
}

void InvariantChecker::violated(std::uint64_t& counter, std::uint64_t tick, std::size_t robot, const std::string& what) {
    ++counter;
    if (!counts_.first_violation.empty()) return;
    counts_.first_violation = std::string(ex::strategy_name(spec_.strategy)) + " seed " + std::to_string(spec_.seed) +
                              " tick " + std::to_string(tick) + " robot " + std::to_string(robot) + ": " + what;
}

void InvariantChecker::observe(const mock::World& world, const ex::RobotTick& t) {
    ++counts_.robot_ticks;
    const std::uint64_t tick = world.tick();
    if (auto e = check_pose(world.robot(t.robot))) violated(counts_.nonfinite_pose, tick, t.robot, "pose " + *e);
    if (auto e = check_snapshot(t.snapshot)) violated(counts_.nonfinite_snapshot, tick, t.robot, "snapshot " + *e);
    if (auto e = check_percepts(t.percepts)) violated(counts_.nonfinite_percepts, tick, t.robot, "percepts " + *e);
    if (auto e = check_command(t.command)) violated(counts_.nonfinite_command, tick, t.robot, "command " + *e);
    if (auto e = check_state(t)) violated(counts_.undefined_state, tick, t.robot, *e);
    counts_.safe_stop_ticks += t.safe_stopped ? 1 : 0;
}

InvariantCounts InvariantChecker::finish(const ex::TrialRecord& record) {
    ++counts_.trials;
    const bool refused = record.failure == ex::Failure::invalid && record.ticks == 0 && counts_.robot_ticks == 0;
    if (refused && refused_ == RefusedWorlds::counted) {
        ++counts_.refused_worlds;
        return counts_;
    }
    const std::uint64_t limit = ex::TrialTracker::tick_limit(spec_.scenario);
    if (auto e = check_trial_end(record, limit)) violated(counts_.unended_trials, record.ticks, 0, "trial end: " + *e);
    return counts_;
}

}  // namespace swarmbot::fault_sweep

// SPDX-License-Identifier: MIT
#pragma once
// The invariants fault_sweep asserts under every fault: no NaN or infinity in any pose (the
// mock world's state), in what a controller reads (its sensor snapshot), perceives (its
// percepts) or commands; no s-bot in an undefined state (the machine's active state a leaf of
// its strategy's machine, its transition chain never cut short); and every trial ending in
// success, topple or timeout within its tick limit. Violations are counted, never thrown:
// a sweep reports all of them and exits non-zero.

#include <cstdint>
#include <optional>
#include <string>

#include "swarmbot/experiment/experiment.hpp"

namespace swarmbot::fault_sweep {

namespace ex = swarmbot::experiment;

// Each check returns nullopt when it holds, else what is wrong (a few words).
std::optional<std::string> check_pose(const mock::RobotView& pose);
std::optional<std::string> check_snapshot(const SensorSnapshot& snapshot);
std::optional<std::string> check_percepts(const Percepts& percepts);
std::optional<std::string> check_command(const ActuatorCommands& command);
std::optional<std::string> check_state(const ex::RobotTick& tick);
// The record of a finished trial: success, toppled or timeout, consistent, within `tick_limit`.
std::optional<std::string> check_trial_end(const ex::TrialRecord& record, std::uint64_t tick_limit);

struct InvariantCounts {
    std::uint64_t trials = 0;
    std::uint64_t robot_ticks = 0;  // (robot, tick) pairs checked
    std::uint64_t nonfinite_pose = 0;
    std::uint64_t nonfinite_snapshot = 0;
    std::uint64_t nonfinite_percepts = 0;
    std::uint64_t nonfinite_command = 0;
    std::uint64_t undefined_state = 0;
    std::uint64_t unended_trials = 0;    // not success / toppled / timeout, or past the tick limit
    std::uint64_t safe_stop_ticks = 0;   // not a violation: robot-ticks in Safe Stop (stale or faulty data)
    std::uint64_t refused_worlds = 0;    // not a violation under RefusedWorlds::counted (see there)
    std::string first_violation;         // where and what, empty when none

    std::uint64_t violations() const {
        return nonfinite_pose + nonfinite_snapshot + nonfinite_percepts + nonfinite_command + undefined_state +
               unended_trials;
    }
    // Sums the counts; keeps the first violation of whichever has one (this first).
    void add(const InvariantCounts& other);
};

// What a trial whose world the mock refused to create (Failure::invalid, no tick run) is.
// The sweep's cells are fixed, valid scenarios: there it is a violation. The soak draws random
// scenarios within the front ends' documented ranges; a world refused there is the mock's
// validation saying no, cleanly, before anything ran: not a crash, NaN or hang, so it is
// counted as a failure reason of its own (and reported) instead.
enum class RefusedWorlds { violation, counted };

// Checks one trial as it runs (give it to ex::run_trial), then its end (finish()).
class InvariantChecker final : public ex::TrialObserver {
public:
    explicit InvariantChecker(const ex::TrialSpec& spec, RefusedWorlds refused = RefusedWorlds::violation)
        : spec_(spec), refused_(refused) {}
    void observe(const mock::World& world, const ex::RobotTick& tick) override;
    // Checks the record and returns the trial's counts.
    InvariantCounts finish(const ex::TrialRecord& record);
    const InvariantCounts& counts() const { return counts_; }

private:
    void violated(std::uint64_t& counter, std::uint64_t tick, std::size_t robot, const std::string& what);

    ex::TrialSpec spec_;
    RefusedWorlds refused_;
    InvariantCounts counts_{};
};

}  // namespace swarmbot::fault_sweep

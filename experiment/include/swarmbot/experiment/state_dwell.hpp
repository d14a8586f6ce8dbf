// SPDX-License-Identifier: MIT
#pragma once
// How long an s-bot of a trial stays in one state: the check that no strategy deadlocks. Wait is
// counted only while no green is seen (the seed keeps an s-bot in Wait as long as others still
// assemble, Figure 2), so a dwell there measures a Wait that no longer has a reason; an s-bot in
// the target zone is not counted (it has arrived and waits for the others).

#include <cstddef>
#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

#include "swarmbot/experiment/trial.hpp"

namespace swarmbot::experiment {

// A strategy's states by id: full paths ("Lead s-bot / Rotate") and which are Wait.
struct StateTable {
    std::vector<std::string> paths;
    std::vector<bool> is_wait;
};

inline StateTable state_table(Family family, StrategyId strategy) {
    StateTable t;
    with_strategy(family, strategy_name(strategy), [&]<class S>() {
        using M = typename Controller<S, mock::MockHAL>::machine_type;
        for (hsm::StateId s = 0; s < M::state_count; ++s) {
            char path[128];
            M::state_path(s, path, sizeof path);
            t.paths.emplace_back(path);
            t.is_wait.push_back(std::string_view(M::state_name(s)) == "Wait");
        }
    });
    return t;
}

// One run of ticks in one state by one s-bot.
struct Dwell {
    std::size_t robot = 0;
    hsm::StateId state = hsm::no_state;
    std::uint64_t from_tick = 0;  // world tick of the run's first observation
    std::uint64_t ticks = 0;
};

// Records every robot's current run and the longest run of the trial so far (the first one of
// that length). The longest is over runs that ended and runs still going.
class StateDwellObserver : public TrialObserver {
public:
    explicit StateDwellObserver(const StateTable& table) : table_(&table) {}

    void observe(const mock::World& world, const RobotTick& tick) override {
        if (tick.robot >= current_.size()) current_.resize(tick.robot + 1);
        Dwell& d = current_[tick.robot];
        const bool waiting_for_green = tick.state < table_->is_wait.size() && table_->is_wait[tick.state] &&
                                       tick.percepts.green.seen;
        const bool exempt = waiting_for_green || world.robot(tick.robot).in_target_zone;
        if (d.ticks == 0 || d.state != tick.state || exempt) {
            d = Dwell{tick.robot, tick.state, world.tick(), 0};
            if (exempt) return;  // the run starts when the reason is gone
        }
        ++d.ticks;
        if (d.ticks > longest_.ticks) longest_ = d;
    }

    const Dwell& longest() const { return longest_; }
    double longest_s() const { return mock::seconds_of(longest_.ticks); }
    std::string_view state_path(const Dwell& d) const {
        return d.state < table_->paths.size() ? std::string_view(table_->paths[d.state]) : std::string_view("?");
    }

private:
    const StateTable* table_;
    std::vector<Dwell> current_;
    Dwell longest_{};
};

}  // namespace swarmbot::experiment

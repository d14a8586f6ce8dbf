// SPDX-License-Identifier: MIT
#include "trial_list.hpp"

namespace swarmbot::hill_crossing {

TrialList::TrialList(const RunConfig& config) : config_(config) {
    total_ = config.controllers.size() * config.strategies.size() * config.scenarios.size() * config.trials_per_cell;
    const std::size_t first = config.shard_k - 1;
    size_ = total_ > first ? (total_ - first + config.shard_n - 1) / config.shard_n : 0;
}

ex::TrialSpec TrialList::spec(std::size_t j) const {
    // all_trials' order: controller, strategy, scenario, then trial index i (seed S + i).
    const std::size_t at = position(j);
    const std::size_t per_cell = config_.trials_per_cell;
    const std::size_t cell = at / per_cell;
    const std::size_t scenarios = config_.scenarios.size();
    const std::size_t strategy_cells = cell / scenarios;
    const std::size_t strategies = config_.strategies.size();
    return ex::TrialSpec{config_.strategies[strategy_cells % strategies], config_.scenarios[cell % scenarios],
                         config_.seed + static_cast<std::uint64_t>(at % per_cell),
                         config_.controllers[strategy_cells / strategies]};
}

programs::RunSize TrialList::run_size() const {
    programs::RunSize s;
    s.trials = size_;
    // This shard's trials of cell c are the positions in [c, c + 1) x per_cell that are
    // congruent to shard_k - 1 modulo shard_n.
    const std::size_t per_cell = config_.trials_per_cell;
    const std::size_t n = config_.shard_n, r = config_.shard_k - 1;
    auto below = [&](std::size_t x) { return x > r ? (x - r + n - 1) / n : 0; };  // positions < x in the shard
    const std::size_t cells = config_.controllers.size() * config_.strategies.size() * config_.scenarios.size();
    for (std::size_t c = 0; c < cells; ++c) {
        const ex::Scenario& sc = config_.scenarios[c % config_.scenarios.size()];
        const auto in_cell = static_cast<double>(below((c + 1) * per_cell) - below(c * per_cell));
        s.robot_seconds += in_cell * static_cast<double>(sc.robots) * sc.time_limit_s;
    }
    return s;
}

}  // namespace swarmbot::hill_crossing

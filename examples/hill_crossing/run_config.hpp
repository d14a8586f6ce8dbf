// SPDX-License-Identifier: MIT
#pragma once
// What one hill_crossing run is: strategies x scenarios x trials per cell from a seed, and the
// shard of that list this process runs. The trial list (and so every trial seed) depends only
// on this, never on --jobs, so shards of one config merge into the unsharded run.

#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include "swarmbot/experiment/experiment.hpp"

namespace swarmbot::hill_crossing {

namespace ex = swarmbot::experiment;

struct RunConfig {
    // Both families by default: the study's controller and ours (refinements.hpp).
    std::vector<ex::ControllerSpec> controllers{ex::ControllerSpec::study(), ex::ControllerSpec::refined()};
    std::vector<ex::StrategyId> strategies;
    std::vector<ex::Scenario> scenarios;
    std::size_t trials_per_cell = ex::default_trials_per_cell;
    std::uint64_t seed = 1;
    std::size_t shard_k = 1;  // 1-based; shard 1 of 1 = the whole list
    std::size_t shard_n = 1;
    ex::Settings settings{};  // --params, --set

    bool sharded() const { return shard_n > 1; }
    // The unsharded trial list, in the canonical order (controller, strategy, scenario, trial index).
    std::vector<ex::TrialSpec> all_trials() const {
        return ex::build_trials(controllers, strategies, scenarios, trials_per_cell, seed);
    }
    // The trials this process runs.
    std::vector<ex::TrialSpec> trials() const { return ex::shard(all_trials(), shard_k, shard_n); }
};

// "flat", "10 deg hill", "30 deg hill at 60 deg", plus " (5 s-bots)" when not the default 3.
std::string scenario_label(const ex::Scenario& sc);

// A controller as tables show it, with the refinements that ran for strategy s: "study",
// "refined", "refined - a, b" (most on) or "study + a, b" (few on).
std::string controller_label(Family family, Refinements ran, ex::StrategyId s);
// Refinement names, comma-separated.
std::string refinement_list(Refinements set);

}  // namespace swarmbot::hill_crossing

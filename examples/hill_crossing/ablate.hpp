// SPDX-License-Identifier: MIT
#pragma once
// hill_crossing ablate: each refinement's effect, in paired trials (the same seeds): the refined
// controller against the refined controller without it, and the study's controller against the
// study's with only it, in every cell (strategy the refinement applies to x scenario).

#include <optional>
#include <string>
#include <vector>

#include "cli.hpp"
#include "json_io.hpp"

namespace swarmbot::hill_crossing {

// One arm of a comparison: its success rate and median completion time.
struct ArmResult {
    std::size_t trials = 0, successes = 0;
    std::optional<double> median_time_s;
};

// One refinement in one cell: base (refined, or study) against changed (without it, or with it).
struct Comparison {
    ArmResult base, changed;
    std::size_t won = 0;   // trials the refinement won: success with it, failure without
    std::size_t lost = 0;  // trials it lost
};

struct AblationRow {
    Refinement refinement{};
    ex::StrategyId strategy{};
    ex::Scenario scenario{};
    Comparison refined;  // base: refined; changed: refined without the refinement
    Comparison study;    // base: study; changed: study with only the refinement
};

// Runs the ablation of cli.ablated over cli.config's strategies, scenarios, trials and seed.
std::vector<AblationRow> run_ablation(const Cli& cli);
std::string ablation_table(const std::vector<AblationRow>& rows);
json ablation_document(const Cli& cli, const std::vector<AblationRow>& rows);

int ablate_command(const Cli& cli);

}  // namespace swarmbot::hill_crossing

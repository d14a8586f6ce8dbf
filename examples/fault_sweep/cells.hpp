// SPDX-License-Identifier: MIT
#pragma once
// fault_sweep's cells: the faults each trial of a cell carries, on the steep oblique
// scenario (30 deg hill met at 60 deg, 3 s-bots).
//
// One fault varied at a time from the fault-free baseline, each at the levels, so that
// each row shows what that fault alone costs and whether success falls off a cliff between its
// levels; plus the goal cell (10 % camera misses with 2 deg accelerometer noise), the
// same pair at the upper levels (degradation beyond the goal), and one s-bot that never moves.
// A full factorial (3 x 3 x 3 x 2 x 2 = 108 cells) would cost 9 times the trials and mostly
// measure interactions nobody asked about; the two combined cells cover the one that was.

#include <string>
#include <vector>

#include "swarmbot/experiment/experiment.hpp"

namespace swarmbot::fault_sweep {

namespace ex = swarmbot::experiment;

struct FaultCell {
    std::string name;       // e.g. "camera 10%"; unique, used in the table and the JSON
    mock::FaultParams faults;
    bool goal = false;      // the goal cell
};

// The cells, baseline ("none") first, in the order the table prints them.
std::vector<FaultCell> fault_cells();

// The scenario every cell runs: 30 deg hill, angle 60, 3 s-bots, default time limit, noise 0.
// The 30 deg hill met at 60 deg, `robots` s-bots (3 by default, --robots).
ex::Scenario steep_oblique(std::size_t robots = 3);

// steep_oblique(robots) carrying `cell`'s faults.
ex::Scenario cell_scenario(const FaultCell& cell, std::size_t robots = 3);

// The goal: this strategy reaches at least this success rate in the goal cell.
inline constexpr ex::StrategyId goal_strategy = ex::StrategyId::coordination;
inline constexpr double goal_success_rate = 0.8;

}  // namespace swarmbot::fault_sweep

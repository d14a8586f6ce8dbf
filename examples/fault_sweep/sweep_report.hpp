// SPDX-License-Identifier: MIT
#pragma once
// The sweep's outputs: the table on stdout and the --json document.

#include <string>
#include <vector>

#include "report_json.hpp"
#include "sweep.hpp"

namespace swarmbot::fault_sweep {

// Success (with its 95 % interval and its change from the fault-free cell), toppled and
// timeout rates, median completion time and invariant violations per strategy and cell; then
// the goal's verdict and the invariants' totals.
std::string sweep_table(const SweepConfig& cfg, const std::vector<CellRow>& rows, const InvariantCounts& total);

// The sweep's --json document is {"config", "cells", "trials", "summary", "goal",
// "invariants"}: sweep_head() gives the members before the trials, sweep_trial_json() each
// trial (its record, faults, invariant violations and cell), sweep_tail() the members after.
json sweep_head(const SweepConfig& cfg, const std::vector<FaultCell>& cells);
json sweep_trial_json(const CheckedTrial& t, const FaultCell& cell);
json sweep_tail(const std::vector<CellRow>& rows, const InvariantCounts& total);

}  // namespace swarmbot::fault_sweep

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

// {"config", "cells", "summary", "goal", "invariants", "trials"}.
json sweep_document(const SweepConfig& cfg, const std::vector<FaultCell>& cells, const std::vector<CellRow>& rows,
                    const CheckedRun& run);

}  // namespace swarmbot::fault_sweep

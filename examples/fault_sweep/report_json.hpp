// SPDX-License-Identifier: MIT
#pragma once
// JSON pieces the sweep's and the soak's --json documents share.

#include <nlohmann/json.hpp>

#include "checked_run.hpp"

namespace swarmbot::fault_sweep {

using json = nlohmann::ordered_json;

json faults_json(const mock::FaultParams& f);
// Counts per invariant, their total, "ok", and the first violation (null when none).
json invariants_json(const InvariantCounts& c);
// The experiment's trial record (the fields hill_crossing writes) plus the trial's faults and
// its invariant violations.
json trial_json(const ex::TrialRecord& r, const InvariantCounts& c);

}  // namespace swarmbot::fault_sweep

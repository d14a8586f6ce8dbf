// SPDX-License-Identifier: MIT
#pragma once
// What merge accepts as a trial record from a --json file: one that hill_crossing could have
// written. Beyond what trial_record_from_json reads strictly (types, ranges, hashes): no field
// it does not know (it used to copy them into the merged file as they were), no trial marked
// invalid ("valid": false, or an "error"), and only outcomes a trial can have: s-bot counts
// within the scenario's, ticks within its limit, times that agree with the ticks.

#include <optional>
#include <string>

#include "json_io.hpp"

namespace swarmbot::hill_crossing {

// nullopt when `t` is such a record (read into `out`), else why not, naming the field
// ("field \"toppled\": 1000 s-bots toppled of 3"). Records without "valid" and "invalid"
// (files written before they existed) count as valid.
std::optional<std::string> trial_record_problem(const json& t, ex::TrialRecord& out);

// The checks on outcomes alone, for a record already read.
std::optional<std::string> impossible_outcome(const ex::TrialRecord& r);

}  // namespace swarmbot::hill_crossing

// SPDX-License-Identifier: MIT
#pragma once
// --csv: one row per trial, the same fields as the JSON trial records (empty cell = null).

#include <string>
#include <vector>

#include "run_config.hpp"

namespace swarmbot::hill_crossing {

// The header line and one trial's line (each ending in '\n'), for a run that streams its rows.
std::string csv_header();
std::string csv_row(const ex::TrialRecord& record);

// csv_header() and a row per record.
std::string trials_csv(const std::vector<ex::TrialRecord>& records);

}  // namespace swarmbot::hill_crossing

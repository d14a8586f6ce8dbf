#pragma once
// --csv: one row per trial, the same fields as the JSON trial records (empty cell = null).

#include <string>
#include <vector>

#include "run_config.hpp"

namespace swarmbot::hill_crossing {

std::string trials_csv(const std::vector<ex::TrialRecord>& records);

}  // namespace swarmbot::hill_crossing

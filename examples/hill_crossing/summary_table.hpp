// SPDX-License-Identifier: MIT
#pragma once
// The summary table printed on stdout: one row per strategy and scenario.

#include <string>
#include <vector>

#include "run_config.hpp"

namespace swarmbot::hill_crossing {

std::string summary_table(const std::vector<ex::CellSummary>& cells);

}  // namespace swarmbot::hill_crossing

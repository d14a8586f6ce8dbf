// SPDX-License-Identifier: MIT
#pragma once
// --svg: success rate per strategy and scenario (bars) and completion-time distributions of
// the successful trials (box plots), with titles, axis labels and a legend; plain SVG text.

#include <string>
#include <vector>

#include "run_config.hpp"

namespace swarmbot::hill_crossing {

std::string svg_report(const RunConfig& config, const std::vector<ex::TrialRecord>& records);

}  // namespace swarmbot::hill_crossing

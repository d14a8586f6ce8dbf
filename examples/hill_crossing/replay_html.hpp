// SPDX-License-Identifier: MIT
#pragma once
// --replay: one self-contained HTML file (inline CSS and JS, no network) animating one trial:
// arena, hill shaded by height, light, target zone, each s-bot with its 8 LED colours,
// gripper direction, connections and state name; play/pause, speed and a time scrubber.

#include <string>

#include "run_config.hpp"

namespace swarmbot::hill_crossing {

// The trial's data, compacted: positions in mm and angles in mrad, each channel delta-coded
// over ticks; the terrain as a run-length-coded height grid.
std::string replay_data_json(const ex::TrialSpec& spec, const ex::TrialRecord& record, const ex::ReplayLog& log);

std::string replay_html(const ex::TrialSpec& spec, const ex::TrialRecord& record, const ex::ReplayLog& log);

}  // namespace swarmbot::hill_crossing

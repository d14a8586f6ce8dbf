// SPDX-License-Identifier: MIT
#pragma once
// --replay: one self-contained HTML file (inline CSS and JS, no network) animating one trial:
// arena, hill shaded by height, light, target zone, each s-bot with its 8 LED colours,
// gripper direction, connections and index, and a table of the s-bots' states beside it;
// play/pause, speed and a time scrubber.

#include <cstddef>
#include <string>

#include "run_config.hpp"

namespace swarmbot::hill_crossing {

// The trial's data, compacted: positions in mm and angles in mrad, each channel delta-coded
// over ticks; the terrain as a run-length-coded height grid.
std::string replay_data_json(const ex::TrialSpec& spec, const ex::TrialRecord& record, const ex::ReplayLog& log);

// The s-bots' index labels, drawn inside their bodies: the font size as a fraction of the
// body's radius such that the widest index's box (text_box, centred on the body) lies within
// `disc` of the radius, inside the ring of LEDs. Two labels can then meet only where two bodies
// overlap by more than (1 - disc) of a diameter, which the mock's collisions do not allow.
struct IndexLabel {
    double disc = 0.6;
    double font_per_radius = 0.0;
};
IndexLabel index_label(std::size_t robots);

std::string replay_html(const ex::TrialSpec& spec, const ex::TrialRecord& record, const ex::ReplayLog& log);

}  // namespace swarmbot::hill_crossing

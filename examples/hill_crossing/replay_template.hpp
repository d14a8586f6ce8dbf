// SPDX-License-Identifier: MIT
#pragma once
// The replay page's HTML, CSS and JS (replay_template.cpp), with /*REPLAY_DATA*/ and
// REPLAY_TITLE where replay_html() puts the trial's data and title.

namespace swarmbot::hill_crossing {

extern const char* const replay_template;

}  // namespace swarmbot::hill_crossing

// SPDX-License-Identifier: MIT
#pragma once
// --list-parameters and --list-refinements: the parameter tables and the refinement table as
// text (stdout) or Markdown (docs/parameters.md is `--list-parameters --format markdown`).

#include <string>

#include "cli.hpp"

namespace swarmbot::hill_crossing {

std::string parameter_listing(ListFormat format);
std::string refinement_listing(ListFormat format);

}  // namespace swarmbot::hill_crossing

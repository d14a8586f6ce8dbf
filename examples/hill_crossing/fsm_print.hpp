// SPDX-License-Identifier: MIT
#pragma once
// --print-fsm: a strategy's state machine, from the engine's own introspection.

#include <string>

#include "cli.hpp"

namespace swarmbot::hill_crossing {

std::string fsm_diagram(Family family, ex::StrategyId strategy, FsmFormat format);

}  // namespace swarmbot::hill_crossing

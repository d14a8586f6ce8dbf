// SPDX-License-Identifier: MIT
#pragma once
// sbot_monitor's table: one row per robot, columns separated by " | ".

#include <span>
#include <string>

#include "bus_watch.hpp"

namespace sbot_monitor {

// The table's lines (a header, a rule, a row per robot), each ending in '\n'.
std::string table(std::span<const BusWatch> robots);

}  // namespace sbot_monitor

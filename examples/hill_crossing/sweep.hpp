// SPDX-License-Identifier: MIT
#pragma once
// hill_crossing sweep NAME=V1,V2,...: the run once per value of one parameter (the calibration
// command of docs/calibration.md), every value on the same seeds.

#include "cli.hpp"

namespace swarmbot::hill_crossing {

int sweep_command(const Cli& cli);

}  // namespace swarmbot::hill_crossing

// SPDX-License-Identifier: MIT
#pragma once
// The hill-crossing experiment: scenario, trial, aggregation, parallel runner.
#include "swarmbot/experiment/runner.hpp"
#include "swarmbot/experiment/scenario.hpp"
#include "swarmbot/experiment/summary.hpp"
#include "swarmbot/experiment/trial.hpp"
#include "swarmbot/experiment/wilson_interval.hpp"

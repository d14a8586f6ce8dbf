// SPDX-License-Identifier: MIT
#pragma once
// swarmbot: the whole core (not the backends: include <swarmbot/hal/mock/...> or
// <swarmbot/hal/socketcan/...> for those).

#include "swarmbot/accelerometer_noise.hpp"
#include "swarmbot/alone.hpp"
#include "swarmbot/angles.hpp"
#include "swarmbot/behaviours.hpp"
#include "swarmbot/connected_steering.hpp"
#include "swarmbot/control_context.hpp"
#include "swarmbot/controller.hpp"
#include "swarmbot/hal.hpp"
#include "swarmbot/hsm/diagram.hpp"
#include "swarmbot/hsm/machine.hpp"
#include "swarmbot/parameters.hpp"
#include "swarmbot/perception.hpp"
#include "swarmbot/perceptron.hpp"
#include "swarmbot/percepts.hpp"
#include "swarmbot/proximity.hpp"
#include "swarmbot/random.hpp"
#include "swarmbot/self_assembly_weights.hpp"
#include "swarmbot/strategies.hpp"

namespace swarmbot {
inline constexpr const char* version = "0.1.0";
}

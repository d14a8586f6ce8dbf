// SPDX-License-Identifier: MIT
#pragma once
// Umbrella header of the kinematic mock backend (target swarmbot::hal_mock).

#include "swarmbot/hal/mock/accelerometer_sensor.hpp"
#include "swarmbot/hal/mock/camera_sensor.hpp"
#include "swarmbot/hal/mock/collisions.hpp"
#include "swarmbot/hal/mock/geometry.hpp"
#include "swarmbot/hal/mock/gripper.hpp"
#include "swarmbot/hal/mock/mock_hal.hpp"
#include "swarmbot/hal/mock/parameters.hpp"
#include "swarmbot/hal/mock/proximity_sensor.hpp"
#include "swarmbot/hal/mock/spatial_grid.hpp"
#include "swarmbot/hal/mock/swarmbot.hpp"
#include "swarmbot/hal/mock/terrain.hpp"
#include "swarmbot/hal/mock/toppling.hpp"
#include "swarmbot/hal/mock/trajectory_hash.hpp"
#include "swarmbot/hal/mock/validation.hpp"
#include "swarmbot/hal/mock/world.hpp"
#include "swarmbot/hal/mock/world_state.hpp"

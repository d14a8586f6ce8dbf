// SPDX-License-Identifier: MIT
#include "cells.hpp"

namespace swarmbot::fault_sweep {

std::vector<FaultCell> fault_cells() {
    return {
        {"none", {}, false},
        {"camera 10%", {.camera_miss_probability = 0.10}, false},
        {"camera 30%", {.camera_miss_probability = 0.30}, false},
        {"accel 2deg", {.accelerometer_noise_deg = 2.0}, false},
        {"accel 5deg", {.accelerometer_noise_deg = 5.0}, false},
        {"proximity 5%", {.proximity_noise = 0.05}, false},
        {"proximity 10%", {.proximity_noise = 0.10}, false},
        {"gripper 20%", {.gripper_failure_probability = 0.20}, false},
        {"camera 10% + accel 2deg", {.camera_miss_probability = 0.10, .accelerometer_noise_deg = 2.0}, true},
        {"camera 30% + accel 5deg", {.camera_miss_probability = 0.30, .accelerometer_noise_deg = 5.0}, false},
        // Robot 0: start slots are drawn at random per trial, so index 0 is no particular place.
        {"frozen s-bot", {.frozen_robot = 0}, false},
    };
}

ex::Scenario steep_oblique(std::size_t robots) {
    ex::Scenario sc;
    sc.hill_slope_deg = 30.0;
    sc.hill_angle_deg = 60.0;
    sc.robots = robots;
    return sc;
}

ex::Scenario cell_scenario(const FaultCell& cell, std::size_t robots) {
    ex::Scenario sc = steep_oblique(robots);
    sc.faults = cell.faults;
    return sc;
}

}  // namespace swarmbot::fault_sweep

#include "cells.hpp"

namespace swarmbot::fault_sweep {

namespace {

mock::FaultParams camera(double p) {
    mock::FaultParams f;
    f.camera_miss_probability = p;
    return f;
}
mock::FaultParams accelerometer(double deg) {
    mock::FaultParams f;
    f.accelerometer_noise_deg = deg;
    return f;
}
mock::FaultParams proximity(double sigma) {
    mock::FaultParams f;
    f.proximity_noise = sigma;
    return f;
}
mock::FaultParams gripper(double p) {
    mock::FaultParams f;
    f.gripper_failure_probability = p;
    return f;
}
mock::FaultParams camera_and_accelerometer(double p, double deg) {
    mock::FaultParams f = camera(p);
    f.accelerometer_noise_deg = deg;
    return f;
}
mock::FaultParams frozen(int robot) {
    mock::FaultParams f;
    f.frozen_robot = robot;
    return f;
}

}  // namespace

std::vector<FaultCell> fault_cells() {
    return {
        {"none", {}, false},
        {"camera 10%", camera(0.10), false},
        {"camera 30%", camera(0.30), false},
        {"accel 2deg", accelerometer(2.0), false},
        {"accel 5deg", accelerometer(5.0), false},
        {"proximity 5%", proximity(0.05), false},
        {"proximity 10%", proximity(0.10), false},
        {"gripper 20%", gripper(0.20), false},
        {"camera 10% + accel 2deg", camera_and_accelerometer(0.10, 2.0), true},
        {"camera 30% + accel 5deg", camera_and_accelerometer(0.30, 5.0), false},
        // Robot 0: start slots are drawn at random per trial, so index 0 is no particular place.
        {"frozen s-bot", frozen(0), false},
    };
}

ex::Scenario steep_oblique() {
    ex::Scenario sc;
    sc.hill_slope_deg = 30.0;
    sc.hill_angle_deg = 60.0;
    sc.robots = 3;
    return sc;
}

ex::Scenario cell_scenario(const FaultCell& cell) {
    ex::Scenario sc = steep_oblique();
    sc.faults = cell.faults;
    return sc;
}

}  // namespace swarmbot::fault_sweep

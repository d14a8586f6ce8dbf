// SPDX-License-Identifier: MIT
#pragma once
// MockHAL: one robot's view of the mock world, satisfying swarmbot::SBotHAL.
//
// Lifecycle (as a real backend): configure() -> activate() -> read()/write() each tick ->
// deactivate(). read() and write() outside the active state return not_configured/not_active
// errors and change nothing. activate() and deactivate() command the safe state (tracks and
// turret stopped, gripper unchanged, LEDs off). read() builds a fresh snapshot from the world as
// it is now (every age 0, camera complete, light visible; the LEDs a camera sees: sim.sensing,
// parameters.hpp); write() stores the commands that the next World::step() applies. Under
// sim.sensing previous_tick, read() writes nothing that another robot's read() uses, so different
// robots' HALs may be read and written on different threads (World::each_robot). A command with a non-finite speed is refused: the robot is put in
// the safe state and write() reports a device_error fault for the device concerned.
// Resolution: the s-bot's boards measure and obey in fixed steps (swarmbot/signal_resolution.hpp,
// the scalings of the CAN protocol). With Resolution::boards, read() delivers every reading at
// that resolution and write() stores the commands as the boards would obey them, through the
// same functions the CAN codec packs and unpacks with: a controller sees the same values, bit
// for bit, here and over CAN against the board emulator, which serves this same view of the
// world. The experiment's trials and the emulator use it; the default, Resolution::exact, gives
// the model's own values (what the mock's physics tests check).
// Sensor noise uses a per-robot generator seeded from the world seed and the robot index, so
// results do not depend on the order in which robots read.

#include <cmath>
#include <cstddef>
#include <cstdint>

#include "swarmbot/hal.hpp"
#include "swarmbot/random.hpp"
#include "swarmbot/signal_resolution.hpp"
#include "swarmbot/hal/mock/accelerometer_sensor.hpp"
#include "swarmbot/hal/mock/camera_sensor.hpp"
#include "swarmbot/hal/mock/gripper.hpp"
#include "swarmbot/hal/mock/proximity_sensor.hpp"
#include "swarmbot/hal/mock/world_state.hpp"

namespace swarmbot::mock {

// One robot's view of the mock world, as an SBotHAL (see the file comment).
class MockHAL {
public:
    // Where the HAL is in configure -> activate -> deactivate.
    enum class Lifecycle : std::uint8_t { unconfigured, inactive, active };

    MockHAL() = default;
    // The HAL of robot `index` of `world` (which must outlive it).
    MockHAL(WorldState* world, std::size_t index)
        : world_(world), index_(index), noise_(world->params.seed ^ (0xD1B54A32D192ED03ull * (index + 1))) {}

    // Readies the HAL (inactive); not_configured without a world or while active.
    HalStatus configure() {
        if (world_ == nullptr) return remember(HalStatus::failed(HalError::not_configured));
        if (lifecycle_ == Lifecycle::active) return remember(HalStatus::failed(HalError::not_configured));
        lifecycle_ = Lifecycle::inactive;
        return remember(HalStatus::good());
    }

    // Commands the safe state and starts the exchange.
    HalStatus activate() {
        if (lifecycle_ == Lifecycle::unconfigured) return remember(HalStatus::failed(HalError::not_configured));
        command_safe_state();
        lifecycle_ = Lifecycle::active;
        return remember(HalStatus::good());
    }

    // Commands the safe state and stops the exchange.
    HalStatus deactivate() {
        if (lifecycle_ != Lifecycle::active) return remember(HalStatus::failed(HalError::not_active));
        command_safe_state();
        lifecycle_ = Lifecycle::inactive;
        return remember(HalStatus::good());
    }

    // A fresh snapshot of the world as it is now (every age 0); not_active outside activate/deactivate.
    HalStatus read(SensorSnapshot& snapshot) {
        if (HalStatus s = check_active(); !s.ok()) return remember(s);
        WorldState& w = *world_;
        w.ensure_grid();
        const RobotState& r = w.robots[index_];
        // The neighbours, gathered once for the three sensors that look at them.
        NearbyEntries near;
        w.grid.gather_near(r.position, w.sensor_range(), index_, near);
        snapshot.proximity = proximity_readings(w, index_, noise_, &near);
        camera_reading(w, index_, snapshot.camera, noise_, &near);
        snapshot.accelerometer = accelerometer_reading(w, index_, noise_);
        snapshot.gripper = gripper_reading(w, index_, &near);
        snapshot.turret_angle = static_cast<float>(r.track_angle);
        snapshot.left_track_speed = r.measured_left;
        snapshot.right_track_speed = r.measured_right;
        snapshot.age.fill(0.0f);
        if (resolution_ == Resolution::boards) resolution::quantise_sensors(snapshot);
        // The trajectory hash, a robot at a time (world_pose_hash.hpp). Not under previous_tick,
        // where robots may be read in parallel: World::step() absorbs the rest in robot order.
        if (w.params.sim.sensing == SensingModel::same_tick) w.pose_hash.absorb_through(index_);
        return remember(HalStatus::good());
    }

    // Stores the commands for the next World::step(); a non-finite speed is refused (safe state, device_error).
    HalStatus write(const ActuatorCommands& commands) {
        if (HalStatus s = check_active(); !s.ok()) return remember(s);
        if (!std::isfinite(commands.left_track_speed) || !std::isfinite(commands.right_track_speed)) {
            command_safe_state();
            return remember(HalStatus::failed(HalError::device_error, Device::traction));
        }
        if (!std::isfinite(commands.turret_rotation_speed)) {
            command_safe_state();
            return remember(HalStatus::failed(HalError::device_error, Device::turret));
        }
        world_->commands[index_] = resolution_ == Resolution::boards ? resolution::quantise_commands(commands) : commands;
        return remember(HalStatus::good());
    }

    // exact: the model's own values; boards: the boards' fixed-point steps, as over CAN.
    enum class Resolution : std::uint8_t { exact, boards };
    void set_resolution(Resolution r) { resolution_ = r; }  // exact values, or the boards' fixed steps
    Resolution resolution() const { return resolution_; }  // as set

    HalStatus status() const { return status_; }  // the status of the last call
    Lifecycle lifecycle() const { return lifecycle_; }  // where the HAL is in its lifecycle
    std::size_t index() const { return index_; }  // the robot's index in the world

private:
    HalStatus check_active() const {
        if (world_ == nullptr || lifecycle_ == Lifecycle::unconfigured) return HalStatus::failed(HalError::not_configured);
        if (lifecycle_ != Lifecycle::active) return HalStatus::failed(HalError::not_active);
        return HalStatus::good();
    }
    void command_safe_state() { world_->commands[index_] = ActuatorCommands::safe(); }
    HalStatus remember(HalStatus s) {
        status_ = s;
        return s;
    }

    WorldState* world_ = nullptr;
    std::size_t index_ = 0;
    Random noise_{};
    Lifecycle lifecycle_ = Lifecycle::unconfigured;
    Resolution resolution_ = Resolution::exact;
    HalStatus status_{};
};

static_assert(SBotHAL<MockHAL>);

}  // namespace swarmbot::mock

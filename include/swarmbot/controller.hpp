// SPDX-License-Identifier: MIT
#pragma once
// Controller<Strategy, HAL>: one control tick = read the HAL, perceive, update the strategy's
// state machine, write the commands. It owns its RNG (seeded) and its memory; it allocates
// nothing, throws nothing, and runs unchanged on the kinematic mock and on the robot.
//
// Faults: when the HAL reports a fault, or any device's data is older than
// Parameters::stale_after, the machine escapes to Safe Stop and the safe command (tracks and
// turret stopped, gripper unchanged, LEDs off) is written; when fresh data comes back the
// machine resumes the state it was in.
//
// Observer (optional, hsm/observer.hpp): a type whose hooks see the machine's transitions with
// the ControlContext (its `tick` is the controller's tick); attach one with set_observer().

#include <cstdint>
#include <new>
#include <type_traits>

#include "swarmbot/hal.hpp"
#include "swarmbot/parameter_table.hpp"
#include "swarmbot/parameters.hpp"
#include "swarmbot/perception.hpp"
#include "swarmbot/random.hpp"
#include "swarmbot/strategies.hpp"

namespace swarmbot {

// The RNG seed of robot `robot` in a trial with seed `trial_seed`: the experiment, the board
// emulator and the firmware all derive it this way, so runs over CAN reproduce in-process runs.
constexpr std::uint64_t controller_seed(std::uint64_t trial_seed, std::uint64_t robot) {
    std::uint64_t z = trial_seed * 0x9E3779B97F4A7C15ull + (robot + 1) * 0xD1B54A32D192ED03ull;
    z = (z ^ (z >> 31)) * 0xBF58476D1CE4E5B9ull;
    return z ^ (z >> 29);
}

template <class Strategy, SBotHAL HAL, class Observer = hsm::no_observer>
class Controller {
public:
    using strategy = Strategy;
    using machine_type = strategy_machine<Strategy, Observer>;

    Controller(HAL& hal, std::uint64_t seed, const Parameters& params = Parameters{})
        : hal_(hal), params_(params), rng_(seed) {}

    // Configure and activate the HAL, then enter the strategy's starting state.
    HalStatus start() {
        HalStatus s = hal_.configure();
        if (s.is_fault()) return s;
        s = hal_.activate();
        if (s.is_fault()) return s;
        ControlContext c = context();
        machine_.start(c);
        return s;
    }

    // Test hook: start the machine in state S (the HAL must already be active).
    template <class S>
    void start_in() {
        ControlContext c = context();
        machine_.template start<S>(c);
    }

    // One control tick.
    HalStatus tick() {
        const HalStatus read_status = hal_.read(snapshot_);
        const bool fresh = data_fresh(snapshot_);
        command_ = ActuatorCommands{};
        ControlContext c = context();
        if (read_status.is_fault() || !fresh) {
            if (!machine_.in_fault()) machine_.enter_fault(c);
            command_ = ActuatorCommands::safe();
            hal_.write(command_);
            ++tick_;
            return read_status.is_fault() ? read_status : HalStatus::failed(HalError::stale_data, stale_device_);
        }
        // Constructed in place from perceive()'s result, which an assignment would copy.
        ::new (static_cast<void*>(&percepts_)) Percepts(perceive(snapshot_, params_));
        if (estimates_noise<Strategy>(params_.refinements)) memory_.accelerometer_noise.observe(percepts_, params_);
        if (machine_.in_fault()) machine_.clear_fault(c);
        machine_.update(c);
        const HalStatus write_status = hal_.write(command_);
        ++tick_;
        return write_status.is_fault() ? write_status : read_status;
    }

    // Deactivate the HAL (it commands the safe state).
    HalStatus stop() { return hal_.deactivate(); }

    // Attach the machine's observer (nullptr detaches); it must outlive its attachment.
    void set_observer(Observer* o)
        requires machine_type::observed
    {
        machine_.set_observer(o);
    }

    const machine_type& machine() const { return machine_; }
    machine_type& machine() { return machine_; }
    const Percepts& percepts() const { return percepts_; }
    const ActuatorCommands& command() const { return command_; }
    const SensorSnapshot& snapshot() const { return snapshot_; }
    const Memory& memory() const { return memory_; }
    Memory& memory() { return memory_; }
    const Parameters& parameters() const { return params_; }
    // Replace the parameters between ticks (the next tick uses them): nullptr when every value
    // lies in its parameter-table range, else the first row that does not, and nothing changes.
    const ParameterRow<Parameters>* set_parameters(const Parameters& p) {
        const ParameterRow<Parameters>* bad = invalid_parameter(p);
        if (bad == nullptr) params_ = p;
        return bad;
    }
    std::uint64_t ticks() const { return tick_; }
    bool safe_stopped() const { return machine_.in_fault(); }

private:
    ControlContext context() { return ControlContext{percepts_, params_, command_, rng_, memory_, tick_}; }

    bool data_fresh(const SensorSnapshot& s) {
        for (std::size_t d = 0; d < device_count; ++d) {
            if (!(s.age[d] <= params_.stale_after)) {  // NaN counts as stale
                stale_device_ = static_cast<Device>(d);
                return false;
            }
        }
        return true;
    }

    static_assert(std::is_trivially_destructible_v<Percepts>, "tick() constructs percepts_ anew in place");

    HAL& hal_;
    Parameters params_;
    Random rng_;
    Memory memory_{};
    machine_type machine_{};
    SensorSnapshot snapshot_{};
    Percepts percepts_{};
    ActuatorCommands command_{};
    std::uint64_t tick_ = 0;
    Device stale_device_ = Device::traction;
};

}  // namespace swarmbot

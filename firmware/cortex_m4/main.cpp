// SPDX-License-Identifier: MIT
// swarmbot on a Cortex-M4F: the real Controller (strategy SBOT_STRATEGY, set by the build;
// connected coordination by default, the largest machine) against a stub HAL, one control tick per loop iteration. It proves
// that the framework builds and links for a bare-metal target without exceptions, RTTI,
// heap or an OS; the build reports its size.
//
// The stub HAL stands in for the board: its readings come from a deterministic synthetic feed
// and it writes the commands to volatile "actuator registers", so nothing is optimised away.
#include <cstdint>

#include "swarmbot/controller.hpp"
#include "swarmbot/hal.hpp"
#include "swarmbot/strategies.hpp"
#include "synthetic_feed.hpp"

#ifndef SBOT_STRATEGY
#define SBOT_STRATEGY Coordination
#endif

namespace {

using swarmbot::ActuatorCommands;
using swarmbot::HalStatus;
using swarmbot::SensorSnapshot;

// What a debugger (or a DMA channel, on a real board) would look at.
volatile float actuator_registers[3];
volatile std::uint8_t gripper_register;
volatile std::uint8_t led_registers[swarmbot::led_count];
volatile std::uint32_t tick_counter;
volatile std::uint32_t safe_stop_ticks;

class StubHal {
public:
    HalStatus configure() { configured_ = true; return HalStatus::good(); }
    HalStatus activate() {
        if (!configured_) return HalStatus::failed(swarmbot::HalError::not_configured);
        active_ = true;
        return write(ActuatorCommands::safe());
    }
    HalStatus deactivate() {
        write(ActuatorCommands::safe());
        active_ = false;
        return HalStatus::good();
    }
    HalStatus read(SensorSnapshot& s) {
        if (!active_) return HalStatus::failed(swarmbot::HalError::not_active);
        feed_.fill(s);
        return HalStatus::good();
    }
    HalStatus write(const ActuatorCommands& c) {
        actuator_registers[0] = c.left_track_speed;
        actuator_registers[1] = c.right_track_speed;
        actuator_registers[2] = c.turret_rotation_speed;
        gripper_register = static_cast<std::uint8_t>(c.gripper);
        for (std::size_t i = 0; i < swarmbot::led_count; ++i) led_registers[i] = static_cast<std::uint8_t>(c.leds[i]);
        return HalStatus::good();
    }
    HalStatus status() const { return HalStatus::good(); }

private:
    sbot_firmware::SyntheticFeed feed_{2026};
    bool configured_ = false;
    bool active_ = false;
};
static_assert(swarmbot::SBotHAL<StubHal>);

using Controller = swarmbot::Controller<swarmbot::strategies::SBOT_STRATEGY, StubHal>;

// Static storage: no heap, and the controller's footprint shows up in .bss.
StubHal hal;
Controller controller{hal, swarmbot::controller_seed(1, 0)};

}  // namespace

extern "C" [[noreturn]] void firmware_main() {
    if (controller.start().is_fault()) {
        for (;;) {
        }
    }
    for (;;) {
        controller.tick();  // a fault is handled inside: the machine escapes to Safe Stop
        if (controller.safe_stopped()) safe_stop_ticks = safe_stop_ticks + 1;
        tick_counter = tick_counter + 1;
    }
}

// swarmbot on a Cortex-M4F: a hierarchical state machine driven by a stub HAL, one control
// tick per loop iteration. It proves that the framework builds and links for a bare-metal
// target without exceptions, RTTI, heap or an OS; the build reports its size.
//
// The stub HAL stands in for the board: it synthesises sensor readings from a seeded RNG and
// writes the commands to volatile "actuator registers", so nothing can be optimised away.
#include <cstdint>

#include "swarmbot/hal.hpp"
#include "swarmbot/hsm/machine.hpp"
#include "swarmbot/proximity.hpp"
#include "swarmbot/random.hpp"

namespace {

namespace hsm = swarmbot::hsm;
using swarmbot::ActuatorCommands;
using swarmbot::HalStatus;
using swarmbot::SensorSnapshot;

// What a debugger (or a DMA channel, on a real board) would look at.
volatile float actuator_registers[3];
volatile std::uint8_t gripper_register;
volatile std::uint32_t tick_counter;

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
        for (auto& p : s.proximity) p = static_cast<std::uint16_t>(random_.below(swarmbot::proximity_raw_max + 1) >> 3);
        s.camera.light_visible = random_.chance(0.9f);
        s.camera.light_bearing = random_.uniform(-swarmbot::pi, swarmbot::pi);
        s.gripper.object_between_jaws = random_.chance(0.02f);
        // Now and then the camera falls silent: a stale device, which the machine treats as a fault.
        s.age[static_cast<std::size_t>(swarmbot::Device::camera)] = random_.chance(0.01f) ? 1.0f : 0.0f;
        return HalStatus::good();
    }
    HalStatus write(const ActuatorCommands& c) {
        actuator_registers[0] = c.left_track_speed;
        actuator_registers[1] = c.right_track_speed;
        actuator_registers[2] = c.turret_rotation_speed;
        gripper_register = static_cast<std::uint8_t>(c.gripper);
        return HalStatus::good();
    }
    HalStatus status() const { return HalStatus::good(); }

private:
    swarmbot::Random random_{2026};
    bool configured_ = false;
    bool active_ = false;
};
static_assert(swarmbot::SBotHAL<StubHal>);

// ---- a small phototaxis machine: search (phototaxis / avoid obstacle), grip, safe stop ----
struct Context {
    SensorSnapshot snapshot{};
    ActuatorCommands commands{};
};

constexpr float cruise_speed = 0.1f;  // m/s
constexpr float obstacle_distance = 0.03f;  // m

float nearest_obstacle(const SensorSnapshot& s) {
    std::uint16_t raw = 0;
    for (auto p : s.proximity) raw = p > raw ? p : raw;
    return swarmbot::proximity_distance_from_raw(raw);
}

struct Phototaxis;
struct AvoidObstacle;
struct Gripping;
struct SafeStop;

struct Searching {
    static constexpr const char* name = "Searching";
    using transitions = hsm::transitions<Gripping>;
    template <class C>
    void update(Context& ctx, C& ctl) {
        if (ctx.snapshot.gripper.object_between_jaws) ctl.template transit<Gripping>();
    }
};
struct Phototaxis {
    static constexpr const char* name = "Phototaxis";
    using transitions = hsm::transitions<AvoidObstacle>;
    template <class C>
    void update(Context& ctx, C& ctl) {
        if (nearest_obstacle(ctx.snapshot) < obstacle_distance) {
            ctl.template transit<AvoidObstacle>();
            return;
        }
        const float turn = ctx.snapshot.camera.light_visible ? 0.5f * ctx.snapshot.camera.light_bearing : 0.0f;
        ctx.commands.left_track_speed = cruise_speed * (1.0f - turn);
        ctx.commands.right_track_speed = cruise_speed * (1.0f + turn);
    }
};
struct AvoidObstacle {
    static constexpr const char* name = "Avoid Obstacle";
    using transitions = hsm::transitions<Phototaxis>;
    template <class C>
    void update(Context& ctx, C& ctl) {
        if (nearest_obstacle(ctx.snapshot) >= obstacle_distance) {
            ctl.template transit<Phototaxis>();
            return;
        }
        ctx.commands.left_track_speed = -cruise_speed;
        ctx.commands.right_track_speed = cruise_speed;
    }
};
struct Gripping {
    static constexpr const char* name = "Gripping";
    using transitions = hsm::transitions<Searching>;
    int ticks = 0;
    template <class C>
    void enter(Context& ctx, C&) {
        ticks = 0;
        ctx.commands = ActuatorCommands::safe();
        ctx.commands.gripper = swarmbot::GripperCommand::close;
    }
    template <class C>
    void update(Context&, C& ctl) {
        if (++ticks == 10) ctl.template transit<Searching>();
    }
    void exit(Context& ctx) { ctx.commands.gripper = swarmbot::GripperCommand::open; }
};
struct SafeStop {
    static constexpr const char* name = "Safe Stop";
    template <class C>
    void enter(Context& ctx, C&) { ctx.commands = ActuatorCommands::safe(); }
};

using Tree = hsm::tree<hsm::composite<Searching, hsm::leaf<Phototaxis>, hsm::leaf<AvoidObstacle>>,
                       hsm::leaf<Gripping>, hsm::leaf<SafeStop>>;
using FirmwareMachine = hsm::Machine<Context, Tree, Searching, SafeStop, hsm::history>;

// Static storage: no heap, and the size shows up in .bss.
StubHal hal;
Context context;
FirmwareMachine machine;

}  // namespace

extern "C" [[noreturn]] void firmware_main() {
    if (!hal.configure().ok() || !hal.activate().ok()) {
        for (;;) {
        }
    }
    machine.start(context);
    for (;;) {
        const HalStatus status = hal.read(context.snapshot);
        const bool stale = context.snapshot.age_of(swarmbot::Device::camera) > 0.5f;
        if (!status.ok() || stale) {
            machine.enter_fault(context);
        } else if (machine.in_fault()) {
            machine.clear_fault(context);
        }
        machine.update(context);
        hal.write(context.commands);
        tick_counter = tick_counter + 1;
    }
}

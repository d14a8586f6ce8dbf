// SPDX-License-Identifier: MIT
// A consumer of swarmbot, built by the package tests with -fno-exceptions -fno-rtti -Werror:
// it includes the umbrella header, runs a Controller against its own HAL for a few ticks and
// checks that the run is deterministic.
#include <swarmbot/swarmbot.hpp>
#include <swarmbot/version.hpp>

#include <cstdint>
#include <cstdio>
#include <string_view>

// One version: the generated header (from the CMake project's VERSION) and the umbrella's.
static_assert(std::string_view(swarmbot::version) == swarmbot::version_string,
              "swarmbot::version differs from the generated swarmbot/version.hpp");

namespace {
class ConsumerHal {
public:
    swarmbot::HalStatus configure() { return {}; }
    swarmbot::HalStatus activate() { active_ = true; return {}; }
    swarmbot::HalStatus deactivate() { active_ = false; return {}; }
    swarmbot::HalStatus read(swarmbot::SensorSnapshot& s) {
        if (!active_) return swarmbot::HalStatus::failed(swarmbot::HalError::not_active);
        s = {};
        s.camera.light_bearing = 0.5f;
        return {};
    }
    swarmbot::HalStatus write(const swarmbot::ActuatorCommands& c) {
        last_ = c;
        ++writes_;
        return {};
    }
    swarmbot::HalStatus status() const { return {}; }

    swarmbot::ActuatorCommands last_{};
    int writes_ = 0;

private:
    bool active_ = false;
};
static_assert(swarmbot::SBotHAL<ConsumerHal>);

// Left track speed after `ticks` ticks of the basic strategy with this seed.
float run(std::uint64_t seed, int ticks, int& writes) {
    ConsumerHal hal;
    swarmbot::Controller<swarmbot::strategies::Basic, ConsumerHal> controller(hal, seed);
    if (controller.start().is_fault()) return -1.0f;
    for (int i = 0; i < ticks; ++i) controller.tick();
    writes = hal.writes_;
    return hal.last_.left_track_speed;
}
}  // namespace

int main() {
    int writes_a = 0, writes_b = 0;
    const float a = run(7, 20, writes_a);
    const float b = run(7, 20, writes_b);
    if (writes_a < 20 || a != b || writes_a != writes_b) {
        std::printf("swarmbot consumer FAILED: writes %d/%d, speeds %g/%g\n", writes_a, writes_b, double(a), double(b));
        return 1;
    }
    std::printf("swarmbot %s consumer ok (pointer size %u, %d ticks)\n", swarmbot::version,
                static_cast<unsigned>(sizeof(void*)), writes_a);
    return 0;
}

// SPDX-License-Identifier: MIT
// Controller<Strategy, HAL>: the tick, the seeded RNG, and the fault escape to Safe Stop.
#include <catch2/catch.hpp>

#include <cmath>
#include <iterator>
#include <string>

#include "swarmbot/controller.hpp"
#include "swarmbot/hsm/observer.hpp"

// One namespace per test file: helpers stay distinct in a unity build.
namespace unit_test_controller {

using namespace swarmbot;

namespace {
// A scriptable HAL: hands out `next` as the snapshot, records every command.
struct ScriptHal {
    SensorSnapshot next{};
    HalStatus read_status{};
    ActuatorCommands last{};
    int writes = 0;
    bool active = false;
    HalStatus configure() { return {}; }
    HalStatus activate() {
        active = true;
        last = ActuatorCommands::safe();
        return {};
    }
    HalStatus deactivate() {
        active = false;
        last = ActuatorCommands::safe();
        return {};
    }
    HalStatus read(SensorSnapshot& s) {
        s = next;
        return read_status;
    }
    HalStatus write(const ActuatorCommands& c) {
        last = c;
        ++writes;
        return {};
    }
    HalStatus status() const { return {}; }
};
static_assert(SBotHAL<ScriptHal>);
using B = strategies::Basic;
}  // namespace

TEST_CASE("Controller: one tick reads, perceives, updates the machine and writes the commands") {
    ScriptHal hal;
    hal.next.camera.light_bearing = 0.0f;
    Controller<B, ScriptHal> c(hal, 1);
    REQUIRE(c.start().ok());
    CHECK(hal.active);
    CHECK(c.machine().is<IndependentPhototaxis<B>>());
    CHECK(c.tick().ok());
    CHECK(hal.writes == 1);
    CHECK(hal.last.left_track_speed > 0.0f);
    CHECK(hal.last.leds[0] == Colour::blue);
    CHECK(c.percepts().light_visible);
    CHECK(c.ticks() == 1);
}

TEST_CASE("Controller: stale data or a HAL fault -> Safe Stop with the safe command, resume when fresh") {
    ScriptHal hal;
    Controller<B, ScriptHal> c(hal, 1);
    c.start();
    c.tick();
    REQUIRE(hal.last.left_track_speed > 0.0f);
    hal.next.age[static_cast<std::size_t>(Device::camera)] = 0.5f;  // older than stale_after
    HalStatus s = c.tick();
    CHECK(s.error == HalError::stale_data);
    CHECK(s.device == Device::camera);
    CHECK(c.safe_stopped());
    CHECK(c.machine().is<SafeStop>());
    CHECK(hal.last.left_track_speed == 0.0f);
    CHECK(hal.last.turret_rotation_speed == 0.0f);
    CHECK(hal.last.gripper == GripperCommand::hold);
    CHECK(hal.last.leds[3] == Colour::off);
    hal.next.age[static_cast<std::size_t>(Device::camera)] = 0.0f;
    c.tick();
    CHECK_FALSE(c.safe_stopped());
    CHECK(c.machine().is<IndependentPhototaxis<B>>());
    CHECK(hal.last.left_track_speed > 0.0f);
    hal.read_status = HalStatus::failed(HalError::bus_off);
    CHECK(c.tick().error == HalError::bus_off);
    CHECK(c.safe_stopped());
    hal.read_status = {};
    hal.next.age[0] = std::nanf("");  // NaN age counts as stale
    c.tick();
    CHECK(c.safe_stopped());
}

TEST_CASE("Controller: an attached observer sees each transition with the controller's tick, fault escape included") {
    using I = strategies::Independent;
    using C = Controller<I, ScriptHal, hsm::TransitionLog<8>>;
    using M = C::machine_type;
    ScriptHal hal;
    C c(hal, 1);
    hsm::TransitionLog<8> log;
    c.set_observer(&log);
    REQUIRE(c.start().ok());
    c.tick();                    // tick 0: Independent Phototaxis stays
    hal.next.proximity[0] = 900;  // tick 1: an obstacle ahead
    c.tick();
    hal.next.age[static_cast<std::size_t>(Device::camera)] = 0.5f;  // tick 2: stale, Safe Stop
    c.tick();
    hal.next.age[static_cast<std::size_t>(Device::camera)] = 0.0f;  // tick 3: resume Avoid Obstacle
    c.tick();
    hal.next.proximity[0] = 0;  // tick 4: clear
    c.tick();
    constexpr hsm::StateId photo = M::id_of<IndependentPhototaxis<I>>, avoid = M::id_of<AvoidObstacle<I>>,
                           stop = M::id_of<SafeStop>;
    using T = hsm::LoggedTransition;
    const T expected[] = {{0, hsm::no_state, photo}, {1, photo, avoid}, {2, avoid, stop}, {3, stop, avoid}, {4, avoid, photo}};
    REQUIRE(log.size() == std::size(expected));
    for (std::size_t i = 0; i < log.size(); ++i) CHECK(log[i] == expected[i]);
    char path[64];
    M::state_path(log[2].to, path, sizeof path);
    CHECK(std::string(path) == "Safe Stop");
}

TEST_CASE("Controller: the RNG is seeded, so the same seed gives the same run") {
    auto run = [](std::uint64_t seed) {
        ScriptHal hal;
        hal.next.camera.light_visible = false;  // nothing seen: Aggregate random-walks
        Controller<strategies::Preemptive, ScriptHal> c(hal, seed);
        c.start();
        float sum = 0.0f;
        for (int i = 0; i < 300; ++i) {
            c.tick();
            sum += hal.last.left_track_speed * static_cast<float>(i % 7 + 1);
        }
        return sum;
    };
    CHECK(run(5) == run(5));
    CHECK(run(5) != run(6));
    CHECK(controller_seed(1, 0) != controller_seed(1, 1));
    CHECK(controller_seed(1, 0) != controller_seed(2, 0));
}

TEST_CASE("Controller: the accelerometer's noise is estimated every tick where a noise-aware refinement runs") {
    static_assert(estimates_noise<strategies::Coordination>(Refinements::all()));
    static_assert(!estimates_noise<strategies::Coordination>(Refinements::none()));
    static_assert(estimates_noise<strategies::Coordination>(Refinements::of(Refinement::noise_aware_hill)));
    static_assert(!estimates_noise<strategies::Basic>(Refinements::all()));
    static_assert(!estimates_noise<strategies::Preemptive>(Refinements::all()));
    static_assert(!estimates_noise<strategies::Independent>(Refinements::all()));
    static_assert(!estimates_noise<strategies::study::Coordination>(Refinements::all()));
    auto run = [](auto strategy, Refinements on = Refinements::all()) {
        using S = decltype(strategy);
        ScriptHal hal;
        hal.next.camera.light_bearing = 0.0f;
        Parameters prm;
        prm.refinements = on;
        Controller<S, ScriptHal> c(hal, 1, prm);
        REQUIRE(c.start().ok());
        for (int t = 0; t < 50; ++t) {
            // The accelerometer rocks by 3 deg each way, tick by tick.
            const float tilt = deg_to_rad(t % 2 == 0 ? 3.0f : -3.0f);
            hal.next.accelerometer = Eigen::Vector3f(std::sin(tilt), 0.0f, std::cos(tilt));
            c.tick();
        }
        return c.memory().accelerometer_noise.sigma();
    };
    CHECK(run(strategies::Coordination{}) > deg_to_rad(1.0f));
    CHECK(run(strategies::Coordination{}, Refinements::none()) == 0.0f);
    CHECK(run(strategies::study::Coordination{}) == 0.0f);
    CHECK(run(strategies::Basic{}) == 0.0f);
}

}  // namespace unit_test_controller

// SPDX-License-Identifier: MIT
// The extension points of docs/extending.md, through the examples a user would write
// (examples/extending): a strategy that drops a state, one that replaces a state by a new one,
// both run by name; per-robot and changed parameters; a user's CAN message.
#include <catch2/catch.hpp>

#include <cstring>
#include <string>

#include "battery_status.hpp"
#include "swarmbot/experiment/trial.hpp"
#include "swarmbot/hal/mock/mock.hpp"
#include "user_strategies.hpp"

using namespace swarmbot;
namespace ex = swarmbot::experiment;

namespace {

template <class S>
bool has_state_named(const char* name) {
    using M = strategy_machine<S>;
    for (hsm::StateId s = 0; s < M::state_count; ++s)
        if (std::strcmp(M::state_name(s), name) == 0) return true;
    return false;
}

ex::TrialSpec spec_of(double slope, std::uint64_t seed) {
    ex::TrialSpec spec;
    spec.scenario.hill_slope_deg = slope;
    spec.seed = seed;
    return spec;
}

}  // namespace

TEST_CASE("a configuration drops a state: Anti Phototaxis is gone and nothing else") {
    using Basic = strategy_machine<strategies::Basic>;
    using Without = strategy_machine<user::BasicWithoutAntiPhototaxis>;
    STATIC_REQUIRE(Without::state_count == Basic::state_count - 1);
    STATIC_REQUIRE_FALSE(Without::contains<AntiPhototaxis<user::BasicWithoutAntiPhototaxis>>);
    STATIC_REQUIRE(Without::contains<Aggregate<user::BasicWithoutAntiPhototaxis>>);
    CHECK_FALSE(has_state_named<user::BasicWithoutAntiPhototaxis>("Anti Phototaxis"));
    CHECK(has_state_named<strategies::Basic>("Anti Phototaxis"));
}

TEST_CASE("a configuration replaces a state: transitions to the old one reach the new one") {
    using X = user::CarefulBasic;
    using M = strategy_machine<X>;
    STATIC_REQUIRE(M::state_count == strategy_machine<strategies::Basic>::state_count);
    STATIC_REQUIRE(std::is_same_v<M::resolved<IndependentPhototaxis<X>>, user::CarefulPhototaxis<X>>);
    STATIC_REQUIRE(M::id_of<IndependentPhototaxis<X>> == M::id_of<user::CarefulPhototaxis<X>>);
    CHECK(std::strcmp(M::state_name(M::initial_state()), "Careful Phototaxis") == 0);
    CHECK_FALSE(has_state_named<X>("Independent Phototaxis"));
    // Avoid Obstacle's way back to phototaxis is declared to Independent Phototaxis.
    bool back_from_avoid = false;
    for (const hsm::Edge& e : hsm::edges<M>())
        back_from_avoid |= e.from == M::id_of<AvoidObstacle<X>> && e.to == M::initial_state();
    CHECK(back_from_avoid);
}

TEST_CASE("a user's strategy set finds its members by name, and nothing else") {
    std::string seen;
    CHECK(user::Strategies::with("careful-basic", [&]<class S>() { seen = S::title; }));
    CHECK(seen == user::CarefulBasic::title);
    CHECK(user::Strategies::contains("basic-without-anti-phototaxis"));
    CHECK_FALSE(user::Strategies::with("independent", [&]<class S>() { seen = "called"; }));
    CHECK(seen == user::CarefulBasic::title);
}

TEST_CASE("run_trial runs a user's strategy: without Anti Phototaxis no swarm-bot forms on a hill") {
    std::size_t basic_assembled = 0;
    for (std::uint64_t seed = 1; seed <= 5; ++seed) {
        const ex::TrialRecord without = ex::run_trial<user::BasicWithoutAntiPhototaxis>(spec_of(30.0, seed));
        CHECK_FALSE(without.assembled);
        CHECK_FALSE(without.success);
        basic_assembled += ex::run_trial<strategies::Basic>(spec_of(30.0, seed)).assembled ? 1 : 0;
    }
    CHECK(basic_assembled == 5);
}

TEST_CASE("run_trial of a library strategy gives the record of run_trial(spec)") {
    const ex::TrialSpec spec = spec_of(30.0, 7);
    ex::Settings settings;
    settings.controller.refinements = spec.controller.effective(spec.strategy);
    CHECK(ex::run_trial<strategies::Basic>(spec, nullptr, settings).trajectory_hash == ex::run_trial(spec).trajectory_hash);
}

TEST_CASE("the replacing state runs: careful phototaxis takes longer on flat ground") {
    double basic = 0.0, careful = 0.0;
    for (std::uint64_t seed = 1; seed <= 3; ++seed) {
        const ex::TrialRecord b = ex::run_trial<strategies::Basic>(spec_of(0.0, seed));
        const ex::TrialRecord c = ex::run_trial<user::CarefulBasic>(spec_of(0.0, seed));
        REQUIRE(b.success);
        REQUIRE(c.success);
        basic += *b.completion_time_s;
        careful += *c.completion_time_s;
    }
    // Half the speed on the whole way to the light: well over 1.5 times as long.
    CHECK(careful > 1.5 * basic);
}

TEST_CASE("Settings::per_robot gives robots their own parameters, and refuses invalid ones") {
    const ex::TrialSpec spec = spec_of(0.0, 3);
    const ex::TrialRecord plain = ex::run_trial(spec);
    ex::Settings same;
    same.per_robot = [](std::size_t, std::size_t, Parameters&) {};
    CHECK(ex::run_trial(spec, nullptr, same).trajectory_hash == plain.trajectory_hash);

    ex::Settings slow_first;
    std::size_t robots_seen = 0;
    slow_first.per_robot = [&](std::size_t robot, std::size_t robots, Parameters& p) {
        robots_seen = robots;
        if (robot == 0) p.max_track_speed *= 0.5f;
    };
    const ex::TrialRecord slow = ex::run_trial(spec, nullptr, slow_first);
    CHECK(robots_seen == spec.scenario.robots);
    CHECK(slow.trajectory_hash != plain.trajectory_hash);
    REQUIRE(slow.success);
    CHECK(*slow.completion_time_s > *plain.completion_time_s);

    ex::Settings broken;
    broken.per_robot = [](std::size_t robot, std::size_t, Parameters& p) {
        if (robot == 2) p.max_track_speed = -1.0f;
    };
    const ex::TrialRecord invalid = ex::run_trial(spec, nullptr, broken);
    CHECK(invalid.failure == ex::Failure::invalid);
    REQUIRE(invalid.error != nullptr);
    CHECK(std::string(invalid.error) == "max_track_speed");
}

TEST_CASE("Controller::set_parameters takes valid parameters between ticks and refuses invalid ones") {
    ex::TrialSpec spec = spec_of(0.0, 1);
    spec.scenario.robots = 1;
    auto created = mock::World::create(ex::world_params(spec.scenario, spec.seed, mock::WorldParams{}));
    REQUIRE(created.ok());
    mock::World& world = created.world();
    Controller<strategies::Basic, mock::MockHAL> c(world.hal(0), 1);
    c.start();
    for (int t = 0; t < 20; ++t) {
        c.tick();
        world.step();
    }
    const float full = std::max(std::abs(c.command().left_track_speed), std::abs(c.command().right_track_speed));
    REQUIRE(full > 0.0f);

    Parameters bad = c.parameters();
    bad.max_track_speed = std::numeric_limits<float>::quiet_NaN();
    const auto* row = c.set_parameters(bad);
    REQUIRE(row != nullptr);
    CHECK(std::string(row->name) == "max_track_speed");
    CHECK(c.parameters().max_track_speed == Parameters{}.max_track_speed);

    Parameters slow = c.parameters();
    slow.max_track_speed = full / 4.0f;
    CHECK(c.set_parameters(slow) == nullptr);
    CHECK(c.parameters().max_track_speed == slow.max_track_speed);
    c.tick();
    CHECK(std::abs(c.command().left_track_speed) <= slow.max_track_speed + 1e-6f);
    CHECK(std::abs(c.command().right_track_speed) <= slow.max_track_speed + 1e-6f);
}

TEST_CASE("a user's CAN message is checked, encoded and decoded by signal name") {
    namespace can = swarmbot::socketcan;
    STATIC_REQUIRE(user::protocol.size() == can::messages.size() + 1);
    STATIC_REQUIRE(can::table_is_consistent(user::protocol));
    const can::Frame f = user::encode({7.4, true, -3.0});
    CHECK(f.id == 0x101);
    CHECK(f.len == 3);
    const user::BatteryStatus b = user::decode(f);
    CHECK(b.voltage == Approx(7.4).margin(0.0005));
    CHECK(b.charging);
    CHECK(b.temperature == -3.0);
    // A message whose identifier the s-bot already uses is refused.
    constexpr std::array<can::MessageSpec, 1> clash{{{0x100, "CLASH", 3, can::Node::traction, can::node_bit(can::Node::host), 100,
                                                       "", user::battery_signals}}};
    STATIC_REQUIRE_FALSE(can::table_is_consistent(can::extend_table(can::messages, clash)));
    const std::string dbc = can::write_dbc(user::protocol);
    CHECK(dbc.find("BO_ 257 BATTERY_STATUS: 3 TRACTION") != std::string::npos);
    CHECK(dbc.find("BO_ 256 TRACTION_SPEED") != std::string::npos);
}

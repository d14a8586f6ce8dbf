// SPDX-License-Identifier: MIT
// The sweep's cells and the soak's random scenarios are what the README and --help say they
// are, and every one of them makes a valid mock world (so no trial is "invalid" by design).
#include <catch2/catch.hpp>

#include <set>
#include <string>

#include "soak.hpp"
#include "sweep.hpp"
#include "swarmbot/experiment/scenario_flags.hpp"

// One namespace per test file: helpers stay distinct in a unity build.
namespace fault_sweep_test_design {

using namespace swarmbot;
using namespace swarmbot::fault_sweep;

namespace {
const FaultCell& cell_named(const std::vector<FaultCell>& cells, const std::string& name) {
    for (const FaultCell& c : cells)
        if (c.name == name) return c;
    FAIL("no cell " << name);
    return cells.front();
}
}  // namespace

TEST_CASE("sweep: the fault-free baseline comes first, then each fault alone at the issue's levels") {
    const std::vector<FaultCell> cells = fault_cells();
    REQUIRE(cells.size() == 11);
    const mock::FaultParams none{};
    CHECK(cells.front().name == "none");
    CHECK(ex::same_faults(cells.front().faults, none));
    std::set<std::string> names;
    for (const FaultCell& c : cells) names.insert(c.name);
    CHECK(names.size() == cells.size());

    CHECK(cell_named(cells, "camera 10%").faults.camera_miss_probability == 0.10);
    CHECK(cell_named(cells, "camera 30%").faults.camera_miss_probability == 0.30);
    CHECK(cell_named(cells, "accel 2deg").faults.accelerometer_noise_deg == 2.0);
    CHECK(cell_named(cells, "accel 5deg").faults.accelerometer_noise_deg == 5.0);
    CHECK(cell_named(cells, "proximity 5%").faults.proximity_noise == 0.05);
    CHECK(cell_named(cells, "proximity 10%").faults.proximity_noise == 0.10);
    CHECK(cell_named(cells, "gripper 20%").faults.gripper_failure_probability == 0.20);
    CHECK(cell_named(cells, "frozen s-bot").faults.frozen_robot == 0);
    const FaultCell& goal = cell_named(cells, "camera 10% + accel 2deg");
    CHECK(goal.goal);
    CHECK(goal.faults.camera_miss_probability == 0.10);
    CHECK(goal.faults.accelerometer_noise_deg == 2.0);
    std::size_t goals = 0;
    for (const FaultCell& c : cells) goals += c.goal ? 1 : 0;
    CHECK(goals == 1);
}

TEST_CASE("sweep: every cell is the steep oblique scenario with its faults, and a valid world") {
    for (const FaultCell& c : fault_cells()) {
        INFO(c.name);
        const ex::Scenario sc = cell_scenario(c);
        CHECK(sc.hill_slope_deg == 30.0);
        CHECK(sc.hill_angle_deg == 60.0);
        CHECK(sc.robots == 3);
        CHECK(sc.noise == 0.0);
        CHECK(sc.time_limit_s == ex::default_time_limit_s);
        CHECK(ex::same_faults(ex::world_params(sc, 1).faults, c.faults));
        CHECK_FALSE(ex::check_scenario_world(sc, 1));
    }
}

TEST_CASE("sweep: trial i of every strategy and cell uses seed S + i") {
    SweepConfig cfg;
    cfg.trials_per_cell = 3;
    cfg.seed = 100;
    const auto cells = fault_cells();
    const auto specs = sweep_trials(cfg, cells);
    REQUIRE(specs.size() == 2 * cells.size() * 3);
    for (std::size_t i = 0; i < specs.size(); ++i) CHECK(specs[i].seed == 100 + i % 3);
    CHECK(specs.front().strategy == ex::StrategyId::basic);
    CHECK(specs.back().strategy == ex::StrategyId::coordination);
    // The run computes trial i instead of listing them: the same trials.
    REQUIRE(sweep_trial_count(cfg, cells) == specs.size());
    std::vector<ex::Scenario> scenarios;
    for (const FaultCell& c : cells) scenarios.push_back(cell_scenario(c));
    for (std::size_t i = 0; i < specs.size(); ++i) {
        const ex::TrialSpec s = sweep_trial(cfg, scenarios, i);
        CHECK(s.strategy == specs[i].strategy);
        CHECK(s.scenario == specs[i].scenario);
        CHECK(s.seed == specs[i].seed);
    }
}

TEST_CASE("sweep: Wilson intervals contain the rate and stay in [0, 1]") {
    const Interval none = wilson_interval(0, 50);
    CHECK(none.low == 0.0);
    CHECK(none.high == Approx(0.0713).margin(1e-3));
    const Interval half = wilson_interval(25, 50);
    CHECK(half.low == Approx(0.366).margin(1e-3));
    CHECK(half.high == Approx(0.634).margin(1e-3));
    const Interval all = wilson_interval(50, 50);
    CHECK(all.high == 1.0);
    CHECK(all.low < 1.0);
}

TEST_CASE("soak: random scenarios stay in the documented ranges, make valid worlds, and are reproducible") {
    std::set<int> robots, strategies;
    std::size_t flat = 0, frozen = 0, faulted = 0;
    constexpr std::size_t n = 2000;
    for (std::size_t k = 0; k < n; ++k) {
        const ex::TrialSpec s = soak_trial(7, k);
        INFO("trial " << k);
        CHECK(s.seed == 7 + k);
        const ex::Scenario& sc = s.scenario;
        REQUIRE(sc.robots >= 1);
        REQUIRE(sc.robots <= 8);
        REQUIRE(sc.hill_slope_deg >= 0.0);
        REQUIRE(sc.hill_slope_deg < ex::max_hill_slope_deg);
        REQUIRE(ex::hill_angle_accepted(sc.hill_angle_deg));
        REQUIRE(sc.noise >= 0.0);
        REQUIRE(sc.noise <= 1.0);
        REQUIRE(sc.faults.camera_miss_probability <= 0.3);
        REQUIRE(sc.faults.accelerometer_noise_deg <= 5.0);
        REQUIRE(sc.faults.proximity_noise <= 0.1);
        REQUIRE(sc.faults.gripper_failure_probability <= 0.2);
        REQUIRE(sc.faults.frozen_robot < static_cast<int>(sc.robots));
        REQUIRE_FALSE(ex::check_scenario_world(sc, s.seed));
        robots.insert(static_cast<int>(sc.robots));
        strategies.insert(static_cast<int>(s.strategy));
        flat += sc.hill_slope_deg == 0.0 ? 1 : 0;
        frozen += sc.faults.frozen_robot >= 0 ? 1 : 0;
        faulted += sc.faults.gripper_failure_probability > 0.0 ? 1 : 0;
        const ex::TrialSpec again = soak_trial(7, k);
        CHECK(again.scenario == sc);
        CHECK(again.strategy == s.strategy);
    }
    CHECK(robots.size() == 8);
    CHECK(strategies.size() == 4);
    // Shares near the documented probabilities (1/5 flat, 1/8 frozen, 1/4 each fault).
    CHECK(flat == Approx(n / 5.0).epsilon(0.2));
    CHECK(frozen == Approx(n / 8.0).epsilon(0.2));
    CHECK(faulted == Approx(n / 4.0).epsilon(0.2));
    // Another seed draws other scenarios.
    CHECK_FALSE(soak_trial(8, 0).scenario == soak_trial(7, 0).scenario);
}

}  // namespace fault_sweep_test_design

// SPDX-License-Identifier: MIT
// The two controller families: the refined controller with every refinement switched off is the
// study's controller, trajectory for trajectory; and every refinement switch is wired, switching
// it off alone changes some trajectory. What the study's controller does by construction.
#include <catch2/catch.hpp>

#include <cstdio>
#include <string>
#include <vector>

#include "swarmbot/experiment/experiment.hpp"
#include "swarmbot/experiment/scenario_flags.hpp"
#include "swarmbot/random.hpp"

using namespace swarmbot;
using namespace swarmbot::experiment;

namespace {

std::vector<TrialSpec> with_controller(std::vector<TrialSpec> specs, const ControllerSpec& c) {
    for (TrialSpec& s : specs) s.controller = c;
    return specs;
}

// Trials of two controllers on the same specs: the indexes whose hash, outcome or ticks differ.
std::vector<std::size_t> differing(const std::vector<TrialSpec>& specs, const ControllerSpec& a, const ControllerSpec& b,
                                   const Settings& settings = {}) {
    auto run = [&](const ControllerSpec& c) {
        return run_trials_with(with_controller(specs, c), 2,
                               [&](const TrialSpec& spec, std::size_t) { return run_trial(spec, nullptr, settings); });
    };
    const std::vector<TrialRecord> x = run(a), y = run(b);
    std::vector<std::size_t> out;
    for (std::size_t i = 0; i < specs.size(); ++i) {
        if (x[i].trajectory_hash != y[i].trajectory_hash || x[i].success != y[i].success || x[i].failure != y[i].failure ||
            x[i].ticks != y[i].ticks)
            out.push_back(i);
    }
    return out;
}

std::vector<TrialSpec> default_matrix() {
    std::vector<StrategyId> strategies(std::begin(all_strategies), std::end(all_strategies));
    std::vector<Scenario> scenarios(std::begin(default_scenarios), std::end(default_scenarios));
    return build_trials(strategies, scenarios, default_trials_per_cell, 1);
}

// Random scenarios (any strategy, 1 to 8 s-bots, flat or a slope below 60 deg at any accepted
// angle, any noise level), each a world the mock accepts; 120 s limit to keep the test short.
std::vector<TrialSpec> random_scenarios(std::size_t n, std::uint64_t seed) {
    Random rng(seed);
    std::vector<TrialSpec> out;
    while (out.size() < n) {
        TrialSpec s;
        s.strategy = all_strategies[rng.below(4)];
        s.scenario.robots = 1 + rng.below(8);
        s.scenario.hill_slope_deg = rng.chance(0.2f) ? 0.0 : rng.uniform(1.0f, 59.0f);
        s.scenario.hill_angle_deg = rng.uniform(-85.0f, 85.0f);
        s.scenario.noise = rng.chance(0.5f) ? 0.0 : rng.uniform(0.0f, 1.0f);
        s.scenario.time_limit_s = 120.0;
        s.seed = 1 + rng.below(1000000);
        if (!check_scenario_world(s.scenario, s.seed)) out.push_back(s);
    }
    return out;
}

}  // namespace

TEST_CASE("families: the refined controller with every refinement off is the study's, on the default matrix") {
    const auto specs = default_matrix();
    const auto diff = differing(specs, ControllerSpec::study(), ControllerSpec::refined(Refinements::none()));
    for (std::size_t i : diff) UNSCOPED_INFO(strategy_name(specs[i].strategy) << " seed " << specs[i].seed);
    CHECK(diff.empty());
}

TEST_CASE("families: the refined controller with every refinement off is the study's, on 200 random scenarios") {
    const auto specs = random_scenarios(200, 20261217);
    const auto diff = differing(specs, ControllerSpec::study(), ControllerSpec::refined(Refinements::none()));
    for (std::size_t i : diff) UNSCOPED_INFO(strategy_name(specs[i].strategy) << " seed " << specs[i].seed);
    CHECK(diff.empty());
}

TEST_CASE("families: the two controllers differ where a refinement matters") {
    const auto specs = default_matrix();
    CHECK_FALSE(differing(specs, ControllerSpec::study(), ControllerSpec::refined()).empty());
}

namespace {
// Where each refinement's rule runs: a scenario, the mock settings it needs (faults, slow jaws),
// and the strategy. Switching the refinement off alone must change a trajectory there.
struct Exercise {
    Refinement refinement;
    StrategyId strategy;
    Scenario scenario;
    Settings settings{};
};

Settings with_world(void (*change)(mock::WorldParams&)) {
    Settings s;
    change(s.world);
    return s;
}

std::vector<Exercise> exercises() {
    const Scenario steep{30.0, 0.0, 3, 300.0, 0.0}, oblique{30.0, 60.0, 3, 300.0, 0.0}, ten{10.0, 0.0, 3, 300.0, 0.0};
    const Scenario alone{0.0, 0.0, 1, 300.0, 0.0}, crowd{30.0, 40.0, 10, 300.0, 0.0}, six{30.0, 0.0, 6, 300.0, 0.0};
    const Settings noisy = with_world([](mock::WorldParams& w) { w.faults.accelerometer_noise_deg = 5.0; });
    const Settings slow_jaws = with_world([](mock::WorldParams& w) { w.sbot.gripper_jaw_speed = 0.7; });
    const Settings misses = with_world([](mock::WorldParams& w) { w.faults.camera_miss_probability = 0.3; });
    std::vector<Exercise> out;
    for (const RefinementInfo& info : refinement_table) {
        Exercise e{info.id, StrategyId::coordination, oblique, {}};
        switch (info.id) {
            case Refinement::independent_slows: e.strategy = StrategyId::independent, e.scenario = ten; break;
            case Refinement::avoid_slows: e.strategy = StrategyId::independent, e.scenario = ten; break;
            case Refinement::noise_aware_danger:
            case Refinement::noise_aware_hill:
            case Refinement::hill_confirmation: e.settings = noisy; break;
            case Refinement::grasp_lapse: e.settings = slow_jaws, e.scenario = steep; break;
            case Refinement::self_assemble_downhill: e.strategy = StrategyId::preemptive; break;
            case Refinement::lone_lead: e.scenario = steep; break;
            case Refinement::avoid_retreats: e.strategy = StrategyId::basic, e.settings = noisy; break;
            case Refinement::near_go_signal: e.settings = misses; break;
            case Refinement::lonely_seed: e.strategy = StrategyId::preemptive, e.scenario = alone; break;
            case Refinement::blocked_approach: e.scenario = crowd; break;
            case Refinement::lone_seed_rejoins: e.scenario = six; break;  // competing_seed_window leaves few lone seeds in 3
            case Refinement::front_go_signal:      // release requests beside a chain are rare in 3
            case Refinement::branch_release_once: e.scenario = six; break;
            default: break;
        }
        out.push_back(e);
    }
    return out;
}
}  // namespace

TEST_CASE("families: every refinement switch is wired: switching it off alone, or on alone, changes some trajectory") {
    for (const Exercise& e : exercises()) {
        INFO(refinement_name(e.refinement) << ", " << strategy_name(e.strategy) << ", slope " << e.scenario.hill_slope_deg
                                           << " angle " << e.scenario.hill_angle_deg);
        REQUIRE(applicable_refinements(e.strategy).has(e.refinement));
        std::vector<TrialSpec> specs;
        for (std::uint64_t seed = 1; seed <= 20; ++seed) specs.push_back(TrialSpec{e.strategy, e.scenario, seed});
        const bool off_alone = !differing(specs, ControllerSpec::refined(),
                                          ControllerSpec::refined(Refinements::all().without(e.refinement)), e.settings)
                                    .empty();
        const bool on_alone =
            off_alone ||
            !differing(specs, ControllerSpec::study(), ControllerSpec::refined(Refinements::of(e.refinement)), e.settings).empty();
        CHECK(on_alone);
    }
}

TEST_CASE("study: independent execution never assembles, on any terrain") {
    std::vector<TrialSpec> specs;
    for (const Scenario& sc : default_scenarios)
        for (std::uint64_t seed = 1; seed <= 10; ++seed)
            specs.push_back(TrialSpec{StrategyId::independent, sc, seed, ControllerSpec::study()});
    for (const TrialRecord& r : run_trials(specs, 2)) {
        CHECK_FALSE(r.assembled);
        CHECK(r.swarmbot_size == 1);
        CHECK(r.refinements.empty());
    }
}

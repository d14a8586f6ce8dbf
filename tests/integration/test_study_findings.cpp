// SPDX-License-Identifier: MIT
// The study's qualitative findings, as the refined controller meets them on the default matrix
// (4 strategies x 4 scenarios x 20 trials x 3 s-bots, seed 1: the seeds the refinements were
// chosen on, so this is a regression test, not a result; docs/results.md has the held-out
// figures of both controllers). Two rows sit exactly on their bound in these 20 trials (basic
// and preemptive on the oblique hill, 10 of 20), so a change that moves one trial there fails here.
#include <catch2/catch.hpp>

#include <cstdio>
#include <vector>

#include "swarmbot/experiment/experiment.hpp"

using namespace swarmbot::experiment;

namespace {
const std::vector<CellSummary>& matrix() {
    static const std::vector<CellSummary> cells = [] {
        std::vector<StrategyId> strategies(std::begin(all_strategies), std::end(all_strategies));
        std::vector<Scenario> scenarios(std::begin(default_scenarios), std::end(default_scenarios));
        auto summary = summarise(run_trials(build_trials(strategies, scenarios, default_trials_per_cell, 1), 2));
        for (const CellSummary& c : summary) {
            std::printf("matrix: %-12s slope=%2.0f angle=%2.0f success=%.2f median_s=%.1f toppled=%.2f assembled=%.2f\n",
                        strategy_name(c.strategy), c.scenario.hill_slope_deg, c.scenario.hill_angle_deg, c.success_rate,
                        c.median_time_s.value_or(-1.0), c.toppled_rate, c.assembly_rate);
        }
        return summary;
    }();
    return cells;
}
const CellSummary& cell(StrategyId s, std::size_t scenario) {
    for (const CellSummary& c : matrix()) {
        if (c.strategy == s && c.scenario == default_scenarios[scenario]) return c;
    }
    FAIL("no such cell");
    return matrix().front();
}
constexpr std::size_t flat = 0, ten = 1, steep = 2, oblique = 3;
}  // namespace

TEST_CASE("findings: on flat ground every strategy succeeds in at least 95% of trials") {
    for (StrategyId s : all_strategies) CHECK(cell(s, flat).success_rate >= 0.95);
}

TEST_CASE("findings: on flat ground basic is as fast as independent (within 10%): nobody assembles") {
    const CellSummary& basic = cell(StrategyId::basic, flat);
    const CellSummary& independent = cell(StrategyId::independent, flat);
    REQUIRE(basic.median_time_s);
    REQUIRE(independent.median_time_s);
    CHECK(*basic.median_time_s <= 1.10 * *independent.median_time_s);
    CHECK(basic.assembly_rate == 0.0);
}

TEST_CASE("findings: on flat ground preemptive is at least 20% slower than independent: it always pays for assembly") {
    const CellSummary& preemptive = cell(StrategyId::preemptive, flat);
    const CellSummary& independent = cell(StrategyId::independent, flat);
    REQUIRE(preemptive.median_time_s);
    REQUIRE(independent.median_time_s);
    CHECK(*preemptive.median_time_s >= 1.20 * *independent.median_time_s);
    CHECK(preemptive.assembly_rate == 1.0);
}

TEST_CASE("findings: a lone s-bot crosses the 10 deg hill") {
    CHECK(cell(StrategyId::independent, ten).success_rate >= 0.95);
}

TEST_CASE("findings: on the 30 deg hill independent execution fails (it topples)") {
    CHECK(cell(StrategyId::independent, steep).success_rate <= 0.05);
    CHECK(cell(StrategyId::independent, oblique).success_rate <= 0.05);
}

TEST_CASE("findings: on the 30 deg hill met straight on, basic and preemptive succeed in at least half the trials") {
    CHECK(cell(StrategyId::basic, steep).success_rate >= 0.5);
    CHECK(cell(StrategyId::preemptive, steep).success_rate >= 0.5);
}

TEST_CASE("findings: on the 30 deg hill met obliquely, basic and preemptive succeed in at least half the trials") {
    CHECK(cell(StrategyId::basic, oblique).success_rate >= 0.5);
    CHECK(cell(StrategyId::preemptive, oblique).success_rate >= 0.5);
}

TEST_CASE("findings: on the 30 deg hill connected coordination succeeds in at least 90% of trials") {
    CHECK(cell(StrategyId::coordination, steep).success_rate >= 0.9);
    CHECK(cell(StrategyId::coordination, oblique).success_rate >= 0.9);
}

TEST_CASE("findings: on the oblique 30 deg hill connected coordination is clearly above basic") {
    // "Clearly": ten points or more (test_closed_loop.cpp checks the same over 200 trials per angle).
    CHECK(cell(StrategyId::coordination, oblique).success_rate >= cell(StrategyId::basic, oblique).success_rate + 0.1);
}

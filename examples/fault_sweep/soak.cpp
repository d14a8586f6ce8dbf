// SPDX-License-Identifier: MIT
#include "soak.hpp"

#include <cstdio>

#include "printable.hpp"
#include "swarmbot/experiment/json_record.hpp"
#include "swarmbot/random.hpp"

namespace swarmbot::fault_sweep {

namespace {

using programs::formatted;

// Trial k's own generator seed: SplitMix64's finaliser over S and k, so neighbouring trials
// draw unrelated scenarios (and never the streams of the controllers, seeded from S + k).
std::uint64_t draw_seed(std::uint64_t seed, std::size_t k) {
    std::uint64_t z = seed + 0x632BE59BD9B4E019ull * (static_cast<std::uint64_t>(k) + 1);
    z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
    z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
    return z ^ (z >> 31);
}

// Uniform in [lo, hi) in double (Random::uniform has 24 bits: plenty for a scenario).
double uniform(Random& rng, double lo, double hi) { return lo + (hi - lo) * static_cast<double>(rng.uniform()); }

std::string outcome_row(const char* label, const OutcomeCounts& c) {
    auto share = [&](std::size_t n) { return c.trials == 0 ? 0.0 : 100.0 * static_cast<double>(n) / static_cast<double>(c.trials); };
    return formatted("%-13s %7zu %7zu (%5.1f%%) %7zu (%5.1f%%) %7zu (%5.1f%%) %7zu\n", label, c.trials, c.success,
                     share(c.success), c.toppled, share(c.toppled), c.timeout, share(c.timeout), c.invalid);
}

json outcome_json(const OutcomeCounts& c) {
    return json{{"trials", c.trials}, {"success", c.success}, {"toppled", c.toppled}, {"timeout", c.timeout},
                {"invalid", c.invalid}};
}

}  // namespace

ex::TrialSpec soak_trial(std::uint64_t seed, std::size_t k) {
    Random rng(draw_seed(seed, k));
    ex::TrialSpec spec;
    spec.seed = seed + k;
    spec.strategy = ex::all_strategies[rng.below(4)];
    ex::Scenario& sc = spec.scenario;
    sc.robots = 1 + rng.below(8);
    sc.hill_slope_deg = rng.chance(0.2f) ? 0.0 : uniform(rng, 0.0, ex::max_hill_slope_deg);
    sc.hill_angle_deg = uniform(rng, -ex::max_hill_angle_deg, ex::max_hill_angle_deg);
    sc.noise = uniform(rng, 0.0, 1.0);
    mock::FaultParams& f = sc.faults;
    if (rng.chance(0.25f)) f.camera_miss_probability = uniform(rng, 0.0, 0.3);
    if (rng.chance(0.25f)) f.accelerometer_noise_deg = uniform(rng, 0.0, 5.0);
    if (rng.chance(0.25f)) f.proximity_noise = uniform(rng, 0.0, 0.1);
    if (rng.chance(0.25f)) f.gripper_failure_probability = uniform(rng, 0.0, 0.2);
    if (rng.chance(0.125f)) f.frozen_robot = static_cast<int>(rng.below(static_cast<std::uint32_t>(sc.robots)));
    return spec;
}

std::vector<ex::TrialSpec> soak_trials(const SoakConfig& cfg) {
    std::vector<ex::TrialSpec> specs;
    specs.reserve(cfg.trials);
    for (std::size_t k = 0; k < cfg.trials; ++k) specs.push_back(soak_trial(cfg.seed, k));
    return specs;
}

void OutcomeCounts::add(const ex::TrialRecord& r) {
    ++trials;
    switch (r.failure) {
        case ex::Failure::none: ++success; break;
        case ex::Failure::toppled: ++toppled; break;
        case ex::Failure::timeout: ++timeout; break;
        case ex::Failure::invalid: ++invalid; break;
    }
}

void SoakTally::add(const CheckedTrial& t) {
    const ex::TrialRecord& r = t.record;
    all.add(r);
    by_strategy[static_cast<std::size_t>(r.strategy)].add(r);
    ticks += r.ticks;
    if (!slowest || t.wall_s > max_trial_wall_s) {
        max_trial_wall_s = t.wall_s;
        slowest = r;
    }
    if (r.failure == ex::Failure::invalid && first_refused.size() < 5) first_refused.push_back(r);
    invariants.add(t.invariants);
}

std::string soak_table(const SoakConfig& cfg, const SoakTally& t, double wall_s) {
    std::string out = formatted("fault_sweep --soak: %zu random trials, seed %llu, %zu jobs, wall %.1f s\n", cfg.trials,
                                static_cast<unsigned long long>(cfg.seed), cfg.jobs, wall_s);
    out += formatted("%-13s %7s %17s %17s %17s %7s\n", "strategy", "trials", "success", "toppled", "timeout", "invalid");
    for (ex::StrategyId s : ex::all_strategies)
        out += outcome_row(ex::strategy_name(s), t.by_strategy[static_cast<std::size_t>(s)]);
    out += outcome_row("all", t.all);
    out += formatted("simulated ticks: %llu (%.0f s of simulated time)\n", static_cast<unsigned long long>(t.ticks),
                     0.1 * static_cast<double>(t.ticks));
    if (t.slowest) {
        const ex::TrialRecord& r = *t.slowest;
        out += formatted("slowest trial: %.3f s wall (%s, %zu s-bots, slope %.1f, angle %.1f, seed %llu, %llu ticks, %s)\n",
                         t.max_trial_wall_s, ex::strategy_name(r.strategy), r.scenario.robots, r.scenario.hill_slope_deg,
                         r.scenario.hill_angle_deg, static_cast<unsigned long long>(r.seed),
                         static_cast<unsigned long long>(r.ticks), r.success ? "success" : ex::failure_name(r.failure));
    }
    const InvariantCounts& total = t.invariants;
    out += formatted("invariants: %llu robot-ticks of %llu trials checked, %llu violations",
                     static_cast<unsigned long long>(total.robot_ticks), static_cast<unsigned long long>(total.trials),
                     static_cast<unsigned long long>(total.violations()));
    out += total.violations() == 0 ? std::string("\n") : "; first: " + total.first_violation + "\n";
    // Worlds the mock refused (counted as "invalid", not as violations): shown, never hidden,
    // since a drawn scenario is within the documented flag ranges and so should have run.
    for (const ex::TrialRecord& r : t.first_refused) {
        out += formatted("refused world: %s seed %llu: slope %.6g deg, angle %.6g deg, %zu s-bots: %s\n",
                         ex::strategy_name(r.strategy), static_cast<unsigned long long>(r.seed), r.scenario.hill_slope_deg,
                         r.scenario.hill_angle_deg, r.scenario.robots, r.error != nullptr ? r.error : "?");
    }
    return out;
}

json soak_head(const SoakConfig& cfg) {
    return json{{"program", "fault_sweep"}, {"mode", "soak"}, {"trials", cfg.trials}, {"seed", cfg.seed}};
}

json soak_tail(const SoakConfig& cfg, const SoakTally& t, double wall_s) {
    json doc;
    doc["outcomes"] = outcome_json(t.all);
    json by = json::array();
    for (ex::StrategyId s : ex::all_strategies) {
        json o = outcome_json(t.by_strategy[static_cast<std::size_t>(s)]);
        o["strategy"] = ex::strategy_name(s);
        by.push_back(o);
    }
    doc["by_strategy"] = by;
    // Wall times vary from run to run and machine to machine; everything else is reproducible.
    doc["timing"] = json{{"jobs", cfg.jobs},
                         {"wall_s", wall_s},
                         {"max_trial_wall_s", t.max_trial_wall_s},
                         {"slowest_trial_seed", t.slowest ? json(t.slowest->seed) : json(nullptr)},
                         {"ticks", t.ticks}};
    doc["invariants"] = invariants_json(t.invariants);
    return doc;
}

}  // namespace swarmbot::fault_sweep

// SPDX-License-Identifier: MIT
// Groups of 3 to 10 s-bots: the scenario that scales with the group (target zone, layout), the
// retreat of connected coordination along chains of any length, and no s-bot stuck in a state.
#include <catch2/catch.hpp>

#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

#include "swarmbot/experiment/experiment.hpp"
#include "swarmbot/experiment/state_dwell.hpp"

using namespace swarmbot;
using namespace swarmbot::experiment;

namespace {

constexpr double deg = 3.14159265358979323846 / 180.0;

// Along the ridge normal: how far a point lies beyond the hill's far foot (negative: before it).
double beyond_far_foot(const mock::WorldParams& w, double x, double y) {
    const double a = w.hill.angle_deg * deg;
    const double half_hill = 0.5 * w.hill.plateau_width + w.hill.height / std::tan(w.hill.slope_deg * deg);
    const double cx = w.start_zone.centre.x + w.hill.position, cy = w.start_zone.centre.y;
    return (x - cx) * std::cos(a) + (y - cy) * std::sin(a) - half_hill;
}

}  // namespace

TEST_CASE("the target zone holds a line of the whole group, and three s-bots keep the 0.3 m zone") {
    const mock::WorldParams base{};
    const double pitch = 2.0 * base.sbot.radius + base.sbot.grip_gap;
    CHECK(group_target_zone_radius(base, 3) == base.target_zone_radius);
    for (std::size_t n = 1; n <= 15; ++n) {
        const double r = group_target_zone_radius(base, n);
        CAPTURE(n, r);
        CHECK(r >= static_cast<double>(n - 1) * pitch + base.sbot.radius - 1e-12);  // the line fits
        CHECK(r >= base.target_zone_radius);
        CHECK(r <= std::max(base.target_zone_radius, static_cast<double>(n) * pitch));  // and no more than that
    }
    // A user's larger zone stays the floor.
    mock::WorldParams wide = base;
    wide.target_zone_radius = 0.8;
    CHECK(group_target_zone_radius(wide, 4) == 0.8);
}

TEST_CASE("every group of 1 to 15 s-bots starts off the slopes and its target zone lies beyond the hill") {
    for (std::size_t n : {1u, 3u, 4u, 6u, 8u, 10u, 15u}) {
        for (double angle : {0.0, 30.0, 60.0, 80.0}) {
            Scenario sc;
            sc.robots = n;
            sc.hill_slope_deg = 30.0;
            sc.hill_angle_deg = angle;
            const mock::WorldParams wp = world_params(sc, 7);
            CAPTURE(n, angle, wp.target_zone_radius, wp.light.x, wp.arena_length);
            // The zone's nearest point along the ridge normal is past the far foot by the clearance.
            CHECK(beyond_far_foot(wp, wp.light.x, wp.light.y) - wp.target_zone_radius >= slope_clearance - 1e-9);
            auto made = mock::World::create(wp);
            REQUIRE(made.ok());
            const mock::World& w = made.world();
            for (std::size_t i = 0; i < w.robot_count(); ++i) CHECK(w.inclination(w.robot(i).x, w.robot(i).y) == 0.0);
        }
    }
}

namespace {

using X = strategies::Coordination;
using C = Controller<X, mock::MockHAL>;

// A line of n s-bots on a 30 deg hill met at 50 deg (an orientation the lead must correct), the
// lead at index `lead`, the others gripping towards it. `tail_first`: the line points away from
// the light, so the member farthest from the lead on the light side meets the hill first.
struct ChainRun {
    std::vector<std::uint64_t> first_retreat;  // tick each member first showed Anti Phototaxis; 0 never
    std::size_t first = 0;                     // who retreated first
    int lead_cycles = 0;
    std::size_t toppled = 0;
};

constexpr std::uint64_t never = 0;

ChainRun run_chain(std::size_t n, std::size_t lead, bool tail_first) {
    mock::WorldParams wp;
    wp.robots = n;
    wp.place_robots = false;
    wp.hill.slope_deg = 30.0;
    wp.hill.angle_deg = 50.0;
    auto made = mock::World::create(wp);
    REQUIRE(made.ok());
    mock::World& w = made.world();
    const double pitch = 2.0 * wp.sbot.radius + wp.sbot.grip_gap;
    // Member k sits at x0 + (k - lead) * step along the axis; the light-side end is the largest k
    // unless tail_first reverses the line.
    const double step = tail_first ? -pitch : pitch;
    const double x0 = tail_first ? 0.15 + static_cast<double>(n - 1 - lead) * pitch : 1.0 - static_cast<double>(n - 1 - lead) * pitch;
    REQUIRE(w.set_pose(lead, x0, 1.0, 0.0, 0.0).ok());
    for (std::size_t k = lead; k-- > 0;) {  // behind the lead: each grips the next one towards it
        const double heading = step > 0 ? 0.0 : 3.14159265358979;
        REQUIRE(w.set_pose(k, x0 + (static_cast<double>(k) - static_cast<double>(lead)) * step, 1.0, heading, 0.0).ok());
        REQUIRE(w.connect(k, k + 1, true).ok());
    }
    for (std::size_t k = lead + 1; k < n; ++k) {  // beyond the lead, facing back towards it
        const double heading = step > 0 ? 3.14159265358979 : 0.0;
        REQUIRE(w.set_pose(k, x0 + (static_cast<double>(k) - static_cast<double>(lead)) * step, 1.0, heading, 0.0).ok());
        REQUIRE(w.connect(k, k - 1, true).ok());
    }
    std::vector<std::unique_ptr<C>> ctl;
    for (std::size_t i = 0; i < n; ++i) {
        w.hal(i).set_resolution(mock::MockHAL::Resolution::boards);
        REQUIRE(w.hal(i).configure().ok());
        REQUIRE(w.hal(i).activate().ok());
        ctl.push_back(std::make_unique<C>(w.hal(i), controller_seed(11, i)));
        if (i == lead) {
            ctl.back()->start_in<LeadResponsivePhototaxis<X>>();
        } else {
            ctl.back()->start_in<FollowerResponsivePhototaxis<X>>();
        }
    }
    ChainRun run;
    run.first_retreat.assign(n, never);
    std::uint64_t first_tick = 0;
    for (std::uint64_t t = 1; t <= 1200; ++t) {
        for (auto& c : ctl) c->tick();
        w.step();
        for (std::size_t i = 0; i < n; ++i) {
            const bool retreats = ctl[i]->machine().is<LeadAntiPhototaxis<X>>() || ctl[i]->machine().is<FollowerAntiPhototaxis<X>>();
            if (retreats && run.first_retreat[i] == never) {
                run.first_retreat[i] = t;
                if (first_tick == 0) {
                    first_tick = t;
                    run.first = i;
                }
            }
        }
        bool all = true;
        for (std::uint64_t f : run.first_retreat) all = all && f != never;
        if (all || w.toppled_count() > 0) break;
    }
    run.lead_cycles = ctl[lead]->memory().lead.retreat_cycles;
    run.toppled = w.toppled_count();
    return run;
}

void check_everyone_retreats(const ChainRun& run, std::size_t expected_first) {
    std::string order;
    for (std::uint64_t f : run.first_retreat) {
        order += ' ';
        order += std::to_string(f);
    }
    std::printf("chain of %zu: first retreat tick per member:%s\n", run.first_retreat.size(), order.c_str());
    INFO("first retreat tick per member:" << order);
    CHECK(run.toppled == 0);
    CHECK(run.first == expected_first);
    for (std::uint64_t f : run.first_retreat) CHECK(f != never);
    CHECK(run.lead_cycles >= 1);
}

}  // namespace

TEST_CASE("connected coordination: a retreat runs along chains of 3, 5 and 8, whichever end meets the hill") {
    for (std::size_t n : {3u, 5u, 8u}) {
        CAPTURE(n);
        // The lead at the end towards the light, at the far end, and in the middle (either side first).
        check_everyone_retreats(run_chain(n, n - 1, false), n - 1);
        check_everyone_retreats(run_chain(n, n - 1, true), 0);
        check_everyone_retreats(run_chain(n, n / 2, false), n - 1);
        check_everyone_retreats(run_chain(n, n / 2, true), 0);
    }
}

namespace {
// Longest any s-bot may stay in one state (state_dwell.hpp): the longest legitimate phases are
// Self Assemble, which gives up at 120 s (self_assemble_give_up), and a swarm-bot driving the
// arena's length in Connected Phototaxis, which the slowest (ten s-bots, half speed as its
// members' tracks disagree) does within twice the time a lone s-bot at full speed takes. The
// bound is their sum: 160 s in the 3 m arena, 306 s in the longest layout (13.95 m).
constexpr double dwell_bound_base_s = 120.0;
double dwell_bound(const Scenario& sc) {
    const mock::WorldParams w = world_params(sc, 1);
    return dwell_bound_base_s + 2.0 * w.arena_length / w.sbot.max_track_speed;
}
}  // namespace

TEST_CASE("no s-bot of the refined controller stays in one state beyond the bound, for groups of 3 to 10") {
    const Scenario cells[] = {{0.0, 0.0}, {30.0, 0.0}, {30.0, 40.0}, {30.0, 80.0}};
    double worst = 0.0;
    for (StrategyId strategy : all_strategies) {
        const StateTable table = state_table(Family::refined, strategy);
        for (std::size_t n : {3u, 4u, 5u, 6u, 8u, 10u}) {
            for (Scenario sc : cells) {
                sc.robots = n;
                for (std::uint64_t seed = 310001; seed < 310006; ++seed) {
                    StateDwellObserver dwell(table);
                    const TrialRecord r = run_trial(TrialSpec{strategy, sc, seed, ControllerSpec::refined()}, nullptr, Settings{}, &dwell);
                    worst = std::max(worst, dwell.longest_s());
                    INFO(strategy_name(strategy) << ", " << n << " s-bots, " << sc.hill_slope_deg << " deg at " << sc.hill_angle_deg
                                                 << ", seed " << seed << " (" << failure_name(r.failure) << "): s-bot "
                                                 << dwell.longest().robot << " in " << dwell.state_path(dwell.longest()) << " for "
                                                 << dwell.longest_s() << " s from tick " << dwell.longest().from_tick);
                    CHECK(dwell.longest_s() <= dwell_bound(sc));
                }
            }
        }
    }
    std::printf("group sizes: longest dwell in one state of the refined controller %.1f s (bounds 160-306 s)\n", worst);
}

TEST_CASE("the dwell check fails on an s-bot held in one state") {
    // A controller held in Aggregate by a lone s-bot that sees nobody: the study's controller,
    // which has no way out of a random walk, stays there for the whole trial.
    Scenario sc;
    sc.robots = 1;
    sc.time_limit_s = 2.0 * dwell_bound(sc);
    const StateTable table = state_table(Family::study, StrategyId::preemptive);
    StateDwellObserver dwell(table);
    run_trial(TrialSpec{StrategyId::preemptive, sc, 5, ControllerSpec::study()}, nullptr, Settings{}, &dwell);
    CHECK(dwell.state_path(dwell.longest()) == "Aggregate");
    CHECK(dwell.longest_s() > dwell_bound(sc));
}

TEST_CASE("groups of 4 and 6 on a 30 deg hill: the refined controller's rates, 200 trials a cell") {
    // Regression bounds on seeds 320001-320200: each is the held-out rate (docs/results.md,
    // seeds 600001-600200) less three standard errors of a 200-trial rate, so a controller that
    // keeps its figures fails this about once in 700 runs a bound; the rates printed are the
    // measured ones. Connected coordination misses the goal from four s-bots on (it falls
    // below basic at six): these bounds guard what it does, they do not claim the goal.
    struct Cell {
        StrategyId strategy;
        std::size_t robots;
        double angle_deg;
        double held_out;  // success rate on the held-out seeds
    };
    const Cell cells[] = {
        {StrategyId::coordination, 4, 0.0, 0.855}, {StrategyId::coordination, 4, 60.0, 0.825},
        {StrategyId::coordination, 6, 0.0, 0.685}, {StrategyId::coordination, 6, 60.0, 0.420},
        {StrategyId::basic, 4, 0.0, 0.845},        {StrategyId::basic, 6, 60.0, 0.850},
    };
    constexpr std::size_t trials = 200;
    for (const Cell& cell : cells) {
        Scenario sc;
        sc.hill_slope_deg = 30.0;
        sc.hill_angle_deg = cell.angle_deg;
        sc.robots = cell.robots;
        const std::vector<TrialSpec> specs = build_trials({cell.strategy}, {sc}, trials, 320001);
        const std::vector<TrialRecord> records = run_trials_with(specs, 2, [](const TrialSpec& s, std::size_t) { return run_trial(s); });
        const CellSummary c = summarise_cell(cell.strategy, sc, records);
        const double se = std::sqrt(cell.held_out * (1.0 - cell.held_out) / static_cast<double>(trials));
        const double bound = cell.held_out - 3.0 * se;
        std::printf("group sizes: %s, %zu s-bots, 30 deg at %.0f deg: %.1f%% (held out %.1f%%, bound %.1f%%)\n",
                    strategy_name(cell.strategy), cell.robots, cell.angle_deg, 100.0 * c.success_rate, 100.0 * cell.held_out,
                    100.0 * bound);
        CHECK(c.success_rate >= bound);
    }
}

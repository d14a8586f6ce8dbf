// SPDX-License-Identifier: MIT
// fault_sweep end to end with few trials per cell: it exits 0 with every invariant checked and
// held, its table and JSON have the documented shape and agree with each other, the faults
// reach the trials, and watching a trial does not change it.
#include <catch2/catch.hpp>

#include <map>
#include <set>
#include <string>

#include <nlohmann/json.hpp>

#include "checked_run.hpp"
#include "process.hpp"
#include "sweep.hpp"

using namespace swarmbot;
using namespace swarmbot::fault_sweep;
using nlohmann::json;

namespace {
const std::string exe = FAULT_SWEEP_EXE;
constexpr int trials = 4;
}  // namespace

TEST_CASE("fault_sweep runs: a short sweep holds every invariant and writes the documented JSON") {
    hc_test::ScratchDir dir;
    const std::string file = dir.file("sweep.json");
    const hc_test::Run r = hc_test::run(exe, {"--trials", std::to_string(trials), "--jobs", "2", "--json", file});
    INFO(r.err);
    REQUIRE(r.status == 0);
    CHECK(r.err.empty());  // stderr is not a terminal: no progress bar

    const json doc = json::parse(hc_test::read_text(file));
    for (const char* key : {"config", "cells", "summary", "goal", "invariants", "trials"}) CHECK(doc.contains(key));
    CHECK(doc["config"]["trials_per_cell"] == trials);
    CHECK(doc["config"]["scenario"]["hill_slope_deg"] == 30.0);
    CHECK(doc["config"]["scenario"]["hill_angle_deg"] == 60.0);
    CHECK(doc["config"]["scenario"]["robots"] == 3);

    const std::vector<FaultCell> cells = fault_cells();
    REQUIRE(doc["cells"].size() == cells.size());
    const std::size_t rows = 2 * cells.size();
    REQUIRE(doc["summary"].size() == rows);
    REQUIRE(doc["trials"].size() == rows * trials);

    // Invariants: checked (ticks of every robot of every trial) and held.
    const json& inv = doc["invariants"];
    CHECK(inv["ok"] == true);
    CHECK(inv["violations"] == 0);
    CHECK(inv["trials"] == rows * trials);
    CHECK(inv["first_violation"].is_null());
    std::uint64_t robot_ticks = 0;
    std::map<std::string, std::map<std::string, int>> successes;
    for (const json& t : doc["trials"]) {
        CHECK(t["invariant_violations"] == 0);
        const std::string failure = t["failure"].is_null() ? "none" : t["failure"].get<std::string>();
        CHECK((failure == "none" || failure == "toppled" || failure == "timeout"));
        CHECK(t["success"] == (failure == "none"));
        robot_ticks += t["ticks"].get<std::uint64_t>() * t["robots"].get<std::uint64_t>();
        successes[t["strategy"]][t["cell"]] += t["success"].get<bool>() ? 1 : 0;
        // Each trial carries its cell's faults.
        for (const FaultCell& c : cells)
            if (c.name == t["cell"]) CHECK(t["faults"]["frozen_robot"] == c.faults.frozen_robot);
    }
    CHECK(inv["robot_ticks"] == robot_ticks);

    // Summary rows agree with the trials; rates are rates.
    for (const json& row : doc["summary"]) {
        INFO(row.dump());
        CHECK(row["trials"] == trials);
        CHECK(row["successes"] == successes[row["strategy"]][row["cell"]]);
        const double s = row["success_rate"], t = row["toppled_rate"], o = row["timeout_rate"];
        CHECK(s + t + o == Approx(1.0));
        CHECK(row["success_ci95"][0].get<double>() <= s);
        CHECK(row["success_ci95"][1].get<double>() >= s);
    }
    CHECK(doc["goal"]["strategy"] == "coordination");
    CHECK(doc["goal"]["cell"] == "camera 10% + accel 2deg");
    CHECK(doc["goal"]["met"] == (doc["goal"]["success_rate"].get<double>() >= 0.8));

    // The table: a header, one row per strategy and cell, the goal line and the invariants line.
    CHECK(r.out.find("invariants: " + std::to_string(robot_ticks) + " robot-ticks") != std::string::npos);
    CHECK(r.out.find(", 0 violations") != std::string::npos);
    CHECK(r.out.find("goal: coordination >= 80% success with camera 10% + accel 2deg") != std::string::npos);
    for (const FaultCell& c : cells) CHECK(r.out.find("coordination  " + c.name) != std::string::npos);
}

TEST_CASE("fault_sweep runs: results do not depend on --jobs") {
    hc_test::ScratchDir dir;
    const hc_test::Run one = hc_test::run(exe, {"--trials", "2", "--jobs", "1", "--strategy", "basic", "--json", dir.file("1.json")});
    const hc_test::Run two = hc_test::run(exe, {"--trials", "2", "--jobs", "2", "--strategy", "basic", "--json", dir.file("2.json")});
    REQUIRE(one.status == 0);
    REQUIRE(two.status == 0);
    CHECK(one.out == two.out);
    CHECK(json::parse(hc_test::read_text(dir.file("1.json"))) == json::parse(hc_test::read_text(dir.file("2.json"))));
}

namespace {
// Records whether any s-bot ever saw a blob, and counts the observations.
struct BlobWatch final : ex::TrialObserver {
    std::size_t blobs = 0, observed = 0;
    void observe(const mock::World&, const ex::RobotTick& t) override {
        blobs += t.snapshot.camera.count;
        ++observed;
    }
};
}  // namespace

TEST_CASE("fault_sweep runs: a trial's faults reach its controllers, and watching it changes nothing") {
    ex::TrialSpec spec;
    spec.strategy = ex::StrategyId::coordination;
    spec.scenario = cell_scenario(fault_cells().front());
    spec.seed = 3;
    const ex::TrialRecord plain = ex::run_trial(spec);
    BlobWatch watch;
    const ex::TrialRecord watched = ex::run_trial(spec, nullptr, Parameters{}, &watch);
    CHECK(watched.trajectory_hash == plain.trajectory_hash);
    CHECK(watched.ticks == plain.ticks);
    CHECK(watch.observed == plain.ticks * 3);
    CHECK(watch.blobs > 0);  // fault-free: the s-bots see each other's LEDs

    spec.scenario.faults.camera_miss_probability = 1.0;  // every blob missed
    BlobWatch blind;
    const ex::TrialRecord blinded = ex::run_trial(spec, nullptr, Parameters{}, &blind);
    CHECK(blind.observed > 0);
    CHECK(blind.blobs == 0);
    CHECK(blinded.trajectory_hash != plain.trajectory_hash);
}

TEST_CASE("fault_sweep runs: run_checked checks every robot-tick of every trial") {
    SweepConfig cfg;
    cfg.trials_per_cell = 1;
    const auto specs = sweep_trials(cfg, fault_cells());
    const CheckedRun run = run_checked(specs, 2, RefusedWorlds::violation);
    REQUIRE(run.records.size() == specs.size());
    std::uint64_t ticks = 0;
    for (std::size_t i = 0; i < specs.size(); ++i) {
        CHECK(run.records[i].seed == specs[i].seed);
        CHECK(run.invariants[i].trials == 1);
        CHECK(run.invariants[i].robot_ticks == run.records[i].ticks * specs[i].scenario.robots);
        ticks += run.invariants[i].robot_ticks;
    }
    CHECK(run.total().robot_ticks == ticks);
    CHECK(run.total().violations() == 0);
}

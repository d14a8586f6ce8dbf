// SPDX-License-Identifier: MIT
// fault_sweep's command line: valid forms parse to the documented run (in process), --help
// exits 0, and every bad argument exits 2 with one line on stderr that names it (as a child
// process, so nothing runs and nothing is written).
#include <catch2/catch.hpp>

#include <string>
#include <thread>
#include <vector>

#include "cells.hpp"
#include "cli.hpp"
#include "process.hpp"
#include "sweep.hpp"
#include "usage_error.hpp"

// One namespace per test file: helpers stay distinct in a unity build.
namespace fault_sweep_test_cli {

using namespace swarmbot::fault_sweep;

namespace {

const std::string exe = FAULT_SWEEP_EXE;

Cli parse_ok(const std::vector<std::string>& args) {
    const CliResult r = parse_cli(args);
    INFO(r.error);
    REQUIRE(r.ok());
    return *r.cli;
}

}  // namespace

TEST_CASE("fault_sweep cli: no arguments sweeps basic and coordination, 200 trials per cell, seed 1, all cores") {
    const Cli c = parse_ok({});
    CHECK(c.mode == Mode::sweep);
    CHECK(c.sweep.strategies == std::vector<ex::StrategyId>{ex::StrategyId::basic, ex::StrategyId::coordination});
    CHECK(c.sweep.trials_per_cell == 200);
    CHECK(c.sweep.seed == 1);
    const unsigned cores = std::thread::hardware_concurrency();
    CHECK(c.jobs == (cores == 0 ? 1u : cores));
    CHECK_FALSE(c.json);
}

TEST_CASE("fault_sweep cli: flags set the sweep and the soak") {
    const Cli c = parse_ok({"--trials", "4", "--seed", "9", "--jobs", "3", "--strategy", "coordination"});
    CHECK(c.sweep.trials_per_cell == 4);
    CHECK(c.sweep.seed == 9);
    CHECK(c.jobs == 3);
    CHECK(c.sweep.strategies == std::vector<ex::StrategyId>{ex::StrategyId::coordination});
    CHECK(parse_ok({"--strategy", "basic"}).sweep.strategies == std::vector<ex::StrategyId>{ex::StrategyId::basic});
    CHECK(parse_ok({"--strategy", "all"}).sweep.strategies.size() == 2);
    CHECK(parse_ok({}).sweep.robots == 3);
    for (std::size_t n : {1u, 4u, 10u, 15u}) {
        const Cli r = parse_ok({"--robots", std::to_string(n)});
        CHECK(r.sweep.robots == n);
        for (const ex::TrialSpec& t : sweep_trials(r.sweep, fault_cells())) CHECK(t.scenario.robots == n);
    }
    const Cli s = parse_ok({"--soak", "10000", "--seed", "5", "--jobs=2"});
    CHECK(s.mode == Mode::soak);
    CHECK(s.soak.trials == 10000);
    CHECK(s.soak.seed == 5);
    CHECK(s.jobs == 2);
    CHECK(parse_ok({"--help"}).mode == Mode::help);
}

TEST_CASE("fault_sweep cli: --help prints the usage and exits 0") {
    for (const char* h : {"--help", "-h"}) {
        const hc_test::Run r = hc_test::run(exe, {h});
        CHECK(r.status == 0);
        CHECK(r.out.find("Usage: fault_sweep") != std::string::npos);
        CHECK(r.out.find("--soak") != std::string::npos);
        CHECK(r.err.empty());
    }
}

TEST_CASE("fault_sweep cli: each bad argument exits 2 with one line naming it, and writes nothing") {
    hc_test::ScratchDir dir;
    const std::string out = dir.file("out.json");
    const std::vector<std::pair<std::vector<std::string>, std::string>> cases = {
        {{"--trials"}, "--trials"},
        {{"--trials", "0"}, "--trials"},
        {{"--robots", "0"}, "--robots"},
        {{"--robots", "16"}, "--robots"},  // more than the start zone holds
        {{"--robots", "x"}, "--robots"},
        {{"--soak", "5", "--robots", "4"}, "--robots"},
        {{"--trials", "x"}, "--trials"},
        {{"--trials", "100001"}, "--trials"},
        {{"--trials", "1e3"}, "--trials"},
        {{"--trials=", "--json", out}, "--trials"},
        {{"--trials", "3", "--trials", "4"}, "--trials"},
        {{"--seed", "-1"}, "--seed"},
        {{"--seed", "18446744073709551616"}, "--seed"},
        {{"--seed", "nan"}, "--seed"},
        {{"--jobs", "0"}, "--jobs"},
        {{"--jobs", "1025"}, "--jobs"},
        {{"--strategy", "preemptive"}, "--strategy"},
        {{"--strategy", ""}, "--strategy"},
        {{"--soak", "0"}, "--soak"},
        {{"--soak", "inf"}, "--soak"},
        {{"--soak", "5", "--trials", "3"}, "--trials"},
        {{"--soak", "5", "--strategy", "basic"}, "--strategy"},
        {{"--json"}, "--json"},
        {{"--json", dir.file("missing/out.json")}, "--json"},
        {{"--json", dir.path.string()}, "--json"},
        {{"--json", ""}, "--json"},
        {{"--json", dir.file("no\nsuch\rdir/out.json")}, "--json"},  // control bytes shown as \xNN: one line
        {{"--bogus"}, "--bogus"},
        {{"--trials", "2", "stray"}, "stray"},
        {{"--trials", "2", "st\nray"}, "st\\x0aray"},            // a stray argument with a control byte: one line
        {{"--trials", "1\n2"}, "--trials"},                      // a bad value with a control byte: one line
    };
    for (const auto& [args, named] : cases) hc_test::check_usage_error(exe, "fault_sweep", args, named);
    CHECK(dir.entries().empty());
}

}  // namespace fault_sweep_test_cli

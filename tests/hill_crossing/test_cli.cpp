// SPDX-License-Identifier: MIT
// hill_crossing's command line: valid forms parse to the documented run (in process), and every
// bad input exits 2 with one line on stderr naming the flag and what it accepts, leaving no
// output file behind (as a child process). No trial runs here.
#include <catch2/catch.hpp>

#include <algorithm>
#include <thread>

#include "cli.hpp"
#include "process.hpp"

// One namespace per test file: helpers stay distinct in a unity build.
namespace hill_crossing_test_cli {

using namespace swarmbot::hill_crossing;
namespace ex = swarmbot::experiment;

namespace {

const std::string exe = HILL_CROSSING_EXE;

Cli parse_ok(const std::vector<std::string>& args) {
    CliResult r = parse_cli(args);
    INFO(r.error.message);
    REQUIRE(r.ok());
    return *r.cli;
}

}  // namespace

TEST_CASE("no arguments runs the default matrix of 2 controllers x 4 strategies x 4 scenarios x 20 trials x 3 s-bots") {
    const Cli c = parse_ok({});
    REQUIRE(c.mode == Mode::run);
    CHECK(c.config.strategies.size() == 4);
    REQUIRE(c.config.scenarios.size() == 4);
    CHECK(c.config.trials_per_cell == 20);
    CHECK(c.config.seed == 1);
    CHECK_FALSE(c.config.sharded());
    CHECK(c.config.all_trials().size() == 640);
    REQUIRE(c.config.controllers.size() == 2);
    CHECK(c.config.controllers[0] == ex::ControllerSpec::study());
    CHECK(c.config.controllers[1] == ex::ControllerSpec::refined());
    for (std::size_t i = 0; i < 4; ++i) CHECK(c.config.scenarios[i] == ex::default_scenarios[i]);
    CHECK(c.config.scenarios[3].hill_slope_deg == 30.0);
    CHECK(c.config.scenarios[3].hill_angle_deg == 60.0);
    for (const ex::Scenario& sc : c.config.scenarios) CHECK(sc.robots == 3);
    const unsigned cores = std::thread::hardware_concurrency();
    CHECK(c.jobs == (cores == 0 ? 1u : cores));
}

TEST_CASE("a scenario flag runs that one scenario for the chosen strategy") {
    const Cli c = parse_ok({"--strategy", "coordination", "--hill-slope", "25.5", "--robots", "4", "--trials", "7",
                            "--seed", "100", "--time-limit", "90", "--noise", "0.5", "--jobs", "3", "--controller",
                            "refined"});
    REQUIRE(c.config.strategies == std::vector<ex::StrategyId>{ex::StrategyId::coordination});
    REQUIRE(c.config.scenarios.size() == 1);
    const ex::Scenario& sc = c.config.scenarios[0];
    CHECK(sc.hill_slope_deg == 25.5);
    CHECK(sc.hill_angle_deg == 0.0);
    CHECK(sc.robots == 4);
    CHECK(sc.time_limit_s == 90.0);
    CHECK(sc.noise == 0.5);
    CHECK(c.config.trials_per_cell == 7);
    CHECK(c.jobs == 3);
    const auto specs = c.config.trials();
    REQUIRE(specs.size() == 7);
    for (std::size_t i = 0; i < specs.size(); ++i) CHECK(specs[i].seed == 100 + i);
}

TEST_CASE("a robots sweep (--robots-sweep) runs the scenarios once per group size, size by size") {
    const Cli all = parse_ok({"--robots-sweep", "3,4,5,6,8,10"});
    REQUIRE(all.config.scenarios.size() == 6 * 4);  // the default matrix per size
    for (std::size_t i = 0; i < all.config.scenarios.size(); ++i) {
        const std::size_t sizes[] = {3, 4, 5, 6, 8, 10};
        CHECK(all.config.scenarios[i].robots == sizes[i / 4]);
        CHECK(all.config.scenarios[i].hill_slope_deg == ex::default_scenarios[i % 4].hill_slope_deg);
    }
    const Cli one = parse_ok({"--robots-sweep", "10,4", "--hill-slope", "30", "--hill-angle", "40"});
    REQUIRE(one.config.scenarios.size() == 2);
    CHECK(one.config.scenarios[0].robots == 10);
    CHECK(one.config.scenarios[1].robots == 4);
    CHECK(one.config.scenarios[1].hill_angle_deg == 40.0);
}

TEST_CASE("a strategy flag alone keeps the default scenarios and all means all four") {
    CHECK(parse_ok({"--strategy", "basic"}).config.scenarios.size() == 4);
    CHECK(parse_ok({"--strategy", "basic"}).config.strategies.size() == 1);
    CHECK(parse_ok({"--strategy", "all"}).config.strategies.size() == 4);
    CHECK(parse_ok({"--hill-angle", "60"}).config.scenarios.size() == 1);
}

TEST_CASE("shard K/N selects every N-th trial from K-1 and the shards partition the list") {
    const Cli whole = parse_ok({"--trials", "5"});
    const auto all = whole.config.all_trials();
    std::size_t total = 0;
    for (int k = 1; k <= 3; ++k) {
        const Cli c = parse_ok({"--trials", "5", "--shard", std::to_string(k) + "/3"});
        CHECK(c.config.sharded());
        const auto part = c.config.trials();
        total += part.size();
        for (std::size_t i = 0; i < part.size(); ++i) {
            const auto& expected = all[static_cast<std::size_t>(k - 1) + 3 * i];
            CHECK(part[i].seed == expected.seed);
            CHECK(part[i].strategy == expected.strategy);
            CHECK(part[i].scenario == expected.scenario);
        }
    }
    CHECK(total == all.size());
}

TEST_CASE("print-fsm and merge parse to their modes") {
    const Cli f = parse_ok({"--print-fsm", "preemptive", "--format", "mermaid"});
    CHECK(f.mode == Mode::print_fsm);
    CHECK(f.fsm_strategy == ex::StrategyId::preemptive);
    CHECK(f.fsm_format == FsmFormat::mermaid);
    CHECK(parse_ok({"--print-fsm", "basic"}).fsm_format == FsmFormat::dot);
    hc_test::ScratchDir d;
    { std::ofstream(d.file("a.json")) << "{}"; }
    const Cli m = parse_ok({"merge", d.file("a.json"), "--json", d.file("out.json")});
    CHECK(m.mode == Mode::merge);
    CHECK(m.merge_inputs == std::vector<std::string>{d.file("a.json")});
    CHECK(m.merge_output == d.file("out.json"));
    CHECK(parse_ok({"--help"}).mode == Mode::help);
}

TEST_CASE("help documents every flag with its range and the default time limit") {
    const hc_test::Run r = hc_test::run(exe, {"--help"});
    CHECK(r.status == 0);
    for (const char* flag : {"--strategy", "--hill-slope", "--hill-angle", "--robots", "--robots-sweep", "--trials", "--seed",
                             "--time-limit", "--jobs", "--shard", "--json", "--csv", "--svg", "--replay", "--noise",
                             "--print-fsm", "--format", "merge", "[0, 60)", "[1, 1000]", "600 s"})
        CHECK(r.out.find(flag) != std::string::npos);
    CHECK(r.err.empty());
}

namespace {

struct BadCase {
    std::vector<std::string> args;
    std::string flag;  // the flag the message must name
};

// Flags added to a bad case (unless it sets them) so that, were it wrongly accepted, it would
// run one quick trial and write files we can see.
std::vector<std::string> with_safety_net(const BadCase& c, const hc_test::ScratchDir& d) {
    std::vector<std::string> args = c.args;
    const bool other_mode = std::find(args.begin(), args.end(), "merge") != args.end() ||
                            std::find(args.begin(), args.end(), "--print-fsm") != args.end() ||
                            std::find(args.begin(), args.end(), "--format") != args.end();
    if (other_mode) return args;
    auto has = [&](const std::string& f) {
        return std::any_of(args.begin(), args.end(), [&](const std::string& a) { return a.rfind(f, 0) == 0; });
    };
    const std::vector<std::pair<std::string, std::string>> net = {{"--strategy", "independent"},
                                                                  {"--trials", "1"},
                                                                  {"--time-limit", "1"},
                                                                  {"--json", d.file("out.json")},
                                                                  {"--csv", d.file("out.csv")},
                                                                  {"--svg", d.file("out.svg")}};
    for (const auto& [flag, value] : net) {
        if (has(flag)) continue;
        args.push_back(flag);
        args.push_back(value);
    }
    return args;
}

}  // namespace

TEST_CASE("every bad input exits 2 with one line naming the flag and what it accepts and writes nothing") {
    hc_test::ScratchDir d;
    const std::string a_file = d.file("plain.txt");
    { std::ofstream(a_file) << "not json\n"; }
    const std::string dir = d.path.string();
    const std::vector<BadCase> cases = {
        {{"--bogus"}, "--bogus"},
        {{"-x"}, "-x"},
        {{"stray"}, "stray"},
        {{"--trials"}, "--trials"},
        {{"--trials", "--seed", "3"}, "--trials"},
        {{"--trials", "abc"}, "--trials"},
        {{"--trials", "0"}, "--trials"},
        {{"--trials", "-1"}, "--trials"},
        {{"--trials", "1.5"}, "--trials"},
        {{"--trials", ""}, "--trials"},
        {{"--trials", "2000000"}, "--trials"},
        {{"--trials", "3", "--trials", "4"}, "--trials"},
        {{"--hill-slope", "nan"}, "--hill-slope"},
        {{"--hill-slope", "inf"}, "--hill-slope"},
        {{"--hill-slope", "60"}, "--hill-slope"},
        {{"--hill-slope", "-1"}, "--hill-slope"},
        {{"--hill-slope", "1e400"}, "--hill-slope"},
        {{"--hill-slope", "10deg"}, "--hill-slope"},
        {{"--hill-angle", "NaN"}, "--hill-angle"},
        {{"--hill-angle", "400"}, "--hill-angle"},
        {{"--hill-angle", "-infinity"}, "--hill-angle"},
        {{"--hill-angle", "90"}, "--hill-angle"},    // ridge parallel to the axis: never crossed
        {{"--hill-angle", "-266"}, "--hill-angle"},  // a ridge 4 deg off parallel
        {{"--robots", "0"}, "--robots"},
        {{"--robots", "1001"}, "--robots"},
        {{"--robots", "2.5"}, "--robots"},
        {{"--robots", "500"}, "--robots"},  // in range, but more than the mock's start zone holds
        {{"--robots-sweep", "3,16"}, "--robots-sweep"},  // 16: more than the start zone holds
        {{"--robots-sweep", "3,x"}, "--robots-sweep"},
        {{"--robots-sweep", "3,,4"}, "--robots-sweep"},
        {{"--robots-sweep", "3,3"}, "--robots-sweep"},
        {{"--robots-sweep", "0"}, "--robots-sweep"},
        {{"--robots-sweep", ""}, "--robots-sweep"},
        {{"--robots-sweep", "4", "--robots", "5"}, "--robots-sweep"},
        // In range, but so gentle a hill needs an arena beyond the mock's 1000 m (found by the soak).
        {{"--hill-slope", "0.0024", "--hill-angle", "70.6"}, "--hill-slope"},
        {{"--seed", "-1"}, "--seed"},
        {{"--seed", "18446744073709551616"}, "--seed"},
        {{"--seed", "0x10"}, "--seed"},
        {{"--time-limit", "0"}, "--time-limit"},
        {{"--time-limit", "-5"}, "--time-limit"},
        {{"--time-limit", "inf"}, "--time-limit"},
        {{"--time-limit", "100000"}, "--time-limit"},
        {{"--jobs", "0"}, "--jobs"},
        {{"--jobs", "two"}, "--jobs"},
        {{"--jobs", "5000"}, "--jobs"},
        {{"--noise", "1.5"}, "--noise"},
        {{"--noise", "-0.1"}, "--noise"},
        {{"--noise", "nan"}, "--noise"},
        {{"--shard", "0/3"}, "--shard"},
        {{"--shard", "4/3"}, "--shard"},
        {{"--shard", "3"}, "--shard"},
        {{"--shard", "1/0"}, "--shard"},
        {{"--shard", "a/b"}, "--shard"},
        {{"--shard", "1/3/4"}, "--shard"},
        {{"--shard", "-1/3"}, "--shard"},
        {{"--strategy", "lazy"}, "--strategy"},
        {{"--strategy", ""}, "--strategy"},
        {{"--json", dir + "/missing/out.json"}, "--json"},
        {{"--json", dir}, "--json"},
        {{"--csv", a_file + "/out.csv"}, "--csv"},
        {{"--svg", ""}, "--svg"},
        {{"--replay", dir + "/no/such/dir/r.html"}, "--replay"},
        {{"--json", dir + "/same", "--csv", dir + "/same"}, "--csv"},
        {{"--print-fsm", "lazy"}, "--print-fsm"},
        {{"--print-fsm"}, "--print-fsm"},
        {{"--print-fsm", "basic", "--format", "svg"}, "--format"},
        {{"--print-fsm", "basic", "--trials", "3"}, "--trials"},
        {{"--format", "dot"}, "--format"},
        {{"merge", a_file}, "--json"},
        {{"merge", "--json", dir + "/m.json"}, "FILE"},
        {{"merge", dir + "/absent.json", "--json", dir + "/m.json"}, "absent.json"},
        {{"merge", a_file, "--json", dir + "/m.json"}, "plain.txt"},
        {{"merge", a_file, "--json", dir + "/nodir/m.json"}, "--json"},
        {{"--trials", "3", "merge", a_file, "--json", dir + "/m.json"}, "--trials"},
    };
    for (const BadCase& c : cases) {
        const std::vector<std::string> args = with_safety_net(c, d);
        std::string shown;
        for (const std::string& a : args) shown += "'" + a + "' ";
        INFO("hill_crossing " << shown);
        const hc_test::Run r = hc_test::run(exe, args);
        INFO("stderr: " << r.err);
        CHECK(r.status == 2);
        CHECK(hc_test::count_lines(r.err) == 1);
        CHECK(r.err.rfind("hill_crossing: ", 0) == 0);
        CHECK(r.err.find(c.flag) != std::string::npos);
        // What is accepted: a range, a list, or a pointer to --help for unknown options.
        const bool says_what = r.err.find("expected") != std::string::npos ||
                               r.err.find("accepted") != std::string::npos;
        CHECK(says_what);
        CHECK(r.out.empty());
        std::vector<std::string> left = d.entries();
        left.erase(std::remove(left.begin(), left.end(), "plain.txt"), left.end());
        CHECK(left.empty());
    }
}

// Found by fuzz_cli (tests/fuzz/regressions/cli/) and while seeding it.
TEST_CASE("errors stay one line and name the argument as given, one file is one file however it is spelt") {
    const CliResult newline = parse_cli({"--trials", "3\nx"});
    REQUIRE_FALSE(newline.ok());
    CHECK(newline.error.message.find('\n') == std::string::npos);
    CHECK(newline.error.message.rfind("--trials: '3\\x0ax' is not valid", 0) == 0);

    const CliResult spaced = parse_cli({"two words"});
    REQUIRE_FALSE(spaced.ok());
    CHECK(spaced.error.message.rfind("'two words': unexpected argument", 0) == 0);
    const CliResult option = parse_cli({"--no such"});
    REQUIRE_FALSE(option.ok());
    CHECK(option.error.message.rfind("--no such: unknown option", 0) == 0);

    // Relative, not yet existing (parse_cli only probes the working directory, writing nothing).
    const CliResult same = parse_cli({"--json", "fuzz-same.json", "--csv", "./fuzz-same.json"});
    REQUIRE_FALSE(same.ok());
    CHECK(same.error.message.rfind("--csv: same file as --json", 0) == 0);
}

TEST_CASE("an accepted value is not rejected: the range bounds themselves parse") {
    for (const std::vector<std::string>& args : std::vector<std::vector<std::string>>{
             {"--hill-slope", "0"},
             {"--hill-slope", "59.999"},
             {"--hill-angle", "-360"},
             {"--hill-angle", "360"},
             {"--hill-angle", "85"},
             {"--hill-angle", "-95"},
             {"--robots", "1"},
             {"--robots", "15"},
             {"--trials", "1000000"},
             {"--seed", "0"},
             {"--seed", "18446744073709551615"},
             {"--time-limit", "86400"},
             {"--time-limit", "0.1"},
             {"--jobs", "1"},
             {"--jobs", "1024"},
             {"--noise", "0"},
             {"--noise", "1"},
             {"--shard", "1/1"},
             {"--shard", "1000000/1000000"},
             {"--trials=4"}}) {
        INFO(args[0] << " " << (args.size() > 1 ? args[1] : ""));
        CHECK(parse_cli(args).ok());
    }
}

}  // namespace hill_crossing_test_cli

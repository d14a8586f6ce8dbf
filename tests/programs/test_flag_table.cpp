// SPDX-License-Identifier: MIT
// The flag table and its parser (examples/common/flag_table.hpp): values as given, every error
// one line naming its flag (or the argument) and what is accepted, --help from the rows.
#include <catch2/catch.hpp>

#include <string>
#include <vector>

#include "flag_table.hpp"
#include "output_target.hpp"
#include "printable.hpp"

// One namespace per test file: helpers stay distinct in a unity build.
namespace programs_test_flag_table {

using namespace swarmbot::programs;

namespace {

Table demo() {
    Table t;
    t.program = "demo";
    t.summary = "demo: a program of every kind of flag.";
    t.footer = "Exit status: 0, or 2 on a bad command line.";
    t.commands = {{"merge", "combine files"}};
    t.flags = {
        {"--trials", "N", "trials per cell; default 20", integer_in(1, 1000)},
        {"--slope", "DEG", "hill slope; default 0", number_in(0.0, 60.0, Interval::right_open, "degrees")},
        {"--time", "SECONDS", "time limit", number_in(0.0, 86400.0, Interval::left_open, "seconds")},
        {"--strategy", "NAME", "strategy to run", one_of({"basic", "coordination"})},
        {"--json", "FILE", "write JSON", path_to_write()},
        {"--sizes", "N,N,...", "group sizes", comma_list("group sizes, comma-separated, each in [1, 9]", [](std::string_view s) {
             return s.size() == 1 && s[0] >= '1' && s[0] <= '9';
         })},
        {"--set", "NAME=VALUE", "a parameter", matching("NAME=VALUE", [](std::string_view s) { return s.find('=') != s.npos; }),
         true},
        {"--yes", "", "run beyond the budget", no_value("no value: run beyond the budget")},
        {"--can", "IF", "interface", matching("an interface name", [](std::string_view s) { return !s.empty(); }), false, true},
        {"FILE", "", "input files", matching("existing files", [](std::string_view s) { return s != "absent"; }), true, true,
         "merge"},
    };
    return t;
}

Parsed run(const std::vector<std::string>& args) {
    std::vector<std::string> with_can = {"--can", "vcan0"};
    with_can.insert(with_can.end(), args.begin(), args.end());
    return parse(demo(), with_can);
}

bool one_printable_line(const std::string& s) {
    for (const char ch : s)
        if (static_cast<unsigned char>(ch) < 0x20 || ch == 0x7f) return false;
    return !s.empty();
}

}  // namespace

TEST_CASE("flag table: values as given, typed readers, repeats and switches") {
    const Parsed p = run({"--trials", "7", "--slope=12.5", "--set", "a=1", "--set", "b=2", "--yes", "--strategy", "basic"});
    REQUIRE(p.ok());
    const Values& v = *p.values;
    CHECK(v.integer("--trials", 20) == 7);
    CHECK(v.number("--slope", 0.0) == 12.5);
    CHECK(v.number("--time", 600.0) == 600.0);  // not given: the default
    CHECK(v.text("--strategy") == "basic");
    CHECK(v.all("--set") == std::vector<std::string>{"a=1", "b=2"});
    CHECK(v.given("--yes"));
    CHECK_FALSE(v.given("--json"));
    CHECK(v.command.empty());
    // Range bounds themselves, a '+' sign, a negative number as a value.
    CHECK(run({"--trials", "1000"}).ok());
    CHECK(run({"--trials", "+1"}).ok());
    CHECK(run({"--slope", "0"}).ok());
    CHECK(run({"--time", "86400"}).ok());
    const Parsed merge = run({"merge", "a", "b"});
    INFO("error: " << merge.error);
    REQUIRE(merge.ok());
    CHECK(merge.values->command == "merge");
    CHECK(merge.values->all("FILE") == std::vector<std::string>{"a", "b"});
    CHECK(run({"--help", "--trials", "x"}).values->help);
}

TEST_CASE("flag table: each bad value is one line naming its flag, the value and what is accepted") {
    struct Case {
        std::vector<std::string> args;
        std::string starts;
    };
    const std::vector<Case> cases = {
        {{"--trials", "0"}, "--trials: '0' is not valid; expected an integer in [1, 1000]"},
        {{"--trials", "1001"}, "--trials: '1001' is not valid; expected an integer in [1, 1000]"},
        {{"--trials", "-1"}, "--trials: '-1' is not valid"},
        {{"--trials", "1.5"}, "--trials: '1.5' is not valid"},
        {{"--trials", ""}, "--trials: '' is not valid"},
        {{"--trials"}, "--trials: missing value; expected an integer in [1, 1000]"},
        {{"--trials", "--slope", "3"}, "--trials: missing value"},
        {{"--trials="}, "--trials: missing value"},
        {{"--trials", "3", "--trials", "4"}, "--trials: given more than once"},
        {{"--slope", "60"}, "--slope: '60' is not valid; expected a number of degrees in [0, 60)"},
        {{"--slope", "nan"}, "--slope: 'nan' is not valid"},
        {{"--slope", "1e400"}, "--slope: '1e400' is not valid"},
        {{"--time", "0"}, "--time: '0' is not valid; expected a number of seconds in (0, 86400]"},
        {{"--strategy", "lazy"}, "--strategy: 'lazy' is not valid; expected one of basic, coordination"},
        {{"--sizes", "3,3"}, "--sizes: '3,3' is not valid ('3' twice); expected group sizes"},
        {{"--sizes", "3,,4"}, "--sizes: '3,,4' is not valid"},
        {{"--json", "/no/such/dir/x.json"}, "--json: "},
        {{"--yes=1"}, "--yes: takes no value; expected no value"},
        {{"--bogus"}, "--bogus: unknown option; see demo --help"},
        {{"-x"}, "-x: unknown option"},
        {{"two words"}, "'two words': unexpected argument; demo takes no more positional arguments; see demo --help"},
        {{"merge", "absent"}, "FILE: 'absent' is not valid; expected existing files"},
        {{"merge"}, "FILE: required"},
    };
    for (const Case& c : cases) {
        INFO(c.args.front());
        const Parsed p = run(c.args);
        INFO("error: " << p.error);
        REQUIRE_FALSE(p.ok());
        CHECK(p.error.rfind(c.starts, 0) == 0);
        CHECK(one_printable_line(p.error));
    }
    const Parsed none = parse(demo(), std::vector<std::string>{});
    REQUIRE_FALSE(none.ok());
    CHECK(none.error == "--can: required; expected an interface name");
}

TEST_CASE("flag table: an error names its flag and never lets a control byte through, for any row and any byte") {
    const Table t = demo();
    for (const Flag& f : t.flags) {
        // Rows whose values may hold any byte (a file name, NAME=VALUE) are tried with one they refuse below.
        if (f.name[0] != '-' || !f.accepts.takes_value || f.name == "--set" || f.name == "--can" || f.name == "--json") continue;
        for (int byte = 1; byte < 0x20; ++byte) {
            const std::string bad = std::string("x") + static_cast<char>(byte) + "y";
            INFO(f.name << " byte " << byte);
            for (const std::vector<std::string>& args : {std::vector<std::string>{f.name, bad}, {f.name + "=" + bad}}) {
                const Parsed p = run(args);
                REQUIRE_FALSE(p.ok());
                CHECK(p.error.rfind(f.name + ": ", 0) == 0);
                CHECK(one_printable_line(p.error));
            }
        }
    }
    for (const std::string& word : {std::string("--no\nsuch"), std::string("two\rlines"), std::string("\x1b[2J")}) {
        const Parsed p = run({word});
        REQUIRE_FALSE(p.ok());
        CHECK(one_printable_line(p.error));
        CHECK(p.error.find(printable(word)) != std::string::npos);
    }
    const Parsed json = run({"--json", "/no/such\ndir/x.json"});
    REQUIRE_FALSE(json.ok());
    CHECK(json.error.rfind("--json: ", 0) == 0);
    CHECK(one_printable_line(json.error));
    // The program's own rules, worded by the table, are one line too.
    CHECK(one_printable_line(t.invalid("--strategy", "a\nb")));
    CHECK(t.invalid("--strategy", "a\nb") == "--strategy: 'a\\x0ab' is not valid; expected one of basic, coordination");
    CHECK(t.error("--trials", "not accepted with merge") == "--trials: not accepted with merge; expected an integer in [1, 1000]");
}

TEST_CASE("flag table: --help has a usage line, one line per flag (metavar, help, accepts) and the footer") {
    const std::string h = demo().help();
    CHECK(h.rfind("demo: a program of every kind of flag.", 0) == 0);
    CHECK(h.find("Usage: demo [OPTIONS]") != std::string::npos);
    CHECK(h.find("--trials N") != std::string::npos);
    CHECK(h.find("trials per cell; default 20 (an integer in [1, 1000])") != std::string::npos);
    CHECK(h.find("--slope DEG") != std::string::npos);
    CHECK(h.find("(a number of degrees in [0, 60))") != std::string::npos);
    CHECK(h.find("--yes ") != std::string::npos);
    CHECK(h.find("merge") != std::string::npos);
    CHECK(h.find("FILE...") != std::string::npos);
    CHECK(h.find("Exit status: 0, or 2 on a bad command line.") != std::string::npos);
    for (const Flag& f : demo().flags) CHECK(h.find(f.accepts.text) != std::string::npos);
}

}  // namespace programs_test_flag_table

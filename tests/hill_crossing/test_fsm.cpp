// SPDX-License-Identifier: MIT
// --print-fsm: the DOT of every strategy is accepted by Graphviz (dot -Tsvg), and the Mermaid
// is a well-formed stateDiagram-v2 that declares every state and every declared transition.
#include <catch2/catch.hpp>

#include <map>
#include <set>
#include <sstream>

#include "fsm_print.hpp"
#include "process.hpp"
#include "swarmbot/hsm/diagram.hpp"
#include "swarmbot/strategies.hpp"

// One namespace per test file: helpers stay distinct in a unity build.
namespace hill_crossing_test_fsm {

using namespace swarmbot::hill_crossing;
namespace ex = swarmbot::experiment;

namespace {

const std::string exe = HILL_CROSSING_EXE;
const char* const dot_exe = "/usr/bin/dot";

struct MachineFacts {
    std::size_t states = 0, edges = 0;
};

MachineFacts facts(ex::StrategyId s) {
    MachineFacts f;
    swarmbot::with_strategy(ex::strategy_name(s), [&]<class S>() {
        using M = swarmbot::strategy_machine<S>;
        f.states = M::state_count;
        f.edges = swarmbot::hsm::edges<M>().size();
    });
    return f;
}

}  // namespace

TEST_CASE("print-fsm dot output is accepted by Graphviz dot -Tsvg for each strategy") {
    if (!std::filesystem::exists(dot_exe)) {
        WARN("skipped: " << dot_exe << " (Graphviz) is not installed");
        return;
    }
    for (ex::StrategyId s : ex::all_strategies) {
        INFO(ex::strategy_name(s));
        hc_test::ScratchDir d;
        const hc_test::Run r = hc_test::run(exe, {"--print-fsm", ex::strategy_name(s), "--format", "dot"});
        REQUIRE(r.status == 0);
        CHECK(r.err.empty());
        CHECK(r.out.rfind("digraph", 0) == 0);
        const std::string dot_file = d.file("m.dot");
        { std::ofstream(dot_file) << r.out; }
        const hc_test::Run g = hc_test::run(dot_exe, {"-Tsvg", dot_file, "-o", d.file("m.svg")});
        INFO("dot: " << g.err);
        CHECK(g.status == 0);
        CHECK(g.err.empty());  // no warnings either
        CHECK(hc_test::read_text(d.file("m.svg")).find("<svg") != std::string::npos);
    }
}

TEST_CASE("print-fsm defaults to dot and prints the same diagram as the library") {
    const hc_test::Run r = hc_test::run(exe, {"--print-fsm", "coordination"});
    CHECK(r.status == 0);
    CHECK(r.out == fsm_diagram(swarmbot::Family::refined, ex::StrategyId::coordination, FsmFormat::dot));
}

TEST_CASE("print-fsm mermaid output is a well-formed stateDiagram-v2 with every state and transition") {
    for (ex::StrategyId s : ex::all_strategies) {
        INFO(ex::strategy_name(s));
        const hc_test::Run r = hc_test::run(exe, {"--print-fsm", ex::strategy_name(s), "--format", "mermaid"});
        REQUIRE(r.status == 0);
        std::istringstream in(r.out);
        std::string line;
        std::vector<std::string> lines;
        while (std::getline(in, line)) lines.push_back(line);
        REQUIRE(lines.size() > 5);
        CHECK(lines[0] == "---");
        CHECK(lines[1].rfind("title: ", 0) == 0);
        CHECK(lines[2] == "---");
        CHECK(lines[3] == "stateDiagram-v2");

        std::set<std::string> declared;
        std::vector<std::pair<std::string, std::string>> transitions;
        int depth = 0, starts = 0;
        for (std::size_t i = 4; i < lines.size(); ++i) {
            std::string l = lines[i];
            l.erase(0, l.find_first_not_of(' '));
            INFO("line " << i << ": " << lines[i]);
            if (l == "}") {
                --depth;
                CHECK(depth >= 0);
                continue;
            }
            if (l.rfind("state \"", 0) == 0) {
                const auto close = l.find("\" as ");
                REQUIRE(close != std::string::npos);
                CHECK(l.find('"', 7) == close);  // the name holds no quote
                std::string id = l.substr(close + 5);
                if (id.size() > 2 && id.compare(id.size() - 2, 2, " {") == 0) {
                    id.resize(id.size() - 2);
                    ++depth;
                }
                CHECK(declared.insert(id).second);  // declared once
                continue;
            }
            const auto arrow = l.find(" --> ");
            REQUIRE(arrow != std::string::npos);
            // A refinement's edge carries its name: "s1 --> s2 : name".
            const std::string from = l.substr(0, arrow), to = l.substr(arrow + 5, l.find(" : ") - arrow - 5);
            CHECK(!from.empty());
            CHECK(!to.empty());
            CHECK(to != "[*]");
            if (from == "[*]") ++starts;
            transitions.emplace_back(from, to);
        }
        CHECK(depth == 0);
        CHECK(starts >= 1);
        const MachineFacts f = facts(s);
        CHECK(declared.size() == f.states);
        std::size_t edges = 0;
        for (const auto& [from, to] : transitions) {
            if (from != "[*]") {
                ++edges;
                CHECK(declared.count(from) == 1);
            }
            CHECK(declared.count(to) == 1);
        }
        CHECK(edges == f.edges);
    }
}

}  // namespace hill_crossing_test_fsm

// The four strategies as configurations of one machine, and their diagrams (Figures 2, 5, 7, 9).
#include <catch2/catch.hpp>

#include <set>
#include <string>
#include <utility>

#include "swarmbot/hsm/diagram.hpp"
#include "swarmbot/strategies.hpp"

using namespace swarmbot;

namespace {
template <class S>
std::set<std::pair<std::string, std::string>> named_edges() {
    using M = strategy_machine<S>;
    std::set<std::pair<std::string, std::string>> out;
    for (const hsm::Edge& e : hsm::edges<M>()) out.insert({M::state_name(e.from), M::state_name(e.to)});
    return out;
}
template <class S>
std::set<std::string> state_names() {
    using M = strategy_machine<S>;
    std::set<std::string> out;
    for (hsm::StateId s = 0; s < M::state_count; ++s) out.insert(M::state_name(s));
    return out;
}
const std::set<std::pair<std::string, std::string>> figure2{
    {"Independent Phototaxis", "Anti Phototaxis"}, {"Independent Phototaxis", "Avoid Obstacle"},
    {"Avoid Obstacle", "Independent Phototaxis"},  {"Anti Phototaxis", "Aggregate"},
    {"Aggregate", "Self Assemble"},                {"Aggregate", "Assembly Seed"},
    {"Assembly Seed", "Aggregate"},                {"Assembly Seed", "Wait"},
    {"Self Assemble", "Wait"},                     {"Wait", "Connected Phototaxis"}};
// Figure 2 plus our Avoid Obstacle -> Anti Phototaxis on danger of toppling (avoid_obstacle.hpp)
// and Wait -> Aggregate for a seed nobody joined that sees red (wait.hpp).
std::set<std::pair<std::string, std::string>> figure2_with_additions() {
    auto edges = figure2;
    edges.insert({"Avoid Obstacle", "Anti Phototaxis"});
    edges.insert({"Wait", "Aggregate"});
    return edges;
}
}  // namespace

TEST_CASE("basic self-assembly response: Figure 2's states and transitions, starting in Independent Phototaxis") {
    using M = strategy_machine<strategies::Basic>;
    CHECK(named_edges<strategies::Basic>() == figure2_with_additions());
    CHECK(std::string(M::state_name(M::initial_state())) == "Independent Phototaxis");
    CHECK(state_names<strategies::Basic>() ==
          std::set<std::string>{"Independent Phototaxis", "Avoid Obstacle", "Anti Phototaxis", "Aggregate", "Assembly Seed",
                                "Self Assemble", "Wait", "Connected Phototaxis", "Safe Stop"});
}

TEST_CASE("independent execution only: Figure 5, only Independent Phototaxis and Avoid Obstacle") {
    CHECK(named_edges<strategies::Independent>() ==
          std::set<std::pair<std::string, std::string>>{{"Independent Phototaxis", "Avoid Obstacle"},
                                                        {"Avoid Obstacle", "Independent Phototaxis"}});
    CHECK(state_names<strategies::Independent>() ==
          std::set<std::string>{"Independent Phototaxis", "Avoid Obstacle", "Safe Stop"});
}

TEST_CASE("preemptive self-assembly: Figure 7, Figure 2's machine starting in Aggregate") {
    using M = strategy_machine<strategies::Preemptive>;
    CHECK(named_edges<strategies::Preemptive>() == figure2_with_additions());
    CHECK(std::string(M::state_name(M::initial_state())) == "Aggregate");
}

TEST_CASE("connected coordination: Figure 9, Figure 2 with Connected Phototaxis replaced by the lead and follower extensions") {
    using M = strategy_machine<strategies::Coordination>;
    auto edges = named_edges<strategies::Coordination>();
    for (const auto& e : figure2) {
        if (e.second == "Connected Phototaxis") continue;
        CHECK(edges.count(e) == 1);
    }
    CHECK(edges.count({"Wait", "Responsive Phototaxis"}) == 1);
    CHECK(edges.count({"Wait", "Connected Phototaxis"}) == 0);
    // Each extension: Responsive -> Anti -> Rotate -> Responsive, Responsive -> Connected.
    CHECK(edges.count({"Responsive Phototaxis", "Anti Phototaxis"}) == 1);
    CHECK(edges.count({"Anti Phototaxis", "Rotate"}) == 1);
    CHECK(edges.count({"Rotate", "Responsive Phototaxis"}) == 1);
    CHECK(edges.count({"Responsive Phototaxis", "Connected Phototaxis"}) == 1);
    CHECK(edges.count({"Anti Phototaxis", "Connected Phototaxis"}) == 1);  // follower: the lead's blue wins
    CHECK(edges.count({"Rotate", "Connected Phototaxis"}) == 1);  // follower: the lead's blue wins
    CHECK(edges.count({"Avoid Obstacle", "Anti Phototaxis"}) == 1);
    CHECK(edges.count({"Wait", "Aggregate"}) == 1);
    // + Wait -> Self Assemble (linear morphology), + follower Anti Phototaxis and Rotate ->
    // Connected Phototaxis, + Avoid Obstacle -> Anti Phototaxis, + Wait -> Aggregate
    CHECK(hsm::edge_count<M> == 9 + 2 + 4 + 4 + 1 + 2 + 1 + 1);
    std::string dot;
    hsm::write_dot<M>([&](const char* s) { dot += s; }, strategies::Coordination::title);
    CHECK(dot.find("label=\"Lead s-bot\"") != std::string::npos);
    CHECK(dot.find("label=\"Follower s-bot\"") != std::string::npos);
}

TEST_CASE("with_strategy dispatches by name and rejects unknown names") {
    std::string seen;
    CHECK(with_strategy("preemptive", [&]<class S>() { seen = S::name; }));
    CHECK(seen == "preemptive");
    CHECK_FALSE(with_strategy("bogus", [&]<class S>() { seen = "called"; }));
    CHECK_FALSE(with_strategy(nullptr, [&]<class S>() { seen = "called"; }));
    CHECK(seen == "preemptive");
}

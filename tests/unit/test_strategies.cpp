// SPDX-License-Identifier: MIT
// The four strategies in two families: the study's machines have exactly the edges of the seed's
// text (Figures 2, 5, 7, 9), the refined machines those plus each refinement's labelled edges.
#include <catch2/catch.hpp>

#include <set>
#include <string>
#include <tuple>

#include "swarmbot/hsm/diagram.hpp"
#include "swarmbot/strategies.hpp"

// One namespace per test file: helpers stay distinct in a unity build.
namespace unit_test_strategies {

using namespace swarmbot;

namespace {

using EdgeSet = std::set<std::tuple<std::string, std::string, std::string>>;  // from, to, label ("" if none)

// A state's name qualified by its composite ("Lead s-bot/Rotate"), so every state is one name.
template <class M>
std::string path_of(hsm::StateId s) {
    const std::string name = M::state_name(s);
    return M::parent(s) == hsm::no_state ? name : std::string(M::state_name(M::parent(s))) + "/" + name;
}

template <class S>
EdgeSet edges_of() {
    using M = strategy_machine<S>;
    EdgeSet out;
    for (const hsm::Edge& e : hsm::edges<M>()) out.insert({path_of<M>(e.from), path_of<M>(e.to), e.label ? e.label : ""});
    return out;
}

template <class S>
std::set<std::string> state_names() {
    using M = strategy_machine<S>;
    std::set<std::string> out;
    for (hsm::StateId s = 0; s < M::state_count; ++s) out.insert(path_of<M>(s));
    return out;
}

// Written from the seed's text, state by state (not from the code).
// Figure 5: "only the states Independent Phototaxis and Avoid Obstacle are executed".
const EdgeSet figure5{{"Independent Phototaxis", "Avoid Obstacle", ""}, {"Avoid Obstacle", "Independent Phototaxis", ""}};
// Figure 2, up to Wait: Independent Phototaxis -> Anti Phototaxis (danger of toppling, red or
// green seen) and -> Avoid Obstacle (proximity over the threshold); Avoid Obstacle ->
// Independent Phototaxis (no reading over it); Anti Phototaxis -> Aggregate (after its time);
// Aggregate -> Self Assemble (red close) and -> Assembly Seed (green close, p = 0.04); Assembly
// Seed -> Aggregate (red within 3 s) and -> Wait (timeout); Self Assemble -> Wait (connected).
const EdgeSet figure2_to_wait{{"Independent Phototaxis", "Anti Phototaxis", ""},
                              {"Independent Phototaxis", "Avoid Obstacle", ""},
                              {"Avoid Obstacle", "Independent Phototaxis", ""},
                              {"Anti Phototaxis", "Aggregate", ""},
                              {"Aggregate", "Self Assemble", ""},
                              {"Aggregate", "Assembly Seed", ""},
                              {"Assembly Seed", "Aggregate", ""},
                              {"Assembly Seed", "Wait", ""},
                              {"Self Assemble", "Wait", ""}};
// Figure 2 (and 7): Wait -> Connected Phototaxis when no green is seen.
EdgeSet figure2() {
    EdgeSet e = figure2_to_wait;
    e.insert({"Wait", "Connected Phototaxis", ""});
    return e;
}
// Figure 9: Wait -> Responsive Phototaxis of the lead or the follower. Lead: Responsive
// Phototaxis -> Connected Phototaxis (appropriate) and -> Anti Phototaxis (not, or green); Anti
// Phototaxis -> Rotate (timeout); Rotate -> Responsive Phototaxis. Follower: Responsive
// Phototaxis -> Anti Phototaxis (hill or green) and -> Connected Phototaxis (blue); Anti
// Phototaxis -> Rotate (red and green in front); Rotate -> Responsive Phototaxis (only red).
EdgeSet figure9() {
    EdgeSet e = figure2_to_wait;
    for (const std::string role : {"Lead s-bot", "Follower s-bot"}) {
        e.insert({"Wait", role + "/Responsive Phototaxis", ""});
        e.insert({role + "/Responsive Phototaxis", role + "/Connected Phototaxis", ""});
        e.insert({role + "/Responsive Phototaxis", role + "/Anti Phototaxis", ""});
        e.insert({role + "/Anti Phototaxis", role + "/Rotate", ""});
        e.insert({role + "/Rotate", role + "/Responsive Phototaxis", ""});
    }
    return e;
}

// The edges the refinements add, as their table and docs/refinements.md describe them.
EdgeSet with_refinement_edges(EdgeSet e, bool coordination) {
    e.insert({"Avoid Obstacle", "Anti Phototaxis", "avoid_retreats"});
    e.insert({"Wait", "Aggregate", "lone_seed_rejoins"});
    if (coordination) {
        e.insert({"Wait", "Self Assemble", "branch_release"});
        e.insert({"Follower s-bot/Anti Phototaxis", "Follower s-bot/Connected Phototaxis", "follower_goes_on_blue"});
        e.insert({"Follower s-bot/Rotate", "Follower s-bot/Connected Phototaxis", "follower_goes_on_blue"});
        e.insert({"Follower s-bot/Anti Phototaxis", "Follower s-bot/Responsive Phototaxis", "signal_timeout"});
    }
    return e;
}

template <class S>
std::string initial_state() {
    using M = strategy_machine<S>;
    return M::state_name(M::initial_state());
}

}  // namespace

TEST_CASE("study: each machine has exactly the edges of the seed's text, and Safe Stop only added") {
    CHECK(edges_of<strategies::study::Independent>() == figure5);
    CHECK(edges_of<strategies::study::Basic>() == figure2());
    CHECK(edges_of<strategies::study::Preemptive>() == figure2());
    CHECK(edges_of<strategies::study::Coordination>() == figure9());
    CHECK(state_names<strategies::study::Independent>() ==
          std::set<std::string>{"Independent Phototaxis", "Avoid Obstacle", "Safe Stop"});
    CHECK(state_names<strategies::study::Basic>() ==
          std::set<std::string>{"Independent Phototaxis", "Avoid Obstacle", "Anti Phototaxis", "Aggregate", "Assembly Seed",
                                "Self Assemble", "Wait", "Connected Phototaxis", "Safe Stop"});
    CHECK(initial_state<strategies::study::Basic>() == "Independent Phototaxis");
    CHECK(initial_state<strategies::study::Preemptive>() == "Aggregate");
    CHECK(initial_state<strategies::study::Coordination>() == "Independent Phototaxis");
    CHECK(initial_state<strategies::study::Independent>() == "Independent Phototaxis");
    static_assert(strategies::study::Coordination::refinements.empty());
}

TEST_CASE("refined: the seed's edges plus each refinement's edge, labelled with its name") {
    CHECK(edges_of<strategies::Independent>() == figure5);
    CHECK(edges_of<strategies::Basic>() == with_refinement_edges(figure2(), false));
    CHECK(edges_of<strategies::Preemptive>() == with_refinement_edges(figure2(), false));
    CHECK(edges_of<strategies::Coordination>() == with_refinement_edges(figure9(), true));
    CHECK(state_names<strategies::Coordination>() == state_names<strategies::study::Coordination>());
    CHECK(initial_state<strategies::Preemptive>() == "Aggregate");
}

TEST_CASE("diagrams draw the refinements' edges dashed with their names, the seed's plain") {
    using R = strategy_machine<strategies::Coordination>;
    using S = strategy_machine<strategies::study::Coordination>;
    std::string refined, study, mermaid;
    hsm::write_dot<R>([&](const char* s) { refined += s; }, strategies::Coordination::title);
    hsm::write_dot<S>([&](const char* s) { study += s; }, strategies::study::Coordination::title);
    hsm::write_mermaid<R>([&](const char* s) { mermaid += s; }, strategies::Coordination::title);
    CHECK(refined.find("style=dashed, label=\"branch_release\"") != std::string::npos);
    CHECK(refined.find("label=\"follower_goes_on_blue\"") != std::string::npos);
    CHECK(study.find("dashed") == std::string::npos);
    CHECK(mermaid.find(" : lone_seed_rejoins") != std::string::npos);
    CHECK(refined.find("label=\"Lead s-bot\"") != std::string::npos);
    CHECK(study.find("label=\"Follower s-bot\"") != std::string::npos);
}

TEST_CASE("each strategy of the refined family honours the refinements its table row gives it") {
    CHECK(strategies::Independent::refinements ==
          Refinements::of(Refinement::independent_slows, Refinement::avoid_slows));
    CHECK(strategies::Basic::refinements == strategies::Preemptive::refinements);
    CHECK_FALSE(strategies::Basic::refinements.has(Refinement::linear_invitation));
    CHECK(strategies::Coordination::refinements.has(Refinement::linear_invitation));
    CHECK_FALSE(strategies::Coordination::refinements.has(Refinement::independent_slows));
    CHECK(strategies::Coordination::refinements.size() == refinement_count - 1);
}

TEST_CASE("with_strategy dispatches by family and name and rejects unknown names") {
    std::string seen;
    CHECK(with_strategy("preemptive", [&]<class S>() { seen = S::title; }));
    CHECK(seen == strategies::Preemptive::title);
    CHECK(with_strategy(Family::study, "coordination", [&]<class S>() { seen = S::title; }));
    CHECK(seen == strategies::study::Coordination::title);
    CHECK_FALSE(with_strategy("bogus", [&]<class S>() { seen = "called"; }));
    CHECK_FALSE(with_strategy(Family::study, nullptr, [&]<class S>() { seen = "called"; }));
    CHECK(seen == strategies::study::Coordination::title);
}

TEST_CASE("refinement names are unique and parse back") {
    std::set<std::string> names;
    for (const RefinementInfo& info : refinement_table) {
        CHECK(names.insert(info.name).second);
        Refinement r{};
        REQUIRE(parse_refinement(info.name, r));
        CHECK(r == info.id);
        CHECK(std::string(info.description).size() > 20);
    }
    Refinement r{};
    CHECK_FALSE(parse_refinement("no_such_refinement", r));
    CHECK(Refinements::all().size() == refinement_count);
    CHECK(Refinements::all().without(Refinement::lone_lead).size() == refinement_count - 1);
}

TEST_CASE("strategies: the lead's and the follower's Rotate share a leaf name but not a path") {
    using M = strategy_machine<strategies::Coordination>;
    using X = strategies::Coordination;
    char lead[96], follower[96];
    M::state_path(M::id_of<LeadRotate<X>>, lead, sizeof lead);
    M::state_path(M::id_of<FollowerRotate<X>>, follower, sizeof follower);
    CHECK(std::string(M::state_name(M::id_of<LeadRotate<X>>)) == std::string(M::state_name(M::id_of<FollowerRotate<X>>)));
    CHECK(std::string(lead) != std::string(follower));
    CHECK(std::string(lead).find("Lead s-bot / Rotate") != std::string::npos);
    CHECK(std::string(follower).find("Follower s-bot / Rotate") != std::string::npos);
}

}  // namespace unit_test_strategies

// SPDX-License-Identifier: MIT
// The engine's transition paths (fixed at compile time) against the semantics that machine.hpp
// documents, computed here independently from a hand-written parent table: for every active
// leaf, every target and every requesting state on the leaf's path, the exact order of the
// observer's transition, exit and entry hooks and of the exit and entry actions; then chains
// requested in entry actions (the last request wins), the chain bound, and the fault escape.
#include <catch2/catch.hpp>

#include <array>
#include <string>
#include <utility>
#include <vector>

#include "swarmbot/hsm/machine.hpp"

// One namespace per test file: helpers stay distinct in a unity build.
namespace unit_test_hsm_paths {

namespace hsm = swarmbot::hsm;

namespace {

// The tree, in pre-order (the engine's ids):
//   0 A { 1 A1 { 2 A11, 3 A12 }, 4 A2 },  5 B { 6 B1, 7 B2 { 8 B21, 9 B22 } },  10 C,  11 F (fault)
constexpr int state_total = 12;
constexpr std::array<int, state_total> parent_of{-1, 0, 1, 1, 0, -1, 5, 5, 7, 7, -1, -1};
constexpr std::array<const char*, state_total> names{"A", "A1", "A11", "A12", "A2", "B", "B1", "B2", "B21", "B22", "C", "F"};
constexpr int fault_id = 11;

struct Ctx {
    int requester = -1;  // the state whose update requests `target`
    int target = -1;
    std::array<int, state_total> enter_request{};  // -1: none; else the target this state's entry requests
    std::vector<std::string> trace;
    Ctx() { enter_request.fill(-1); }
};

template <int N>
struct S;

template <class C, std::size_t... I>
void request(int target, C& ctl, std::index_sequence<I...>) {
    ((target == static_cast<int>(I) ? ctl.template transit<S<static_cast<int>(I)>>() : void()), ...);
}

template <class Seq>
struct all_states;
template <std::size_t... I>
struct all_states<std::index_sequence<I...>> {
    using type = hsm::transitions<S<static_cast<int>(I)>...>;
};

// Every state may request every state; which one it requests is data in the context.
template <int N>
struct S {
    static constexpr const char* name = names[N];
    using transitions = typename all_states<std::make_index_sequence<state_total>>::type;
    template <class C>
    void enter(Ctx& c, C& ctl) {
        c.trace.push_back(std::string("+") + name);
        if (c.enter_request[N] >= 0) request(c.enter_request[N], ctl, std::make_index_sequence<state_total>{});
    }
    template <class C>
    void update(Ctx& c, C& ctl) {
        if (c.requester == N) request(c.target, ctl, std::make_index_sequence<state_total>{});
    }
    void exit(Ctx& c) { c.trace.push_back(std::string("-") + name); }
};

// Writes the observer's hooks into the same trace as the actions, so their order is checked too.
struct Tracer {
    std::vector<std::string>* out = nullptr;
    void on_transition(const Ctx&, hsm::StateId from, hsm::StateId to) {
        out->push_back(std::string("T ") + (from == hsm::no_state ? "-" : names[from]) + ">" + names[to]);
    }
    void on_enter(const Ctx&, hsm::StateId s) { out->push_back(std::string("e ") + names[s]); }
    void on_exit(const Ctx&, hsm::StateId s) { out->push_back(std::string("x ") + names[s]); }
};

using Tree = hsm::tree<hsm::composite<S<0>, hsm::composite<S<1>, hsm::leaf<S<2>>, hsm::leaf<S<3>>>, hsm::leaf<S<4>>>,
                       hsm::composite<S<5>, hsm::leaf<S<6>>, hsm::composite<S<7>, hsm::leaf<S<8>>, hsm::leaf<S<9>>>>,
                       hsm::leaf<S<10>>, hsm::leaf<S<11>>>;
using M = hsm::Machine<Ctx, Tree, S<0>, S<11>, hsm::history, Tracer>;

static_assert(M::state_count == state_total);
static_assert(M::id_of<S<9>> == 9 && M::parent(9) == 7 && M::parent(7) == 5);

// ---- the reference: machine.hpp's semantics, written out from the table above ----
bool is_leaf(int s) {
    for (int p : parent_of)
        if (p == s) return false;
    return true;
}
int first_child(int s) {
    for (int i = 0; i < state_total; ++i)
        if (parent_of[i] == s) return i;
    return -1;
}
bool is_ancestor_or_self(int a, int s) {
    for (; s != -1; s = parent_of[s])
        if (s == a) return true;
    return false;
}
int leaf_of(int s) {
    while (!is_leaf(s)) s = first_child(s);
    return s;
}

struct Reference {
    const std::array<int, state_total>& enter_request;
    int leaf;
    std::vector<std::string> trace{};
    bool overflowed = false;

    Reference(const std::array<int, state_total>& requests, int active_leaf) : enter_request(requests), leaf(active_leaf) {}

    // One transition from the active leaf; returns what its entry actions requested (last wins).
    int transit(int target) {
        trace.push_back(std::string("T ") + (leaf == -1 ? "-" : names[leaf]) + ">" + names[leaf_of(target)]);
        int s = leaf;
        while (s != -1 && (s == target || !is_ancestor_or_self(s, target))) {  // exits, innermost first
            trace.push_back(std::string("-") + names[s]);
            trace.push_back(std::string("x ") + names[s]);
            s = parent_of[s];
        }
        std::vector<int> down;  // entries, outermost first, then initial children
        for (int a = target; a != s; a = parent_of[a]) down.insert(down.begin(), a);
        for (int c = target; !is_leaf(c);) down.push_back(c = first_child(c));
        int requested = -1;
        for (int e : down) {
            trace.push_back(std::string("e ") + names[e]);
            trace.push_back(std::string("+") + names[e]);
            if (enter_request[e] >= 0) requested = enter_request[e];
        }
        leaf = down.empty() ? target : down.back();
        return requested;
    }
    // A request and the chain it starts, at most max_transition_chain transitions counted from `taken`.
    void settle(int pending, std::size_t taken) {
        while (pending != -1) {
            if (taken++ == M::max_transition_chain) {
                overflowed = true;
                return;
            }
            pending = transit(pending);
        }
    }
};

std::vector<int> path_of(int leaf) {
    std::vector<int> p;
    for (int s = leaf; s != -1; s = parent_of[s]) p.insert(p.begin(), s);
    return p;
}

struct Run {
    Ctx ctx;
    Tracer tracer;
    M m;
    Run() {
        tracer.out = &ctx.trace;
        m.set_observer(&tracer);
    }
};

template <int... L>
void start_at(Run& r, int leaf, std::integer_sequence<int, L...>) {
    ((leaf == L ? r.m.template start<S<L>>(r.ctx) : void()), ...);
}
void start_at(Run& r, int leaf) { start_at(r, leaf, std::make_integer_sequence<int, state_total>{}); }

const std::vector<int> leaves{2, 3, 4, 6, 8, 9, 10};

}  // namespace

TEST_CASE("hsm paths: the hand-written reference gives the documented sequences") {
    const std::array<int, state_total> none = [] {
        std::array<int, state_total> a{};
        a.fill(-1);
        return a;
    }();
    Reference r(none, 2);  // A11 -> B22: leave A11, A1, A; enter B, B2, B22
    r.transit(9);
    CHECK(r.trace == std::vector<std::string>{"T A11>B22", "-A11", "x A11", "-A1", "x A1", "-A", "x A", "e B", "+B", "e B2",
                                              "+B2", "e B22", "+B22"});
    r.trace.clear();
    r.transit(5);  // B22 -> B (its ancestor): external, B is left and re-entered to its initial leaf
    CHECK(r.trace == std::vector<std::string>{"T B22>B1", "-B22", "x B22", "-B2", "x B2", "-B", "x B", "e B", "+B", "e B1", "+B1"});
    r.trace.clear();
    r.transit(6);  // B1 -> B1: a self-transition
    CHECK(r.trace == std::vector<std::string>{"T B1>B1", "-B1", "x B1", "e B1", "+B1"});
}

TEST_CASE("hsm paths: every leaf, target and requesting state takes the documented exits and entries") {
    int cases = 0;
    for (int leaf : leaves) {
        for (int target = 0; target < state_total; ++target) {
            for (int requester : path_of(leaf)) {
                Run run;
                start_at(run, leaf);
                REQUIRE(run.m.active() == leaf);
                run.ctx.trace.clear();
                run.ctx.requester = requester;
                run.ctx.target = target;
                run.m.update(run.ctx);
                Reference ref(run.ctx.enter_request, leaf);
                ref.settle(target, 0);
                INFO("leaf " << names[leaf] << ", requested by " << names[requester] << ", target " << names[target]);
                CHECK(run.ctx.trace == ref.trace);
                CHECK(static_cast<int>(run.m.active()) == ref.leaf);
                CHECK_FALSE(run.m.transition_chain_overflowed());
                ++cases;
            }
        }
    }
    CHECK(cases == 12 * (3 + 3 + 2 + 2 + 3 + 3 + 1));
}

TEST_CASE("hsm paths: chains requested in entry actions, the last request of a chain winning") {
    struct Chain {
        int from, target;
        std::vector<std::pair<int, int>> entry_requests;  // state, the target its entry requests
    };
    const std::vector<Chain> chains{
        {4, 3, {{3, 9}}},            // A2 -> A12, whose entry goes on to B22
        {10, 0, {{1, 10}}},          // C -> A: A1's entry requests C after A, A1, A11 are entered
        {10, 0, {{0, 6}, {2, 10}}},  // two requests in one chain: A11's (the later) wins
        {2, 7, {{7, 3}, {3, 4}}},    // A11 -> B2 (its entry: A12) -> A12 (its entry: A2), across depths
        {6, 6, {{6, 4}}},            // a self-transition whose re-entry moves on
    };
    for (const Chain& c : chains) {
        Run run;
        start_at(run, c.from);
        for (const auto& [state, target] : c.entry_requests) run.ctx.enter_request[state] = target;
        run.ctx.trace.clear();
        run.ctx.requester = c.from;
        run.ctx.target = c.target;
        run.m.update(run.ctx);
        Reference ref(run.ctx.enter_request, c.from);
        ref.settle(c.target, 0);
        INFO("from " << names[c.from] << " to " << names[c.target]);
        CHECK(run.ctx.trace == ref.trace);
        CHECK(static_cast<int>(run.m.active()) == ref.leaf);
        CHECK_FALSE(run.m.transition_chain_overflowed());
    }
}

TEST_CASE("hsm paths: an endless entry chain stops after max_transition_chain transitions, as the reference") {
    Run run;
    start_at(run, 8);
    run.ctx.enter_request[3] = 9;  // A12 -> B22 -> A12 -> ...
    run.ctx.enter_request[9] = 3;
    run.ctx.trace.clear();
    run.ctx.requester = 7;  // B2 requests A12 while B21 is active
    run.ctx.target = 3;
    run.m.update(run.ctx);
    Reference ref(run.ctx.enter_request, 8);
    ref.settle(3, 0);
    CHECK(ref.overflowed);
    CHECK(run.m.transition_chain_overflowed());
    CHECK(run.ctx.trace == ref.trace);
    CHECK(static_cast<int>(run.m.active()) == ref.leaf);
}

TEST_CASE("hsm paths: start and the fault escape enter and leave along the documented paths") {
    Run run;
    run.m.start(run.ctx);  // A's initial chain
    CHECK(run.ctx.trace == std::vector<std::string>{"T ->A11", "e A", "+A", "e A1", "+A1", "e A11", "+A11"});
    for (int leaf : leaves) {
        start_at(run, leaf);
        run.ctx.trace.clear();
        run.m.enter_fault(run.ctx);
        Reference ref(run.ctx.enter_request, leaf);
        ref.settle(fault_id, 0);
        ref.settle(leaf, 0);  // clear_fault with history: back to the leaf that was active
        run.m.clear_fault(run.ctx);
        INFO("fault escape from " << names[leaf]);
        CHECK(run.ctx.trace == ref.trace);
        CHECK(static_cast<int>(run.m.active()) == leaf);
    }
}

}  // namespace unit_test_hsm_paths

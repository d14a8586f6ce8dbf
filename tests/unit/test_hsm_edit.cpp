// SPDX-License-Identifier: MIT
// Editing node lists (hsm/edit.hpp) and states that stand in for others (`using replaces`).
#include <catch2/catch.hpp>

#include <string>
#include <type_traits>

#include "swarmbot/hsm/edit.hpp"
#include "swarmbot/hsm/machine.hpp"

// One namespace per test file: helpers stay distinct in a unity build.
namespace unit_test_hsm_edit {

namespace hsm = swarmbot::hsm;

namespace {

struct Ctx {
    int go = 0;
    std::string trace;
};

struct A;
struct B;
struct P;
struct P1;
struct P2;

struct A {
    static constexpr const char* name = "A";
    using transitions = hsm::transitions<B, P2>;
    template <class C>
    void update(Ctx& c, C& ctl) {
        c.trace += "uA";
        if (c.go == 1) hsm::transit<B>(ctl);
        if (c.go == 2) hsm::transit<P2>(ctl);
    }
};
struct B {
    static constexpr const char* name = "B";
    using transitions = hsm::transitions<A>;
    void enter(Ctx& c) { c.trace += "+B"; }  // an entry that requests nothing takes no Control
    template <class C>
    void update(Ctx& c, C& ctl) {
        c.trace += "uB";
        if (c.go == 3) ctl.template transit<A>();
    }
};
struct P {
    static constexpr const char* name = "P";
};
struct P1 {
    static constexpr const char* name = "P1";
};
struct P2 {
    static constexpr const char* name = "P2";
};
// A new state in B's place: B's transitions, its own update.
struct NewB : B {
    using replaces = B;
    static constexpr const char* name = "NewB";
    int updates = 0;
    template <class C>
    void update(Ctx& c, C& ctl) {
        ++updates;
        c.trace += "uNewB";
        B::update(c, ctl);
    }
};

using Nodes = hsm::type_list<hsm::leaf<A>, hsm::leaf<B>, hsm::composite<P, hsm::leaf<P1>, hsm::leaf<P2>>>;

template <class List>
struct machine_of;
template <class... N>
struct machine_of<hsm::type_list<N...>> {
    using type = hsm::Machine<Ctx, hsm::tree<N...>, A>;
};

}  // namespace

TEST_CASE("without_t drops a leaf anywhere in the tree, and a composite's next child becomes initial") {
    STATIC_REQUIRE(std::is_same_v<hsm::without_t<Nodes, B>,
                                  hsm::type_list<hsm::leaf<A>, hsm::composite<P, hsm::leaf<P1>, hsm::leaf<P2>>>>);
    using Dropped = hsm::without_t<Nodes, P1>;
    STATIC_REQUIRE(std::is_same_v<Dropped, hsm::type_list<hsm::leaf<A>, hsm::leaf<B>, hsm::composite<P, hsm::leaf<P2>>>>);
    using M = machine_of<Dropped>::type;
    STATIC_REQUIRE(M::initial_child(M::id_of<P>) == M::id_of<P2>);
    STATIC_REQUIRE_FALSE(M::contains<P1>);
}

TEST_CASE("replace_t puts a state in another's place, leaf or composite") {
    STATIC_REQUIRE(std::is_same_v<hsm::replace_t<Nodes, B, NewB>,
                                  hsm::type_list<hsm::leaf<A>, hsm::leaf<NewB>, hsm::composite<P, hsm::leaf<P1>, hsm::leaf<P2>>>>);
    STATIC_REQUIRE(std::is_same_v<hsm::replace_t<Nodes, P, NewB>,
                                  hsm::type_list<hsm::leaf<A>, hsm::leaf<B>, hsm::composite<NewB, hsm::leaf<P1>, hsm::leaf<P2>>>>);
    STATIC_REQUIRE(std::is_same_v<hsm::node_states_t<Nodes>, hsm::type_list<A, B, P, P1, P2>>);
}

TEST_CASE("a state that replaces another receives the transitions, queries and state() meant for it") {
    using M = machine_of<hsm::replace_t<Nodes, B, NewB>>::type;
    STATIC_REQUIRE(M::contains<B>);
    STATIC_REQUIRE(M::id_of<B> == M::id_of<NewB>);
    STATIC_REQUIRE(std::is_same_v<M::resolved<B>, NewB>);
    STATIC_REQUIRE(std::is_same_v<M::resolved<A>, A>);
    M m;
    Ctx c;
    m.start(c);
    c.go = 1;  // A requests B
    m.update(c);
    CHECK(std::string(m.active_name()) == "NewB");
    CHECK(m.is<B>());
    c.go = 0;
    m.update(c);
    CHECK(m.state<B>().updates == 1);
    c.go = 3;  // NewB's inherited update requests A
    m.update(c);
    CHECK(std::string(m.active_name()) == "A");
    CHECK(c.trace == "uA+BuNewBuBuNewBuB");  // NewB's entry is B's, inherited
    // The declared edge A -> B is drawn to NewB.
    bool a_to_new = false;
    for (const hsm::Edge& e : hsm::edges<M>()) a_to_new |= e.from == M::id_of<A> && e.to == M::id_of<NewB>;
    CHECK(a_to_new);
}

}  // namespace unit_test_hsm_edit

// SPDX-License-Identifier: MIT
// Machine observers (hsm/observer.hpp): what an attached observer sees, with the tick, and that
// an unobserved machine stores nothing for observation.
#include <catch2/catch.hpp>

#include <cstdint>
#include <string>
#include <vector>

#include "swarmbot/hsm/machine.hpp"
#include "swarmbot/hsm/observer.hpp"
#include "swarmbot/hsm/recorder.hpp"
#include "swarmbot/strategies.hpp"

// One namespace per test file: helpers stay distinct in a unity build.
namespace unit_test_hsm_observer {

namespace hsm = swarmbot::hsm;

namespace {

struct Ctx {
    std::uint64_t tick = 0;
    int go = 0;
};

struct A;
struct B;
struct B1;
struct B2;
struct Bounce;
struct Fault;

struct A {
    static constexpr const char* name = "A";
    using transitions = hsm::transitions<B, Bounce>;
    template <class C>
    void update(Ctx& c, C& ctl) {
        if (c.go == 1) ctl.template transit<B>();
        if (c.go == 2) ctl.template transit<Bounce>();
    }
};
struct B {
    static constexpr const char* name = "B";
};
struct B1 {
    static constexpr const char* name = "B1";
    using transitions = hsm::transitions<A>;
    template <class C>
    void update(Ctx& c, C& ctl) {
        if (c.go == 3) ctl.template transit<A>();
    }
};
struct B2 {
    static constexpr const char* name = "B2";
};
// Requests a transition from its entry action.
struct Bounce {
    static constexpr const char* name = "Bounce";
    using transitions = hsm::transitions<B2>;
    template <class C>
    void enter(Ctx&, C& ctl) { ctl.template transit<B2>(); }
};
struct Fault {
    static constexpr const char* name = "Fault";
};

using Tree = hsm::tree<hsm::leaf<A>, hsm::composite<B, hsm::leaf<B1>, hsm::leaf<B2>>, hsm::leaf<Bounce>, hsm::leaf<Fault>>;
template <class Observer = hsm::no_observer>
using M = hsm::Machine<Ctx, Tree, A, Fault, hsm::history, Observer>;
using Log = hsm::TransitionLog<16>;

// Counts entries only: hooks it lacks are not called.
struct EntryCounter {
    int entries = 0;
    void on_enter(const Ctx&, hsm::StateId) { ++entries; }
};

std::vector<hsm::LoggedTransition> entries(const Log& log) {
    std::vector<hsm::LoggedTransition> out;
    for (std::size_t i = 0; i < log.size(); ++i) out.push_back(log[i]);
    return out;
}

}  // namespace

// No observer: nothing stored. The observed machine holds a pointer more, so the unobserved one
// holds none; on 64-bit targets the Coordination machine (8-aligned, no padding left for a
// pointer) with an observer adds exactly its pointer.
static_assert(std::is_empty_v<hsm::no_observer>);
static_assert(sizeof(M<>) + sizeof(void*) <= sizeof(M<Log>));
#if UINTPTR_MAX == UINT64_MAX
static_assert(sizeof(swarmbot::strategy_machine<swarmbot::strategies::Coordination>) + sizeof(void*) ==
              sizeof(swarmbot::strategy_machine<swarmbot::strategies::Coordination, Log>));
#endif
static_assert(!M<>::observed && M<Log>::observed);
static_assert(hsm::machine_observer<hsm::Recorder, Ctx> && hsm::machine_observer<EntryCounter, Ctx>);
static_assert(!hsm::machine_observer<int, Ctx> && !hsm::machine_observer<std::string, Ctx>);

TEST_CASE("hsm observer: sees every transition with its tick, entry-action requests and the fault escape included") {
    using I = M<Log>;
    Ctx c;
    I m;
    Log log;
    m.set_observer(&log);
    m.start(c);
    c.tick = 1, c.go = 1;  // into the composite: ends in its initial leaf
    m.update(c);
    c.tick = 2, c.go = 3;
    m.update(c);
    c.tick = 3, c.go = 2;  // Bounce's entry action requests B2
    m.update(c);
    c.tick = 4, c.go = 0;
    m.enter_fault(c);
    m.update(c);  // in fault: no transition
    c.tick = 5;
    m.clear_fault(c);  // history: back to B2
    m.update(c);
    using T = hsm::LoggedTransition;
    const std::vector<T> expected{{0, hsm::no_state, I::id_of<A>}, {1, I::id_of<A>, I::id_of<B1>},
                                  {2, I::id_of<B1>, I::id_of<A>},   {3, I::id_of<A>, I::id_of<Bounce>},
                                  {3, I::id_of<Bounce>, I::id_of<B2>}, {4, I::id_of<B2>, I::id_of<Fault>},
                                  {5, I::id_of<Fault>, I::id_of<B2>}};
    CHECK(entries(log) == expected);
    char path[32];
    I::state_path(log[6].to, path, sizeof path);
    CHECK(std::string(path) == "B / B2");

    m.set_observer(nullptr);  // detached: nothing more is logged
    c.go = 0;
    m.start(c);
    CHECK(log.total() == expected.size());
}

TEST_CASE("hsm observer: hooks an observer lacks are skipped, and the log keeps the last N") {
    Ctx c;
    M<EntryCounter> counted;
    EntryCounter counter;
    counted.set_observer(&counter);
    counted.start(c);
    c.go = 1;
    counted.update(c);  // exits A, enters B and B1
    CHECK(counter.entries == 3);

    M<hsm::TransitionLog<2>> ringed;
    hsm::TransitionLog<2> ring;
    ringed.set_observer(&ring);
    ringed.start(c);   // start
    ringed.update(c);  // A -> B1 (go is still 1)
    c.go = 3;
    ringed.update(c);  // B1 -> A
    REQUIRE(ring.size() == 2);
    CHECK(ring.total() == 3);
    using T = hsm::LoggedTransition;
    CHECK(ring[0] == T{0, M<>::id_of<A>, M<>::id_of<B1>});  // the oldest (start) was overwritten
    CHECK(ring[1] == T{0, M<>::id_of<B1>, M<>::id_of<A>});
}

TEST_CASE("hsm observer: a callback observer forwards each transition to a function and user pointer") {
    using Callback = hsm::TransitionCallback<Ctx>;
    std::vector<hsm::StateId> seen;
    Callback cb{[](void* user, const Ctx&, hsm::StateId, hsm::StateId to) { static_cast<std::vector<hsm::StateId>*>(user)->push_back(to); },
                &seen};
    M<Callback> m;
    m.set_observer(&cb);
    Ctx c;
    m.start(c);
    c.go = 1;
    m.update(c);
    CHECK(seen == std::vector<hsm::StateId>{M<>::id_of<A>, M<>::id_of<B1>});
}

}  // namespace unit_test_hsm_observer

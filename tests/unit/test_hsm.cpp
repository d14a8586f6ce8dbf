// SPDX-License-Identifier: MIT
// The generic state-machine engine: hierarchy, transitions, entry-action requests, fault
// escape, introspection and the event recorder.
#include <catch2/catch.hpp>

#include <string>
#include <vector>

#include "swarmbot/hsm/diagram.hpp"
#include "swarmbot/hsm/machine.hpp"
#include "swarmbot/hsm/recorder.hpp"

// One namespace per test file: helpers stay distinct in a unity build.
namespace unit_test_hsm {

namespace hsm = swarmbot::hsm;

namespace {

struct Ctx {
    int go = 0;        // which transition the states should request next
    int updates = 0;
    std::string trace;  // "+X" enter, "-X" exit, "uX" update
};

struct Idle;
struct Running;
struct Starting;
struct Cruising;
struct Braking;
struct Stopped;
struct Bouncer;
struct Looper;

template <class Self>
struct Traced {
    template <class C>
    void enter(Ctx& c, C&) { c.trace += std::string("+") + Self::name; }
    void exit(Ctx& c) { c.trace += std::string("-") + Self::name; }
};

struct Idle : Traced<Idle> {
    static constexpr const char* name = "Idle";
    using transitions = hsm::transitions<Running, Cruising, Idle, Bouncer, Looper>;
    template <class C>
    void update(Ctx& c, C& ctl) {
        c.trace += "uIdle";
        ++c.updates;
        if (c.go == 1) ctl.template transit<Running>();
        if (c.go == 2) ctl.template transit<Cruising>();
        if (c.go == 3) ctl.template transit<Idle>();
        if (c.go == 4) ctl.template transit<Bouncer>();
        if (c.go == 5) ctl.template transit<Looper>();
    }
};
struct Running : Traced<Running> {
    static constexpr const char* name = "Running";
    using transitions = hsm::transitions<Stopped, Running>;
    template <class C>
    void update(Ctx& c, C& ctl) {
        c.trace += "uRunning";
        if (c.go == 10) ctl.template transit<Stopped>();
        if (c.go == 11) ctl.template transit<Running>();
    }
};
struct Starting : Traced<Starting> {
    static constexpr const char* name = "Starting";
    using transitions = hsm::transitions<Cruising>;
    template <class C>
    void update(Ctx& c, C& ctl) {
        c.trace += "uStarting";
        if (c.go == 20) ctl.template transit<Cruising>();
    }
};
struct Cruising : Traced<Cruising> {
    static constexpr const char* name = "Cruising";
    using transitions = hsm::transitions<Braking, Idle>;
    template <class C>
    void update(Ctx& c, C& ctl) {
        c.trace += "uCruising";
        if (c.go == 30) ctl.template transit<Braking>();
        if (c.go == 31) ctl.template transit<Idle>();
    }
};
struct Braking : Traced<Braking> {
    static constexpr const char* name = "Braking";
};
struct Stopped : Traced<Stopped> {
    static constexpr const char* name = "Stopped";
};
// Requests a transition from its entry action.
struct Bouncer : Traced<Bouncer> {
    static constexpr const char* name = "Bouncer";
    using transitions = hsm::transitions<Cruising>;
    template <class C>
    void enter(Ctx& c, C& ctl) {
        c.trace += "+Bouncer";
        ctl.template transit<Cruising>();
    }
};
// Requests a transition to itself from its entry action: an endless chain, which the engine bounds.
struct Looper {
    static constexpr const char* name = "Looper";
    using transitions = hsm::transitions<Looper>;
    int entries = 0;
    template <class C>
    void enter(Ctx&, C& ctl) {
        ++entries;
        ctl.template transit<Looper>();
    }
};
struct SafeStop : Traced<SafeStop> {
    static constexpr const char* name = "Safe Stop";
    template <class C>
    void update(Ctx& c, C&) { c.trace += "uSafeStop"; }
};

using Tree = hsm::tree<hsm::leaf<Idle>,
                       hsm::composite<Running, hsm::leaf<Starting>, hsm::leaf<Cruising>, hsm::leaf<Braking>>,
                       hsm::leaf<Stopped>, hsm::leaf<Bouncer>, hsm::leaf<Looper>, hsm::leaf<SafeStop>>;
using M = hsm::Machine<Ctx, Tree, Idle, SafeStop, hsm::history>;
using MResumeIdle = hsm::Machine<Ctx, Tree, Idle, SafeStop, Idle>;
using MRecorded = hsm::Machine<Ctx, Tree, Idle, SafeStop, hsm::history, hsm::Recorder>;

// A second configuration of the same state types without Cruising and Braking.
struct Solo {
    static constexpr const char* name = "Solo";
    using transitions = hsm::transitions<Cruising, Stopped>;
    template <class C>
    void update(Ctx& c, C& ctl) {
        if constexpr (C::template has<Cruising>) {
            ctl.template transit<Cruising>();
        } else {
            c.trace += "no-cruising";
            ctl.template transit<Stopped>();
        }
    }
};
using Small = hsm::Machine<Ctx, hsm::tree<hsm::leaf<Solo>, hsm::leaf<Stopped>>, Solo>;

}  // namespace

// Compile-time tables.
static_assert(M::state_count == 9);
static_assert(M::id_of<Idle> == 0 && M::id_of<Running> == 1 && M::id_of<Starting> == 2);
static_assert(M::parent(M::id_of<Cruising>) == M::id_of<Running>);
static_assert(M::parent(M::id_of<Idle>) == hsm::no_state);
static_assert(M::initial_child(M::id_of<Running>) == M::id_of<Starting>);
static_assert(M::is_leaf(M::id_of<Braking>) && !M::is_leaf(M::id_of<Running>));
static_assert(M::depth(M::id_of<Braking>) == 1);
static_assert(M::contains<Braking> && !M::contains<Solo>);
static_assert(hsm::edge_count<M> == 5 + 2 + 1 + 2 + 1 + 1);
static_assert(hsm::edge_count<Small> == 1);  // Solo -> Cruising is not in Small
static_assert(!std::is_polymorphic_v<M>);

TEST_CASE("hsm: start enters the initial state and composite targets enter their initial child") {
    Ctx c;
    M m;
    CHECK(std::string(m.active_name()) == "(not started)");
    m.start(c);
    CHECK(m.is<Idle>());
    CHECK(c.trace == "+Idle");
    c.trace.clear();
    c.go = 1;
    m.update(c);
    CHECK(c.trace == "uIdle-Idle+Running+Starting");
    CHECK(m.is<Starting>());
    CHECK(m.is<Running>());
    CHECK_FALSE(m.is<Idle>());
    CHECK(std::string(m.active_name()) == "Starting");
    CHECK(m.active() == M::id_of<Starting>);
}

TEST_CASE("hsm: updates run outermost first and an outer request skips inner updates") {
    Ctx c;
    M m;
    m.start<Starting>(c);
    CHECK(c.trace == "+Running+Starting");
    c.trace.clear();
    m.update(c);
    CHECK(c.trace == "uRunninguStarting");
    c.trace.clear();
    c.go = 10;  // Running (outer) requests Stopped: Starting's update does not run
    m.update(c);
    CHECK(c.trace == "uRunning-Starting-Running+Stopped");
    CHECK(m.is<Stopped>());
}

TEST_CASE("hsm: a transition between siblings stays inside the common composite") {
    Ctx c;
    M m;
    m.start<Starting>(c);
    c.trace.clear();
    c.go = 20;
    m.update(c);
    CHECK(c.trace == "uRunninguStarting-Starting+Cruising");
    c.trace.clear();
    c.go = 31;  // leave the composite: exits innermost first
    m.update(c);
    CHECK(c.trace == "uRunninguCruising-Cruising-Running+Idle");
}

TEST_CASE("hsm: a transition into a nested state from outside enters outermost first") {
    Ctx c;
    M m;
    m.start(c);
    c.trace.clear();
    c.go = 2;
    m.update(c);
    CHECK(c.trace == "uIdle-Idle+Running+Cruising");
    CHECK(m.is<Cruising>());
}

TEST_CASE("hsm: a self-transition re-enters the state and one to an ancestor re-enters the composite") {
    Ctx c;
    M m;
    m.start(c);
    c.trace.clear();
    c.go = 3;
    m.update(c);
    CHECK(c.trace == "uIdle-Idle+Idle");
    m.start<Cruising>(c);
    c.trace.clear();
    c.go = 11;  // Running -> Running while Cruising is active
    m.update(c);
    CHECK(c.trace == "uRunning-Cruising-Running+Running+Starting");
    CHECK(m.is<Starting>());
}

TEST_CASE("hsm: a transition requested in an entry action runs after that entry chain completes") {
    Ctx c;
    MRecorded m;
    m.start(c);
    hsm::Recorder rec;
    m.set_observer(&rec);
    c.trace.clear();
    c.go = 4;
    m.update(c);
    CHECK(c.trace == "uIdle-Idle+Bouncer-Bouncer+Running+Cruising");
    CHECK(m.is<Cruising>());
    using hsm::entered, hsm::exited, hsm::transited;
    std::vector<hsm::Event> expected{
        transited(M::id_of<Idle>, M::id_of<Bouncer>),   exited(M::id_of<Idle>),     entered(M::id_of<Bouncer>),
        transited(M::id_of<Bouncer>, M::id_of<Cruising>), exited(M::id_of<Bouncer>), entered(M::id_of<Running>),
        entered(M::id_of<Cruising>)};
    CHECK(std::vector<hsm::Event>(rec.begin(), rec.end()) == expected);
    CHECK_FALSE(m.transition_chain_overflowed());
}

TEST_CASE("hsm: an endless chain of entry-action transitions is bounded") {
    Ctx c;
    M m;
    m.start(c);
    c.go = 5;
    m.update(c);
    CHECK(m.is<Looper>());
    CHECK(m.transition_chain_overflowed());
    CHECK(m.state<Looper>().entries == static_cast<int>(M::max_transition_chain));
}

TEST_CASE("hsm: the fault escape leaves any state and resumes the previous leaf (history)") {
    Ctx c;
    M m;
    m.start<Cruising>(c);
    c.trace.clear();
    m.enter_fault(c);
    CHECK(m.in_fault());
    CHECK(m.is<SafeStop>());
    CHECK(c.trace == "-Cruising-Running+Safe Stop");
    c.trace.clear();
    c.go = 30;  // would make Cruising brake; but only the fault state runs now
    m.update(c);
    CHECK(c.trace == "uSafeStop");
    m.enter_fault(c);  // idempotent
    CHECK(c.trace == "uSafeStop");
    c.trace.clear();
    m.clear_fault(c);
    CHECK_FALSE(m.in_fault());
    CHECK(m.is<Cruising>());
    CHECK(c.trace == "-Safe Stop+Running+Cruising");
}

TEST_CASE("hsm: the fault escape can resume a designated state") {
    Ctx c;
    MResumeIdle m;
    m.start<Braking>(c);
    m.enter_fault(c);
    m.clear_fault(c);
    CHECK(m.is<Idle>());
}

TEST_CASE("hsm: a shared state type adapts to a configuration that lacks a target") {
    Ctx c;
    Small s;
    s.start(c);
    s.update(c);
    CHECK(c.trace.find("no-cruising") != std::string::npos);
    CHECK(s.is<Stopped>());
}

TEST_CASE("hsm: machines are independent instances") {
    std::vector<M> many(1000);
    std::vector<Ctx> ctx(1000);
    for (std::size_t i = 0; i < many.size(); ++i) {
        many[i].start(ctx[i]);
        ctx[i].go = (i % 2) ? 1 : 0;
        many[i].update(ctx[i]);
    }
    for (std::size_t i = 0; i < many.size(); ++i) CHECK(many[i].is<Running>() == (i % 2 == 1));
}

TEST_CASE("hsm: the recorder counts what it cannot hold") {
    hsm::Recorder r;
    for (std::size_t i = 0; i < hsm::Recorder::capacity + 3; ++i) r.record(hsm::entered(0));
    CHECK(r.size() == hsm::Recorder::capacity);
    CHECK(r.dropped() == 3);
    r.clear();
    CHECK(r.size() == 0);
}

TEST_CASE("hsm: DOT and Mermaid diagrams list every state by name and every declared edge") {
    std::string dot, mer;
    hsm::write_dot<M>([&](const char* s) { dot += s; }, "demo");
    hsm::write_mermaid<M>([&](const char* s) { mer += s; }, "demo");
    for (const char* n : {"Idle", "Running", "Starting", "Cruising", "Braking", "Stopped", "Safe Stop"}) {
        CHECK(dot.find(std::string("\"") + n + "\"") != std::string::npos);
        CHECK(mer.find(std::string("\"") + n + "\"") != std::string::npos);
    }
    CHECK(dot.find("subgraph cluster_1") != std::string::npos);
    CHECK(dot.find("s0 -> s2 [lhead=cluster_1];") != std::string::npos);  // Idle -> Running
    CHECK(dot.find("s3 -> s0;") != std::string::npos);                    // Cruising -> Idle
    CHECK(mer.find("state \"Running\" as s1 {") != std::string::npos);
    CHECK(mer.find("[*] --> s2") != std::string::npos);
    CHECK(mer.find("s0 --> s1") != std::string::npos);
    std::size_t arrows = 0;
    for (std::size_t p = mer.find("-->"); p != std::string::npos; p = mer.find("-->", p + 1)) ++arrows;
    CHECK(arrows == hsm::edge_count<M> + 2);  // edges + top-level and composite initial markers
}

TEST_CASE("hsm: a state's path names its ancestors, and a short buffer is cut but terminated") {
    char buf[64];
    CHECK(M::state_path(M::id_of<Cruising>, buf, sizeof buf) == std::string("Running / Cruising").size());
    CHECK(std::string(buf) == "Running / Cruising");
    M::state_path(M::id_of<Idle>, buf, sizeof buf);
    CHECK(std::string(buf) == "Idle");
    char small[8];
    CHECK(M::state_path(M::id_of<Cruising>, small, sizeof small) == 18);
    CHECK(std::string(small) == "Running");
    Ctx c;
    M m;
    m.active_path(buf, sizeof buf);
    CHECK(std::string(buf) == "(not started)");
    m.start<Braking>(c);
    m.active_path(buf, sizeof buf);
    CHECK(std::string(buf) == "Running / Braking");
}

}  // namespace unit_test_hsm

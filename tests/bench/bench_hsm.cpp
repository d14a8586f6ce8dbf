// SPDX-License-Identifier: MIT
// bench_hsm: swarmbot's hsm engine against a hand-written enum + switch machine of the same
// shape: the same states (a composite with two children and two more leaves), the same
// transitions, taken on the same pseudo-random decisions, and the same work in every update,
// entry and exit. Both machines thread one accumulator through all their work, so the
// optimiser can delete nothing, and both must end in the same state with the same
// accumulator and transition count (checked: exit status 1 otherwise).
//
//   bench_hsm [--updates N] [--repeat R] [--only switch|hsm]
// prints: bench_hsm switch_ns=<ns per update> hsm_ns=<ns per update> ratio=<hsm/switch> ...
// --only runs one machine (for instruction counts: valgrind --tool=callgrind bench_hsm --only hsm).
#include <chrono>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>

#include "bench_hsm_options.hpp"
#include "swarmbot/hsm/machine.hpp"

namespace {

namespace hsm = swarmbot::hsm;

struct Ctx {
    std::uint32_t acc = 0;
    std::uint32_t transitions = 0;
};

// The work of one action: one step of an LCG mixed with the action's own constant.
inline void work(Ctx& c, std::uint32_t k) { c.acc = c.acc * 1664525u + 1013904223u + k; }
// A decision taken with probability about t/256, from the accumulator's high bits.
inline bool decide(const Ctx& c, std::uint32_t t) { return (c.acc >> 24) < t; }

// ---- the engine's machine ---------------------------------------------------------------------
//   Search (composite) { Phototaxis (initial), Avoid },  Grip,  Connected
struct Search;
struct Phototaxis;
struct Avoid;
struct Grip;
struct Connected;

struct Search {
    static constexpr const char* name = "Search";
    using transitions = hsm::transitions<Grip>;
    template <class C>
    void update(Ctx& c, C& ctl) {
        work(c, 1);
        if (decide(c, 6)) ++c.transitions, ctl.template transit<Grip>();
    }
};
struct Phototaxis {
    static constexpr const char* name = "Phototaxis";
    using transitions = hsm::transitions<Avoid>;
    template <class C>
    void update(Ctx& c, C& ctl) {
        work(c, 2);
        if (decide(c, 30)) ++c.transitions, ctl.template transit<Avoid>();
    }
};
struct Avoid {
    static constexpr const char* name = "Avoid";
    using transitions = hsm::transitions<Phototaxis>;
    template <class C>
    void enter(Ctx& c, C&) { work(c, 3); }
    template <class C>
    void update(Ctx& c, C& ctl) {
        work(c, 4);
        if (decide(c, 80)) ++c.transitions, ctl.template transit<Phototaxis>();
    }
};
struct Grip {
    static constexpr const char* name = "Grip";
    using transitions = hsm::transitions<Connected, Search>;
    template <class C>
    void enter(Ctx& c, C&) { work(c, 5); }
    template <class C>
    void update(Ctx& c, C& ctl) {
        work(c, 6);
        if (decide(c, 100)) {
            ++c.transitions, ctl.template transit<Connected>();
        } else if (decide(c, 140)) {
            ++c.transitions, ctl.template transit<Search>();
        }
    }
    void exit(Ctx& c) { work(c, 7); }
};
struct Connected {
    static constexpr const char* name = "Connected";
    using transitions = hsm::transitions<Search>;
    template <class C>
    void update(Ctx& c, C& ctl) {
        work(c, 8);
        if (decide(c, 20)) ++c.transitions, ctl.template transit<Search>();
    }
};

using Tree = hsm::tree<hsm::composite<Search, hsm::leaf<Phototaxis>, hsm::leaf<Avoid>>, hsm::leaf<Grip>, hsm::leaf<Connected>>;
using Engine = hsm::Machine<Ctx, Tree, Search>;

// ---- the same machine by hand -------------------------------------------------------------------
enum class State : std::uint8_t { phototaxis, avoid, grip, connected };

struct SwitchMachine {
    State state = State::phototaxis;

    void update(Ctx& c) {
        switch (state) {
            case State::phototaxis:
            case State::avoid:
                // Search's update runs first; a transition there skips the child's update.
                work(c, 1);
                if (decide(c, 6)) {
                    ++c.transitions;  // Phototaxis, Avoid and Search have no exit actions
                    state = State::grip;
                    work(c, 5);  // enter Grip
                    return;
                }
                if (state == State::phototaxis) {
                    work(c, 2);
                    if (decide(c, 30)) {
                        ++c.transitions;
                        state = State::avoid;
                        work(c, 3);  // enter Avoid
                    }
                } else {
                    work(c, 4);
                    if (decide(c, 80)) {
                        ++c.transitions;
                        state = State::phototaxis;
                    }
                }
                return;
            case State::grip:
                work(c, 6);
                if (decide(c, 100)) {
                    ++c.transitions;
                    work(c, 7);  // exit Grip
                    state = State::connected;
                } else if (decide(c, 140)) {
                    ++c.transitions;
                    work(c, 7);  // exit Grip
                    state = State::phototaxis;  // Search's initial child
                }
                return;
            case State::connected:
                work(c, 8);
                if (decide(c, 20)) {
                    ++c.transitions;
                    state = State::phototaxis;
                }
                return;
        }
    }
};

const char* leaf_name(State s) {
    switch (s) {
        case State::phototaxis: return Phototaxis::name;
        case State::avoid: return Avoid::name;
        case State::grip: return Grip::name;
        case State::connected: return Connected::name;
    }
    return "?";
}

volatile std::uint32_t seed_source = 12345;  // read at run time: nothing is known at compile time
volatile std::uint32_t sink;

struct Result {
    double ns_per_update;
    Ctx ctx;
    const char* final_state;
};

template <class Run>
Result measure(std::uint64_t updates, Run&& run) {
    Ctx c;
    c.acc = seed_source;
    const auto t0 = std::chrono::steady_clock::now();
    const char* final_state = run(c, updates);
    const auto t1 = std::chrono::steady_clock::now();
    sink = c.acc;
    const double ns = std::chrono::duration<double, std::nano>(t1 - t0).count();
    return {ns / static_cast<double>(updates), c, final_state};
}

Result run_switch(std::uint64_t updates) {
    return measure(updates, [](Ctx& c, std::uint64_t n) {
        SwitchMachine m;
        for (std::uint64_t i = 0; i < n; ++i) m.update(c);
        return leaf_name(m.state);
    });
}

Result run_engine(std::uint64_t updates) {
    return measure(updates, [](Ctx& c, std::uint64_t n) {
        Engine m;
        m.start(c);
        for (std::uint64_t i = 0; i < n; ++i) m.update(c);
        return m.active_name();
    });
}

}  // namespace

int main(int argc, char** argv) {
    const bench_hsm::ParseResult parsed = bench_hsm::parse_options(argc, argv);
    if (const auto status = swarmbot::programs::exit_before_work("bench_hsm", parsed)) return *status;
    const std::uint64_t updates = parsed.options->updates, repeat = parsed.options->repeat;
    const char* only = parsed.options->only.empty() ? nullptr : parsed.options->only.c_str();

    if (only != nullptr) {
        const bool hsm_only = std::strcmp(only, "hsm") == 0;
        Result best{};
        for (std::uint64_t r = 0; r < repeat; ++r) {
            const Result x = hsm_only ? run_engine(updates) : run_switch(updates);
            if (r == 0 || x.ns_per_update < best.ns_per_update) best = x;
        }
        std::printf("bench_hsm %s_ns=%.3f updates=%llu repeat=%llu transitions=%u final=%s\n", only, best.ns_per_update,
                    static_cast<unsigned long long>(updates), static_cast<unsigned long long>(repeat),
                    static_cast<unsigned>(best.ctx.transitions), best.final_state);
        return 0;
    }

    Result best_switch{}, best_engine{};
    for (std::uint64_t r = 0; r < repeat; ++r) {
        const Result s = run_switch(updates);
        const Result e = run_engine(updates);
        if (r == 0 || s.ns_per_update < best_switch.ns_per_update) best_switch = s;
        if (r == 0 || e.ns_per_update < best_engine.ns_per_update) best_engine = e;
    }

    const bool same = best_switch.ctx.acc == best_engine.ctx.acc &&
                      best_switch.ctx.transitions == best_engine.ctx.transitions &&
                      std::strcmp(best_switch.final_state, best_engine.final_state) == 0;
    std::printf("bench_hsm switch_ns=%.3f hsm_ns=%.3f ratio=%.3f updates=%llu repeat=%llu transitions=%u final=%s\n",
                best_switch.ns_per_update, best_engine.ns_per_update,
                best_engine.ns_per_update / best_switch.ns_per_update, static_cast<unsigned long long>(updates),
                static_cast<unsigned long long>(repeat), static_cast<unsigned>(best_engine.ctx.transitions),
                best_engine.final_state);
    if (!same) {
        std::fprintf(stderr, "bench_hsm: the machines disagree: switch acc=%u transitions=%u final=%s, hsm acc=%u transitions=%u final=%s\n",
                     static_cast<unsigned>(best_switch.ctx.acc), static_cast<unsigned>(best_switch.ctx.transitions),
                     best_switch.final_state, static_cast<unsigned>(best_engine.ctx.acc),
                     static_cast<unsigned>(best_engine.ctx.transitions), best_engine.final_state);
        return 1;
    }
    return 0;
}

// SPDX-License-Identifier: MIT
// Zero heap allocations on the per-tick path. This program replaces the global operator
// new/delete and glibc's malloc family with counting versions, then runs a machine for
// 10,000 updates and the Controller of every strategy (and one with an observer attached) for
// 10,000 ticks, and asserts that nothing was allocated meanwhile.
#include <catch2/catch.hpp>

#include <array>
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <new>
#include <utility>

#include "swarmbot/controller.hpp"
#include "swarmbot/hal.hpp"
#include "swarmbot/hsm/machine.hpp"
#include "swarmbot/hsm/observer.hpp"
#include "swarmbot/hsm/recorder.hpp"
#include "swarmbot/random.hpp"
#include "swarmbot/strategies.hpp"
#include "synthetic_feed.hpp"  // firmware/cortex_m4: the firmware's own sensor stream

// ---- counting allocator -------------------------------------------------------------------
extern "C" {
// glibc's own entry points, which the replacements forward to.
void* __libc_malloc(std::size_t);
void* __libc_calloc(std::size_t, std::size_t);
void* __libc_realloc(void*, std::size_t);
void* __libc_memalign(std::size_t, std::size_t);
void __libc_free(void*);
}

namespace {
struct Counters {
    std::size_t mallocs = 0;  // malloc, calloc, realloc, aligned allocations
    std::size_t news = 0;     // every global operator new
};
Counters counters;
}  // namespace

extern "C" void* malloc(std::size_t n) noexcept {
    ++counters.mallocs;
    return __libc_malloc(n);
}
extern "C" void* calloc(std::size_t count, std::size_t n) noexcept {
    ++counters.mallocs;
    return __libc_calloc(count, n);
}
extern "C" void* realloc(void* p, std::size_t n) noexcept {
    ++counters.mallocs;
    return __libc_realloc(p, n);
}
extern "C" void* aligned_alloc(std::size_t alignment, std::size_t n) noexcept {
    ++counters.mallocs;
    return __libc_memalign(alignment, n);
}
extern "C" void free(void* p) noexcept { __libc_free(p); }

namespace {
void* counted_new(std::size_t n, std::size_t alignment = alignof(std::max_align_t)) {
    ++counters.news;
    if (n == 0) n = 1;
    void* p = alignment > alignof(std::max_align_t) ? __libc_memalign(alignment, n) : __libc_malloc(n);
    if (p == nullptr) std::abort();  // built without exceptions: no std::bad_alloc
    return p;
}
}  // namespace

void* operator new(std::size_t n) { return counted_new(n); }
void* operator new[](std::size_t n) { return counted_new(n); }
void* operator new(std::size_t n, std::align_val_t a) { return counted_new(n, static_cast<std::size_t>(a)); }
void* operator new[](std::size_t n, std::align_val_t a) { return counted_new(n, static_cast<std::size_t>(a)); }
void* operator new(std::size_t n, const std::nothrow_t&) noexcept { return counted_new(n); }
void* operator new[](std::size_t n, const std::nothrow_t&) noexcept { return counted_new(n); }
void operator delete(void* p) noexcept { __libc_free(p); }
void operator delete[](void* p) noexcept { __libc_free(p); }
void operator delete(void* p, std::size_t) noexcept { __libc_free(p); }
void operator delete[](void* p, std::size_t) noexcept { __libc_free(p); }
void operator delete(void* p, std::align_val_t) noexcept { __libc_free(p); }
void operator delete[](void* p, std::align_val_t) noexcept { __libc_free(p); }
void operator delete(void* p, std::size_t, std::align_val_t) noexcept { __libc_free(p); }
void operator delete[](void* p, std::size_t, std::align_val_t) noexcept { __libc_free(p); }

namespace {
// Allocations made while `f` runs. Read before any assertion (Catch itself may allocate).
template <class F>
Counters allocations_during(F&& f) {
    const Counters before = counters;
    f();
    return {counters.mallocs - before.mallocs, counters.news - before.news};
}

// ---- a machine with every engine feature on the per-tick path ------------------------------
namespace hsm = swarmbot::hsm;

struct Ctx {
    swarmbot::Random random{42};
    swarmbot::ActuatorCommands commands{};
    std::uint32_t work = 0;
};

struct Search;
struct Phototaxis;
struct Avoid;
struct Grip;
struct Connected;
struct SafeStop;

struct Search {
    static constexpr const char* name = "Search";
    using transitions = hsm::transitions<Grip>;
    template <class C>
    void update(Ctx& ctx, C& ctl) {
        if (ctx.random.chance(0.05f)) ctl.template transit<Grip>();
    }
};
struct Phototaxis {
    static constexpr const char* name = "Phototaxis";
    using transitions = hsm::transitions<Avoid>;
    template <class C>
    void update(Ctx& ctx, C& ctl) {
        ctx.commands.left_track_speed = ctx.random.uniform(0.0f, 0.1f);
        if (ctx.random.chance(0.2f)) ctl.template transit<Avoid>();
    }
};
struct Avoid {
    static constexpr const char* name = "Avoid";
    using transitions = hsm::transitions<Phototaxis>;
    template <class C>
    void update(Ctx& ctx, C& ctl) {
        ctx.commands.left_track_speed = -0.05f;
        if (ctx.random.chance(0.3f)) ctl.template transit<Phototaxis>();
    }
};
struct Grip {
    static constexpr const char* name = "Grip";
    using transitions = hsm::transitions<Connected, Search>;
    template <class C>
    void enter(Ctx& ctx, C&) { ctx.commands.gripper = swarmbot::GripperCommand::close; }
    template <class C>
    void update(Ctx& ctx, C& ctl) {
        if (ctx.random.chance(0.5f)) {
            ctl.template transit<Connected>();
        } else {
            ctl.template transit<Search>();
        }
    }
    void exit(Ctx& ctx) { ctx.work += 1; }
};
struct Connected {
    static constexpr const char* name = "Connected";
    using transitions = hsm::transitions<Search>;
    template <class C>
    void update(Ctx& ctx, C& ctl) {
        ctx.work += 2;
        if (ctx.random.chance(0.1f)) ctl.template transit<Search>();
    }
};
struct SafeStop {
    static constexpr const char* name = "Safe Stop";
    template <class C>
    void enter(Ctx& ctx, C&) { ctx.commands = swarmbot::ActuatorCommands::safe(); }
};

using Tree = hsm::tree<hsm::composite<Search, hsm::leaf<Phototaxis>, hsm::leaf<Avoid>>, hsm::leaf<Grip>,
                       hsm::leaf<Connected>, hsm::leaf<SafeStop>>;
using Machine = hsm::Machine<Ctx, Tree, Search, SafeStop, hsm::history, hsm::Recorder>;

constexpr int updates = 10'000;
}  // namespace

TEST_CASE("the allocation counters see allocations") {
    // Proves the replacements are in effect, so that a zero below means something.
    const Counters c = allocations_during([] {
        int* volatile p = new int(1);
        delete p;
        void* volatile q = std::malloc(16);
        std::free(q);
    });
    CHECK(c.news == 1);
    CHECK(c.mallocs == 1);  // operator new forwards to glibc directly: only malloc counts here
}

TEST_CASE("a machine allocates nothing over 10,000 updates, transitions and faults included") {
    Ctx ctx;
    Machine machine;
    hsm::Recorder recorder;
    machine.set_observer(&recorder);
    std::uint32_t transitions_seen = 0;
    std::uint32_t faults = 0;
    const Counters c = allocations_during([&] {
        machine.start(ctx);
        hsm::StateId last = machine.active();
        for (int i = 0; i < updates; ++i) {
            if (i % 1000 == 500) {
                machine.enter_fault(ctx);
                ++faults;
            } else if (machine.in_fault()) {
                machine.clear_fault(ctx);
            }
            machine.update(ctx);
            if (machine.active() != last) ++transitions_seen;
            last = machine.active();
        }
    });
    CHECK(c.news == 0);
    CHECK(c.mallocs == 0);
    // The run exercised the engine: many transitions and every fault escape.
    CHECK(transitions_seen > 1000);
    CHECK(faults == 10);
    CHECK_FALSE(machine.transition_chain_overflowed());
}

namespace {
// The firmware's stub HAL: readings from the synthetic feed, commands kept.
class FeedHal {
public:
    explicit FeedHal(std::uint64_t seed) : feed_(seed) {}
    swarmbot::HalStatus configure() { return {}; }
    swarmbot::HalStatus activate() { return {}; }
    swarmbot::HalStatus deactivate() { return {}; }
    swarmbot::HalStatus read(swarmbot::SensorSnapshot& s) {
        feed_.fill(s);
        return {};
    }
    swarmbot::HalStatus write(const swarmbot::ActuatorCommands& c) {
        last = c;
        return {};
    }
    swarmbot::HalStatus status() const { return {}; }
    swarmbot::ActuatorCommands last{};

private:
    sbot_firmware::SyntheticFeed feed_;
};
}  // namespace

TEMPLATE_TEST_CASE("a Controller allocates nothing over 10,000 ticks, from its start and from every state", "",
                   swarmbot::strategies::Independent, swarmbot::strategies::Basic, swarmbot::strategies::Preemptive,
                   swarmbot::strategies::Coordination) {
    using Controller = swarmbot::Controller<TestType, FeedHal>;
    using States = typename Controller::machine_type::states;
    constexpr std::size_t state_count = Controller::machine_type::state_count;
    constexpr int ticks_per_start_state = 1000;

    FeedHal hal(1);
    Controller controller(hal, swarmbot::controller_seed(1, 0));
    std::array<bool, state_count> visited{};
    std::uint32_t safe_stops = 0;
    auto run = [&](int ticks) {
        for (int i = 0; i < ticks; ++i) {
            controller.tick();
            visited[controller.machine().active()] = true;
            if (controller.safe_stopped()) ++safe_stops;
        }
    };
    const Counters c = allocations_during([&] {
        controller.start();
        run(updates);
        // The random feed rarely leads far into self-assembly: also start in every state (the
        // test hook) so that each state's entry and update run here.
        [&]<std::size_t... I>(std::index_sequence<I...>) {
            ((controller.template start_in<swarmbot::hsm::at_t<I, States>>(), run(ticks_per_start_state)), ...);
        }(std::make_index_sequence<state_count>{});
    });
    CHECK(c.news == 0);
    CHECK(c.mallocs == 0);
    std::size_t states_visited = 0;
    for (bool v : visited) states_visited += v ? 1 : 0;
    INFO(states_visited << " of " << state_count << " states active after a tick, " << safe_stops << " safe-stop ticks");
    CHECK(states_visited >= 3);  // the run went through several states...
    CHECK(safe_stops > 0);       // ...and through the fault escape
    CHECK(controller.ticks() == static_cast<std::uint64_t>(updates + ticks_per_start_state * static_cast<int>(state_count)));
}

TEST_CASE("a Controller with an attached observer allocates nothing over 10,000 ticks") {
    using Log = swarmbot::hsm::TransitionLog<16>;
    FeedHal hal(1);
    swarmbot::Controller<swarmbot::strategies::Coordination, FeedHal, Log> controller(hal, swarmbot::controller_seed(1, 0));
    Log log;
    controller.set_observer(&log);
    const Counters c = allocations_during([&] {
        controller.start();
        for (int i = 0; i < updates; ++i) controller.tick();
    });
    CHECK(c.news == 0);
    CHECK(c.mallocs == 0);
    CHECK(log.total() > Log::capacity);  // the ring wrapped: the observer ran throughout
}

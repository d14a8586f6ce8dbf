// SPDX-License-Identifier: MIT
#pragma once
// Observers of a machine: the Machine's last template parameter (default no_observer). An
// observer is a type with any of these hooks, called with the machine's context:
//
//   void on_transition(const Ctx&, StateId from, StateId to);  // before the transition's exits
//   void on_enter(const Ctx&, StateId state);                   // before the state's entry action
//   void on_exit(const Ctx&, StateId state);                    // after the state's exit action
//
// `from` is the active leaf (no_state for start()), `to` the leaf the transition ends in (the
// requested target followed through initial children). The fault escape and its resume are
// transitions. Hooks an observer lacks are not called; with no_observer the machine holds no
// pointer and emits no code for observation (if constexpr), so an unobserved machine pays nothing.
// The machine holds the observer by pointer (Machine::set_observer), never owns or allocates it.

#include <array>
#include <concepts>
#include <cstddef>
#include <cstdint>
#include <type_traits>

#include "swarmbot/hsm/tree.hpp"

namespace swarmbot::hsm {

// The default observer: nothing is stored and nothing is called.
struct no_observer {};

// Which hooks observer type O provides for a machine with context Context.
template <class O, class Context>
concept observes_transitions = requires(O& o, const Context& c, StateId s) { o.on_transition(c, s, s); };
template <class O, class Context>
concept observes_entries = requires(O& o, const Context& c, StateId s) { o.on_enter(c, s); };
template <class O, class Context>
concept observes_exits = requires(O& o, const Context& c, StateId s) { o.on_exit(c, s); };

// What a machine with context Context accepts as its Observer parameter.
template <class O, class Context>
concept machine_observer = std::is_same_v<O, no_observer> || observes_transitions<O, Context> ||
                           observes_entries<O, Context> || observes_exits<O, Context>;

// The context's `tick` member (ControlContext carries the controller's tick), or 0 without one.
template <class Context>
constexpr std::uint64_t tick_of(const Context& c) {
    if constexpr (requires { static_cast<std::uint64_t>(c.tick); }) {
        return static_cast<std::uint64_t>(c.tick);
    } else {
        return 0;
    }
}

// One entry of a TransitionLog: the transition from leaf `from` to leaf `to` in tick `tick`.
struct LoggedTransition {
    std::uint64_t tick = 0;
    StateId from = no_state;
    StateId to = no_state;
    friend constexpr bool operator==(const LoggedTransition&, const LoggedTransition&) = default;
};

// The last N transitions of a machine, with the tick each happened in (tick_of): a fixed ring,
// oldest overwritten first. Names: Machine::state_path(entry.from, buf, size).
template <std::size_t N>
class TransitionLog {
    static_assert(N > 0, "hsm: a TransitionLog holds at least one transition");

public:
    static constexpr std::size_t capacity = N;

    template <class Context>
    constexpr void on_transition(const Context& c, StateId from, StateId to) {
        ring_[total_ % N] = LoggedTransition{tick_of(c), from, to};
        ++total_;
    }

    // Transitions held (at most N); entry 0 is the oldest held.
    constexpr std::size_t size() const { return total_ < N ? static_cast<std::size_t>(total_) : N; }
    // Transitions seen since construction or clear(), including those overwritten.
    constexpr std::uint64_t total() const { return total_; }
    constexpr const LoggedTransition& operator[](std::size_t i) const { return ring_[(total_ - size() + i) % N]; }
    constexpr void clear() { total_ = 0; }

private:
    std::array<LoggedTransition, N> ring_{};
    std::uint64_t total_ = 0;
};

// Forwards each transition to a plain function with a user pointer (e.g. to a serial log).
template <class Context>
struct TransitionCallback {
    void (*function)(void* user, const Context& c, StateId from, StateId to) = nullptr;
    void* user = nullptr;

    void on_transition(const Context& c, StateId from, StateId to) const {
        if (function != nullptr) function(user, c, from, to);
    }
};

}  // namespace swarmbot::hsm

// SPDX-License-Identifier: MIT
#pragma once
// A fixed-capacity log of a machine's enter/exit/transition events, for tests that assert
// exact sequences: an observer (observer.hpp) that takes every hook. Use it as the machine's
// Observer parameter and attach with Machine::set_observer(&recorder); detach with nullptr. No heap.

#include <array>
#include <cstddef>
#include <cstdint>

#include "swarmbot/hsm/tree.hpp"

namespace swarmbot::hsm {

enum class EventKind : std::uint8_t { enter, exit, transition };

struct Event {
    EventKind kind = EventKind::enter;
    StateId state = no_state;   // entered / exited state, or the transition's source leaf
    StateId target = no_state;  // the leaf the transition ends in (transition events only)

    friend constexpr bool operator==(const Event&, const Event&) = default;
};

constexpr Event entered(StateId s) { return {EventKind::enter, s, no_state}; }
constexpr Event exited(StateId s) { return {EventKind::exit, s, no_state}; }
constexpr Event transited(StateId from, StateId to) { return {EventKind::transition, from, to}; }

class Recorder {
public:
    static constexpr std::size_t capacity = 256;

    constexpr void record(const Event& e) {
        if (count_ < capacity) {
            events_[count_++] = e;
        } else {
            ++dropped_;
        }
    }
    template <class Context>
    constexpr void on_transition(const Context&, StateId from, StateId to) {
        record(transited(from, to));
    }
    template <class Context>
    constexpr void on_enter(const Context&, StateId s) {
        record(entered(s));
    }
    template <class Context>
    constexpr void on_exit(const Context&, StateId s) {
        record(exited(s));
    }
    constexpr void clear() {
        count_ = 0;
        dropped_ = 0;
    }
    constexpr std::size_t size() const { return count_; }
    constexpr std::size_t dropped() const { return dropped_; }
    constexpr const Event& operator[](std::size_t i) const { return events_[i]; }
    constexpr const Event* begin() const { return events_.data(); }
    constexpr const Event* end() const { return events_.data() + count_; }

private:
    std::array<Event, capacity> events_{};
    std::size_t count_ = 0;
    std::size_t dropped_ = 0;
};

}  // namespace swarmbot::hsm

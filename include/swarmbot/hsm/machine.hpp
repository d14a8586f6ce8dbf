// SPDX-License-Identifier: MIT
#pragma once
// A generic hierarchical state machine: states are types, a machine is an instance.
//
// A state is a plain struct (it may hold data; each machine owns one object of each state):
//
//   struct Heating {
//       static constexpr const char* name = "Heating";          // required: diagrams and logs
//       using transitions = hsm::transitions<Idle, Heating>;    // optional: the declared edges
//       void enter(Ctx& ctx);                                          // optional, or:
//       template <class Control> void enter(Ctx& ctx, Control& ctl);   //   one that may request
//       template <class Control> void update(Ctx& ctx, Control& ctl);  // optional
//       void exit(Ctx& ctx);                                           // optional
//   };
//
// A state may stand in for another: `struct Careful : Heating { using replaces = Heating; ... };`
// in a tree that has Careful where Heating was (hsm/edit.hpp's replace_t) receives every
// transition, query and state<Heating>() addressed to Heating, so a variant needs no copy of the
// states that lead to it.
//
// Inside enter/update a state requests a transition with `hsm::transit<Idle>(ctl)` (the same as
// `ctl.template transit<Idle>()`).
// Two compile-time checks guard every request: the target must be a state of this machine,
// and it must be listed in the requesting state's `transitions`, so the printed diagram
// (diagram.hpp) is exactly the set of transitions the code can take. `Control::has<S>` tells a
// state whether S exists in this machine, so one state type can serve several machines (a
// transition to a state that a configuration leaves out is skipped with `if constexpr`).
//
// Semantics
// - update(ctx) runs the update of every state on the active path, outermost first. When one
//   of them requests a transition, the inner ones are skipped, and the transition runs after
//   the update returns.
// - A transition from the active leaf L to target T exits states innermost first up to the
//   lowest common ancestor of L and T, then enters states outermost first down to T and on
//   through initial children to a leaf. Transitions are external: a transition to the active
//   leaf itself or to one of its ancestors exits and re-enters that state (a self-transition
//   re-enters the state, running exit then enter).
// - A transition requested in an entry action is taken after the entry chain that was running
//   has reached its leaf (so every entered state is entered completely); if several entry
//   actions of one chain request, the last request wins. One update() (or start, enter_fault,
//   clear_fault) takes at most `max_transition_chain` transitions; past that the machine stays
//   in the state it reached
//   and `transition_chain_overflowed()` becomes true (a bug in the states, never a hang).
//   Requests made in exit actions are not possible (exit gets no Control).
// - Fault escape: enter_fault(ctx) leaves any state for the designated Fault state (a leaf at
//   the top level); clear_fault(ctx) returns to the designated Resume state, or with
//   `hsm::history` to the leaf that was active when the fault came. While in fault, update()
//   runs only the Fault state's update.
// - Observation (observer.hpp): the Observer parameter's hooks see every transition (start
//   included), entry and exit; with the default no_observer none of that code exists.
// - Every transition a state can request is compiled to its own sequence of exit and entry calls
//   (one for each active leaf and declared target: path_of() evaluated at compile time), so that
//   taking it walks no table; only the fault escape and its resume find their path at run time.
// - Nothing allocates, throws, or uses RTTI or virtual dispatch.

#include <array>
#include <cstddef>
#include <cstdint>
#include <tuple>
#include <type_traits>
#include <utility>

#include "swarmbot/hsm/observer.hpp"
#include "swarmbot/hsm/tree.hpp"
#include "swarmbot/hsm/type_list.hpp"

namespace swarmbot::hsm {

template <class... Targets>
using transitions = type_list<Targets...>;

// A declared transition that carries a label (Label::name), e.g. the rule that adds it to a
// machine; it works as a plain target, and diagrams draw it dashed and labelled.
template <class Target, class Label>
struct labelled {};

// Tag for the Resume parameter: return to the leaf that was active when the fault came.
struct history {};
// Tag for the Fault parameter: this machine has no fault state.
struct no_fault {};

namespace detail {
template <class S>
struct declared_transitions {
    using type = type_list<>;
};
template <class S>
    requires requires { typename S::transitions; }
struct declared_transitions<S> {
    using type = typename S::transitions;
};
}  // namespace detail

template <class S>
using declared_transitions_t = typename detail::declared_transitions<S>::type;

namespace detail {
template <class S, class T>
concept replaces = requires { typename S::replaces; } && std::is_same_v<typename S::replaces, T>;
template <class T, class List>
struct stand_in {
    using type = T;
};
template <class T, class S, class... Ss>
struct stand_in<T, type_list<S, Ss...>> {
    using type = std::conditional_t<replaces<S, T>, S, typename stand_in<T, type_list<Ss...>>::type>;
};
}  // namespace detail

// The state of `States` that stands in for T: the one declaring `using replaces = T;`, else T.
template <class T, class States>
using stand_in_t = typename detail::stand_in<T, States>::type;

namespace detail {
template <class T>
struct edge_target {
    using type = T;
    static constexpr const char* label = nullptr;
};
template <class T, class L>
struct edge_target<labelled<T, L>> {
    using type = T;
    static constexpr const char* label = L::name;
};
template <class List>
struct targets_of;
template <class... Ts>
struct targets_of<type_list<Ts...>> {
    using type = type_list<typename edge_target<Ts>::type...>;
};
}  // namespace detail

// The target states a state declares, labels stripped.
template <class S>
using declared_targets_t = typename detail::targets_of<declared_transitions_t<S>>::type;

template <class Machine, class From>
class Control;

template <class Context, class Tree, class Initial, class Fault = no_fault, class Resume = history,
          class Observer = no_observer>
class Machine {
    using info = tree_info<Tree>;
    static_assert(machine_observer<Observer, Context>,
                  "hsm: the observer has none of on_transition, on_enter, on_exit for this context");

public:
    using context_type = Context;
    using states = typename info::states;
    static constexpr std::size_t state_count = info::size;
    static constexpr std::size_t max_transition_chain = 8;

    // A state that declares `using replaces = T;` stands in for T: requests, queries and
    // state<T>() addressed to T reach it (hsm/edit.hpp's replace_t puts it in T's place).
    template <class S>
    using resolved = stand_in_t<S, states>;
    template <class S>
    static constexpr bool contains = contains_v<resolved<S>, states>;
    template <class S>
    static constexpr StateId id_of = static_cast<StateId>(index_of_v<resolved<S>, states>);

    static constexpr bool has_fault = !std::is_same_v<Fault, no_fault>;
    using observer_type = Observer;
    static constexpr bool observed = !std::is_same_v<Observer, no_observer>;

    static_assert(contains<Initial>, "hsm: the initial state is not a state of this machine");

    // ---- compile-time introspection ----
    static constexpr StateId parent(StateId s) { return info::tables.parent[s]; }
    static constexpr StateId initial_child(StateId s) { return info::tables.initial_child[s]; }
    static constexpr bool is_leaf(StateId s) { return info::tables.initial_child[s] == no_state; }
    static constexpr std::uint8_t depth(StateId s) { return info::tables.depth[s]; }
    static constexpr const char* state_name(StateId s) { return names_[s]; }
    static constexpr StateId initial_state() { return id_of<Initial>; }
    // The leaf a transition to `s` ends in: s, then its initial children down to a leaf.
    static constexpr StateId leaf_of(StateId s) {
        while (!is_leaf(s)) s = initial_child(s);
        return s;
    }
    static constexpr StateId fault_state() {
        if constexpr (has_fault) {
            return id_of<Fault>;
        } else {
            return no_state;
        }
    }

    // ---- lifecycle ----
    Machine() = default;

    // Enter the initial state (and its initial descendants).
    void start(Context& ctx) { start_at<id_of<Initial>>(ctx); }
    // Test hook and configuration point: enter the machine directly in state S.
    template <class S>
    void start(Context& ctx) {
        static_assert(contains<S>, "hsm: start state is not a state of this machine");
        start_at<id_of<S>>(ctx);
    }

    void update(Context& ctx) {
        if (active_ == no_state) return;
        if (in_fault_) {
            if constexpr (has_fault) update_one<id_of<Fault>>(ctx);
            if (pending_ != no_state) settle(ctx, 0);
        } else {
            visit(active_, [&]<std::size_t I>() {
                if constexpr (is_leaf(I)) {
                    update_path<I>(ctx);
                    if (pending_ != no_state) settle_from<I>(ctx, 0);  // most updates request nothing
                }
            });
        }
    }

    void enter_fault(Context& ctx) {
        static_assert(has_fault, "hsm: this machine has no fault state");
        if constexpr (has_fault) {
            static_assert(info::tables.parent[id_of<Fault>] == no_state && info::tables.initial_child[id_of<Fault>] == no_state,
                          "hsm: the fault state must be a top-level leaf");
            if (in_fault_ || active_ == no_state) return;
            saved_ = active_;
            in_fault_ = true;
            go(ctx, id_of<Fault>);
            if (pending_ != no_state) settle(ctx, 0);
        }
    }

    void clear_fault(Context& ctx) {
        if constexpr (has_fault) {
            if (!in_fault_) return;
            in_fault_ = false;
            StateId target = saved_;
            if constexpr (!std::is_same_v<Resume, history>) target = id_of<Resume>;
            go(ctx, target);
            if (pending_ != no_state) settle(ctx, 0);
        }
    }

    // ---- queries ----
    // True if S is the active leaf or one of its ancestors.
    template <class S>
    bool is() const {
        static_assert(contains<S>, "hsm: is<S>() with a state that is not in this machine");
        // Pre-order ids: S's subtree is the ids [id, id + subtree_size); no_state lies beyond every one.
        return static_cast<unsigned>(active_ - id_of<S>) < info::tables.subtree_size[id_of<S>];
    }
    StateId active() const { return active_; }
    const char* active_name() const { return active_ == no_state ? "(not started)" : names_[active_]; }
    // The full path of state `s` from its top-level ancestor, joined by " / " ("Lead / Rotate"),
    // written to out[0, size) and always terminated; returns the length it needed (as snprintf).
    static std::size_t state_path(StateId s, char* out, std::size_t size) {
        std::array<StateId, state_count> chain{};
        std::size_t depth_n = 0;
        for (StateId a = s; a != no_state && depth_n < state_count; a = parent(a)) chain[depth_n++] = a;
        std::size_t n = 0;
        const auto put = [&](const char* text) {
            for (; *text != '\0'; ++text, ++n)
                if (n + 1 < size) out[n] = *text;
        };
        if (depth_n == 0) put("(not started)");
        while (depth_n > 0) {
            put(names_[chain[--depth_n]]);
            if (depth_n > 0) put(" / ");
        }
        if (size > 0) out[n < size ? n : size - 1] = '\0';
        return n;
    }
    // state_path() of the active leaf.
    std::size_t active_path(char* out, std::size_t size) const { return state_path(active_, out, size); }
    bool in_fault() const { return in_fault_; }
    bool transition_chain_overflowed() const { return overflowed_; }

    // The state objects (their data), e.g. for memory shared across states or for tests.
    template <class S>
    resolved<S>& state() {
        return std::get<id_of<S>>(objects_);
    }
    template <class S>
    const resolved<S>& state() const {
        return std::get<id_of<S>>(objects_);
    }

    // Attach the observer (nullptr detaches); the machine does not own it.
    void set_observer(Observer* o)
        requires observed
    {
        observer_ = o;
    }
    Observer* observer() const
        requires observed
    {
        return observer_;
    }

private:
    template <class M, class F>
    friend class Control;

    template <std::size_t I>
    using state_at = at_t<I, states>;

    static constexpr std::array<const char*, state_count> names_ =
        []<std::size_t... I>(std::index_sequence<I...>) {
            return std::array<const char*, state_count>{state_at<I>::name...};
        }(std::make_index_sequence<state_count>{});

    // Run f.template operator()<I>() for the state whose runtime id is `id`.
    template <class F>
    static void visit(StateId id, F&& f) {
        [&]<std::size_t... I>(std::index_sequence<I...>) {
            // The fold's value only stops the search; cast away so clang's -Wunused-value stays quiet.
            static_cast<void>(((id == I ? (f.template operator()<I>(), true) : false) || ...));
        }(std::make_index_sequence<state_count>{});
    }

    template <std::size_t I>
    void update_path(Context& ctx) {
        constexpr StateId up = info::tables.parent[I];
        if constexpr (up != no_state) {
            update_path<up>(ctx);
            if (pending_ != no_state) return;
        }
        update_one<I>(ctx);
    }

    template <std::size_t I>
    void update_one(Context& ctx) {
        using S = state_at<I>;
        auto& s = std::get<I>(objects_);
        if constexpr (requires(Control<Machine, S>& c) { s.update(ctx, c); }) {
            Control<Machine, S> ctl{*this};
            s.update(ctx, ctl);
        }
    }

    template <std::size_t I>
    void call_enter(Context& ctx) {
        if constexpr (observes_entries<Observer, Context>) {
            if (observer_ != nullptr) observer_->on_enter(std::as_const(ctx), static_cast<StateId>(I));
        }
        using S = state_at<I>;
        auto& s = std::get<I>(objects_);
        if constexpr (requires(Control<Machine, S>& c) { s.enter(ctx, c); }) {
            Control<Machine, S> ctl{*this};
            s.enter(ctx, ctl);
        } else if constexpr (requires { s.enter(ctx); }) {
            s.enter(ctx);
        }
    }

    template <std::size_t I>
    void call_exit(Context& ctx) {
        auto& s = std::get<I>(objects_);
        if constexpr (requires { s.exit(ctx); }) s.exit(ctx);
        if constexpr (observes_exits<Observer, Context>) {
            if (observer_ != nullptr) observer_->on_exit(std::as_const(ctx), static_cast<StateId>(I));
        }
    }

    void notify_transition(const Context& ctx, StateId from, StateId target) {
        if constexpr (observes_transitions<Observer, Context>) {
            if (observer_ != nullptr) observer_->on_transition(ctx, from, leaf_of(target));
        }
    }

    static constexpr bool is_ancestor_or_self(StateId ancestor, StateId s) {
        for (; s != no_state; s = parent(s)) {
            if (s == ancestor) return true;
        }
        return false;
    }

    // What one transition from leaf `from` (no_state: start) to `target` exits and enters.
    struct Path {
        std::array<StateId, state_count> exits{};    // innermost first
        std::size_t exit_count = 0;
        std::array<StateId, state_count> entries{};  // outermost first, on through initial children
        std::size_t entry_count = 0;
        StateId leaf = no_state;                      // where it ends
    };

    // The semantics of a transition, in one place: exit up to the lowest common ancestor (and
    // external: a target that is `from` or one of its ancestors is exited too), then enter down
    // to the target and through initial children to a leaf. Evaluated at compile time for every
    // transition a state can request; at run time only for the fault escape.
    static constexpr Path path_of(StateId from, StateId target) {
        Path p{};
        StateId s = from;
        while (s != no_state && (s == target || !is_ancestor_or_self(s, target))) {
            p.exits[p.exit_count++] = s;
            s = parent(s);
        }
        std::array<StateId, state_count> up{};
        std::size_t n = 0;
        for (StateId a = target; a != s; a = parent(a)) up[n++] = a;
        while (n > 0) p.entries[p.entry_count++] = up[--n];
        StateId leaf_id = target;
        while (!is_leaf(leaf_id)) {
            leaf_id = initial_child(leaf_id);
            p.entries[p.entry_count++] = leaf_id;
        }
        p.leaf = leaf_id;
        return p;
    }

    // The transition from leaf From to Target, its exits and entries unrolled.
    template <StateId From, StateId Target>
    void go(Context& ctx) {
        static constexpr Path p = path_of(From, Target);
        notify_transition(ctx, From, Target);
        [&]<std::size_t... K>(std::index_sequence<K...>) {
            (call_exit<p.exits[K]>(ctx), ...);
        }(std::make_index_sequence<p.exit_count>{});
        active_ = no_state;
        [&]<std::size_t... K>(std::index_sequence<K...>) {
            (call_enter<p.entries[K]>(ctx), ...);
        }(std::make_index_sequence<p.entry_count>{});
        active_ = p.leaf;
    }

    // The same transition from the active leaf, chosen at run time (the fault escape and resume).
    void go(Context& ctx, StateId target) {
        const Path p = path_of(active_, target);
        notify_transition(ctx, active_, target);
        for (std::size_t k = 0; k < p.exit_count; ++k) visit(p.exits[k], [&]<std::size_t I>() { call_exit<I>(ctx); });
        active_ = no_state;
        for (std::size_t k = 0; k < p.entry_count; ++k) visit(p.entries[k], [&]<std::size_t I>() { call_enter<I>(ctx); });
        active_ = p.leaf;
    }

    template <StateId Target>
    void start_at(Context& ctx) {
        active_ = no_state;
        in_fault_ = false;
        overflowed_ = false;
        pending_ = no_state;
        go<no_state, Target>(ctx);
        if (pending_ != no_state) settle_from<leaf_of(Target)>(ctx, 0);
    }

    // Every target that a state on leaf L's path (L and its ancestors) declares, each once: what
    // an update or an entry action can request while L is the active leaf.
    struct Targets {
        std::array<StateId, state_count> ids{};
        std::size_t count = 0;
    };
    template <class... Ts>
    static constexpr void mark_declared(std::array<bool, state_count>& row, type_list<Ts...>) {
        (
            [&] {
                if constexpr (contains<Ts>) row[id_of<Ts>] = true;
            }(),
            ...);
    }
    // declares_[s][t]: state s declares a transition to t.
    static constexpr std::array<std::array<bool, state_count>, state_count> declares_ =
        []<std::size_t... I>(std::index_sequence<I...>) {
            std::array<std::array<bool, state_count>, state_count> d{};
            (mark_declared(d[I], declared_targets_t<state_at<I>>{}), ...);
            return d;
        }(std::make_index_sequence<state_count>{});
    static constexpr Targets targets_from(StateId leaf_id) {
        Targets t{};
        for (std::size_t to = 0; to < state_count; ++to) {
            bool declared = false;
            for (StateId s = leaf_id; s != no_state; s = parent(s)) declared = declared || declares_[s][to];
            if (declared) t.ids[t.count++] = static_cast<StateId>(to);
        }
        return t;
    }

    // Take the pending transition and those its entry actions request, leaf L being active and
    // `chain` transitions taken so far; each request's path was fixed at compile time. Inlined
    // where an update requests; the rare chains that entry actions request continue out of line.
    template <StateId L>
    [[gnu::always_inline]] inline void settle_from(Context& ctx, std::size_t chain) {
        if (chain == max_transition_chain) {
            pending_ = no_state;
            overflowed_ = true;
            return;
        }
        const StateId target = pending_;
        pending_ = no_state;
        static constexpr Targets t = targets_from(L);
        const bool taken = [&]<std::size_t... K>(std::index_sequence<K...>) {
            return ((target == t.ids[K] ? (take<L, t.ids[K]>(ctx, chain + 1), true) : false) || ...);
        }(std::make_index_sequence<t.count>{});
        if (!taken) {  // only a request made while in fault from a state off L's path
            go(ctx, target);
            if (pending_ != no_state) settle(ctx, chain + 1);
        }
    }

    template <StateId L, StateId Target>
    [[gnu::always_inline]] inline void take(Context& ctx, std::size_t chain) {
        go<L, Target>(ctx);
        if (pending_ != no_state) continue_from<leaf_of(Target)>(ctx, chain);
    }

    template <StateId L>
    [[gnu::noinline]] void continue_from(Context& ctx, std::size_t chain) {
        settle_from<L>(ctx, chain);
    }

    // settle_from() for the active leaf, chosen at run time (after the fault escape and resume).
    void settle(Context& ctx, std::size_t chain) {
        visit(active_, [&]<std::size_t I>() {
            if constexpr (is_leaf(I)) settle_from<I>(ctx, chain);
        });
    }

    as_tuple_t<states> objects_{};
    StateId active_ = no_state;
    StateId pending_ = no_state;
    StateId saved_ = no_state;
    bool in_fault_ = false;
    bool overflowed_ = false;
    // Observer* when observed; otherwise an empty member that takes no storage.
    [[no_unique_address]] std::conditional_t<observed, Observer*, no_observer> observer_{};
};

// What a state sees of its machine while it runs: transition requests, and queries.
template <class M, class From>
class Control {
public:
    explicit Control(M& machine) : machine_(machine) {}

    template <class To>
    void transit() {
        static_assert(M::template contains<To>, "hsm: transition target is not a state of this machine");
        static_assert(contains_v<To, declared_targets_t<From>>,
                      "hsm: transition is not declared in the source state's `transitions` list");
        machine_.pending_ = M::template id_of<To>;
    }

    // Whether state S exists in this machine (for states shared between configurations).
    template <class S>
    static constexpr bool has = M::template contains<S>;

    template <class S>
    S& state() {
        return machine_.template state<S>();
    }
    template <class S>
    bool is() const {
        return machine_.template is<S>();
    }
    bool transition_requested() const { return machine_.pending_ != no_state; }

private:
    M& machine_;
};

// Request a transition to To from a state's enter or update: transit<To>(ctl), with the checks of
// Control::transit.
template <class To, class C>
void transit(C& ctl) {
    ctl.template transit<To>();
}

// ---- declared transitions, as data (for diagrams and tests) ----
struct Edge {
    StateId from;
    StateId to;
    const char* label = nullptr;  // hsm::labelled edges: the label's name
    friend constexpr bool operator==(const Edge& a, const Edge& b) { return a.from == b.from && a.to == b.to; }
};

namespace detail {
template <class M, class... Ts>
constexpr std::size_t count_targets(type_list<Ts...>) {
    return ((M::template contains<typename edge_target<Ts>::type> ? 1 : 0) + ... + 0);
}
template <class M, std::size_t... I>
constexpr std::size_t count_edges(std::index_sequence<I...>) {
    return (count_targets<M>(declared_transitions_t<at_t<I, typename M::states>>{}) + ... + 0);
}
template <class M, std::size_t N, class... Ts>
constexpr void add_edges(std::array<Edge, N>& out, std::size_t& n, StateId from, type_list<Ts...>) {
    (void)from;
    (
        [&] {
            using T = typename edge_target<Ts>::type;
            if constexpr (M::template contains<T>) out[n++] = Edge{from, M::template id_of<T>, edge_target<Ts>::label};
        }(),
        ...);
}
}  // namespace detail

// Number of declared transitions of machine M whose target is in M.
template <class M>
inline constexpr std::size_t edge_count = detail::count_edges<M>(std::make_index_sequence<M::state_count>{});

// Every declared transition of machine M whose target is in M, in state order.
template <class M>
constexpr std::array<Edge, edge_count<M>> edges() {
    std::array<Edge, edge_count<M>> out{};
    std::size_t n = 0;
    [&]<std::size_t... I>(std::index_sequence<I...>) {
        (detail::add_edges<M>(out, n, static_cast<StateId>(I), declared_transitions_t<at_t<I, typename M::states>>{}), ...);
    }(std::make_index_sequence<M::state_count>{});
    return out;
}

}  // namespace swarmbot::hsm

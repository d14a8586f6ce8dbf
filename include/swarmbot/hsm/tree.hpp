// SPDX-License-Identifier: MIT
#pragma once
// The shape of a hierarchical state machine, written as a type:
//
//   using Tree = hsm::tree<
//       hsm::leaf<Idle>,
//       hsm::composite<Running,          // a composite state...
//           hsm::leaf<Starting>,         // ...whose first child is its initial child
//           hsm::leaf<Cruising>>>;
//
// The tree is flattened depth-first (pre-order) into state ids 0..N-1, with constexpr tables
// of each state's parent, initial child, depth and subtree size (pre-order keeps a subtree's ids
// contiguous), so that the engine never searches at run time for anything the compiler already knows.

#include <array>
#include <cstddef>
#include <cstdint>

#include "swarmbot/hsm/type_list.hpp"

namespace swarmbot::hsm {

using StateId = std::uint8_t;
inline constexpr StateId no_state = 0xFF;

template <class S>
struct leaf {};
template <class S, class Initial, class... Others>
struct composite {};
template <class... Nodes>
struct tree {};

namespace detail {

template <class Node>
struct node_info;

template <class S>
struct node_info<leaf<S>> {
    using states = type_list<S>;
    static constexpr std::size_t size = 1;
    template <std::size_t N>
    static constexpr void fill(std::array<StateId, N>& parent, std::array<StateId, N>& child,
                               std::array<std::uint8_t, N>& depth, std::size_t self, StateId up,
                               std::uint8_t level) {
        parent[self] = up;
        child[self] = no_state;
        depth[self] = level;
    }
};

template <class S, class... Children>
struct node_info<composite<S, Children...>> {
    using states = concat_t<type_list<S>, typename node_info<Children>::states...>;
    static constexpr std::size_t size = 1 + (node_info<Children>::size + ...);
    template <std::size_t N>
    static constexpr void fill(std::array<StateId, N>& parent, std::array<StateId, N>& child,
                               std::array<std::uint8_t, N>& depth, std::size_t self, StateId up,
                               std::uint8_t level) {
        parent[self] = up;
        child[self] = static_cast<StateId>(self + 1);  // the first child is the initial one
        depth[self] = level;
        std::size_t next = self + 1;
        ((node_info<Children>::fill(parent, child, depth, next, static_cast<StateId>(self),
                                    static_cast<std::uint8_t>(level + 1)),
          next += node_info<Children>::size),
         ...);
    }
};

}  // namespace detail

template <class Tree>
struct tree_info;

template <class... Nodes>
struct tree_info<tree<Nodes...>> {
    using states = concat_t<typename detail::node_info<Nodes>::states...>;
    static constexpr std::size_t size = (detail::node_info<Nodes>::size + ... + 0);
    static_assert(size > 0, "hsm: a machine needs at least one state");
    static_assert(size < no_state, "hsm: too many states");
    static_assert(all_unique<states>::value, "hsm: a state type appears twice in the tree");

    struct Tables {
        std::array<StateId, size> parent{};
        std::array<StateId, size> initial_child{};
        std::array<std::uint8_t, size> depth{};
        std::array<StateId, size> subtree_size{};  // the state and its descendants: ids [s, s + size)
    };
    static constexpr Tables make_tables() {
        Tables t{};
        std::size_t next = 0;
        ((detail::node_info<Nodes>::fill(t.parent, t.initial_child, t.depth, next, no_state, 0),
          next += detail::node_info<Nodes>::size),
         ...);
        for (std::size_t s = 0; s < size; ++s) {
            std::size_t end = s + 1;
            while (end < size && t.depth[end] > t.depth[s]) ++end;
            t.subtree_size[s] = static_cast<StateId>(end - s);
        }
        return t;
    }
    static constexpr Tables tables = make_tables();
};

}  // namespace swarmbot::hsm

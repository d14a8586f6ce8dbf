// SPDX-License-Identifier: MIT
#pragma once
// Editing a machine's node list (a type_list of hsm::leaf / hsm::composite), so that a
// configuration can derive from another without spelling the whole list out:
//
//   without_t<Nodes, S>          drop state S (a leaf, anywhere in the tree; a composite's first
//                                remaining child becomes its initial one)
//   replace_t<Nodes, Old, New>   put state New where Old was (a leaf or a composite's own state)
//
// A state that is dropped is skipped by the states that target it under `Control::has<S>`; a
// transition they request to it unconditionally does not compile. A state that replaces another
// declares `using replaces = Old;` (machine.hpp), so that transitions to Old reach it. Both
// edits fail to compile when the state they name is not in the list.

#include <type_traits>

#include "swarmbot/hsm/tree.hpp"
#include "swarmbot/hsm/type_list.hpp"

namespace swarmbot::hsm {

namespace detail {

template <class Node, class S>
struct node_without {
    using type = type_list<Node>;
};
template <class S>
struct node_without<leaf<S>, S> {
    using type = type_list<>;
};
template <class List, class S>
struct list_without;
template <class... Nodes, class S>
struct list_without<type_list<Nodes...>, S> {
    using type = concat_t<typename node_without<Nodes, S>::type...>;
};
template <class C, class... Children, class S>
struct node_without<composite<C, Children...>, S> {
    template <class List>
    struct rebuild;
    template <class... Kept>
    struct rebuild<type_list<Kept...>> {
        static_assert(sizeof...(Kept) > 0, "hsm::without_t: a composite state would have no child left");
        using type = type_list<composite<C, Kept...>>;
    };
    using type = typename rebuild<typename list_without<type_list<Children...>, S>::type>::type;
};

template <class Node, class Old, class New>
struct node_replace {
    using type = Node;
};
template <class Old, class New>
struct node_replace<leaf<Old>, Old, New> {
    using type = leaf<New>;
};
template <class C, class... Children, class Old, class New>
struct node_replace<composite<C, Children...>, Old, New> {
    using state = std::conditional_t<std::is_same_v<C, Old>, New, C>;
    using type = composite<state, typename node_replace<Children, Old, New>::type...>;
};

template <class List, class Old, class New>
struct list_replace;
template <class... Nodes, class Old, class New>
struct list_replace<type_list<Nodes...>, Old, New> {
    using type = type_list<typename node_replace<Nodes, Old, New>::type...>;
};

template <class List>
struct states_of_nodes;
template <class... Nodes>
struct states_of_nodes<type_list<Nodes...>> {
    using type = typename tree_info<tree<Nodes...>>::states;
};

}  // namespace detail

// Every state of a node list, in tree order.
template <class Nodes>
using node_states_t = typename detail::states_of_nodes<Nodes>::type;

template <class Nodes, class S>
    requires contains_v<S, node_states_t<Nodes>>
using without_t = typename detail::list_without<Nodes, S>::type;

template <class Nodes, class Old, class New>
    requires contains_v<Old, node_states_t<Nodes>>
using replace_t = typename detail::list_replace<Nodes, Old, New>::type;

}  // namespace swarmbot::hsm

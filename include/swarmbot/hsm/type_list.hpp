// SPDX-License-Identifier: MIT
#pragma once
// Compile-time lists of types: the vocabulary the state-machine engine is built from.

#include <cstddef>
#include <tuple>
#include <type_traits>

namespace swarmbot::hsm {

template <class... Ts>
struct type_list {
    static constexpr std::size_t size = sizeof...(Ts);
};

// ---- concatenation ----
template <class... Lists>
struct concat;
template <>
struct concat<> {
    using type = type_list<>;
};
template <class... As>
struct concat<type_list<As...>> {
    using type = type_list<As...>;
};
template <class... As, class... Bs, class... Rest>
struct concat<type_list<As...>, type_list<Bs...>, Rest...> {
    using type = typename concat<type_list<As..., Bs...>, Rest...>::type;
};
template <class... Lists>
using concat_t = typename concat<Lists...>::type;

// ---- membership and position ----
template <class T, class List>
struct contains;
template <class T, class... Ts>
struct contains<T, type_list<Ts...>> : std::bool_constant<(std::is_same_v<T, Ts> || ...)> {};
template <class T, class List>
inline constexpr bool contains_v = contains<T, List>::value;

template <class T, class List>
struct index_of;
template <class T, class... Ts>
struct index_of<T, type_list<T, Ts...>> : std::integral_constant<std::size_t, 0> {};
template <class T, class U, class... Ts>
struct index_of<T, type_list<U, Ts...>>
    : std::integral_constant<std::size_t, 1 + index_of<T, type_list<Ts...>>::value> {};
template <class T, class List>
inline constexpr std::size_t index_of_v = index_of<T, List>::value;

// ---- element access ----
template <std::size_t I, class List>
struct at;
template <std::size_t I, class... Ts>
struct at<I, type_list<Ts...>> {
    using type = std::tuple_element_t<I, std::tuple<Ts...>>;
};
template <std::size_t I, class List>
using at_t = typename at<I, List>::type;

// ---- std::tuple of the listed types ----
template <class List>
struct as_tuple;
template <class... Ts>
struct as_tuple<type_list<Ts...>> {
    using type = std::tuple<Ts...>;
};
template <class List>
using as_tuple_t = typename as_tuple<List>::type;

// ---- unique elements ----
template <class List>
struct all_unique;
template <>
struct all_unique<type_list<>> : std::true_type {};
template <class T, class... Ts>
struct all_unique<type_list<T, Ts...>>
    : std::bool_constant<!contains_v<T, type_list<Ts...>> && all_unique<type_list<Ts...>>::value> {};

}  // namespace swarmbot::hsm

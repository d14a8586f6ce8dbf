// SPDX-License-Identifier: MIT
#pragma once
// A set of strategy configurations that programs look up by name: the library's two families are
// two such sets (strategies.hpp), and a user's program may form its own, e.g.
//
//   using MyStrategies = StrategySet<strategies::Basic, BasicWithoutAntiPhototaxis>;
//   MyStrategies::with("basic-without-anti-phototaxis", [&]<class S>() { run<S>(); });
//
// Names are compared exactly; two members with one name do not compile.

#include <array>
#include <concepts>
#include <cstddef>
#include <cstdint>
#include <string_view>
#include <utility>

#include "swarmbot/hsm/type_list.hpp"
#include "swarmbot/refinements.hpp"

namespace swarmbot {

enum class Family : std::uint8_t { study, refined };
constexpr const char* family_name(Family f) { return f == Family::study ? "study" : "refined"; }

// What a strategy configuration provides: a name for command lines and records, a title for
// diagrams, its family, the refinements its states honour, its states (a node list of
// hsm::leaf / hsm::composite) and its starting state.
template <class S>
concept StrategyConfiguration = requires {
    { S::name } -> std::convertible_to<const char*>;
    { S::title } -> std::convertible_to<const char*>;
    { S::family } -> std::convertible_to<Family>;
    { S::refinements } -> std::convertible_to<Refinements>;
    typename S::nodes;
    typename S::start;
};

template <StrategyConfiguration... S>
struct StrategySet {
    using members = hsm::type_list<S...>;
    static constexpr std::size_t size = sizeof...(S);
    static constexpr std::array<const char*, sizeof...(S)> names{S::name...};
    static constexpr std::array<const char*, sizeof...(S)> titles{S::title...};
    static constexpr std::array<Refinements, sizeof...(S)> refinements{S::refinements...};

    static constexpr bool names_unique() {
        for (std::size_t i = 0; i < size; ++i)
            for (std::size_t j = i + 1; j < size; ++j)
                if (std::string_view{names[i]} == names[j]) return false;
        return true;
    }
    static_assert(names_unique(), "StrategySet: two strategies share a name");

    // Whether some member is named `name`.
    static constexpr bool contains(std::string_view name) {
        return index_of(name) < size;
    }
    // The position of the member named `name`, or size if there is none.
    static constexpr std::size_t index_of(std::string_view name) {
        for (std::size_t i = 0; i < size; ++i)
            if (name == names[i]) return i;
        return size;
    }

    // Call f.template operator()<Member>() for the member named `name`; false, calling nothing,
    // if there is none.
    template <class F>
    static bool with(std::string_view name, F&& f) {
        return with_index(index_of(name), std::forward<F>(f));
    }

    // Call f.template operator()<Member>() for the member at position `index`; false, calling
    // nothing, if index >= size.
    template <class F>
    static bool with_index(std::size_t index, F&& f) {
        std::size_t i = 0;
        return ((index == i++ ? (f.template operator()<S>(), true) : false) || ...);
    }

    // Call f.template operator()<Member>() for every member, in order.
    template <class F>
    static void for_each(F&& f) {
        (f.template operator()<S>(), ...);
    }
};

}  // namespace swarmbot

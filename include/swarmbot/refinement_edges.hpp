// SPDX-License-Identifier: MIT
#pragma once
// The transitions a refinement adds to a machine: declared only in strategy configurations that
// honour it (X::refinements), labelled with its name so that diagrams draw them distinctly.

#include <type_traits>

#include "swarmbot/hsm/machine.hpp"
#include "swarmbot/refinements.hpp"

namespace swarmbot {

template <Refinement R>
struct RefinementLabel {
    static constexpr const char* name = refinement_name(R);
};

// A type list holding the edge to Target labelled with refinement R, or nothing.
template <class X, Refinement R, class Target>
using refinement_edge = std::conditional_t<X::refinements.has(R), hsm::type_list<hsm::labelled<Target, RefinementLabel<R>>>,
                                           hsm::type_list<>>;

}  // namespace swarmbot

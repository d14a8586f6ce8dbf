#pragma once
// PLACEHOLDER until examples/evolve_self_assembly has produced the evolved weights: all zero.
// (A zero network neither moves nor grips.) This file is overwritten by the evolution program.

#include "swarmbot/perceptron.hpp"

namespace swarmbot {

inline constexpr bool self_assembly_weights_evolved = false;
inline constexpr PerceptronWeights self_assembly_weights{};

}  // namespace swarmbot

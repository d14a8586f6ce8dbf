// SPDX-License-Identifier: MIT
#pragma once
// The self-assembly perceptron's weights, evolved by examples/evolve_self_assembly (generated
// file: do not edit by hand; regenerate with the command below).
//   command: evolve_self_assembly --targets linear --seed 1 --generations 150 --population 20 --configurations 40 --jobs 2 --output include/swarmbot/linear_self_assembly_weights.hpp
//   seed 1, 150 generations, population 20, 40 approach configurations per generation
//   best fitness 0.950000 (training), chosen weights' validation fitness 0.863841

#include "swarmbot/perceptron.hpp"

namespace swarmbot {

inline constexpr bool linear_self_assembly_weights_evolved = true;
inline constexpr unsigned long long linear_self_assembly_weights_seed = 1ull;
inline constexpr int linear_self_assembly_weights_generations = 150;
inline constexpr PerceptronWeights linear_self_assembly_weights{
    // i1 (red front-left), i2 (red front-right), i3 (IR front-left), i4 (IR front-right), bias
    -54.9653091f, 93.1507416f, 34.4058952f, -13.5201044f, -1.50208652f,   // o1, left track
    6.04507875f, -44.0673904f, -24.9185238f, 14.7087955f, 52.2416344f,   // o2, right track
    22.9594517f, 35.2397232f, -0.530557036f, 13.5695286f, 18.7186127f  // o3, gripper
};

}  // namespace swarmbot

// SPDX-License-Identifier: MIT
#pragma once
// The self-assembly perceptron's weights, evolved by examples/evolve_self_assembly (generated
// file: do not edit by hand; regenerate with the command below).
//   command: evolve_self_assembly --seed 1 --generations 150 --population 20 --configurations 40 --jobs 2 --output include/swarmbot/self_assembly_weights.hpp
//   seed 1, 150 generations, population 20, 40 approach configurations per generation
//   best fitness 0.976146 (training), chosen weights' validation fitness 0.971838

#include "swarmbot/perceptron.hpp"

namespace swarmbot {

inline constexpr bool self_assembly_weights_evolved = true;
inline constexpr unsigned long long self_assembly_weights_seed = 1ull;
inline constexpr int self_assembly_weights_generations = 150;
inline constexpr PerceptronWeights self_assembly_weights{
    // i1 (red front-left), i2 (red front-right), i3 (IR front-left), i4 (IR front-right), bias
    -27.0694141f, 76.9738388f, -66.7625046f, 8.73815441f, -4.73913765f,   // o1, left track
    44.3814278f, -43.6296196f, 8.65793037f, -12.9594526f, 5.79170609f,   // o2, right track
    28.0145226f, -14.9074306f, -26.0437145f, 47.3863258f, 14.9150181f  // o3, gripper
};

}  // namespace swarmbot

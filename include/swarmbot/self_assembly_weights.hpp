#pragma once
// The self-assembly perceptron's weights, evolved by examples/evolve_self_assembly (generated
// file: do not edit by hand; regenerate with the command below).
//   command: evolve_self_assembly --seed 1 --generations 150 --population 20 --configurations 40 --jobs 2 --output include/swarmbot/self_assembly_weights.hpp
//   seed 1, 150 generations, population 20, 40 approach configurations per generation
//   best fitness 0.976083 (training), chosen weights' validation fitness 0.971738

#include "swarmbot/perceptron.hpp"

namespace swarmbot {

inline constexpr bool self_assembly_weights_evolved = true;
inline constexpr unsigned long long self_assembly_weights_seed = 1ull;
inline constexpr int self_assembly_weights_generations = 150;
inline constexpr PerceptronWeights self_assembly_weights{
    // i1 (red front-left), i2 (red front-right), i3 (IR front-left), i4 (IR front-right), bias
    -15.7833786f, 62.4495773f, -52.6749306f, 0.879194677f, -5.50429249f,   // o1, left track
    45.4156189f, -46.4731293f, 21.0218506f, -22.1949406f, 5.74659777f,   // o2, right track
    -0.593885124f, 21.8570404f, -42.5451851f, 11.8106356f, 9.03238678f  // o3, gripper
};

}  // namespace swarmbot

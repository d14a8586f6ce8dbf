#pragma once
// The self-assembly perceptron's weights, evolved by examples/evolve_self_assembly (generated
// file: do not edit by hand; regenerate with the command below).
//   command: evolve_self_assembly --targets linear --seed 1 --generations 150 --population 20 --configurations 40 --jobs 2 --output include/swarmbot/linear_self_assembly_weights.hpp
//   seed 1, 150 generations, population 20, 40 approach configurations per generation
//   best fitness 0.948479 (training), chosen weights' validation fitness 0.859131

#include "swarmbot/perceptron.hpp"

namespace swarmbot {

inline constexpr bool linear_self_assembly_weights_evolved = true;
inline constexpr unsigned long long linear_self_assembly_weights_seed = 1ull;
inline constexpr int linear_self_assembly_weights_generations = 150;
inline constexpr PerceptronWeights linear_self_assembly_weights{
    // i1 (red front-left), i2 (red front-right), i3 (IR front-left), i4 (IR front-right), bias
    -14.5299807f, 32.3002777f, 0.709127784f, 9.74376202f, -2.33643246f,   // o1, left track
    14.3243265f, 17.0245667f, 20.2833767f, 7.54083443f, 0.30686152f,   // o2, right track
    -9.0824213f, 5.37830782f, -3.50589323f, 2.38910985f, 23.4151344f  // o3, gripper
};

}  // namespace swarmbot

#pragma once
// The self-assembly perceptron's weights, evolved by examples/evolve_self_assembly (generated
// file: do not edit by hand; regenerate with the command below).
//   command: evolve_self_assembly --seed 1 --generations 150 --population 20 --configurations 40 --jobs 2 --output include/swarmbot/self_assembly_weights.hpp
//   seed 1, 150 generations, population 20, 40 approach configurations per generation
//   best fitness 0.975458 (training), chosen weights' validation fitness 0.971650

#include "swarmbot/perceptron.hpp"

namespace swarmbot {

inline constexpr bool self_assembly_weights_evolved = true;
inline constexpr unsigned long long self_assembly_weights_seed = 1ull;
inline constexpr int self_assembly_weights_generations = 150;
inline constexpr PerceptronWeights self_assembly_weights{
    // i1 (red front-left), i2 (red front-right), i3 (IR front-left), i4 (IR front-right), bias
    -38.4722862f, 109.887283f, -25.9433289f, -48.5339737f, -9.511796f,   // o1, left track
    56.0122681f, -54.3344727f, 15.1875858f, -26.8136406f, 9.97908688f,   // o2, right track
    -21.3612995f, -52.7141418f, 40.5920219f, -19.7477112f, 88.5423508f  // o3, gripper
};

}  // namespace swarmbot

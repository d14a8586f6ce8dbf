// SPDX-License-Identifier: MIT
#pragma once
// The self-assembly perceptron: a single-layer feed-forward network (Figure 3, right).
//
// Inputs (each in [0, 1]):
//   i1, i2  camera: closeness (1 - d / 0.5 m) of the nearest red LED in the front-left
//           (0, +90 deg] and front-right [-90 deg, 0) sectors; 0 when none is seen there.
//   i3, i4  proximity: strongest reading of the front-left sensors (0, 1, 2: 0..48 deg) and
//           of the front-right sensors (0, 14, 13: 0..-48 deg), log-scaled so that the
//           calibration curve's wide range (20 at 15 cm ... 3700 at 0.5 cm) maps evenly.
// Outputs: o1, o2 = tanh(.) in [-1, 1]: left and right track speed as a fraction of the
//          Self Assemble speed; o3 = logistic(.) in [0, 1]: close the gripper when > 0.5
//          (and the grasping requirements of SelfAssemble are met).
// Weights are designed by artificial evolution (examples/evolve_self_assembly); the evolved
// set lives in self_assembly_weights.hpp.

#include <array>
#include <cmath>

#include "swarmbot/percepts.hpp"

namespace swarmbot {

inline constexpr std::size_t perceptron_inputs = 4;
inline constexpr std::size_t perceptron_outputs = 3;
inline constexpr std::size_t perceptron_weight_count = perceptron_outputs * (perceptron_inputs + 1);

// Row j holds output j's weights for i1..i4 followed by its bias.
using PerceptronWeights = std::array<float, perceptron_weight_count>;

struct PerceptronInput {
    std::array<float, perceptron_inputs> i{};
};
struct PerceptronOutput {
    float o1 = 0.0f, o2 = 0.0f, o3 = 0.0f;
};

inline float log_proximity(float normalised) {
    // normalised = raw / 8191; log(1 + raw) / log(1 + 8191)
    const float raw = normalised * 8191.0f;
    return std::log1p(raw) / std::log1p(8191.0f);
}

inline PerceptronInput perceptron_input(const Percepts& p) {
    PerceptronInput in;
    in.i[0] = p.red.front_left_closeness;
    in.i[1] = p.red.front_right_closeness;
    in.i[2] = log_proximity(std::max({p.proximity[0], p.proximity[1], p.proximity[2]}));
    in.i[3] = log_proximity(std::max({p.proximity[0], p.proximity[14], p.proximity[13]}));
    return in;
}

inline PerceptronOutput evaluate(const PerceptronWeights& w, const PerceptronInput& in) {
    float sum[perceptron_outputs];
    for (std::size_t j = 0; j < perceptron_outputs; ++j) {
        const float* row = &w[j * (perceptron_inputs + 1)];
        float s = row[perceptron_inputs];
        for (std::size_t k = 0; k < perceptron_inputs; ++k) s += row[k] * in.i[k];
        sum[j] = s;
    }
    return {std::tanh(sum[0]), std::tanh(sum[1]), 1.0f / (1.0f + std::exp(-sum[2]))};
}

}  // namespace swarmbot

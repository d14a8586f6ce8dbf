// SPDX-License-Identifier: MIT
#pragma once
// Writing and reading include/swarmbot/self_assembly_weights.hpp.
//
// The evolution writes the header (with the exact command line, seed, generation count and
// fitness in its comment); the evaluation mode reads one back. Values are printed with 9
// significant digits, which round-trips every float exactly.

#include <cctype>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <optional>
#include <string>

#include "swarmbot/perceptron.hpp"

namespace swarmbot::evolution {

struct WeightsProvenance {
    std::string command;  // the exact command line
    unsigned long long seed = 0;
    std::size_t generations = 0;
    std::size_t population = 0;
    std::size_t configurations = 0;
    double best_fitness = 0.0;
    double validation_fitness = 0.0;
    // C++ name of the weights (and prefix of the provenance constants): self_assembly_weights
    // (targets lit all round) or linear_self_assembly_weights (rear-lit chain ends).
    std::string name = "self_assembly_weights";
};

inline std::string float_literal(float v) {
    char buf[40];
    std::snprintf(buf, sizeof buf, "%.9g", static_cast<double>(v));
    std::string s = buf;
    if (s.find_first_of(".eEn") == std::string::npos) s += ".0";  // "3" is not a float literal
    return s + "f";
}

inline std::string weights_header(const PerceptronWeights& w, const WeightsProvenance& p) {
    static const char* const rows[perceptron_outputs] = {"o1, left track", "o2, right track", "o3, gripper"};
    char line[256];
    std::string h;
    h += "// SPDX-License-Identifier: MIT\n";
    h += "#pragma once\n";
    h += "// The self-assembly perceptron's weights, evolved by examples/evolve_self_assembly (generated\n";
    h += "// file: do not edit by hand; regenerate with the command below).\n";
    std::string command = p.command;
    for (char& c : command)
        if (c == '\n' || c == '\r') c = ' ';  // one comment line
    h += "//   command: " + command + "\n";
    std::snprintf(line, sizeof line, "//   seed %llu, %zu generations, population %zu, %zu approach configurations per generation\n",
                  p.seed, p.generations, p.population, p.configurations);
    h += line;
    std::snprintf(line, sizeof line, "//   best fitness %.6f (training), chosen weights' validation fitness %.6f\n", p.best_fitness,
                  p.validation_fitness);
    h += line;
    h += "\n#include \"swarmbot/perceptron.hpp\"\n\nnamespace swarmbot {\n\n";
    h += "inline constexpr bool " + p.name + "_evolved = true;\n";
    h += "inline constexpr unsigned long long " + p.name + "_seed = " + std::to_string(p.seed) + "ull;\n";
    h += "inline constexpr int " + p.name + "_generations = " + std::to_string(p.generations) + ";\n";
    h += "inline constexpr PerceptronWeights " + p.name + "{\n";
    h += "    // i1 (red front-left), i2 (red front-right), i3 (IR front-left), i4 (IR front-right), bias\n";
    for (std::size_t j = 0; j < perceptron_outputs; ++j) {
        h += "    ";
        for (std::size_t k = 0; k <= perceptron_inputs; ++k) {
            h += float_literal(w[j * (perceptron_inputs + 1) + k]);
            if (j + 1 < perceptron_outputs || k < perceptron_inputs) h += ", ";
        }
        h += std::string("  // ") + rows[j] + "\n";
    }
    h += "};\n\n}  // namespace swarmbot\n";
    return h;
}

// The weights of a header written by weights_header() (or of the same shape): the 15 numbers
// between the braces of `NAME{ ... }`, comments skipped. nullopt if malformed.
inline std::optional<PerceptronWeights> parse_weights_header(const std::string& text,
                                                             const std::string& name = "self_assembly_weights") {
    const std::string key = "PerceptronWeights " + name + "{";
    const std::size_t start = text.find(key);
    if (start == std::string::npos) return std::nullopt;
    std::size_t i = start + key.size();
    PerceptronWeights w{};
    std::size_t count = 0;
    while (i < text.size()) {
        const char c = text[i];
        if (c == '}') break;
        if (c == '/' && i + 1 < text.size() && text[i + 1] == '/') {
            i = text.find('\n', i);
            if (i == std::string::npos) return std::nullopt;
            continue;
        }
        if (std::isspace(static_cast<unsigned char>(c)) || c == ',') {
            ++i;
            continue;
        }
        const char* begin = text.c_str() + i;
        char* end = nullptr;
        const float v = std::strtof(begin, &end);
        if (end == begin || count == w.size() || !std::isfinite(v)) return std::nullopt;
        w[count++] = v;
        i += static_cast<std::size_t>(end - begin);
        if (i < text.size() && (text[i] == 'f' || text[i] == 'F')) ++i;
    }
    if (i >= text.size() || count != w.size()) return std::nullopt;
    return w;
}

}  // namespace swarmbot::evolution

// SPDX-License-Identifier: MIT
// evolve_self_assembly: evolves the weights of the self-assembly perceptron in the kinematic
// mock (CMA-ES), or evaluates weights on held-out approach configurations.
//
//   evolve_self_assembly [--seed S] [--generations G] [--population L] [--configurations C]
//                        [--validation V] [--jobs N] [--output FILE]
//   evolve_self_assembly [--evaluate FILE] [--held-out N] [--jobs N]
//
// Evolution prints one line per generation (best and mean fitness, step size), then the chosen
// weights' validation fitness and held-out figures; --output writes them as the header
// include/swarmbot/self_assembly_weights.hpp. The result does not depend on --jobs.
// Evaluation (--evaluate or --held-out) prints
//   held_out configurations=N success_rate=X median_time_s=Y
// for the weights compiled into this program (swarmbot/self_assembly_weights.hpp), or for
// those of the header FILE given to --evaluate.

#include <cstdint>
#include <cstdio>
#include <fstream>
#include <sstream>
#include <string>

#include "atomic_output.hpp"
#include "cli.hpp"
#include "evolution.hpp"
#include "printable.hpp"
#include "standard_output.hpp"
#include "swarmbot/linear_self_assembly_weights.hpp"
#include "swarmbot/self_assembly_weights.hpp"
#include "temporary_file.hpp"
#include "weights_header.hpp"

namespace {

using namespace swarmbot;
using namespace swarmbot::evolution;

// `arg` as a shell word, for the command line the header records.
std::string shell_word(const std::string& arg) {
    if (!arg.empty() && arg.find_first_of(" \t\n'\"\\$`*?;&|<>()") == std::string::npos) return arg;
    std::string q = "'";
    for (char c : arg) q += c == '\'' ? std::string("'\\''") : std::string(1, c);
    return q + "'";
}

void print_summary(const char* label, const SetSummary& s) {
    std::printf("%s configurations=%zu success_rate=%.3f median_time_s=%.1f\n", label, s.configurations, s.success_rate,
                s.median_time);
}

int bad_argument(const std::string& message) {
    std::fprintf(stderr, "evolve_self_assembly: %s\n", message.c_str());
    return 2;
}

int run(int argc, char** argv);

}  // namespace

int main(int argc, char** argv) {
    // A run stopped by Ctrl-C leaves neither a partial --output nor its temporary behind.
    swarmbot::programs::remove_temporaries_on_signals();
    return swarmbot::programs::checked_stdout_status("evolve_self_assembly", run(argc, argv), 1);
}

namespace {

// Evaluation (--evaluate or --held-out): the held-out figures of the weights.
int evaluate(const EvolveCli& c) {
    PerceptronWeights w = c.options.targets == behaviours::Morphology::linear ? linear_self_assembly_weights : self_assembly_weights;
    if (c.evaluate) {
        std::ifstream in(*c.evaluate);
        std::stringstream text;
        text << in.rdbuf();
        const std::string file = swarmbot::programs::quoted(*c.evaluate);
        if (!in) return bad_argument(std::string("--evaluate: cannot read ").append(file));
        const auto parsed = parse_weights_header(text.str(), c.weights_name);
        if (!parsed) {
            std::string message = "--evaluate: no 15 finite weights in 'PerceptronWeights ";
            message.append(c.weights_name).append("{...}' in ").append(file);
            return bad_argument(message);
        }
        w = *parsed;
    } else if (!self_assembly_weights_evolved) {
        std::printf("note: the compiled-in weights are the zero placeholder (self_assembly_weights_evolved = false)\n");
    }
    print_summary("held_out", evaluate_set(w, ConfigSet::held_out, c.held_out, c.options.jobs, c.options.targets));
    return 0;
}

int run(int argc, char** argv) {
    const EvolveCliResult parsed = parse_cli(argc, argv);
    if (!parsed.help.empty()) {
        std::fputs(parsed.help.c_str(), stdout);
        return 0;
    }
    if (!parsed.cli) return bad_argument(parsed.error);
    const EvolveCli& c = *parsed.cli;
    if (c.evaluating) return evaluate(c);
    const EvolutionOptions& o = c.options;
    const std::size_t held_out = c.held_out;
    const std::string& weights_name = c.weights_name;

    std::string command = "evolve_self_assembly";
    for (int i = 1; i < argc; ++i) command.append(" ").append(shell_word(argv[i]));
    std::printf("# %s\n# seed %llu, %zu generations, population %zu, %zu configurations per generation, %zu jobs\n",
                command.c_str(), static_cast<unsigned long long>(o.seed), o.generations, o.population, o.configurations,
                o.jobs);
    std::fflush(stdout);
    const EvolutionResult r = evolve(o, [](const GenerationStats& s) {
        std::printf("generation %zu best %.4f mean %.4f sigma %.4f\n", s.generation, s.best, s.mean, s.sigma);
        std::fflush(stdout);
    });
    std::printf("best_fitness %.6f validation_fitness %.6f\nweights", r.best_fitness, r.validation_fitness);
    for (float v : r.weights) std::printf(" %s", float_literal(v).c_str());
    std::printf("\n");
    print_summary("held_out", evaluate_set(r.weights, ConfigSet::held_out, held_out, o.jobs, o.targets));

    if (c.output) {
        const std::string& output = *c.output;
        WeightsProvenance p;
        p.command = command;
        p.seed = o.seed;
        p.generations = o.generations;
        p.population = o.population;
        p.configurations = o.configurations;
        p.best_fitness = r.best_fitness;
        p.validation_fitness = r.validation_fitness;
        p.name = weights_name;
        // Atomically: the header is the whole new one or the old one, never truncated.
        if (auto e = swarmbot::programs::write_file_atomically(output, weights_header(r.weights, p))) {
            std::fprintf(stderr, "evolve_self_assembly: --output: %s\n", e->c_str());
            return 1;
        }
        std::printf("wrote %s\n", output.c_str());
    }
    return 0;
}

}  // namespace

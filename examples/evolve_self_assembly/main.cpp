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
#include <thread>

#include <CLI/CLI.hpp>

#include "atomic_output.hpp"
#include "evolution.hpp"
#include "output_target.hpp"
#include "standard_output.hpp"
#include "swarmbot/linear_self_assembly_weights.hpp"
#include "swarmbot/self_assembly_weights.hpp"
#include "temporary_file.hpp"
#include "weights_header.hpp"

namespace {

using namespace swarmbot;
using namespace swarmbot::evolution;

std::string quoted(const std::string& arg) {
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

int run(int argc, char** argv) {
    CLI::App app{"Evolve the self-assembly perceptron's weights in the kinematic mock (CMA-ES), or evaluate weights "
                 "on held-out approach configurations."};
    EvolutionOptions o;
    o.jobs = std::max(1u, std::thread::hardware_concurrency());
    std::string output, evaluate;
    std::size_t held_out = 200;
    // CLI11 would wrap "-1" round to 2^64 - 1: refuse a sign instead.
    const CLI::Validator unsigned_number(
        [](std::string& s) { return s.find('-') != std::string::npos ? std::string("must not be negative: " + s) : std::string(); },
        "UINT");
    app.add_option("--seed", o.seed, "Seed of the evolution run")->check(unsigned_number)->capture_default_str();
    app.add_option("--generations", o.generations, "Generations")->check(CLI::Range(1, 100000))->capture_default_str();
    app.add_option("--population", o.population, "Candidates per generation (CMA-ES lambda)")
        ->check(CLI::Range(4, 10000))
        ->capture_default_str();
    app.add_option("--configurations", o.configurations, "Approach configurations per generation")
        ->check(CLI::Range(1, 100000))
        ->capture_default_str();
    app.add_option("--validation", o.validation, "Validation configurations used to choose the final weights")
        ->check(CLI::Range(1, 100000))
        ->capture_default_str();
    app.add_option("--jobs", o.jobs, "Threads (results do not depend on it)")->check(CLI::Range(1, 256))->capture_default_str();
    std::string targets = "any";
    app.add_option("--targets", targets,
                   "How the red structures invite grips: any (all LEDs red: basic, preemptive) or linear (rear-lit "
                   "chain ends: connected coordination; writes linear_self_assembly_weights)")
        ->check(CLI::IsMember({"any", "linear"}))
        ->capture_default_str();
    auto* out_opt = app.add_option("--output", output, "Write the evolved weights as a header (format of "
                                                       "include/swarmbot/self_assembly_weights.hpp)");
    auto* eval_opt = app.add_option("--evaluate", evaluate, "Evaluate the weights of this header instead of evolving")
                         ->check(CLI::ExistingFile);
    auto* held_opt = app.add_option("--held-out", held_out, "Evaluate on this many held-out configurations "
                                                            "(the compiled-in weights unless --evaluate is given)")
                         ->check(CLI::Range(1, 1000000))
                         ->capture_default_str();
    eval_opt->excludes(out_opt);
    held_opt->excludes(out_opt);
    try {
        app.parse(argc, argv);
    } catch (const CLI::CallForHelp& e) {
        return app.exit(e);
    } catch (const CLI::CallForAllHelp& e) {
        return app.exit(e);
    } catch (const CLI::ParseError& e) {
        return bad_argument(e.what());
    }
    o.targets = targets == "linear" ? behaviours::Morphology::linear : behaviours::Morphology::any;
    const std::string weights_name = targets == "linear" ? "linear_self_assembly_weights" : "self_assembly_weights";

    if (!eval_opt->empty() || !held_opt->empty()) {
        PerceptronWeights w = o.targets == behaviours::Morphology::linear ? linear_self_assembly_weights : self_assembly_weights;
        if (!eval_opt->empty()) {
            std::ifstream in(evaluate);
            std::stringstream text;
            text << in.rdbuf();
            if (!in) return bad_argument("--evaluate: cannot read " + evaluate);
            const auto parsed = parse_weights_header(text.str(), weights_name);
            if (!parsed)
                return bad_argument("--evaluate: no 15 finite weights in 'PerceptronWeights " + weights_name + "{...}' in " + evaluate);
            w = *parsed;
        } else if (!self_assembly_weights_evolved) {
            std::printf("note: the compiled-in weights are the zero placeholder (self_assembly_weights_evolved = false)\n");
        }
        print_summary("held_out", evaluate_set(w, ConfigSet::held_out, held_out, o.jobs, o.targets));
        return 0;
    }

    // Fail on an unusable --output now, not after the run (an empty one wrote nothing, silently).
    if (!out_opt->empty()) {
        if (auto problem = swarmbot::programs::output_target_problem(output))
            return bad_argument("--output: " + *problem + "; expected a writable path of a new or regular file");
    }
    std::string command = "evolve_self_assembly";
    for (int i = 1; i < argc; ++i) command += " " + quoted(argv[i]);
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

    if (!out_opt->empty()) {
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

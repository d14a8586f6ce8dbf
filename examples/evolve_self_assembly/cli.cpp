// SPDX-License-Identifier: MIT
// evolve_self_assembly's flag table (programs::Table checks each value) and its rule between
// flags: evaluation writes no --output.
#include "cli.hpp"

#include <filesystem>
#include <system_error>

#include "flag_table.hpp"
#include "output_target.hpp"
#include "ordered_runs.hpp"
#include "printable.hpp"

namespace swarmbot::evolution {

namespace {

programs::Table make_table() {
    using programs::integer_in;
    programs::Table t;
    t.program = "evolve_self_assembly";
    t.summary = "evolve_self_assembly: evolves the self-assembly perceptron's weights in the kinematic mock (CMA-ES), or\n"
                "evaluates weights on held-out approach configurations.";
    t.usage = "[--seed S] [--generations G] ... [--output FILE] | [--evaluate FILE] [--held-out N] [--jobs N]";
    t.footer = "Evolution prints one line per generation (best and mean fitness, step size), then the chosen weights'\n"
               "validation fitness and held-out figures; --output writes them as the header\n"
               "include/swarmbot/self_assembly_weights.hpp (atomically: the whole new one or the old one). The result does\n"
               "not depend on --jobs. Evaluation (--evaluate or --held-out) prints\n"
               "  held_out configurations=N success_rate=X median_time_s=Y\n"
               "for the weights compiled in, or those of the header given to --evaluate.\n"
               "Exit status: 0 success, 1 --output or standard output could not be written, 2 bad command line.";
    t.flags = {
        {"--seed", "S", "seed of the evolution run; default 1", integer_in(0, UINT64_MAX)},
        {"--generations", "G", "generations; default 150", integer_in(1, 100000)},
        {"--population", "L", "candidates per generation (CMA-ES lambda); default 20", integer_in(4, 10000)},
        {"--configurations", "C", "approach configurations per generation; default 40", integer_in(1, 100000)},
        {"--validation", "V", "validation configurations used to choose the final weights; default 200", integer_in(1, 100000)},
        {"--jobs", "N", "threads (results do not depend on it); default the number of cores", integer_in(1, 256)},
        {"--targets", "KIND",
         "how the red structures invite grips: any (all LEDs red: basic, preemptive) or linear (rear-lit chain ends: "
         "connected coordination; writes linear_self_assembly_weights); default any",
         programs::one_of({"any", "linear"})},
        {"--output", "FILE", "write the evolved weights as a header (format of include/swarmbot/self_assembly_weights.hpp)",
         programs::path_to_write()},
        {"--evaluate", "FILE", "evaluate the weights of this header instead of evolving",
         programs::Accepts{"an existing header file", [](std::string_view f) -> std::optional<std::string> {
                               std::error_code ec;
                               if (std::filesystem::is_regular_file(std::string(f), ec)) return std::nullopt;
                               return programs::quoted(f) + " is not a readable file";
                           }}},
        {"--held-out", "N", "evaluate on this many held-out configurations (the compiled-in weights unless --evaluate); default 200",
         integer_in(1, 1000000)},
    };
    return t;
}

EvolveCliResult fail(std::string message) {
    EvolveCliResult r;
    r.error = std::move(message);
    return r;
}

}  // namespace

const programs::Table& cli_table() {
    static const programs::Table t = make_table();
    return t;
}

EvolveCliResult parse_cli(int argc, const char* const* argv) {
    const programs::Table& table = cli_table();
    const programs::Parsed parsed = programs::parse(table, argc, argv);
    if (!parsed.ok()) return fail(parsed.error);
    const programs::Values& v = *parsed.values;
    EvolveCliResult r;
    if (v.help) {
        r.help = table.help();
        return r;
    }
    EvolveCli c;
    c.evaluating = v.given("--evaluate") || v.given("--held-out");
    if (c.evaluating && v.given("--output")) {
        const char* by = v.given("--evaluate") ? "--evaluate" : "--held-out";
        return fail(table.error("--output", std::string("not accepted with ") + by + " (evaluation writes nothing)"));
    }
    EvolutionOptions& o = c.options;
    o.seed = v.integer("--seed", o.seed);
    o.generations = static_cast<std::size_t>(v.integer("--generations", o.generations));
    o.population = static_cast<std::size_t>(v.integer("--population", o.population));
    o.configurations = static_cast<std::size_t>(v.integer("--configurations", o.configurations));
    o.validation = static_cast<std::size_t>(v.integer("--validation", o.validation));
    o.jobs = static_cast<std::size_t>(v.integer("--jobs", programs::default_jobs()));
    const bool linear = v.text("--targets") == "linear";
    o.targets = linear ? behaviours::Morphology::linear : behaviours::Morphology::any;
    c.weights_name = linear ? "linear_self_assembly_weights" : "self_assembly_weights";
    if (v.given("--output")) c.output = v.text("--output");
    if (v.given("--evaluate")) c.evaluate = v.text("--evaluate");
    c.held_out = static_cast<std::size_t>(v.integer("--held-out", c.held_out));
    r.cli = std::move(c);
    return r;
}

}  // namespace swarmbot::evolution

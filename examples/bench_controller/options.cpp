// SPDX-License-Identifier: MIT
#include "options.hpp"

namespace bench_controller {

namespace programs = swarmbot::programs;

const programs::Table& options_table() {
    static const programs::Table table = [] {
        programs::Table t;
        t.program = "bench_controller";
        t.summary = "bench_controller: cost and heap allocations of one control tick";
        t.footer = "Prints controller=, strategy=, ticks=, ns_per_tick=, allocations_per_tick=, states_visited=.\n"
                   "Exit status 0, 1 when --require-zero-allocations finds an allocation, 2 on bad arguments.";
        t.flags = {
            {"--strategy", "NAME", "the strategy to tick; default basic", programs::one_of({"independent", "basic", "preemptive", "coordination"})},
            {"--controller", "NAME", "the study's controller or ours; default refined", programs::one_of({"study", "refined"})},
            {"--ticks", "N", "control ticks to run; default 1000000", programs::integer_in(1, 10000000000ull)},
            {"--require-zero-allocations", "", "exit 1 if the control loop allocates", programs::no_value("no value")},
        };
        return t;
    }();
    return table;
}

ParseResult parse_options(int argc, const char* const* argv) {
    return programs::parse_into<Options>(options_table(), argc, argv, [](const programs::Values& v, Options& o) -> std::optional<std::string> {
        if (v.given("--strategy")) o.strategy = v.text("--strategy");
        if (v.given("--controller")) o.controller = v.text("--controller");
        o.ticks = v.integer("--ticks", o.ticks);
        o.require_zero = v.given("--require-zero-allocations");
        return std::nullopt;
    });
}

}  // namespace bench_controller

// SPDX-License-Identifier: MIT
#include "bench_hsm_options.hpp"

#include <optional>

namespace bench_hsm {

namespace programs = swarmbot::programs;

const programs::Table& options_table() {
    static const programs::Table table = [] {
        programs::Table t;
        t.program = "bench_hsm";
        t.summary = "bench_hsm: swarmbot's hsm engine against a hand-written enum+switch machine of the same shape";
        t.footer = "Prints nanoseconds per update for both machines and their ratio (hsm/switch), best of --repeat runs.\n"
                   "Exit status 1 if the two machines disagree on the final state, accumulator or transition count.";
        t.flags = {
            {"--updates", "N", "updates of each machine; default 10000000", programs::integer_in(1, 1'000'000'000'000ull)},
            {"--repeat", "R", "runs of each, the best kept; default 3", programs::integer_in(1, 100)},
            {"--only", "MACHINE", "run just this machine and print its figures (no comparison)", programs::one_of({"switch", "hsm"})},
        };
        return t;
    }();
    return table;
}

ParseResult parse_options(int argc, const char* const* argv) {
    return programs::parse_into<Options>(options_table(), argc, argv, [](const programs::Values& v, Options& o) -> std::optional<std::string> {
        o.updates = v.integer("--updates", o.updates);
        o.repeat = v.integer("--repeat", o.repeat);
        if (v.given("--only")) o.only = v.text("--only");
        return std::nullopt;
    });
}

}  // namespace bench_hsm

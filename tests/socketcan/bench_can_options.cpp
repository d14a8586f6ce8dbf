// SPDX-License-Identifier: MIT
#include "bench_can_options.hpp"

#include <optional>
#include <string>

namespace bench_can {

namespace programs = swarmbot::programs;

const programs::Table& options_table() {
    static const programs::Table table = [] {
        programs::Table t;
        t.program = "bench_can";
        t.summary = "bench_can: the CAN codec's cost per control tick (host and board side) and the protocol's bus load";
        t.footer = "Prints the bus load per robot per tick for 0, 8 and 24 blobs, then ns per tick of each codec direction.";
        t.flags = {
            {"--ticks", "N", "control ticks encoded and decoded; default 100000", programs::integer_in(1, 1000000000)},
        };
        return t;
    }();
    return table;
}

ParseResult parse_options(int argc, const char* const* argv) {
    return programs::parse_into<Options>(options_table(), argc, argv, [](const programs::Values& v, Options& o) -> std::optional<std::string> {
        o.ticks = v.integer("--ticks", o.ticks);
        return std::nullopt;
    });
}

}  // namespace bench_can

// SPDX-License-Identifier: MIT
#include "bench_mock_options.hpp"

#include <sched.h>

#include "comma_list.hpp"

namespace bench_mock {

namespace programs = swarmbot::programs;

const programs::Table& options_table() {
    static const programs::Table table = [] {
        programs::Table t;
        t.program = "bench_mock";
        t.summary = "bench_mock: robot-steps per second of the kinematic mock, per swarm size";
        t.footer = "Prints: robots=N robot_steps_per_s=X per size (per second of CPU time, one core).\n"
                   "Worlds have about 4 robots per m^2; every robot reads all sensors each tick.";
        t.flags = {
            {"--robot-steps", "N", "robot-steps measured per swarm size; default 300000", programs::integer_in(1, 1000000000)},
            {"--seed", "S", "world and random-walk seed; default 1", programs::integer_in(0, UINT64_MAX)},
            {"--sizes", "N,N,...", "swarm sizes; default 3,30,300,3000",
             programs::comma_list("comma-separated integers in [1, 100000]",
                                  [](std::string_view s) { return programs::whole_integer(s, 100000).value_or(0) >= 1; }, true)},
            {"--cpu", "N", "run pinned to logical CPU N; default: wherever the scheduler puts it",
             programs::integer_in(0, CPU_SETSIZE - 1)},
            {"--print-hash", "", "also print each run's trajectory_hash and sensor checksum", programs::no_value("no value")},
        };
        return t;
    }();
    return table;
}

ParseResult parse_options(int argc, const char* const* argv) {
    return programs::parse_into<Options>(options_table(), argc, argv, [](const programs::Values& v, Options& o) -> std::optional<std::string> {
        o.robot_steps = v.integer("--robot-steps", o.robot_steps);
        o.seed = v.integer("--seed", o.seed);
        if (v.given("--sizes")) {
            o.sizes.clear();
            for (const std::string& n : programs::comma_items(v.text("--sizes")))
                o.sizes.push_back(static_cast<std::size_t>(programs::whole_integer(n, 100000).value_or(1)));
        }
        if (v.given("--cpu")) o.cpu = static_cast<int>(v.integer("--cpu", 0));
        o.print_hash = v.given("--print-hash");
        return std::nullopt;
    });
}

}  // namespace bench_mock

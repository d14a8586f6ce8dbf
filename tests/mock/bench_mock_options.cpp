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
        t.footer = "Prints: robots=N robot_steps_per_s=X per size (per second of CPU time, one core); with --threads\n"
                   "also threads=T wall_robot_steps_per_s=W speedup=S (wall time, against the first thread count)\n"
                   "sense_us=A step_us=B (wall microseconds per robot-step in World::each_robot and World::step);\n"
                   "with --construction robots=N construction_s=X us_per_robot=Y.\n"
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
            {"--sensing", "MODEL",
             "what cameras see of LEDs (sim.sensing): same_tick (default; robots read in order, one random walk) or "
             "previous_tick (the two-phase tick: World::each_robot, a random walk per robot)",
             programs::one_of({"same_tick", "previous_tick"})},
            {"--threads", "N,N,...",
             "thread counts (World::set_threads), each size run at each; more than 1 needs --sensing previous_tick; "
             "default 1",
             programs::comma_list("comma-separated integers in [1, 64]",
                                  [](std::string_view s) { return programs::whole_integer(s, 64).value_or(0) >= 1; })},
            {"--min-part", "N",
             "with --threads: the fewest robots or bodies a thread takes in a step's per-robot loops "
             "(World::set_threads); default World::default_min_part",
             programs::integer_in(1, 100000000)},
            {"--construction", "", "only time World::create at each size (default sizes 1000,10000,100000)",
             programs::no_value("no value")},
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
        o.previous_tick = v.text("--sensing") == "previous_tick";
        if (v.given("--threads")) {
            o.threads.clear();
            for (const std::string& n : programs::comma_items(v.text("--threads")))
                o.threads.push_back(static_cast<std::size_t>(programs::whole_integer(n, 64).value_or(1)));
        }
        if (v.given("--min-part")) o.min_part = static_cast<std::size_t>(v.integer("--min-part", 1));
        o.construction = v.given("--construction");
        if (o.construction && !v.given("--sizes")) o.sizes = {1000, 10000, 100000};
        for (std::size_t n : o.threads)
            if (n > 1 && !o.previous_tick)
                return options_table().error("--threads", "more than one thread needs --sensing previous_tick");
        return std::nullopt;
    });
}

}  // namespace bench_mock

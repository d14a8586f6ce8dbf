// SPDX-License-Identifier: MIT
// bench_model_parameter's flag table and its rule between flags: each --values item must be a
// value the mock accepts for --parameter (mock::validate decides).
#include "bench_model_parameter_options.hpp"

#include "comma_list.hpp"
#include "ordered_runs.hpp"
#include "printable.hpp"
#include "swarmbot/hal/mock/validation.hpp"

namespace bench_model_parameter {

namespace {

namespace programs = swarmbot::programs;
namespace mock = swarmbot::mock;

constexpr Parameter parameters[] = {
    {"gripper_jaw_speed", &mock::SbotParams::gripper_jaw_speed, "10,2.8,1.4,0.7,0.35"},
    {"connected_drive_efficiency", &mock::SbotParams::connected_drive_efficiency, "1,0.95,0.9,0.85,0.8"},
};

bool finite(std::string_view s) { return programs::finite_number(s).has_value(); }

}  // namespace

const programs::Table& options_table() {
    static const programs::Table table = [] {
        programs::Table t;
        t.program = "bench_model_parameter";
        t.summary = "bench_model_parameter: what one of the mock's unmeasured physical parameters (a field of SbotParams\n"
                    "that no s-bot figure fixes) does to the hill-crossing experiment.";
        t.footer = "  gripper_jaw_speed           rad/s of aperture (default values 10,2.8,1.4,0.7,0.35)\n"
                   "  connected_drive_efficiency  share of the commanded track speed a swarm-bot member achieves\n"
                   "                              (default values 1,0.95,0.9,0.85,0.8)\n"
                   "For each value runs preemptive and independent on flat ground (--flat-trials each) and basic,\n"
                   "preemptive and coordination on the 30 deg hill at angles 0 and 60 (--hill-trials per cell), 3 s-bots,\n"
                   "trial i with seed S + i (--seed, default 1: the default matrix's seeds). Prints one line per value.";
        t.flags = {
            {"--parameter", "NAME", "the parameter swept", programs::one_of({parameters[0].name, parameters[1].name}), false, true},
            {"--values", "V,V,...", "the values swept; default the parameter's",
             programs::comma_list("finite numbers separated by commas, each one the mock accepts", finite, true)},
            {"--flat-trials", "N", "trials per flat cell; default 1000", programs::integer_in(1, 1000000)},
            {"--hill-trials", "N", "trials per hill cell; default 200", programs::integer_in(1, 1000000)},
            {"--seed", "S", "trial i has seed S + i; default 1", programs::integer_in(0, 1000000000000ull)},
            {"--jobs", "N", "threads; default the number of cores", programs::integer_in(1, 1024)},
        };
        return t;
    }();
    return table;
}

ParseResult parse_options(int argc, const char* const* argv) {
    return programs::parse_into<Options>(options_table(), argc, argv, [](const programs::Values& v, Options& o) -> std::optional<std::string> {
        for (const Parameter& p : parameters)
            if (v.text("--parameter") == p.name) o.parameter = &p;
        const std::string list = v.given("--values") ? v.text("--values") : o.parameter->default_values;
        for (const std::string& item : programs::comma_items(list)) {
            mock::WorldParams w;
            w.sbot.*(o.parameter->field) = *programs::finite_number(item);
            if (const auto error = mock::validate(w))
                return "--values: " + programs::quoted(item) + " is not valid: " + error->parameter + " " + error->reason;
            o.values.push_back(w.sbot.*(o.parameter->field));
        }
        o.flat_trials = static_cast<std::size_t>(v.integer("--flat-trials", o.flat_trials));
        o.hill_trials = static_cast<std::size_t>(v.integer("--hill-trials", o.hill_trials));
        o.seed = v.integer("--seed", o.seed);
        o.jobs = static_cast<std::size_t>(v.integer("--jobs", programs::default_jobs()));
        return std::nullopt;
    });
}

}  // namespace bench_model_parameter

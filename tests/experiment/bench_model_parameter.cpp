// SPDX-License-Identifier: MIT
// bench_model_parameter: what one of the mock's unmeasured physical parameters does to the
// hill-crossing experiment. The README's tables "The gripper takes time" (gripper_jaw_speed)
// and "A swarm-bot drives slower" (connected_drive_efficiency) are its output.
//
//   bench_model_parameter --parameter NAME [--values LIST] [--flat-trials N] [--hill-trials N]
//                         [--seed S] [--jobs N]
//
// For each value: preemptive against independent on flat ground (medians of the successful
// trials, and how much slower preemptive is), and the success of basic, preemptive and
// coordination on the 30 deg hill met straight on and at angle 60. Trial i has seed S + i, as in
// hill_crossing (default S = 1, the default matrix's seeds), so the default value's figures are
// hill_crossing's; another S gives seeds the matrix does not use.
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <optional>
#include <string>
#include <thread>
#include <vector>

#include "swarmbot/experiment/experiment.hpp"
#include "swarmbot/experiment/scenario_flags.hpp"

namespace {

namespace ex = swarmbot::experiment;
namespace mock = swarmbot::mock;

[[noreturn]] void usage_error(const char* flag, const char* message, const char* value) {
    std::fprintf(stderr, "bench_model_parameter: %s %s, not '%s' (see --help)\n", flag, message, value ? value : "");
    std::exit(2);
}

// A whole number in [min, max] (the experiment's own flag parser reads it).
std::uint64_t parse_unsigned(const char* flag, const char* text, std::uint64_t min, std::uint64_t max) {
    if (text == nullptr) usage_error(flag, "needs a value", "");
    const std::optional<std::uint64_t> v = ex::parse_flag_integer(text, max);
    if (!v || *v < min) usage_error(flag, "takes a whole number in range", text);
    return *v;
}

// A parameter the bench can sweep: its SbotParams field and the values swept by default.
struct Parameter {
    const char* name;
    double mock::SbotParams::*field;
    const char* default_values;
};
constexpr Parameter parameters[] = {
    {"gripper_jaw_speed", &mock::SbotParams::gripper_jaw_speed, "10,2.8,1.4,0.7,0.35"},
    {"connected_drive_efficiency", &mock::SbotParams::connected_drive_efficiency, "1,0.95,0.9,0.85,0.8"},
};

const Parameter* find_parameter(const char* name) {
    if (name == nullptr) usage_error("--parameter", "needs a value", "");
    for (const Parameter& p : parameters) {
        if (std::strcmp(p.name, name) == 0) return &p;
    }
    usage_error("--parameter", "is one of gripper_jaw_speed, connected_drive_efficiency", name);
}

// Comma-separated values, each one the mock accepts for the parameter (mock::validate decides).
std::vector<double> parse_values(const Parameter& p, const char* text) {
    if (text == nullptr) usage_error("--values", "needs a value", "");
    std::vector<double> out;
    const std::string s = text;
    std::size_t start = 0;
    while (true) {
        const std::size_t comma = s.find(',', start);
        const std::string item = s.substr(start, comma == std::string::npos ? std::string::npos : comma - start);
        const std::optional<double> v = ex::parse_flag_number(item);
        if (!v) usage_error("--values", "takes finite numbers separated by commas", text);
        mock::WorldParams w;
        w.sbot.*p.field = *v;
        if (const auto error = mock::validate(w)) {
            std::fprintf(stderr, "bench_model_parameter: --values %s: %s %s, not '%s'\n", text, error->parameter,
                         error->reason, item.c_str());
            std::exit(2);
        }
        out.push_back(*v);
        if (comma == std::string::npos) break;
        start = comma + 1;
    }
    return out;
}

struct Cell {
    ex::StrategyId strategy;
    ex::Scenario scenario;
    std::size_t trials;
};

ex::CellSummary run_cell(const Cell& cell, const Parameter& p, double value, std::uint64_t seed, std::size_t jobs) {
    const auto specs = ex::build_trials({cell.strategy}, {cell.scenario}, cell.trials, seed);
    const ex::WorldAdjustment set = [&p, value](mock::WorldParams& w) { w.sbot.*p.field = value; };
    const auto records = ex::run_trials_with(specs, jobs, [&](const ex::TrialSpec& spec, std::size_t) {
        return ex::run_trial(spec, nullptr, swarmbot::Parameters{}, nullptr, set);
    });
    return ex::summarise_cell(cell.strategy, cell.scenario, records);
}

}  // namespace

int main(int argc, char** argv) {
    const Parameter* parameter = nullptr;
    const char* values_text = nullptr;
    std::size_t flat_trials = 1000, hill_trials = 200;
    std::uint64_t seed = 1;
    std::size_t jobs = std::thread::hardware_concurrency() == 0 ? 1 : std::thread::hardware_concurrency();
    for (int i = 1; i < argc; ++i) {
        const char* a = argv[i];
        const char* value = i + 1 < argc ? argv[i + 1] : nullptr;
        if (std::strcmp(a, "--help") == 0 || std::strcmp(a, "-h") == 0) {
            std::printf(
                "usage: bench_model_parameter --parameter NAME [--values LIST] [--flat-trials N] [--hill-trials N]\n"
                "                             [--seed S] [--jobs N]\n"
                "  NAME is a field of the mock's SbotParams that no s-bot figure fixes:\n"
                "    gripper_jaw_speed           rad/s of aperture (default values 10,2.8,1.4,0.7,0.35)\n"
                "    connected_drive_efficiency  share of the commanded track speed a swarm-bot member\n"
                "                                achieves (default values 1,0.95,0.9,0.85,0.8)\n"
                "  For each value runs preemptive and independent on flat ground (--flat-trials each,\n"
                "  default 1000) and basic, preemptive and coordination on the 30 deg hill at angles 0\n"
                "  and 60 (--hill-trials per cell, default 200), 3 s-bots, trial i with seed S + i\n"
                "  (--seed, default 1: the default matrix's seeds), on --jobs threads (default: the\n"
                "  cores). Prints one line per value.\n");
            return 0;
        } else if (std::strcmp(a, "--parameter") == 0) {
            parameter = find_parameter(value);
            ++i;
        } else if (std::strcmp(a, "--values") == 0) {
            if (value == nullptr) usage_error(a, "needs a value", "");
            values_text = value;
            ++i;
        } else if (std::strcmp(a, "--flat-trials") == 0) {
            flat_trials = parse_unsigned(a, value, 1, 1'000'000);
            ++i;
        } else if (std::strcmp(a, "--hill-trials") == 0) {
            hill_trials = parse_unsigned(a, value, 1, 1'000'000);
            ++i;
        } else if (std::strcmp(a, "--seed") == 0) {
            seed = parse_unsigned(a, value, 0, 1'000'000'000'000ull);
            ++i;
        } else if (std::strcmp(a, "--jobs") == 0) {
            jobs = parse_unsigned(a, value, 1, 1024);
            ++i;
        } else {
            usage_error("argument", "is not one of --parameter, --values, --flat-trials, --hill-trials, --seed, --jobs, --help",
                        a);
        }
    }
    if (parameter == nullptr) usage_error("--parameter", "is required", "");
    const std::vector<double> values = parse_values(*parameter, values_text ? values_text : parameter->default_values);

    const ex::Scenario flat{0.0, 0.0, 3, ex::default_time_limit_s, 0.0};
    const ex::Scenario straight{30.0, 0.0, 3, ex::default_time_limit_s, 0.0};
    const ex::Scenario oblique{30.0, 60.0, 3, ex::default_time_limit_s, 0.0};
    for (const double v : values) {
        const ex::CellSummary pre = run_cell({ex::StrategyId::preemptive, flat, flat_trials}, *parameter, v, seed, jobs);
        const ex::CellSummary ind = run_cell({ex::StrategyId::independent, flat, flat_trials}, *parameter, v, seed, jobs);
        std::printf("%s=%g flat(%zu): preemptive_median_s=%.2f independent_median_s=%.2f slower=%.1f%%", parameter->name, v,
                    flat_trials, pre.median_time_s.value_or(NAN), ind.median_time_s.value_or(NAN),
                    100.0 * (pre.median_time_s.value_or(NAN) / ind.median_time_s.value_or(NAN) - 1.0));
        std::printf(" hill30(%zu):", hill_trials);
        for (const ex::StrategyId s : {ex::StrategyId::basic, ex::StrategyId::preemptive, ex::StrategyId::coordination}) {
            const ex::CellSummary a0 = run_cell({s, straight, hill_trials}, *parameter, v, seed, jobs);
            const ex::CellSummary a60 = run_cell({s, oblique, hill_trials}, *parameter, v, seed, jobs);
            std::printf(" %s=%.1f/%.1f%%", ex::strategy_name(s), 100.0 * a0.success_rate, 100.0 * a60.success_rate);
        }
        std::printf("\n");
        std::fflush(stdout);
    }
    return 0;
}

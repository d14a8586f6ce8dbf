// SPDX-License-Identifier: MIT
#pragma once
// The rows of the world flags every program that builds a trial takes (--hill-slope,
// --hill-angle, --robots, --seed, --time-limit, --noise, --strategy), with the experiment's
// limits, and the scenario they describe. Header-only: swarmbot_programs does not link the
// experiment; the programs that include this do.

#include <cstdint>
#include <string>
#include <string_view>

#include "flag_table.hpp"
#include "swarmbot/experiment/scenario.hpp"
#include "swarmbot/experiment/scenario_flags.hpp"

namespace swarmbot::programs {

namespace scenario_rows {

inline Flag hill_slope(std::string help) {
    return {"--hill-slope", "DEG", std::move(help), number_in(0.0, experiment::max_hill_slope_deg, Interval::right_open, "degrees")};
}
inline Flag hill_angle(std::string help) {
    return {"--hill-angle", "DEG", std::move(help),
            matching("a number of degrees in [-360, 360], the ridge not within 5 deg of parallel to the start->light axis",
                     [](std::string_view v) {
                         const auto x = experiment::parse_flag_number(v);
                         return x && experiment::hill_angle_accepted(*x);
                     })};
}
inline Flag robots(std::string help, std::uint64_t max = experiment::max_robots, std::string accepts = "") {
    Flag f{"--robots", "N", std::move(help), integer_in(1, max)};
    if (!accepts.empty()) f.accepts.text = std::move(accepts);
    return f;
}
inline Flag seed(std::string help) {
    return {"--seed", "S", std::move(help), integer_in(0, UINT64_MAX)};
}
inline Flag time_limit(std::string help) {
    return {"--time-limit", "SECONDS", std::move(help), number_in(0.0, experiment::max_time_limit_s, Interval::left_open, "seconds")};
}
inline Flag noise(std::string help) { return {"--noise", "LEVEL", std::move(help), number_in(0.0, 1.0, Interval::closed)}; }
// --strategy NAME, one of the four (and `extra` names, e.g. "all").
inline Flag strategy(std::string help, std::vector<std::string> extra = {}) {
    std::vector<std::string> names;
    for (experiment::StrategyId s : experiment::all_strategies) names.emplace_back(experiment::strategy_name(s));
    names.insert(names.end(), extra.begin(), extra.end());
    return {"--strategy", "NAME", std::move(help), one_of(std::move(names))};
}

}  // namespace scenario_rows

// The scenario fields of the world flags given in `v` (checked by the rows above), over `sc`.
inline void apply_scenario_rows(const Values& v, experiment::Scenario& sc) {
    sc.hill_slope_deg = v.number("--hill-slope", sc.hill_slope_deg);
    sc.hill_angle_deg = v.number("--hill-angle", sc.hill_angle_deg);
    sc.robots = static_cast<std::size_t>(v.integer("--robots", sc.robots));
    sc.time_limit_s = v.number("--time-limit", sc.time_limit_s);
    sc.noise = v.number("--noise", sc.noise);
}

}  // namespace swarmbot::programs

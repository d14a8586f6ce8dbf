// SPDX-License-Identifier: MIT
#include "run_config.hpp"
#include "printable.hpp"

#include <cstdio>

namespace swarmbot::hill_crossing {

namespace {
std::string number(double v) { return programs::formatted("%g", v); }
}  // namespace

std::string scenario_label(const ex::Scenario& sc) {
    std::string s = sc.hill_slope_deg == 0.0 ? std::string("flat") : number(sc.hill_slope_deg) + " deg hill";
    if (sc.hill_slope_deg != 0.0 && sc.hill_angle_deg != 0.0) s += " at " + number(sc.hill_angle_deg) + " deg";
    if (sc.robots != 3) s += ", " + std::to_string(sc.robots) + (sc.robots == 1 ? " s-bot" : " s-bots");
    if (sc.noise != 0.0) s += ", noise " + number(sc.noise);
    return s;
}

std::string refinement_list(Refinements set) {
    std::string out;
    for (const RefinementInfo& info : refinement_table) {
        if (!set.has(info.id)) continue;
        if (!out.empty()) out += ", ";
        out += info.name;
    }
    return out;
}

std::string controller_label(Family family, Refinements ran, ex::StrategyId s) {
    if (family == Family::study) return "study";
    const Refinements all = ex::applicable_refinements(s);
    Refinements missing;
    for (const RefinementInfo& info : refinement_table) {
        if (all.has(info.id) && !ran.has(info.id)) missing = missing.with(info.id);
    }
    if (missing.empty()) return "refined";
    if (ran.size() <= missing.size()) return ran.empty() ? "refined, none" : "study + " + refinement_list(ran);
    return "refined - " + refinement_list(missing);
}

}  // namespace swarmbot::hill_crossing

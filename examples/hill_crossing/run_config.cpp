#include "run_config.hpp"

#include <cstdio>

namespace swarmbot::hill_crossing {

namespace {
std::string number(double v) {
    char buf[32];
    std::snprintf(buf, sizeof buf, "%g", v);
    return buf;
}
}  // namespace

std::string scenario_label(const ex::Scenario& sc) {
    std::string s = sc.hill_slope_deg == 0.0 ? std::string("flat") : number(sc.hill_slope_deg) + " deg hill";
    if (sc.hill_slope_deg != 0.0 && sc.hill_angle_deg != 0.0) s += " at " + number(sc.hill_angle_deg) + " deg";
    if (sc.robots != 3) s += ", " + std::to_string(sc.robots) + (sc.robots == 1 ? " s-bot" : " s-bots");
    if (sc.noise != 0.0) s += ", noise " + number(sc.noise);
    return s;
}

}  // namespace swarmbot::hill_crossing

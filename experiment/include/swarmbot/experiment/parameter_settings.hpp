// SPDX-License-Identifier: MIT
#pragma once
// --set NAME=VALUE and --params FILE for programs: one lookup over the controller's parameter
// table (swarmbot/parameter_table.hpp) and the mock's (hal/mock/parameter_table.hpp), with every
// error one line naming the parameter. For programs (std::string); the framework never includes it.

#include <cctype>
#include <cmath>
#include <cstdio>
#include <optional>
#include <string>
#include <string_view>

#include "swarmbot/experiment/scenario_flags.hpp"
#include "swarmbot/experiment/trial.hpp"
#include "swarmbot/hal/mock/parameter_table.hpp"
#include "swarmbot/parameter_table.hpp"

namespace swarmbot::experiment {

// A parameter of either table, as programs address it.
struct SettingRef {
    const ParameterRow<Parameters>* controller = nullptr;
    const ParameterRow<mock::WorldParams>* world = nullptr;

    bool found() const { return controller != nullptr || world != nullptr; }
    const char* name() const { return controller ? controller->name : world->name; }
    const char* unit() const { return controller ? controller->unit : world->unit; }
    ParameterRange range() const { return controller ? controller->range : world->range; }
    bool integer() const { return controller ? controller->integer : world->integer; }
    double get(const Settings& s) const { return controller ? controller->get(s.controller) : world->get(s.world); }
    void set(Settings& s, double v) const {
        if (controller) {
            controller->set(s.controller, v);
        } else {
            world->set(s.world, v);
        }
    }
};

inline SettingRef find_setting(std::string_view name) {
    return SettingRef{find_parameter(controller_parameters, name), find_parameter(mock::world_parameters, name)};
}

// "[0, 1]", "(0, 1]": a range as help texts and errors print it.
inline std::string range_text(const ParameterRange& r) {
    char buf[96];
    std::snprintf(buf, sizeof buf, "%c%g, %g%c", r.min_open ? '(' : '[', r.min, r.max, r.max_open ? ')' : ']');
    return buf;
}

// Sets one parameter from its value text: a number, optionally followed by the table's unit
// ("20deg", "0.1s"). nullopt on success, else one line naming the parameter.
inline std::optional<std::string> set_parameter(Settings& s, const SettingRef& ref, std::string_view text) {
    const std::string unit = ref.unit();
    std::string_view number = text;
    if (!unit.empty() && number.size() > unit.size() && number.substr(number.size() - unit.size()) == unit)
        number.remove_suffix(unit.size());
    const std::string expected = std::string(ref.integer() ? "an integer" : "a number") + " in " + range_text(ref.range()) +
                                 (unit.empty() ? std::string() : " " + unit);
    const auto v = parse_flag_number(number);
    if (!v) {
        const bool has_letters = !number.empty() && (std::isalpha(static_cast<unsigned char>(number.back())) != 0 ||
                                                     number.back() == '/');
        const std::string problem = has_letters ? "wrong unit or not a number" : "not a number";
        return std::string(ref.name()) + ": '" + std::string(text) + "' is " + problem + "; expected " + expected;
    }
    if ((ref.integer() && *v != std::floor(*v)) || !ref.range().contains(*v))
        return std::string(ref.name()) + ": " + std::string(text) + " is out of range; expected " + expected;
    ref.set(s, *v);
    return std::nullopt;
}

// "NAME=VALUE".
inline std::optional<std::string> apply_setting(Settings& s, std::string_view assignment) {
    const auto eq = assignment.find('=');
    if (eq == std::string_view::npos || eq == 0)
        return "'" + std::string(assignment) + "' is not NAME=VALUE; expected a parameter of --list-parameters";
    const std::string_view name = assignment.substr(0, eq);
    const SettingRef ref = find_setting(name);
    if (!ref.found()) return "'" + std::string(name) + "' is not a parameter; expected a name of --list-parameters";
    return set_parameter(s, ref, assignment.substr(eq + 1));
}

// The mock's own checks of how its values relate (validate()), on the world of `sc`.
inline std::optional<std::string> check_world_settings(const Settings& s, const Scenario& sc, std::uint64_t seed) {
    if (const auto e = mock::validate(world_params(sc, seed, s.world)))
        return std::string(e->parameter) + ": " + e->reason;
    return std::nullopt;
}

}  // namespace swarmbot::experiment

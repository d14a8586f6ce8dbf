// SPDX-License-Identifier: MIT
#pragma once
// Every parameter of a run as JSON ({"NAME": value, ...}, both tables, table order), and --params
// files back: a flat object of that shape, or a --json document whose config holds one. For
// programs (nlohmann/json); the framework never includes it.

#include <optional>
#include <string>

#include "swarmbot/experiment/json_record.hpp"
#include "swarmbot/experiment/parameter_settings.hpp"

namespace swarmbot::experiment {

inline record_json parameters_to_json(const Settings& s) {
    record_json out = record_json::object();
    for (const auto& row : controller_parameters) out[row.name] = row.get(s.controller);
    for (const auto& row : mock::world_parameters) out[row.name] = row.get(s.world);
    return out;
}

// Applies each entry of `j` in turn: nullopt on success, else one line naming the parameter.
inline std::optional<std::string> parameters_from_json(const record_json& j, Settings& s) {
    const record_json* object = &j;
    if (j.is_object() && j.contains("config") && j["config"].is_object() && j["config"].contains("parameters"))
        object = &j["config"]["parameters"];
    if (!object->is_object()) return std::string("not an object of parameters {\"NAME\": number, ...}");
    for (const auto& [name, value] : object->items()) {
        const SettingRef ref = find_setting(name);
        if (!ref.found()) return quoted_for_message(name) + " is not a parameter; expected a name of --list-parameters";
        if (!value.is_number()) return std::string(ref.name()) + ": " + value.dump() + " is not a number";
        const std::string text = value.dump();
        if (auto e = set_parameter(s, ref, text)) return e;
    }
    return std::nullopt;
}

}  // namespace swarmbot::experiment

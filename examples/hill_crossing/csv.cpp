// SPDX-License-Identifier: MIT
#include "csv.hpp"

#include <string_view>

#include "json_io.hpp"

namespace swarmbot::hill_crossing {

namespace {

// One CSV cell from a JSON value: null -> empty, strings quoted when they need it.
std::string cell(const json& v) {
    if (v.is_null()) return "";
    if (v.is_string()) {
        const std::string s = v.get<std::string>();
        if (s.find_first_of(",\"\n") == std::string::npos) return s;
        std::string q = "\"";
        for (char c : s) q += c == '"' ? std::string("\"\"") : std::string(1, c);
        return q + "\"";
    }
    return v.dump();  // numbers round-trip exactly; booleans as true/false
}

// The refinements that ran, ';'-separated (a CSV cell needs no quotes then).
std::string names(const json& list) {
    std::string out;
    for (const json& n : list) {
        if (!out.empty()) out += ';';
        out += n.get<std::string>();
    }
    return out;
}

// The columns, in the order of the JSON trial record.
constexpr const char* columns[] = {"controller", "refinements", "strategy", "hill_slope_deg", "hill_angle_deg", "robots", "time_limit_s",
                                   "noise", "seed", "success", "completion_time_s", "failure", "toppled",
                                   "assembled", "swarmbot_size", "time_to_assemble_s", "ticks",
                                   "trajectory_hash", "retreat_cycles"};

}  // namespace

std::string csv_header() {
    std::string out;
    for (const char* c : columns) {
        if (!out.empty()) out += ',';
        out += c;
    }
    out += '\n';
    return out;
}

std::string csv_row(const ex::TrialRecord& r) {
    const json j = trial_to_json(r);
    std::string out;
    bool first = true;
    for (const char* c : columns) {
        if (!first) out += ',';
        first = false;
        out += std::string_view(c) == "refinements" ? names(j.at(c)) : cell(j.at(c));
    }
    out += '\n';
    return out;
}

std::string trials_csv(const std::vector<ex::TrialRecord>& records) {
    std::string out = csv_header();
    for (const ex::TrialRecord& r : records) out += csv_row(r);
    return out;
}

}  // namespace swarmbot::hill_crossing

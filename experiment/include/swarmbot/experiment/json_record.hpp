#pragma once
// A trial record as JSON, and back: the one writer and reader of the record fields that
// hill_crossing's --json files and sbot_board_emulator's --json file share, so that a run over
// CAN and an in-process run can be compared field by field.
//
// For programs only (it needs nlohmann/json and throws on malformed input while parsing): the
// framework and the backends never include it.

#include <cinttypes>
#include <cstdint>
#include <cstdio>
#include <exception>
#include <optional>
#include <stdexcept>
#include <string>

#include <nlohmann/json.hpp>

#include "swarmbot/experiment/trial.hpp"

namespace swarmbot::experiment {

// ordered: files list the fields in the order the documentation gives them.
using record_json = nlohmann::ordered_json;

// "0x" and 16 hex digits: 64-bit hashes do not survive JSON readers that use doubles.
inline std::string hash_hex(std::uint64_t h) {
    char buf[24];
    std::snprintf(buf, sizeof buf, "0x%016" PRIx64, h);
    return buf;
}

inline record_json scenario_to_json(const Scenario& sc) {
    return record_json{{"hill_slope_deg", sc.hill_slope_deg},
                       {"hill_angle_deg", sc.hill_angle_deg},
                       {"robots", sc.robots},
                       {"time_limit_s", sc.time_limit_s},
                       {"noise", sc.noise}};
}

// Throws nlohmann's exceptions on missing or mistyped fields.
inline Scenario scenario_from_json(const record_json& j) {
    Scenario sc;
    sc.hill_slope_deg = j.at("hill_slope_deg").get<double>();
    sc.hill_angle_deg = j.at("hill_angle_deg").get<double>();
    sc.robots = j.at("robots").get<std::size_t>();
    sc.time_limit_s = j.at("time_limit_s").get<double>();
    sc.noise = j.at("noise").get<double>();
    return sc;
}

inline StrategyId strategy_from_json(const record_json& j) {
    auto s = parse_strategy(j.get<std::string>());
    if (!s) throw std::invalid_argument("unknown strategy '" + j.get<std::string>() + "'");
    return *s;
}

namespace json_detail {
inline record_json optional_number(const std::optional<double>& v) { return v ? record_json(*v) : record_json(nullptr); }
inline std::optional<double> optional_from(const record_json& j, const char* key) {
    const record_json& v = j.at(key);
    if (v.is_null()) return std::nullopt;
    return v.get<double>();
}
}  // namespace json_detail

inline record_json trial_record_to_json(const TrialRecord& r) {
    record_json j = {{"strategy", strategy_name(r.strategy)}};
    j.update(scenario_to_json(r.scenario));
    j["seed"] = r.seed;
    j["success"] = r.success;
    j["completion_time_s"] = json_detail::optional_number(r.completion_time_s);
    j["failure"] = r.failure == Failure::none ? record_json(nullptr) : record_json(failure_name(r.failure));
    j["toppled"] = r.toppled;
    j["assembled"] = r.assembled;
    j["swarmbot_size"] = r.swarmbot_size;
    j["time_to_assemble_s"] = json_detail::optional_number(r.time_to_assemble_s);
    j["ticks"] = r.ticks;
    j["trajectory_hash"] = hash_hex(r.trajectory_hash);
    j["retreat_cycles"] = r.retreat_cycles;
    if (r.error != nullptr) j["error"] = r.error;
    return j;
}

// Reads a record written by trial_record_to_json: nullopt on success, else what is wrong (one
// line). `out` is changed only on success.
inline std::optional<std::string> trial_record_from_json(const record_json& j, TrialRecord& out) {
    try {
        TrialRecord r;
        r.strategy = strategy_from_json(j.at("strategy"));
        r.scenario = scenario_from_json(j);
        r.seed = j.at("seed").get<std::uint64_t>();
        r.success = j.at("success").get<bool>();
        r.completion_time_s = json_detail::optional_from(j, "completion_time_s");
        const record_json& f = j.at("failure");
        r.failure = Failure::none;
        if (!f.is_null()) {
            const std::string name = f.get<std::string>();
            bool known = false;
            for (Failure x : {Failure::toppled, Failure::timeout, Failure::invalid}) {
                if (name == failure_name(x)) {
                    r.failure = x;
                    known = true;
                }
            }
            if (!known) return "unknown failure '" + name + "'";
        }
        if (r.success != (r.failure == Failure::none) || r.success != r.completion_time_s.has_value())
            return "inconsistent success, failure and completion_time_s";
        r.toppled = j.at("toppled").get<std::size_t>();
        r.assembled = j.at("assembled").get<bool>();
        r.swarmbot_size = j.at("swarmbot_size").get<std::size_t>();
        r.time_to_assemble_s = json_detail::optional_from(j, "time_to_assemble_s");
        r.ticks = j.at("ticks").get<std::uint64_t>();
        const std::string h = j.at("trajectory_hash").get<std::string>();
        if (h.size() != 18 || h.compare(0, 2, "0x") != 0) return "trajectory_hash is not 0x and 16 hex digits";
        r.trajectory_hash = std::stoull(h.substr(2), nullptr, 16);
        r.retreat_cycles = j.at("retreat_cycles").get<int>();
        out = r;
        return std::nullopt;
    } catch (const std::exception& e) {
        return std::string("bad trial record: ") + e.what();
    }
}

}  // namespace swarmbot::experiment

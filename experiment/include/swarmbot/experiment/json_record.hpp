// SPDX-License-Identifier: MIT
#pragma once
// A trial record as JSON, and back: the one writer and reader of the record fields that
// hill_crossing's --json files and sbot_board_emulator's --json file share, so that a run over
// CAN and an in-process run can be compared field by field.
//
// For programs only (it needs nlohmann/json and throws on malformed input while parsing): the
// framework and the backends never include it.

#include <charconv>
#include <cinttypes>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <exception>
#include <limits>
#include <optional>
#include <stdexcept>
#include <string>
#include <system_error>
#include <type_traits>
#include <vector>

#include <nlohmann/json.hpp>

#include "swarmbot/experiment/trial.hpp"
#include "swarmbot/experiment/validity.hpp"

namespace swarmbot::experiment {

// ordered: files list the fields in the order the documentation gives them.
using record_json = nlohmann::ordered_json;

// "0x" and 16 hex digits: 64-bit hashes do not survive JSON readers that use doubles.
inline std::string hash_hex(std::uint64_t h) {
    char buf[24];
    std::snprintf(buf, sizeof buf, "0x%016" PRIx64, h);
    return buf;
}

// An integer field, exactly. Found by fuzz_json: nlohmann's get<Int>() converts whatever number
// it finds, so a float beyond Int's range (e.g. "robots": 5e59) was undefined behaviour and a
// negative count ("robots": -1) silently became 2^64 - 1. Throws std::invalid_argument (the
// readers turn it into their one-line error) unless the value is an integer that Int holds.
template <class Int>
Int integer_from(const record_json& v, const char* name) {
    static_assert(std::is_integral_v<Int>);
    bool fits = false;
    Int out = 0;
    if (v.is_number_unsigned()) {
        const auto x = v.get<std::uint64_t>();
        fits = x <= static_cast<std::uint64_t>(std::numeric_limits<Int>::max());
        out = static_cast<Int>(x);
    } else if (v.is_number_integer()) {
        const auto x = v.get<std::int64_t>();
        fits = x >= static_cast<std::int64_t>(std::numeric_limits<Int>::min()) &&
               (x < 0 || static_cast<std::uint64_t>(x) <= static_cast<std::uint64_t>(std::numeric_limits<Int>::max()));
        out = static_cast<Int>(x);
    }
    if (!fits) throw std::invalid_argument(std::string(name) + ": " + v.dump() + " is not an integer in range");
    return out;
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
    sc.robots = integer_from<std::size_t>(j.at("robots"), "robots");
    sc.time_limit_s = j.at("time_limit_s").get<double>();
    sc.noise = j.at("noise").get<double>();
    return sc;
}

// A string read from a file, quoted for a one-line message. Found by fuzz_json: names were
// echoed as read, so a strategy named "a\nb" (a JSON escape) split the error over two lines;
// JSON's own quoting escapes every control character (and replaces invalid UTF-8).
inline std::string quoted_for_message(const std::string& text) {
    return record_json(text).dump(-1, ' ', false, record_json::error_handler_t::replace);
}

inline StrategyId strategy_from_json(const record_json& j) {
    auto s = parse_strategy(j.get<std::string>());
    if (!s) throw std::invalid_argument("unknown strategy " + quoted_for_message(j.get<std::string>()));
    return *s;
}

// The names of a set of refinements, in table order.
inline record_json refinements_to_json(Refinements on) {
    record_json names = record_json::array();
    for (const RefinementInfo& info : refinement_table) {
        if (on.has(info.id)) names.push_back(info.name);
    }
    return names;
}
inline Refinements refinements_from_json(const record_json& j) {
    if (!j.is_array()) throw std::invalid_argument("refinements is not an array of names");
    Refinements on;
    for (const record_json& name : j) {
        Refinement r{};
        if (!name.is_string() || !parse_refinement(name.get<std::string>(), r))
            throw std::invalid_argument("unknown refinement " + name.dump(-1, ' ', false, record_json::error_handler_t::replace));
        on = on.with(r);
    }
    return on;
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
    record_json j = {{"controller", family_name(r.controller)}, {"strategy", strategy_name(r.strategy)}};
    j["refinements"] = refinements_to_json(ControllerSpec{r.controller, r.refinements}.effective(r.strategy));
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
    j["valid"] = r.valid;
    j["invalid"] = record_json::array();
    for (std::size_t i = 0; i < invalidity_count; ++i)
        if (r.invalid & (1u << i)) j["invalid"].push_back(invalidity_names[i]);
    if (r.error != nullptr) j["error"] = r.error;
    return j;
}

// Reads a record written by trial_record_to_json: nullopt on success, else what is wrong (one
// line). `out` is changed only on success.
inline std::optional<std::string> trial_record_from_json(const record_json& j, TrialRecord& out) {
    try {
        TrialRecord r;
        r.strategy = strategy_from_json(j.at("strategy"));
        // Files written before the study family existed hold refined trials, every refinement on.
        r.controller = Family::refined;
        if (j.contains("controller")) {
            const auto f = parse_family(j.at("controller").get<std::string>());
            if (!f) return "unknown controller " + quoted_for_message(j.at("controller").get<std::string>());
            r.controller = *f;
        }
        r.refinements = j.contains("refinements") ? refinements_from_json(j.at("refinements"))
                                                  : ControllerSpec{r.controller, Refinements::all()}.effective(r.strategy);
        if (!(r.refinements == ControllerSpec{r.controller, r.refinements}.effective(r.strategy)))
            return "refinements that the controller and strategy do not run";
        r.scenario = scenario_from_json(j);
        r.seed = integer_from<std::uint64_t>(j.at("seed"), "seed");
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
            if (!known) return "unknown failure " + quoted_for_message(name);
        }
        if (r.success != (r.failure == Failure::none) || r.success != r.completion_time_s.has_value())
            return "inconsistent success, failure and completion_time_s";
        // Found by fuzz_json: any number was taken as a time, and the quartiles of -1.7e308 and
        // 1.7e308 overflowed to inf, which the merged summary wrote as null. A time is >= 0.
        if (r.completion_time_s && !(std::isfinite(*r.completion_time_s) && *r.completion_time_s >= 0.0))
            return "completion_time_s is not a number of seconds >= 0";
        r.toppled = integer_from<std::size_t>(j.at("toppled"), "toppled");
        r.assembled = j.at("assembled").get<bool>();
        r.swarmbot_size = integer_from<std::size_t>(j.at("swarmbot_size"), "swarmbot_size");
        r.time_to_assemble_s = json_detail::optional_from(j, "time_to_assemble_s");
        if (r.time_to_assemble_s && !(std::isfinite(*r.time_to_assemble_s) && *r.time_to_assemble_s >= 0.0))
            return "time_to_assemble_s is not a number of seconds >= 0";
        r.ticks = integer_from<std::uint64_t>(j.at("ticks"), "ticks");
        const std::string h = j.at("trajectory_hash").get<std::string>();
        if (h.size() != 18 || h.compare(0, 2, "0x") != 0) return "trajectory_hash is not 0x and 16 hex digits";
        // Found by fuzz_json: std::stoull read only a prefix ("0x12zz..." as 0x12) and took a sign
        // ("0x-00...01" as 2^64 - 1). from_chars takes no sign for an unsigned type: all 16
        // characters must be hex digits.
        const auto [end, ec] = std::from_chars(h.data() + 2, h.data() + h.size(), r.trajectory_hash, 16);
        if (ec != std::errc{} || end != h.data() + h.size()) return "trajectory_hash is not 0x and 16 hex digits";
        r.retreat_cycles = integer_from<int>(j.at("retreat_cycles"), "retreat_cycles");
        if (const auto v = j.find("valid"); v != j.end()) r.valid = v->get<bool>();  // absent in files before validity
        if (const auto list = j.find("invalid"); list != j.end()) {
            for (const auto& name : list->get<std::vector<std::string>>()) {
                const auto reason = parse_invalidity(name);
                if (!reason) return "unknown invalidity reason " + quoted_for_message(name);
                r.invalid |= invalidity_bit(*reason);
            }
        }
        if (r.valid != (r.invalid == 0)) return "inconsistent valid and invalid";
        out = r;
        return std::nullopt;
    } catch (const std::exception& e) {
        return std::string("bad trial record: ") + e.what();
    }
}

}  // namespace swarmbot::experiment

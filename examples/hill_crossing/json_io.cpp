// SPDX-License-Identifier: MIT
#include "json_io.hpp"

#include <algorithm>
#include <cinttypes>
#include <cstdio>
#include <limits>
#include <stdexcept>
#include <tuple>
#include <vector>

#include "swarmbot/experiment/parameter_json.hpp"
#include "swarmbot/version.hpp"

namespace swarmbot::hill_crossing {

namespace {

json optional_number(const std::optional<double>& v) { return v ? json(*v) : json(nullptr); }

json scenario_fields(const ex::Scenario& sc) { return ex::scenario_to_json(sc); }
ex::Scenario scenario_from(const json& j) { return ex::scenario_from_json(j); }
ex::StrategyId strategy_from(const json& j) { return ex::strategy_from_json(j); }

}  // namespace

std::string hash_hex(std::uint64_t h) { return ex::hash_hex(h); }

// The record's fields are the experiment's (swarmbot/experiment/json_record.hpp), shared with
// sbot_board_emulator.
json trial_to_json(const ex::TrialRecord& r) { return ex::trial_record_to_json(r); }

std::optional<std::string> trial_from_json(const json& j, ex::TrialRecord& out) { return ex::trial_record_from_json(j, out); }

json controller_to_json(const ex::ControllerSpec& c) {
    return json{{"family", family_name(c.family)}, {"refinements", ex::refinements_to_json(c.refinements)}};
}

ex::ControllerSpec controller_from_json(const json& j) {
    const auto f = ex::parse_family(j.at("family").get<std::string>());
    if (!f) throw std::invalid_argument("unknown controller family " + ex::quoted_for_message(j.at("family").get<std::string>()));
    return ex::ControllerSpec{*f, ex::refinements_from_json(j.at("refinements"))};
}

// The build a file came from: swarmbot's version and the git commit of the source tree when the
// build was configured ("unknown" outside a git checkout; "-dirty" with uncommitted changes).
json build_to_json() {
#ifndef SWARMBOT_GIT_COMMIT
#define SWARMBOT_GIT_COMMIT "unknown"
#endif
    return json{{"swarmbot_version", swarmbot::version_string}, {"git_commit", SWARMBOT_GIT_COMMIT}};
}

json config_to_json(const RunConfig& c) {
    json controllers = json::array();
    for (const ex::ControllerSpec& ctl : c.controllers) controllers.push_back(controller_to_json(ctl));
    json strategies = json::array();
    for (ex::StrategyId s : c.strategies) strategies.push_back(ex::strategy_name(s));
    json scenarios = json::array();
    for (const ex::Scenario& sc : c.scenarios) scenarios.push_back(scenario_fields(sc));
    return json{{"program", "hill_crossing"},
                {"format_version", json_format_version},
                {"controllers", controllers},
                {"strategies", strategies},
                {"scenarios", scenarios},
                {"trials_per_cell", c.trials_per_cell},
                {"seed", c.seed},
                {"trials_total", c.controllers.size() * c.strategies.size() * c.scenarios.size() * c.trials_per_cell},
                {"shard", c.sharded() ? json{{"k", c.shard_k}, {"n", c.shard_n}} : json(nullptr)},
                {"parameters", ex::parameters_to_json(c.settings)},
                {"build", build_to_json()}};
}

std::optional<std::string> config_from_json(const json& j, RunConfig& out) {
    try {
        if (j.at("program").get<std::string>() != "hill_crossing") return "not a hill_crossing file";
        // Integers through ex::integer_from: get<Int>() converts any number (see json_record.hpp).
        if (ex::integer_from<int>(j.at("format_version"), "format_version") != json_format_version)
            return "format_version " + j.at("format_version").dump() + " (this program reads " +
                   std::to_string(json_format_version) + ")";
        RunConfig c;
        c.controllers.clear();
        for (const json& ctl : j.at("controllers")) c.controllers.push_back(controller_from_json(ctl));
        for (const json& s : j.at("strategies")) c.strategies.push_back(strategy_from(s));
        for (const json& sc : j.at("scenarios")) c.scenarios.push_back(scenario_from(sc));
        c.trials_per_cell = ex::integer_from<std::size_t>(j.at("trials_per_cell"), "trials_per_cell");
        c.seed = ex::integer_from<std::uint64_t>(j.at("seed"), "seed");
        const json& sh = j.at("shard");
        if (!sh.is_null()) {
            c.shard_k = ex::integer_from<std::size_t>(sh.at("k"), "shard.k");
            c.shard_n = ex::integer_from<std::size_t>(sh.at("n"), "shard.n");
        }
        if (auto e = ex::parameters_from_json(j.at("parameters"), c.settings)) return "parameters: " + *e;
        if (c.controllers.empty() || c.strategies.empty() || c.scenarios.empty() || c.trials_per_cell < 1 || c.shard_k < 1 ||
            c.shard_k > c.shard_n)
            return "config out of range";
        // The merge numbers trials strategy x scenario x trial: that count must fit, and each
        // strategy and scenario must be listed once (hill_crossing never writes one twice) for a
        // trial to have one place.
        if (c.trials_per_cell >
            std::numeric_limits<std::size_t>::max() / c.controllers.size() / c.strategies.size() / c.scenarios.size())
            return "config out of range (more trials than can be counted)";
        std::vector<ex::StrategyId> strategies = c.strategies;
        std::sort(strategies.begin(), strategies.end());
        if (std::adjacent_find(strategies.begin(), strategies.end()) != strategies.end())
            return "config lists a strategy twice";
        for (std::size_t a = 0; a < c.controllers.size(); ++a)
            for (std::size_t b = a + 1; b < c.controllers.size(); ++b)
                if (c.controllers[a] == c.controllers[b]) return "config lists a controller twice";
        using Fields = std::tuple<double, double, std::size_t, double, double>;  // ordered like ==
        std::vector<Fields> scenarios;
        for (const ex::Scenario& sc : c.scenarios)
            scenarios.emplace_back(sc.hill_slope_deg, sc.hill_angle_deg, sc.robots, sc.time_limit_s, sc.noise);
        std::sort(scenarios.begin(), scenarios.end());
        if (std::adjacent_find(scenarios.begin(), scenarios.end()) != scenarios.end())
            return "config lists a scenario twice";
        out = c;
        return std::nullopt;
    } catch (const std::exception& e) {
        return std::string("bad config: ") + e.what();
    }
}

json summary_to_json(const std::vector<ex::CellSummary>& cells) {
    json out = json::array();
    for (const ex::CellSummary& c : cells) {
        json j = {{"controller", family_name(c.controller)},
                  {"refinements", ex::refinements_to_json(c.refinements)},
                  {"strategy", ex::strategy_name(c.strategy)}};
        j.update(scenario_fields(c.scenario));
        j["trials"] = c.trials;
        j["successes"] = c.successes;
        j["success_rate"] = c.success_rate;
        j["median_time_s"] = optional_number(c.median_time_s);
        j["q1_time_s"] = optional_number(c.q1_time_s);
        j["q3_time_s"] = optional_number(c.q3_time_s);
        j["toppled_rate"] = c.toppled_rate;
        j["assembly_rate"] = c.assembly_rate;
        j["mean_retreat_cycles"] = c.mean_retreat_cycles;
        out.push_back(std::move(j));
    }
    return out;
}

json run_document(const RunConfig& c, const std::vector<ex::TrialRecord>& records) {
    json trials = json::array();
    for (const ex::TrialRecord& r : records) trials.push_back(trial_to_json(r));
    return json{{"config", config_to_json(c)}, {"trials", trials}, {"summary", summary_to_json(ex::summarise(records))}};
}

namespace {
// `v` as dump(1) prints it nested `level` deep: every line after the first indented by level.
// Strings never hold a raw newline (JSON escapes it), so every '\n' is a line break.
std::string dump_at(const json& v, std::size_t level) {
    const std::string flat = v.dump(1);
    std::string out;
    out.reserve(flat.size() + flat.size() / 8);
    for (const char c : flat) {
        out += c;
        if (c == '\n') out.append(level, ' ');
    }
    return out;
}
}  // namespace

void JsonObjectWriter::key(std::string_view name) {
    out_(members_++ == 0 ? "{\n " : ",\n ");
    out_(json(std::string(name)).dump() + ": ");
}

void JsonObjectWriter::member(std::string_view name, const json& value) {
    key(name);
    out_(dump_at(value, 1));
}

void JsonObjectWriter::begin_array(std::string_view name) {
    key(name);
    out_("[");
    elements_ = 0;
}

void JsonObjectWriter::element(const json& value) {
    out_(elements_++ == 0 ? "\n  " : ",\n  ");
    out_(dump_at(value, 2));
}

void JsonObjectWriter::end_array() { out_(elements_ == 0 ? "]" : "\n ]"); }

void JsonObjectWriter::end() { out_(members_ == 0 ? "{}\n" : "\n}\n"); }

void RunDocumentWriter::begin(const json& config) {
    writer_.member("config", config);
    writer_.begin_array("trials");
}

void RunDocumentWriter::end(const json& summary) {
    writer_.end_array();
    writer_.member("summary", summary);
    writer_.end();
}

}  // namespace swarmbot::hill_crossing

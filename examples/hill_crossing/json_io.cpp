#include "json_io.hpp"

#include <algorithm>
#include <cinttypes>
#include <cstdio>
#include <map>
#include <stdexcept>
#include <tuple>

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

json config_to_json(const RunConfig& c) {
    json strategies = json::array();
    for (ex::StrategyId s : c.strategies) strategies.push_back(ex::strategy_name(s));
    json scenarios = json::array();
    for (const ex::Scenario& sc : c.scenarios) scenarios.push_back(scenario_fields(sc));
    return json{{"program", "hill_crossing"},
                {"format_version", json_format_version},
                {"strategies", strategies},
                {"scenarios", scenarios},
                {"trials_per_cell", c.trials_per_cell},
                {"seed", c.seed},
                {"trials_total", c.strategies.size() * c.scenarios.size() * c.trials_per_cell},
                {"shard", c.sharded() ? json{{"k", c.shard_k}, {"n", c.shard_n}} : json(nullptr)}};
}

std::optional<std::string> config_from_json(const json& j, RunConfig& out) {
    try {
        if (j.at("program").get<std::string>() != "hill_crossing") return "not a hill_crossing file";
        if (j.at("format_version").get<int>() != json_format_version)
            return "format_version " + j.at("format_version").dump() + " (this program reads " +
                   std::to_string(json_format_version) + ")";
        RunConfig c;
        for (const json& s : j.at("strategies")) c.strategies.push_back(strategy_from(s));
        for (const json& sc : j.at("scenarios")) c.scenarios.push_back(scenario_from(sc));
        c.trials_per_cell = j.at("trials_per_cell").get<std::size_t>();
        c.seed = j.at("seed").get<std::uint64_t>();
        const json& sh = j.at("shard");
        if (!sh.is_null()) {
            c.shard_k = sh.at("k").get<std::size_t>();
            c.shard_n = sh.at("n").get<std::size_t>();
        }
        if (c.strategies.empty() || c.scenarios.empty() || c.trials_per_cell < 1 || c.shard_k < 1 ||
            c.shard_k > c.shard_n)
            return "config out of range";
        out = c;
        return std::nullopt;
    } catch (const std::exception& e) {
        return std::string("bad config: ") + e.what();
    }
}

json summary_to_json(const std::vector<ex::CellSummary>& cells) {
    json out = json::array();
    for (const ex::CellSummary& c : cells) {
        json j = {{"strategy", ex::strategy_name(c.strategy)}};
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

MergeResult merge_documents(const std::vector<std::pair<std::string, json>>& docs) {
    MergeResult m;
    if (docs.empty()) {
        m.error = "merge: no input files";
        return m;
    }
    json reference;  // config without its shard
    RunConfig config;
    for (std::size_t d = 0; d < docs.size(); ++d) {
        const auto& [name, doc] = docs[d];
        if (!doc.is_object() || !doc.contains("config") || !doc.contains("trials") || !doc["trials"].is_array()) {
            m.error = "merge: '" + name + "' is not a hill_crossing --json file (no config and trials)";
            return m;
        }
        RunConfig c;
        if (auto e = config_from_json(doc["config"], c)) {
            m.error = "merge: '" + name + "': " + *e;
            return m;
        }
        json unsharded = doc["config"];
        unsharded["shard"] = nullptr;
        if (d == 0) {
            reference = unsharded;
            config = c;
        } else if (unsharded != reference) {
            m.error = "merge: '" + name + "' comes from a different run than '" + docs[0].first +
                      "' (configs differ in more than the shard)";
            return m;
        }
    }
    config.shard_k = config.shard_n = 1;

    // Index of each trial in the unsharded list.
    using Key = std::tuple<int, std::size_t, std::uint64_t>;  // strategy, scenario index, seed
    const std::vector<ex::TrialSpec> all = config.all_trials();
    auto scenario_index = [&](const ex::Scenario& sc) -> std::optional<std::size_t> {
        for (std::size_t i = 0; i < config.scenarios.size(); ++i)
            if (config.scenarios[i] == sc) return i;
        return std::nullopt;
    };
    std::map<Key, std::size_t> index;
    for (std::size_t i = 0; i < all.size(); ++i)
        index[{static_cast<int>(all[i].strategy), *scenario_index(all[i].scenario), all[i].seed}] = i;

    std::vector<const json*> slot(all.size(), nullptr);
    std::vector<std::string> origin(all.size());
    std::vector<ex::TrialRecord> records;
    for (const auto& [name, doc] : docs) {
        for (const json& t : doc["trials"]) {
            ex::TrialRecord r;
            if (auto e = trial_from_json(t, r)) {
                m.error = "merge: '" + name + "': " + *e;
                return m;
            }
            const auto si = scenario_index(r.scenario);
            const auto it = si ? index.find({static_cast<int>(r.strategy), *si, r.seed}) : index.end();
            if (it == index.end()) {
                m.error = "merge: '" + name + "' holds a trial (" + ex::strategy_name(r.strategy) + ", seed " +
                          std::to_string(r.seed) + ") that is not in its config's trial list";
                return m;
            }
            if (slot[it->second] != nullptr) {
                m.error = "merge: trial " + std::to_string(it->second) + " (" + ex::strategy_name(r.strategy) +
                          ", seed " + std::to_string(r.seed) + ") appears in both '" + origin[it->second] + "' and '" +
                          name + "'";
                return m;
            }
            slot[it->second] = &t;
            origin[it->second] = name;
        }
    }
    json trials = json::array();
    for (std::size_t i = 0; i < all.size(); ++i) {
        if (slot[i] == nullptr) continue;
        ex::TrialRecord r;
        trial_from_json(*slot[i], r);
        records.push_back(r);
        trials.push_back(*slot[i]);  // the shard's record as written, unchanged
    }
    m.trials_expected = all.size();
    m.trials_present = records.size();
    m.config = config;
    m.records = records;
    m.document = json{{"config", reference}, {"trials", trials}, {"summary", summary_to_json(ex::summarise(records))}};
    return m;
}

}  // namespace swarmbot::hill_crossing

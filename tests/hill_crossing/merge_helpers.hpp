// SPDX-License-Identifier: MIT
#pragma once
// Test helpers: a small run's config, made-up trial records of it, shard documents, and merge
// run on documents held in memory (as hill_crossing merge runs it on files).
#include <sstream>
#include <string>
#include <utility>
#include <vector>

#include "json_io.hpp"
#include "merge.hpp"
#include "swarmbot/units.hpp"

namespace hc_test {

using swarmbot::hill_crossing::json;
using swarmbot::hill_crossing::RunConfig;
namespace ex = swarmbot::experiment;

inline RunConfig small_config() {
    RunConfig c;
    c.strategies = {ex::StrategyId::independent, ex::StrategyId::coordination};
    c.scenarios = {ex::default_scenarios[0], ex::default_scenarios[3]};
    c.trials_per_cell = 3;
    c.seed = 10;
    return c;
}

// Made-up outcomes that exercise every field (successes, a topple, a timeout), each one a
// trial could have.
inline std::vector<ex::TrialRecord> fake_records(const std::vector<ex::TrialSpec>& specs) {
    std::vector<ex::TrialRecord> out;
    for (const ex::TrialSpec& s : specs) {
        ex::TrialRecord r;
        r.strategy = s.strategy;
        r.controller = s.controller.family;
        r.refinements = s.controller.effective(s.strategy);
        r.scenario = s.scenario;
        r.seed = s.seed;
        const std::uint64_t k = s.seed % 3;
        r.ticks = 100 + s.seed;
        r.trajectory_hash = 0xfedcba9876543210ull ^ s.seed;
        if (k == 0) {
            r.success = true;
            r.completion_time_s = swarmbot::seconds_of(r.ticks);  // as World::time()
            r.assembled = s.strategy == ex::StrategyId::coordination;
            r.swarmbot_size = r.assembled ? 3 : 1;
            if (r.assembled) r.time_to_assemble_s = 4.2;  // before the success, at 10.1 s or later
            r.retreat_cycles = r.assembled ? 2 : 0;
        } else if (k == 1) {
            r.failure = ex::Failure::toppled;
            r.toppled = 1;
        } else {
            r.failure = ex::Failure::timeout;
            r.ticks = ex::TrialTracker::tick_limit(s.scenario);  // a timeout ends at the limit
        }
        out.push_back(r);
    }
    return out;
}

// Shard k of n of a run of `all_records` (its trials in the run's order), as --json writes it.
inline json doc_of(RunConfig c, const std::vector<ex::TrialRecord>& all_records, std::size_t k, std::size_t n) {
    c.shard_k = k;
    c.shard_n = n;
    std::vector<ex::TrialRecord> part;
    for (std::size_t i = k - 1; i < all_records.size(); i += n) part.push_back(all_records[i]);
    return swarmbot::hill_crossing::run_document(c, part);
}

struct Merged {
    swarmbot::hill_crossing::MergeResult result;
    std::string text;  // what merge wrote
};

// merge on texts as they would be in files.
inline Merged merge_texts(const std::vector<std::pair<std::string, std::string>>& files) {
    std::vector<std::stringbuf> bufs;
    bufs.reserve(files.size());
    std::vector<swarmbot::hill_crossing::MergeInput> inputs;
    for (const auto& [name, text] : files) {
        bufs.emplace_back(text, std::ios::in);
        inputs.push_back({name, &bufs.back()});
    }
    Merged m;
    m.result = swarmbot::hill_crossing::merge_streams(inputs, [&m](std::string_view t) { m.text.append(t); });
    return m;
}

// merge on documents, written as hill_crossing writes them (dump(1)).
inline Merged merge_docs(const std::vector<std::pair<std::string, json>>& docs) {
    std::vector<std::pair<std::string, std::string>> files;
    for (const auto& [name, doc] : docs) files.emplace_back(name, doc.dump(1) + "\n");
    return merge_texts(files);
}

}  // namespace hc_test

#pragma once
// hill_crossing's JSON: {"config": {...}, "trials": [...], "summary": [...]}, the reading of
// such files back, and the merge of shard files into the unsharded run's document.

#include <cstddef>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include <nlohmann/json.hpp>

#include "run_config.hpp"
#include "swarmbot/experiment/json_record.hpp"

namespace swarmbot::hill_crossing {

// ordered: files list the fields in the order the issue documents them.
using json = ex::record_json;  // nlohmann::ordered_json

// Bumped when a field changes meaning; merge refuses files of another version.
inline constexpr int json_format_version = 1;

json trial_to_json(const ex::TrialRecord& r);
json config_to_json(const RunConfig& c);
json summary_to_json(const std::vector<ex::CellSummary>& cells);
json run_document(const RunConfig& c, const std::vector<ex::TrialRecord>& records);

// Readers: nullopt on success, else what is wrong (one line).
std::optional<std::string> trial_from_json(const json& j, ex::TrialRecord& out);
std::optional<std::string> config_from_json(const json& j, RunConfig& out);

// "0x" and 16 hex digits: 64-bit hashes do not survive JSON readers that use doubles.
std::string hash_hex(std::uint64_t h);

struct MergeResult {
    std::optional<json> document;  // on success
    std::string error;             // otherwise, one line
    std::size_t trials_expected = 0, trials_present = 0;
    RunConfig config;                       // the unsharded config
    std::vector<ex::TrialRecord> records;   // the merged trials, in the unsharded order
};

// Merge parsed --json documents (name = file name, for messages). They must share one config
// (all but the shard), no trial may appear twice, and every trial must belong to the config.
// The merged trials are in the unsharded run's order and the summary is recomputed from them;
// the merged config has "shard": null.
MergeResult merge_documents(const std::vector<std::pair<std::string, json>>& docs);

}  // namespace swarmbot::hill_crossing

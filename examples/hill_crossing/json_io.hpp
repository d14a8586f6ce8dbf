// SPDX-License-Identifier: MIT
#pragma once
// hill_crossing's JSON: {"config": {...}, "trials": [...], "summary": [...]}, its writing piece
// by piece, and the reading of its parts back (merge.hpp merges whole files).

#include <cstddef>
#include <functional>
#include <optional>
#include <string>
#include <string_view>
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
// swarmbot's version and the git commit the build was configured from (`config.build`).
json build_to_json();
json config_to_json(const RunConfig& c);
json summary_to_json(const std::vector<ex::CellSummary>& cells);
json run_document(const RunConfig& c, const std::vector<ex::TrialRecord>& records);

// Readers: nullopt on success, else what is wrong (one line).
std::optional<std::string> trial_from_json(const json& j, ex::TrialRecord& out);
std::optional<std::string> config_from_json(const json& j, RunConfig& out);

// "0x" and 16 hex digits: 64-bit hashes do not survive JSON readers that use doubles.
std::string hash_hex(std::uint64_t h);

// A JSON object written member by member as it is produced, byte for byte as the whole
// object's dump(1) + "\n" would be: member() for a whole value, begin_array(), element() and
// end_array() for an array written element by element, end() to close the object. Programs
// stream their trials through it instead of holding them (hill_crossing's run and merge,
// fault_sweep).
class JsonObjectWriter {
public:
    using Sink = std::function<void(std::string_view)>;
    explicit JsonObjectWriter(Sink out) : out_(std::move(out)) {}
    void member(std::string_view key, const json& value);
    void begin_array(std::string_view key);
    void element(const json& value);
    void end_array();
    void end();

private:
    void key(std::string_view name);

    Sink out_;
    std::size_t members_ = 0, elements_ = 0;
};

// hill_crossing's document {"config", "trials", "summary"} through a JsonObjectWriter:
// begin() with the config, trial() for each record in order, end() with the summary; the
// result is run_document(...).dump(1) + "\n".
class RunDocumentWriter {
public:
    explicit RunDocumentWriter(JsonObjectWriter::Sink out) : writer_(std::move(out)) {}
    void begin(const json& config);
    void trial(const json& t) { writer_.element(t); }
    void end(const json& summary);

private:
    JsonObjectWriter writer_;
};

}  // namespace swarmbot::hill_crossing

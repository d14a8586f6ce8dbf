// SPDX-License-Identifier: MIT
#pragma once
// `hill_crossing merge`: the --json files of one run's shards back into the unsharded run's
// document, streamed. Each shard holds its trials in the run's order (every N-th from K), so
// the merged order is a merge of sorted streams: one trial per file is held at a time, plus the
// summary being tallied; memory does not grow with the files' size.

#include <cstddef>
#include <functional>
#include <streambuf>
#include <string>
#include <string_view>
#include <vector>

#include "json_io.hpp"

namespace swarmbot::hill_crossing {

// Arrays and objects nested in a file (hill_crossing writes 4), and the longest text of one
// piece (a config, a trial or a summary cell).
inline constexpr std::size_t max_json_depth = 16;
inline constexpr std::size_t max_json_piece_bytes = 1 << 20;

struct MergeInput {
    std::string name;  // for messages
    std::streambuf* in;
};

struct MergeResult {
    bool ok = false;
    std::string error;  // when not ok: one line, starting "merge: ", naming the file and field
    std::size_t trials_expected = 0, trials_present = 0;
    RunConfig config;                      // the unsharded config
    std::vector<ex::CellSummary> summary;  // of the merged trials
};

// Writes the merged document to `out`, byte for byte the unsharded run's --json when every
// shard is there. The files must share one config (all but the shard), with "config" their
// first field (as hill_crossing writes it); each trial must belong to its file's shard, come
// in the run's order, appear in one file only, and pass trial_record_problem(); fields other
// than config, trials and summary, nesting beyond max_json_depth, and pieces beyond
// max_json_piece_bytes are refused. On an error what was written to `out` is incomplete and
// must be discarded.
MergeResult merge_streams(const std::vector<MergeInput>& inputs, const std::function<void(std::string_view)>& out);

}  // namespace swarmbot::hill_crossing

// libFuzzer target: the merge of hill_crossing --json documents (merge_documents), as
// `hill_crossing merge` runs it. Input: up to three documents separated by NUL bytes, each
// parsed by nlohmann without exceptions as merge_command does (text that is not JSON is skipped
// there with an error, so here too). Invariants, checked with __builtin_trap():
// merge_documents never throws; a failure is one non-empty line starting "merge: "; a success
// is a well-formed document: {"config", "trials", "summary"} whose config reads back with
// config_from_json (shard null, the config MergeResult reports), whose trials each read back,
// belong to the config's trial list, appear once, in the unsharded order, equal the records
// reported, and whose summary is the summary of those records; it dumps (as merge writes it)
// and parses back to itself.
#include <cctype>
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "json_io.hpp"

using namespace swarmbot;
using namespace swarmbot::hill_crossing;

namespace {
void check(bool ok) {
    if (!ok) __builtin_trap();
}

const bool verbose = std::getenv("FUZZ_VERBOSE") != nullptr;

bool same_record(const ex::TrialRecord& a, const ex::TrialRecord& b) {
    return a.strategy == b.strategy && a.scenario == b.scenario && a.seed == b.seed && a.success == b.success &&
           a.completion_time_s == b.completion_time_s && a.failure == b.failure && a.toppled == b.toppled &&
           a.assembled == b.assembled && a.swarmbot_size == b.swarmbot_size &&
           a.time_to_assemble_s == b.time_to_assemble_s && a.ticks == b.ticks &&
           a.trajectory_hash == b.trajectory_hash && a.retreat_cycles == b.retreat_cycles;
}

void check_merged(const MergeResult& m) {
    const json& doc = *m.document;
    check(doc.is_object() && doc.size() == 3);
    auto it = doc.begin();
    check(it.key() == "config" && (++it).key() == "trials" && (++it).key() == "summary");
    RunConfig c;
    check(!config_from_json(doc.at("config"), c).has_value());
    check(doc.at("config").at("shard").is_null() && !c.sharded());
    check(c.strategies == m.config.strategies && c.scenarios == m.config.scenarios &&
          c.trials_per_cell == m.config.trials_per_cell && c.seed == m.config.seed && !m.config.sharded());

    check(m.trials_expected == c.strategies.size() * c.scenarios.size() * c.trials_per_cell);
    // The unsharded list (RunConfig::all_trials) is built only when small: a config may claim
    // billions of trials, and merge must not (and here need not) list them.
    const bool list_all = m.trials_expected <= 100000;
    const std::vector<ex::TrialSpec> all = list_all ? c.all_trials() : std::vector<ex::TrialSpec>{};
    check(!list_all || all.size() == m.trials_expected);
    const json& trials = doc.at("trials");
    check(trials.is_array() && trials.size() == m.trials_present && m.records.size() == m.trials_present);
    check(m.trials_present <= m.trials_expected);
    std::size_t previous = 0;
    for (std::size_t k = 0; k < trials.size(); ++k) {
        ex::TrialRecord r;
        check(!trial_from_json(trials[k], r).has_value());
        check(same_record(r, m.records[k]));
        // The schema's hash: "0x" and 16 hex digits (json_io.hpp), nothing else.
        const std::string h = trials[k].at("trajectory_hash").get<std::string>();
        check(h.size() == 18 && h[0] == '0' && h[1] == 'x');
        for (std::size_t i = 2; i < h.size(); ++i) check(std::isxdigit(static_cast<unsigned char>(h[i])) != 0);
        // Its place: strategy, scenario, trial index (seed - config seed), as all_trials orders.
        std::size_t st = 0, sc = 0;
        while (st < c.strategies.size() && c.strategies[st] != r.strategy) ++st;
        while (sc < c.scenarios.size() && !(c.scenarios[sc] == r.scenario)) ++sc;
        check(st < c.strategies.size() && sc < c.scenarios.size());
        const std::uint64_t i = r.seed - c.seed;
        check(i < c.trials_per_cell);
        const std::size_t at = (st * c.scenarios.size() + sc) * c.trials_per_cell + i;
        if (list_all) check(all[at].strategy == r.strategy && all[at].scenario == r.scenario && all[at].seed == r.seed);
        check(k == 0 || at > previous);  // unsharded order, no trial twice
        previous = at;
    }
    check(doc.at("summary") == summary_to_json(ex::summarise(m.records)));

    const std::string text = doc.dump(1);  // as merge_command writes it; throws on invalid UTF-8
    check(json::parse(text, nullptr, false) == doc);
}
}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    const std::string_view input(reinterpret_cast<const char*>(data), size);
    std::vector<std::pair<std::string, json>> docs;
    std::size_t start = 0;
    for (int d = 0; d < 3 && start <= input.size(); ++d) {
        std::size_t end = input.find('\0', start);
        if (end == std::string_view::npos || d == 2) end = input.size();
        json doc = json::parse(input.substr(start, end - start), nullptr, false);
        if (!doc.is_discarded()) docs.emplace_back("doc" + std::to_string(d) + ".json", std::move(doc));
        start = end + 1;
    }
    const MergeResult m = merge_documents(docs);  // an exception escaping here is a finding
    if (verbose) std::fprintf(stderr, "merge: %zu documents: %s\n", docs.size(), m.document ? "ok" : m.error.c_str());
    if (m.document) {
        check_merged(m);
    } else {
        check(m.error.rfind("merge: ", 0) == 0 && m.error.size() > 7);
        // One line: no control character (what a line break or a terminal escape is made of).
        for (const char ch : m.error) check(static_cast<unsigned char>(ch) >= 0x20);
    }
    return 0;
}

// SPDX-License-Identifier: MIT
// libFuzzer target: `hill_crossing merge` (merge_streams) on up to three documents held in
// memory, read piece by piece as merge reads files. Input: the documents separated by NUL
// bytes. In a document the byte 0x01 followed by bytes H, L and c stands for c repeated
// 4 x (256 H + L + 1) times (up to 262,144): short inputs then reach deep nesting and long
// pieces (the 8 KB inputs of a short run never nested 70,000 arrays), and since 0x01 cannot
// appear in JSON text nothing else is lost. Invariants, checked with __builtin_trap():
// merge_streams never throws or crashes; a failure is one non-empty line starting "merge: ";
// a success means that every input was valid JSON (nlohmann's grammar, as merge promises)
// and the output is a well-formed merge: its text is its own dump(1) + "\n" (what the
// unsharded run writes); its config reads back with config_from_json, shard null, as
// MergeResult reports it; its trials are exactly the inputs' trials, each once, in the
// unsharded order, each a record merge accepts; its summary is the summary of those records.
#include <cctype>
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <map>
#include <sstream>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "json_io.hpp"
#include "merge.hpp"
#include "trial_checks.hpp"

using namespace swarmbot;
using namespace swarmbot::hill_crossing;

namespace {
void check(bool ok) {
    if (!ok) __builtin_trap();
}

const bool verbose = std::getenv("FUZZ_VERBOSE") != nullptr;

// The input's repetitions written out (see above), up to 2 MiB a document (twice merge's
// largest piece) so that many of them cannot exhaust the fuzzer's memory.
std::string expand(std::string_view in) {
    constexpr std::size_t cap = 2u << 20;
    std::string out;
    for (std::size_t i = 0; i < in.size(); ++i) {
        if (in[i] != '\x01' || i + 3 >= in.size()) {
            out += in[i];
            continue;
        }
        std::size_t n = 4 * (256 * static_cast<unsigned char>(in[i + 1]) + static_cast<unsigned char>(in[i + 2]) + 1);
        if (out.size() + n > cap) n = out.size() < cap ? cap - out.size() : 0;
        out.append(n, in[i + 3]);
        i += 3;
    }
    return out;
}

// Position of a trial of config c in the unsharded list: strategy, scenario, trial index.
std::size_t position(const RunConfig& c, const ex::TrialRecord& r) {
    std::size_t st = 0, sc = 0;
    while (st < c.strategies.size() && c.strategies[st] != r.strategy) ++st;
    while (sc < c.scenarios.size() && !(c.scenarios[sc] == r.scenario)) ++sc;
    check(st < c.strategies.size() && sc < c.scenarios.size());
    const std::uint64_t i = r.seed - c.seed;
    check(i < c.trials_per_cell);
    return (st * c.scenarios.size() + sc) * c.trials_per_cell + i;
}

void check_merged(const MergeResult& m, const std::string& text, const std::vector<std::string>& inputs) {
    const json doc = json::parse(text, nullptr, false);
    check(!doc.is_discarded() && doc.is_object() && doc.size() == 3);
    check(doc.dump(1) + "\n" == text);  // byte for byte as a whole document is written
    auto it = doc.begin();
    check(it.key() == "config" && (++it).key() == "trials" && (++it).key() == "summary");
    RunConfig c;
    check(!config_from_json(doc.at("config"), c).has_value());
    check(doc.at("config").at("shard").is_null() && !c.sharded());
    check(c.strategies == m.config.strategies && c.scenarios == m.config.scenarios &&
          c.trials_per_cell == m.config.trials_per_cell && c.seed == m.config.seed && !m.config.sharded());
    check(m.trials_expected == c.strategies.size() * c.scenarios.size() * c.trials_per_cell);

    // The inputs' trials, by position (each once: merge refuses a trial given twice).
    std::map<std::size_t, json> given;
    for (const std::string& in : inputs) {
        check(json::accept(in));  // merge accepted it: it is JSON
        const json parsed = json::parse(in);
        for (const json& t : parsed.at("trials")) {
            ex::TrialRecord r;
            check(!trial_record_problem(t, r).has_value());
            check(given.emplace(position(c, r), t).second);
        }
    }
    const json& trials = doc.at("trials");
    check(trials.is_array() && trials.size() == m.trials_present && trials.size() == given.size());
    std::vector<ex::TrialRecord> records;
    auto expected = given.begin();
    for (const json& t : trials) {
        ex::TrialRecord r;
        check(!trial_record_problem(t, r).has_value());
        check(position(c, r) == expected->first && t == expected->second);  // in order, as given
        ++expected;
        records.push_back(r);
    }
    check(doc.at("summary") == summary_to_json(ex::summarise(records)));
    check(summary_to_json(m.summary) == doc.at("summary"));
}
}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    const std::string_view input(reinterpret_cast<const char*>(data), size);
    std::vector<std::string> docs;
    std::size_t start = 0;
    for (int d = 0; d < 3 && start <= input.size(); ++d) {
        std::size_t end = input.find('\0', start);
        if (end == std::string_view::npos || d == 2) end = input.size();
        docs.push_back(expand(input.substr(start, end - start)));
        start = end + 1;
    }
    std::vector<std::string> names;
    std::vector<std::stringbuf> bufs;
    bufs.reserve(docs.size());
    std::vector<MergeInput> inputs;
    for (std::size_t d = 0; d < docs.size(); ++d) names.push_back("doc" + std::to_string(d) + ".json");
    for (std::size_t d = 0; d < docs.size(); ++d) {
        bufs.emplace_back(docs[d], std::ios::in);
        inputs.push_back(MergeInput{names[d], &bufs.back()});
    }
    std::string text;
    const MergeResult m = merge_streams(inputs, [&text](std::string_view t) { text.append(t); });  // a throw is a finding
    if (verbose) std::fprintf(stderr, "merge: %zu documents: %s\n", docs.size(), m.ok ? "ok" : m.error.c_str());
    if (m.ok) {
        check_merged(m, text, docs);
    } else {
        check(m.error.rfind("merge: ", 0) == 0 && m.error.size() > 7);
        // One line: no control character (what a line break or a terminal escape is made of).
        for (const char ch : m.error) check(static_cast<unsigned char>(ch) >= 0x20);
    }
    return 0;
}

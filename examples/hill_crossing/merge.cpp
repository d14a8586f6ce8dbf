// SPDX-License-Identifier: MIT
#include "merge.hpp"

#include <algorithm>
#include <memory>
#include <optional>
#include <queue>
#include <stdexcept>
#include <utility>

#include "json_scanner.hpp"
#include "printable.hpp"
#include "summary_tally.hpp"
#include "trial_checks.hpp"

namespace swarmbot::hill_crossing {

namespace {

// An error in one file (the message is prefixed with "merge: 'file': ").
struct FileError : std::runtime_error {
    using std::runtime_error::runtime_error;
};
// An error between files (the message is complete after "merge: ").
struct MergeError : std::runtime_error {
    using std::runtime_error::runtime_error;
};

std::string trial_label(const ex::TrialRecord& r) {
    return std::string(ex::strategy_name(r.strategy)) + ", seed " + std::to_string(r.seed);
}

// One input file as it is read: its config, then its trials one at a time (the head).
struct Source {
    const std::string* name = nullptr;
    JsonScanner scanner;
    RunConfig config;
    bool trials_seen = false, summary_seen = false;
    std::size_t read = 0;                  // trials read so far
    std::optional<std::size_t> previous;   // position of the trial before the head
    json trial;                            // the head: the next trial to merge
    ex::TrialRecord record;
    std::size_t position = 0;

    Source(const std::string& n, std::streambuf& in) : name(&n), scanner(in, max_json_depth, max_json_piece_bytes) {}
};

class Merger {
public:
    explicit Merger(const std::function<void(std::string_view)>& out) : writer_(out) {}
    MergeResult run(const std::vector<MergeInput>& inputs);
    // The file being read when an error was thrown.
    const std::string* current_file() const { return current_; }

private:
    void read_config(Source& s);
    void skip_summary(Source& s);
    // Reads top-level members until the trials array is entered (true) or the document ends.
    bool to_next_array(Source& s);
    bool pull(Source& s);
    std::optional<std::size_t> position_of(const ex::TrialRecord& r) const;

    RunDocumentWriter writer_;
    json reference_;   // the first file's config, its shard null
    const std::string* reference_file_ = nullptr;
    RunConfig config_; // the unsharded config
    SummaryTally tally_;
    const std::string* current_ = nullptr;  // the file being read (owned by the inputs), for messages
};

void Merger::read_config(Source& s) {
    s.scanner.begin_object();
    const std::optional<std::string> key = s.scanner.next_key();
    if (!key) throw FileError("not a hill_crossing --json file (no config and trials)");
    if (*key != "config")
        throw FileError("its first field is " + ex::quoted_for_message(*key) +
                        "; expected \"config\" first, as hill_crossing writes it");
    const json config = s.scanner.value("config");
    if (auto e = config_from_json(config, s.config)) throw FileError(*e);
    json unsharded = config;
    unsharded["shard"] = nullptr;
    if (reference_.is_null()) {
        reference_ = unsharded;
        reference_file_ = s.name;
        config_ = s.config;
        config_.shard_k = config_.shard_n = 1;
    } else if (unsharded != reference_) {
        throw FileError("comes from a different run than " + programs::quoted(*reference_file_) +
                        " (configs differ in more than the shard)");
    }
}

void Merger::skip_summary(Source& s) {
    if (s.summary_seen) throw FileError("field \"summary\" given twice");
    s.summary_seen = true;
    s.scanner.begin_array("summary");
    for (std::size_t i = 0; s.scanner.next_element(); ++i) {
        const std::string where = "summary[" + std::to_string(i) + "]";
        if (!s.scanner.value(where).is_object()) throw FileError(where + ": not an object");
    }
}

bool Merger::to_next_array(Source& s) {
    while (const std::optional<std::string> key = s.scanner.next_key()) {
        if (*key == "summary") {
            skip_summary(s);
        } else if (*key == "trials") {
            if (s.trials_seen) throw FileError("field \"trials\" given twice");
            s.trials_seen = true;
            s.scanner.begin_array("trials");
            return true;
        } else if (*key == "config") {
            throw FileError("field \"config\" given twice");
        } else {
            throw FileError("unknown field " + ex::quoted_for_message(*key) + " (a --json file has config, trials, summary)");
        }
    }
    s.scanner.end_document();
    if (!s.trials_seen) throw FileError("not a hill_crossing --json file (no trials)");
    return false;
}

// Position in the unsharded list (RunConfig::all_trials' order: controller, strategy, scenario,
// trial index i whose seed is seed + i), computed rather than looked up: a small file may claim
// a run of 10^12 trials.
std::optional<std::size_t> Merger::position_of(const ex::TrialRecord& r) const {
    const auto ctl = std::find_if(config_.controllers.begin(), config_.controllers.end(), [&](const ex::ControllerSpec& c) {
        return c.family == r.controller && c.effective(r.strategy) == r.refinements;
    });
    const auto s = std::find(config_.strategies.begin(), config_.strategies.end(), r.strategy);
    const auto sc = std::find(config_.scenarios.begin(), config_.scenarios.end(), r.scenario);
    const std::uint64_t i = r.seed - config_.seed;  // wraps like the seeds do
    if (ctl == config_.controllers.end() || s == config_.strategies.end() || sc == config_.scenarios.end() ||
        i >= config_.trials_per_cell)
        return std::nullopt;
    const std::size_t per_strategy = config_.scenarios.size() * config_.trials_per_cell;
    const std::size_t per_controller = config_.strategies.size() * per_strategy;
    return static_cast<std::size_t>(ctl - config_.controllers.begin()) * per_controller +
           static_cast<std::size_t>(s - config_.strategies.begin()) * per_strategy +
           static_cast<std::size_t>(sc - config_.scenarios.begin()) * config_.trials_per_cell +
           static_cast<std::size_t>(i);
}

bool Merger::pull(Source& s) {
    current_ = s.name;
    if (!s.scanner.next_element()) {
        to_next_array(s);  // the rest of the file: a summary, its end (a second "trials" is refused)
        return false;
    }
    const std::string where = "trials[" + std::to_string(s.read++) + "]";
    s.trial = s.scanner.value(where);
    if (auto e = trial_record_problem(s.trial, s.record)) throw FileError(where + ": " + *e);
    const std::string label = where + " (" + trial_label(s.record) + ")";
    const auto at = position_of(s.record);
    if (!at) throw FileError(label + " is not in its config's trial list");
    if (*at % s.config.shard_n != s.config.shard_k - 1)
        throw FileError(label + " belongs to shard " + std::to_string(*at % s.config.shard_n + 1) + "/" +
                        std::to_string(s.config.shard_n) + ", not to the file's " + std::to_string(s.config.shard_k) +
                        "/" + std::to_string(s.config.shard_n));
    if (s.previous && *at == *s.previous) throw FileError(label + " appears twice");
    if (s.previous && *at < *s.previous)
        throw FileError(label + " comes after a later trial of the run; merge reads trials in the run's order, as "
                                "hill_crossing writes them");
    s.previous = s.position = *at;
    return true;
}

MergeResult Merger::run(const std::vector<MergeInput>& inputs) {
    MergeResult m;
    std::vector<std::unique_ptr<Source>> sources;
    for (const MergeInput& in : inputs) sources.push_back(std::make_unique<Source>(in.name, *in.in));
    for (auto& s : sources) {
        current_ = s->name;
        read_config(*s);
    }
    writer_.begin(reference_);
    using Head = std::pair<std::size_t, std::size_t>;  // position, source: ties go to the earlier file
    std::priority_queue<Head, std::vector<Head>, std::greater<Head>> heads;
    for (std::size_t i = 0; i < sources.size(); ++i) {
        current_ = sources[i]->name;
        if (to_next_array(*sources[i]) && pull(*sources[i])) heads.emplace(sources[i]->position, i);
    }
    while (!heads.empty()) {
        const auto [at, i] = heads.top();
        heads.pop();
        Source& s = *sources[i];
        if (!heads.empty() && heads.top().first == at)
            throw MergeError("trial " + std::to_string(at) + " (" + trial_label(s.record) + ") appears in both " +
                             programs::quoted(*s.name) + " and " + programs::quoted(*sources[heads.top().second]->name));
        writer_.trial(s.trial);
        tally_.add(s.record);
        ++m.trials_present;
        if (pull(s)) heads.emplace(s.position, i);
    }
    m.summary = tally_.cells();
    writer_.end(summary_to_json(m.summary));
    m.trials_expected = config_.controllers.size() * config_.strategies.size() * config_.scenarios.size() * config_.trials_per_cell;
    m.config = config_;
    m.ok = true;
    return m;
}

}  // namespace

MergeResult merge_streams(const std::vector<MergeInput>& inputs, const std::function<void(std::string_view)>& out) {
    MergeResult failed;
    if (inputs.empty()) {
        failed.error = "merge: no input files";
        return failed;
    }
    Merger merger(out);
    try {
        return merger.run(inputs);
    } catch (const MergeError& e) {
        failed.error = std::string("merge: ") + e.what();
    } catch (const std::exception& e) {
        // FileError, JsonScanError, or anything else while a file was read (out of memory).
        const std::string* file = merger.current_file();
        failed.error = "merge: " + (file != nullptr ? programs::quoted(*file) + ": " : std::string()) + e.what();
    }
    return failed;
}

}  // namespace swarmbot::hill_crossing

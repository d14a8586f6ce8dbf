// SPDX-License-Identifier: MIT
// The pieces that let a run and a merge stream their trials instead of holding them: the
// document writer (byte for byte the whole document's dump), the summary tally (ex::summarise
// bit for bit) and the trial list by index (RunConfig::trials() without the list).
#include <catch2/catch.hpp>

#include "merge_helpers.hpp"
#include "swarmbot/version.hpp"
#include "summary_tally.hpp"
#include "trial_list.hpp"

// One namespace per test file: helpers stay distinct in a unity build.
namespace hill_crossing_test_streaming {

using namespace swarmbot::hill_crossing;
using namespace hc_test;

namespace {

std::string streamed(const RunConfig& c, const std::vector<ex::TrialRecord>& records) {
    std::string out;
    RunDocumentWriter w([&out](std::string_view t) { out.append(t); });
    w.begin(config_to_json(c));
    for (const ex::TrialRecord& r : records) w.trial(trial_to_json(r));
    w.end(summary_to_json(ex::summarise(records)));
    return out;
}

}  // namespace

TEST_CASE("the streamed document is byte for byte the whole document's dump, with trials or without") {
    RunConfig c = small_config();
    const auto records = fake_records(c.all_trials());
    CHECK(streamed(c, records) == run_document(c, records).dump(1) + "\n");
    CHECK(streamed(c, {}) == run_document(c, {}).dump(1) + "\n");
    c.shard_k = 2;
    c.shard_n = 5;
    const std::vector<ex::TrialRecord> one(records.begin(), records.begin() + 1);
    CHECK(streamed(c, one) == run_document(c, one).dump(1) + "\n");
}

TEST_CASE("the summary tally gives ex::summarise's cells exactly, times repeated or not") {
    RunConfig c = small_config();
    c.trials_per_cell = 40;
    auto records = fake_records(c.all_trials());
    // Repeated completion times and interleaved cells, as a merge may add them.
    for (std::size_t i = 0; i < records.size(); ++i)
        if (records[i].success) records[i].completion_time_s = 0.1 * static_cast<double>(100 + (i % 7));
    std::vector<ex::TrialRecord> interleaved;
    for (std::size_t i = 0; i < records.size(); i += 2) interleaved.push_back(records[i]);
    for (std::size_t i = 1; i < records.size(); i += 2) interleaved.push_back(records[i]);
    for (const auto* set : {&records, &interleaved}) {
        SummaryTally t;
        for (const ex::TrialRecord& r : *set) t.add(r);
        CHECK(t.trials() == set->size());
        const json tallied = summary_to_json(t.cells());
        const json direct = summary_to_json(ex::summarise(*set));
        CHECK(tallied.dump() == direct.dump());  // the same text: the same doubles
    }
}

TEST_CASE("the trial list gives RunConfig::trials() by index, and its size for the budget") {
    RunConfig c = small_config();
    c.trials_per_cell = 7;
    for (auto [k, n] : {std::pair<std::size_t, std::size_t>{1, 1}, {1, 3}, {3, 3}, {5, 8}, {28, 28}, {29, 40}}) {
        c.shard_k = k;
        c.shard_n = n;
        INFO(k << "/" << n);
        const std::vector<ex::TrialSpec> listed = c.trials();
        const TrialList list(c);
        REQUIRE(list.size() == listed.size());
        double robot_seconds = 0.0;
        for (std::size_t j = 0; j < listed.size(); ++j) {
            const ex::TrialSpec s = list.spec(j);
            CHECK(s.strategy == listed[j].strategy);
            CHECK(s.scenario == listed[j].scenario);
            CHECK(s.seed == listed[j].seed);
            robot_seconds += static_cast<double>(s.scenario.robots) * s.scenario.time_limit_s;
        }
        CHECK(list.run_size().trials == listed.size());
        CHECK(list.run_size().robot_seconds == Approx(robot_seconds));
    }
}

TEST_CASE("a run's config names the build: swarmbot's version and the commit it was configured from") {
    const json build = config_to_json(small_config()).at("build");
    CHECK(build.at("swarmbot_version").get<std::string>() == swarmbot::version_string);
    const std::string commit = build.at("git_commit").get<std::string>();
    const bool hex = commit.size() >= 40 && commit.find_first_not_of("0123456789abcdef") >= 40;
    CHECK((commit == "unknown" || (hex && (commit.size() == 40 || commit.substr(40) == "-dirty"))));
}

}  // namespace hill_crossing_test_streaming

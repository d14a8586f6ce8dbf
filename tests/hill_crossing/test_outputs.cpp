// SPDX-License-Identifier: MIT
// hill_crossing's outputs on synthetic trial records (no trial runs): JSON records and their
// reading back, merge (order, duplicates, foreign configs, strict reading), CSV, SVG and the
// summary table. test_merge.cpp has merge's refusals of impossible and malformed files.
#include <catch2/catch.hpp>

#include <algorithm>
#include <sstream>

#include "csv.hpp"
#include "json_io.hpp"
#include "merge_helpers.hpp"
#include "summary_table.hpp"
#include "svg_report.hpp"

// One namespace per test file: helpers stay distinct in a unity build.
namespace hill_crossing_test_outputs {

using namespace swarmbot::hill_crossing;
using namespace hc_test;
namespace ex = swarmbot::experiment;


TEST_CASE("a JSON trial record has the documented fields and reads back to the same record") {
    const RunConfig c = small_config();
    for (const ex::TrialRecord& r : fake_records(c.all_trials())) {
        const json j = trial_to_json(r);
        for (const char* field : {"controller", "refinements", "strategy", "hill_slope_deg", "hill_angle_deg", "robots", "seed", "success",
                                  "completion_time_s", "failure", "toppled", "assembled", "swarmbot_size",
                                  "time_to_assemble_s", "ticks", "trajectory_hash"})
            CHECK(j.contains(field));
        if (r.success) {
            CHECK(j["failure"].is_null());
            CHECK(j["completion_time_s"].is_number());
        } else {
            CHECK(j["completion_time_s"].is_null());
            CHECK(j["failure"] == (r.failure == ex::Failure::toppled ? "toppled" : "timeout"));
        }
        ex::TrialRecord back;
        REQUIRE_FALSE(trial_from_json(json::parse(j.dump()), back).has_value());
        CHECK(trial_to_json(back) == j);
        CHECK(back.trajectory_hash == r.trajectory_hash);
    }
}

TEST_CASE("merge of shards equals the unsharded document, byte for byte, whatever the order of the files") {
    const RunConfig c = small_config();
    const auto records = fake_records(c.all_trials());
    const std::string whole = run_document(c, records).dump(1) + "\n";
    const Merged m = merge_docs({{"s3", doc_of(c, records, 3, 3)}, {"s1", doc_of(c, records, 1, 3)}, {"s2", doc_of(c, records, 2, 3)}});
    INFO(m.result.error);
    REQUIRE(m.result.ok);
    CHECK(m.text == whole);
    CHECK(m.result.trials_present == records.size());
    CHECK(m.result.trials_expected == records.size());
    CHECK(summary_to_json(m.result.summary) == summary_to_json(ex::summarise(records)));
}

TEST_CASE("merge rejects a trial given twice and files of another run and trials foreign to the config") {
    const RunConfig c = small_config();
    const auto records = fake_records(c.all_trials());
    const json s1 = doc_of(c, records, 1, 2);
    const json s2 = doc_of(c, records, 2, 2);

    const Merged twice = merge_docs({{"a.json", s1}, {"b.json", s1}});
    CHECK_FALSE(twice.result.ok);
    CHECK(twice.result.error.find("appears in both 'a.json' and 'b.json'") != std::string::npos);

    RunConfig other = c;
    other.seed = 11;
    const Merged foreign = merge_docs({{"a.json", s1}, {"c.json", doc_of(other, fake_records(other.all_trials()), 2, 2)}});
    CHECK_FALSE(foreign.result.ok);
    CHECK(foreign.result.error.find("'c.json': comes from a different run than 'a.json'") != std::string::npos);

    json tampered = s2;
    tampered["trials"][0]["seed"] = 999;
    const Merged stray = merge_docs({{"a.json", s1}, {"t.json", tampered}});
    CHECK_FALSE(stray.result.ok);
    CHECK(stray.result.error.find("not in its config") != std::string::npos);

    const Merged not_ours = merge_docs({{"x.json", json{{"hello", 1}}}});
    CHECK_FALSE(not_ours.result.ok);
    CHECK(not_ours.result.error.find("'x.json'") != std::string::npos);

    // A missing shard is not an error, but is counted.
    const Merged partial = merge_docs({{"a.json", s1}});
    REQUIRE(partial.result.ok);
    CHECK(partial.result.trials_present == s1["trials"].size());
    CHECK(partial.result.trials_expected == records.size());
}

// Found by fuzz_json (tests/fuzz/regressions/json/).
TEST_CASE("merge reads counts, hashes and names strictly and does not list a run it is told is huge") {
    const RunConfig c = small_config();
    const auto records = fake_records(c.all_trials());
    const json s1 = doc_of(c, records, 1, 2);
    auto rejected = [](const json& doc) {
        const Merged m = merge_docs({{"a.json", doc}});
        CHECK_FALSE(m.result.ok);
        CHECK(m.result.error.find('\n') == std::string::npos);
        return m.result.error;
    };
    json t = s1;
    t["trials"][0]["robots"] = 5e59;  // was undefined behaviour (a float converted to size_t)
    CHECK(rejected(t).find("robots") != std::string::npos);
    t = s1;
    t["trials"][0]["toppled"] = -1;  // was read as 2^64 - 1
    CHECK(rejected(t).find("toppled") != std::string::npos);
    t = s1;
    t["config"]["trials_per_cell"] = 2.5;
    CHECK(rejected(t).find("trials_per_cell") != std::string::npos);
    t = s1;
    t["trials"][0]["trajectory_hash"] = "0x12zzzzzzzzzzzzzz";  // stoull read it as 0x12
    CHECK(rejected(t).find("trajectory_hash") != std::string::npos);
    t = s1;
    t["trials"][0]["trajectory_hash"] = "0x-000000000000001";
    CHECK(rejected(t).find("trajectory_hash") != std::string::npos);
    t = s1;
    t["config"]["strategies"][0] = "a\nb";
    CHECK(rejected(t).find("\"a\\nb\"") != std::string::npos);
    t = s1;
    t["trials"][0]["success"] = true;  // made consistent: a success with a negative time
    t["trials"][0]["failure"] = nullptr;
    t["trials"][0]["completion_time_s"] = -1.7e308;
    CHECK(rejected(t).find("completion_time_s") != std::string::npos);
    t = s1;
    t["config"]["strategies"][1] = t["config"]["strategies"][0];
    CHECK(rejected(t).find("strategy twice") != std::string::npos);

    // A shard of a run of 2 x 2 x 2 x 10^12 trials holding none of them: merged at once (it used
    // to build the whole trial list: std::bad_alloc).
    t = s1;
    t["config"]["trials_per_cell"] = 1000000000000ull;
    t["config"]["shard"] = {{"k", 5}, {"n", 1000000}};
    t["trials"] = json::array();
    const Merged big = merge_docs({{"big.json", t}});
    INFO(big.result.error);
    REQUIRE(big.result.ok);
    CHECK(big.result.trials_present == 0);
    CHECK(big.result.trials_expected == 8000000000000ull);  // 2 controllers
    t["config"]["trials_per_cell"] = 18446744073709551615ull;  // 4 x that does not fit
    CHECK(rejected(t).find("config out of range") != std::string::npos);
}

TEST_CASE("CSV: a header and one row per trial with the JSON record's fields") {
    const RunConfig c = small_config();
    const auto records = fake_records(c.all_trials());
    const std::string csv = trials_csv(records);
    std::istringstream in(csv);
    std::string line;
    std::getline(in, line);
    CHECK(line.rfind("controller,refinements,strategy,hill_slope_deg,hill_angle_deg,robots,", 0) == 0);
    const auto columns = std::count(line.begin(), line.end(), ',');
    std::size_t rows = 0;
    while (std::getline(in, line)) {
        ++rows;
        CHECK(std::count(line.begin(), line.end(), ',') == columns);
    }
    CHECK(rows == records.size());
    CHECK(csv.find(",toppled,") != std::string::npos);
    CHECK(csv.find(",timeout,") != std::string::npos);
}

TEST_CASE("SVG has titles and axis labels and a legend and bars and box plots") {
    const RunConfig c = small_config();
    const auto records = fake_records(c.all_trials());
    const std::string svg = svg_report(c, records);
    CHECK(svg.rfind("<?xml", 0) == 0);
    CHECK(svg.find("<svg xmlns=\"http://www.w3.org/2000/svg\"") != std::string::npos);
    CHECK(svg.find("</svg>") != std::string::npos);
    for (const char* text : {"Success rate per strategy and scenario", "Completion time of successful trials",
                             "completion time (s)", "success rate", "scenario", "independent", "coordination", "flat",
                             "30 deg hill at 60 deg"})
        CHECK(svg.find(text) != std::string::npos);
    std::size_t opens = 0, closes = 0;
    for (std::size_t p = svg.find("<text"); p != std::string::npos; p = svg.find("<text", p + 1)) ++opens;
    for (std::size_t p = svg.find("</text>"); p != std::string::npos; p = svg.find("</text>", p + 1)) ++closes;
    CHECK(opens == closes);
}

TEST_CASE("the summary table has a row per cell with success rate and median and IQR and toppled and assembly rates") {
    const RunConfig c = small_config();
    const auto records = fake_records(c.all_trials());
    const std::string t = summary_table(ex::summarise(records));
    std::istringstream in(t);
    std::string head;
    std::getline(in, head);
    for (const char* col : {"controller", "strategy", "scenario", "success", "95% CI", "median [IQR] time (s)", "toppled", "assembled"})
        CHECK(head.find(col) != std::string::npos);
    CHECK(std::count(t.begin(), t.end(), '\n') == 2 + 8);  // 2 controllers x 2 strategies x 2 scenarios
    CHECK(t.find("study       independent") != std::string::npos);
    CHECK(t.find("refined     coordination") != std::string::npos);
    // Seeds 10, 11, 12: one success (seed 12, 11.2 s), one topple, one timeout in every cell.
    CHECK(t.find("33%") != std::string::npos);
    CHECK(t.find("33%      [6.1, 79.2]") != std::string::npos);  // Wilson's 95% interval of 1 in 3
    CHECK(t.find("11.2 [11.2, 11.2]") != std::string::npos);
}

}  // namespace hill_crossing_test_outputs

// SPDX-License-Identifier: MIT
// merge's refusals (exit status 2 in the program): records no trial can produce, fields it does
// not know, trials marked invalid, nesting beyond the fixed depth, files not as hill_crossing
// writes them. Each names the file and the field. No trial runs here.
#include <catch2/catch.hpp>

#include <string>

#include "merge_helpers.hpp"
#include "trial_checks.hpp"

// One namespace per test file: helpers stay distinct in a unity build.
namespace hill_crossing_test_merge {

using namespace swarmbot::hill_crossing;
using namespace hc_test;

namespace {

// A two-shard run's first shard, whose first trial is a success (seed 12), then the toppled
// (seed 10) and the timeout (seed 11) of the first cells.
json shard_one() {
    const RunConfig c = small_config();
    return doc_of(c, fake_records(c.all_trials()), 1, 2);
}

// The error merge gives for one file, after checking it is one line naming the file.
std::string refusal(const json& doc) {
    const Merged m = merge_docs({{"s1.json", doc}});
    CHECK_FALSE(m.result.ok);
    CHECK(m.result.error.find('\n') == std::string::npos);
    CHECK(m.result.error.rfind("merge: 's1.json': ", 0) == 0);
    return m.result.error;
}

std::string refusal_of_text(const std::string& text) {
    const Merged m = merge_texts({{"s1.json", text}});
    CHECK_FALSE(m.result.ok);
    CHECK(m.result.error.find('\n') == std::string::npos);
    CHECK(m.result.error.rfind("merge: 's1.json': ", 0) == 0);
    return m.result.error;
}

// The index in doc["trials"] of the first trial that ended as `failure` ("toppled", "timeout" or null).
std::size_t first_with(const json& doc, const json& failure) {
    for (std::size_t i = 0; i < doc["trials"].size(); ++i)
        if (doc["trials"][i]["failure"] == failure) return i;
    FAIL("no such trial");
    return 0;
}

bool says(const std::string& error, const std::string& what) {
    INFO(error);
    return error.find(what) != std::string::npos;
}

}  // namespace

TEST_CASE("merge accepts the made-up shard as it is (the refusals below are each one change to it)") {
    const Merged m = merge_docs({{"s1.json", shard_one()}});
    INFO(m.result.error);
    CHECK(m.result.ok);
}

TEST_CASE("merge refuses records no trial can produce, naming the trial and the field") {
    const json base = shard_one();
    const std::size_t toppled = first_with(base, "toppled"), timeout = first_with(base, "timeout"),
                      success = first_with(base, nullptr);
    json d = base;
    d["trials"][toppled]["toppled"] = 1000;  // of 3
    CHECK(says(refusal(d), "trials[" + std::to_string(toppled) + "]"));
    CHECK(says(refusal(d), "field \"toppled\": 1000 s-bots toppled of 3 s-bots"));
    d = base;
    d["trials"][timeout]["toppled"] = 1;  // a timeout with a toppled s-bot
    CHECK(says(refusal(d), "field \"toppled\""));
    d = base;
    d["trials"][success]["completion_time_s"] = 5000.0;  // against a 600 s limit
    CHECK(says(refusal(d), "field \"completion_time_s\": 5000 s, beyond the time limit of 600 s"));
    d = base;
    d["trials"][success]["completion_time_s"] = 99.0;  // not the time of its last tick
    CHECK(says(refusal(d), "field \"completion_time_s\": 99 s, not the time of its last tick"));
    d = base;
    d["trials"][success]["ticks"] = 7000;  // beyond the 6000 of 600 s
    CHECK(says(refusal(d), "field \"ticks\""));
    d = base;
    d["trials"][timeout]["ticks"] = 10;  // a timeout before the limit
    CHECK(says(refusal(d), "field \"ticks\": a timeout after 10 ticks, not at the limit of 6000"));
    d = base;
    d["trials"][toppled]["ticks"] = 0;
    CHECK(says(refusal(d), "field \"ticks\""));
    d = base;
    d["trials"][toppled]["swarmbot_size"] = 4;
    CHECK(says(refusal(d), "field \"swarmbot_size\": a swarm-bot of 4 of 3 s-bots"));
    d = base;
    d["trials"][toppled]["assembled"] = true;  // with a largest swarm-bot of 1
    CHECK(says(refusal(d), "field \"assembled\""));
    d = base;
    d["trials"][toppled]["time_to_assemble_s"] = 1.0;  // no swarm-bot formed
    CHECK(says(refusal(d), "field \"time_to_assemble_s\""));
    d = base;
    d["trials"][toppled]["retreat_cycles"] = -3;
    CHECK(says(refusal(d), "field \"retreat_cycles\""));
    for (double limit : {1e308, -5.0, 0.0}) {  // a tick count from these would be undefined
        d = base;
        d["trials"][toppled]["time_limit_s"] = limit;
        CHECK(says(refusal(d), "field \"time_limit_s\""));
    }
}

TEST_CASE("merge refuses fields it does not know instead of copying them, and trials marked invalid") {
    const json base = shard_one();
    json d = base;
    d["trials"][1]["x"] = 1;
    CHECK(says(refusal(d), "trials[1]: unknown field \"x\""));
    d = base;
    d["trials"][0]["valid"] = false;
    d["trials"][0]["invalid"] = {"late host ticks", "duplicate sender"};
    CHECK(says(refusal(d), "trials[0]"));
    CHECK(says(refusal(d), "marked invalid: \"late host ticks\"; \"duplicate sender\""));
    d = base;
    d["trials"][0]["valid"] = "yes";
    CHECK(says(refusal(d), "field \"valid\": not true or false"));
    d = base;
    d["trials"][0]["invalid"] = "late";
    CHECK(says(refusal(d), "field \"invalid\": not a list of reasons"));
    d = base;
    d["trials"][0]["valid"] = true;
    d["trials"][0]["invalid"] = {"drops"};
    CHECK(says(refusal(d), "reasons given for a trial marked valid"));
    d = base;
    d["trials"][0]["error"] = "robots";
    CHECK(says(refusal(d), "marked invalid (its world was refused)"));
    d = base;
    d["extra"] = json::array();
    CHECK(says(refusal(d), "unknown field \"extra\""));

    // Valid records, with the verdict or without it (files written before it existed).
    d = base;
    for (json& t : d["trials"]) {
        t["valid"] = true;
        t["invalid"] = json::array();
    }
    const Merged m = merge_docs({{"s1.json", d}});
    INFO(m.result.error);
    REQUIRE(m.result.ok);
    CHECK(json::parse(m.text)["trials"][0]["valid"] == true);
}

TEST_CASE("merge refuses nesting beyond its fixed depth while reading, naming the field, and never builds it") {
    const json base = shard_one();
    std::string text = base.dump(1);
    const std::string field = "\"ticks\": ";
    const auto at = text.find(field);
    REQUIRE(at != std::string::npos);
    for (std::size_t depth : {14u, 70000u}) {  // 3 + 14 = 17 levels, and the case
        INFO(depth);
        std::string deep = text;
        deep.insert(at + field.size(), std::string(depth, '[') + std::string(depth, ']') + ", \"x\": ");
        const std::string e = refusal_of_text(deep);
        CHECK(says(e, "trials[0].ticks: nested deeper than 16 levels"));
    }
    // 13 levels inside a trial (3 deep) stay within the 16: it is then the record that is wrong.
    std::string within = text;
    within.insert(at + field.size(), std::string(13, '[') + std::string(13, ']') + ", \"x\": ");
    CHECK(says(refusal_of_text(within), "trials[0]: unknown field \"x\""));
}

TEST_CASE("merge reads files as hill_crossing writes them and refuses what is not") {
    const json base = shard_one();
    const std::string text = base.dump(1) + "\n";
    CHECK(says(refusal_of_text(text.substr(0, text.size() / 2)), "the file ends inside it"));
    CHECK(says(refusal_of_text(text + "{}"), "more text after its end"));
    CHECK(says(refusal_of_text("[" + text + "]"), "expected '{'"));
    CHECK(says(refusal_of_text(""), "expected '{', found the end of the file"));
    std::string bad = text;
    bad.replace(bad.find("\"success\": "), 11, "\"success\": tru");
    CHECK(says(refusal_of_text(bad), "trials[0]: not valid JSON"));

    // Config not first; a field twice.
    json reordered = json::object();
    reordered["trials"] = base["trials"];
    reordered["config"] = base["config"];
    CHECK(says(refusal(reordered), "its first field is \"trials\"; expected \"config\" first"));
    std::string twice = text;
    twice.insert(twice.rfind('}'), ", \"trials\": []");
    CHECK(says(refusal_of_text(twice), "field \"trials\" given twice"));
    json no_trials = json::object();
    no_trials["config"] = base["config"];
    CHECK(says(refusal(no_trials), "no trials"));
    json bad_summary = base;
    bad_summary["summary"] = json::array({1});
    CHECK(says(refusal(bad_summary), "summary[0]: not an object"));

    // Trials out of the run's order, twice in one file, or of another shard.
    json swapped = base;
    std::swap(swapped["trials"][0], swapped["trials"][1]);
    CHECK(says(refusal(swapped), "comes after a later trial of the run"));
    json doubled = base;
    doubled["trials"].insert(doubled["trials"].begin() + 1, doubled["trials"][0]);
    CHECK(says(refusal(doubled), "appears twice"));
    const RunConfig c = small_config();
    json moved = doc_of(c, fake_records(c.all_trials()), 2, 2);
    moved["config"]["shard"]["k"] = 1;
    CHECK(says(refusal(moved), "belongs to shard 2/2, not to the file's 1/2"));

    // A piece beyond the limit (a string of 2 MB in a trial).
    json huge = base;
    huge["trials"][0]["strategy"] = std::string(2 << 20, 'x');
    CHECK(says(refusal(huge), "trials[0]: longer than 1048576 bytes"));
}

TEST_CASE("a trial's outcome checks pass every record a real trial produces") {
    // Records from run_trial itself: a success, a topple and a timeout, on the mock.
    const ex::TrialSpec specs[] = {{ex::StrategyId::basic, ex::default_scenarios[0], 1},
                                   {ex::StrategyId::independent, ex::default_scenarios[3], 1},
                                   {ex::StrategyId::basic, {0.0, 0.0, 3, 1.0, 0.0}, 1}};
    for (const ex::TrialSpec& s : specs) {
        const ex::TrialRecord r = ex::run_trial(s);
        INFO(ex::failure_name(r.failure) << " after " << r.ticks << " ticks");
        CHECK_FALSE(impossible_outcome(r).has_value());
        ex::TrialRecord back;
        CHECK_FALSE(trial_record_problem(trial_to_json(r), back).has_value());
    }
}

}  // namespace hill_crossing_test_merge

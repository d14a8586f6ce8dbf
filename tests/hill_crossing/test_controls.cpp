// SPDX-License-Identifier: MIT
// hill_crossing's controls of the controller (few, short trials): --controller, --without,
// --only, --set, --params reach the trials; ablate's two arms are the runs they name; sweep
// runs once per value; bad input exits 2 with one line naming the argument and writes nothing.
#include <catch2/catch.hpp>

#include <set>

#include "json_io.hpp"
#include "process.hpp"

using namespace swarmbot::hill_crossing;

namespace {

const std::string exe = HILL_CROSSING_EXE;
// One steep cell of basic, where the refinements change outcomes: 6 trials from seed 3.
const std::vector<std::string> cell = {"--strategy", "basic", "--hill-slope", "30", "--trials", "6", "--seed", "3", "--jobs", "2"};

std::vector<std::string> plus(std::vector<std::string> a, const std::vector<std::string>& b) {
    a.insert(a.end(), b.begin(), b.end());
    return a;
}

json run_json(const std::vector<std::string>& args, const std::string& file) {
    const hc_test::Run r = hc_test::run(exe, plus(args, {"--json", file}));
    INFO("args end: " << args.back() << "; stderr: " << r.err);
    REQUIRE(r.status == 0);
    return json::parse(hc_test::read_text(file));
}

std::vector<std::string> hashes(const json& doc) {
    std::vector<std::string> out;
    for (const json& t : doc.at("trials")) out.push_back(t.at("trajectory_hash").get<std::string>());
    return out;
}

std::size_t successes(const json& doc) {
    std::size_t n = 0;
    for (const json& t : doc.at("trials")) n += t.at("success").get<bool>();
    return n;
}

}  // namespace

TEST_CASE("without and only change the refined controller's trials and are recorded") {
    hc_test::ScratchDir d;
    const json all = run_json(plus(cell, {"--controller", "refined"}), d.file("all.json"));
    const json without = run_json(plus(cell, {"--controller", "refined", "--without", "competing_seed_window"}), d.file("w.json"));
    const json only = run_json(plus(cell, {"--controller", "refined", "--only", "competing_seed_window"}), d.file("o.json"));
    const json study = run_json(plus(cell, {"--controller", "study"}), d.file("s.json"));
    REQUIRE(all.at("trials").size() == 6);
    CHECK(hashes(all) != hashes(without));
    CHECK(hashes(only) != hashes(study));
    CHECK(hashes(run_json(plus(cell, {"--controller", "refined", "--without", "all"}), d.file("none.json"))) == hashes(study));
    const json& rec = without.at("trials").at(0);
    CHECK(rec.at("controller") == "refined");
    const auto names = rec.at("refinements").get<std::vector<std::string>>();
    CHECK(names.size() == all.at("trials").at(0).at("refinements").size() - 1);
    CHECK(std::find(names.begin(), names.end(), "competing_seed_window") == names.end());
    CHECK(only.at("trials").at(0).at("refinements") == json::array({"competing_seed_window"}));
    CHECK(study.at("trials").at(0).at("refinements").empty());
}

TEST_CASE("set changes a parameter for the trials and the config, and params of a run's json repeats it") {
    hc_test::ScratchDir d;
    const std::vector<std::string> flat = {"--strategy", "preemptive", "--hill-slope", "0", "--trials", "3", "--controller", "refined"};
    const json base = run_json(flat, d.file("base.json"));
    const json set = run_json(plus(flat, {"--set", "sbot.connected_drive_efficiency=1", "--set", "topple_danger_inclination=12deg"}),
                              d.file("set.json"));
    CHECK(hashes(base) != hashes(set));
    CHECK(set.at("config").at("parameters").at("sbot.connected_drive_efficiency") == 1.0);
    CHECK(set.at("config").at("parameters").at("topple_danger_inclination") == 12.0);
    const json again = run_json(plus(flat, {"--params", d.file("set.json")}), d.file("again.json"));
    CHECK(hashes(again) == hashes(set));
    CHECK(again.at("config").at("parameters") == set.at("config").at("parameters"));
}

TEST_CASE("ablate's arms are the runs they name: refined without it, and the study's with only it") {
    hc_test::ScratchDir d;
    const json ab = run_json(plus({"ablate"}, cell), d.file("ab.json"));
    std::set<std::string> seen;
    for (const json& row : ab.at("rows")) {
        seen.insert(row.at("refinement").get<std::string>());
        if (row.at("refinement") != "competing_seed_window") continue;
        const json without = run_json(plus(cell, {"--controller", "refined", "--without", "competing_seed_window"}), d.file("w.json"));
        const json only = run_json(plus(cell, {"--controller", "refined", "--only", "competing_seed_window"}), d.file("o.json"));
        const json refined = run_json(plus(cell, {"--controller", "refined"}), d.file("r.json"));
        const json study = run_json(plus(cell, {"--controller", "study"}), d.file("s.json"));
        CHECK(row.at("refined").at("refined").at("successes") == successes(refined));
        CHECK(row.at("refined").at("without").at("successes") == successes(without));
        CHECK(row.at("study").at("study").at("successes") == successes(study));
        CHECK(row.at("study").at("with").at("successes") == successes(only));
        CHECK(row.at("refined").at("refined").at("trials") == 6);
    }
    // Every refinement that basic honours has a row; coordination's own do not.
    CHECK(seen.count("competing_seed_window") == 1);
    CHECK(seen.count("self_assemble_give_up") == 1);
    CHECK(seen.count("linear_invitation") == 0);
    CHECK(ab.at("config").at("program") == "hill_crossing ablate");
}

TEST_CASE("sweep runs once per value, and the value reaches the trials") {
    const hc_test::Run r = hc_test::run(exe, plus({"sweep", "sbot.connected_drive_efficiency=1,0.8"},
                                                  {"--strategy", "preemptive", "--hill-slope", "0", "--trials", "3", "--controller", "refined"}));
    INFO(r.err);
    REQUIRE(r.status == 0);
    CHECK(hc_test::count_lines(r.out) == 2 + 2);  // head, ruler, one row per value
    std::istringstream in(r.out);
    std::string head, ruler, one, two;
    std::getline(in, head);
    std::getline(in, ruler);
    std::getline(in, one);
    std::getline(in, two);
    CHECK(one.rfind("1 ", 0) == 0);
    CHECK(two.rfind("0.8 ", 0) == 0);
    // Slower swarm-bots: the median time differs between the two rows.
    CHECK(one.substr(head.find("median")) != two.substr(head.find("median")));
}

TEST_CASE("bad controls exit 2 with one line naming the argument, before any trial or file") {
    hc_test::ScratchDir d;
    const std::string out = d.file("never.json");
    const std::vector<std::pair<std::vector<std::string>, std::string>> cases = {
        {{"--controller", "x"}, "--controller"},
        {{"--without", "nosuch"}, "--without"},
        {{"--only", "nosuch"}, "--only"},
        {{"--controller", "study", "--without", "lone_lead"}, "--without"},
        {{"--set", "nosuch=1"}, "--set"},
        {{"--set", "topple_danger_inclination=200"}, "--set"},
        {{"--set", "topple_danger_inclination=11m"}, "--set"},
        {{"--set", "foo"}, "--set"},
        {{"--params", d.file("missing.json")}, "--params"},
        {{"sweep"}, "NAME=VALUES"},
        {{"sweep", "nosuch=1,2"}, "NAME=VALUES"},
        {{"sweep", "lead_advance_delay=-1"}, "lead_advance_delay"},
        {{"ablate", "--trials", "0"}, "--trials"},
        {{"ablate", "--only", "nosuch"}, "--only"},
        {{"ablate", "--without", "lone_lead"}, "--without"},
    };
    for (const auto& [args, named] : cases) {
        const hc_test::Run r = hc_test::run(exe, plus(args, {"--json", out}));
        INFO(args.front() << " ...: " << r.err);
        CHECK(r.status == 2);
        CHECK(hc_test::count_lines(r.err) == 1);
        CHECK(r.err.find(named) != std::string::npos);
        CHECK(r.out.empty());
        CHECK_FALSE(hc_test::fs::exists(out));
    }
}

// SPDX-License-Identifier: MIT
// hill_crossing runs (few, short trials): results do not depend on --jobs, merged shards equal
// the unsharded run, and the output files agree with each other.
#include <catch2/catch.hpp>

#include "json_io.hpp"
#include "process.hpp"

using namespace swarmbot::hill_crossing;

namespace {

const std::string exe = HILL_CROSSING_EXE;
// All four strategies x the four default scenarios x 2 trials, 40 s of simulated time each.
const std::vector<std::string> small = {"--trials", "2", "--time-limit", "40", "--seed", "7"};

std::vector<std::string> plus(std::vector<std::string> a, const std::vector<std::string>& b) {
    a.insert(a.end(), b.begin(), b.end());
    return a;
}

json run_json(const std::vector<std::string>& args, const std::string& file) {
    const hc_test::Run r = hc_test::run(exe, plus(args, {"--json", file}));
    INFO("stderr: " << r.err);
    REQUIRE(r.status == 0);
    CHECK(r.err.empty());  // stderr is not a terminal: no progress bar
    return json::parse(hc_test::read_text(file));
}

}  // namespace

TEST_CASE("jobs 1 and jobs 2 give identical JSON trial records and summary") {
    hc_test::ScratchDir d;
    const json one = run_json(plus(small, {"--jobs", "1"}), d.file("one.json"));
    const json two = run_json(plus(small, {"--jobs", "2"}), d.file("two.json"));
    REQUIRE(one["trials"].size() == 64);  // 2 controllers x 4 strategies x 4 scenarios x 2 trials
    CHECK(one["trials"] == two["trials"]);
    CHECK(one["summary"] == two["summary"]);
    CHECK(one["config"] == two["config"]);
    // Trial i of every cell uses seed S + i.
    for (const json& t : one["trials"]) CHECK((t["seed"] == 7 || t["seed"] == 8));
}

TEST_CASE("merged shards equal the unsharded run and merge rejects duplicated trials and other runs") {
    hc_test::ScratchDir d;
    const json whole = run_json(small, d.file("whole.json"));
    std::vector<std::string> shards;
    for (int k = 1; k <= 3; ++k) {
        const std::string f = d.file("shard" + std::to_string(k) + ".json");
        const json s = run_json(plus(small, {"--shard", std::to_string(k) + "/3", "--jobs", "1"}), f);
        CHECK(s["config"]["shard"]["k"] == k);
        shards.push_back(f);
    }
    // Files in any order.
    const hc_test::Run m = hc_test::run(exe, {"merge", shards[2], shards[0], shards[1], "--json", d.file("merged.json")});
    INFO("merge stderr: " << m.err);
    REQUIRE(m.status == 0);
    CHECK(m.err.empty());
    CHECK(m.out.find("median [IQR]") != std::string::npos);
    const json merged = json::parse(hc_test::read_text(d.file("merged.json")));
    CHECK(merged["trials"] == whole["trials"]);
    CHECK(merged["summary"] == whole["summary"]);
    CHECK(merged["config"] == whole["config"]);

    const hc_test::Run dup = hc_test::run(exe, {"merge", shards[0], shards[1], shards[0], "--json", d.file("dup.json")});
    CHECK(dup.status == 2);
    CHECK(hc_test::count_lines(dup.err) == 1);
    CHECK(dup.err.find("appears in both") != std::string::npos);
    CHECK_FALSE(std::filesystem::exists(d.file("dup.json")));

    const json other = run_json({"--trials", "2", "--time-limit", "40", "--seed", "8", "--shard", "2/3"}, d.file("other.json"));
    (void)other;
    const hc_test::Run foreign = hc_test::run(exe, {"merge", shards[0], d.file("other.json"), "--json", d.file("f.json")});
    CHECK(foreign.status == 2);
    CHECK(foreign.err.find("different run") != std::string::npos);
    CHECK_FALSE(std::filesystem::exists(d.file("f.json")));
}

TEST_CASE("json and csv and svg outputs of one run agree and the summary table is on stdout") {
    hc_test::ScratchDir d;
    const hc_test::Run r =
        hc_test::run(exe, {"--strategy", "independent", "--hill-slope", "10", "--trials", "3", "--time-limit", "60",
                           "--controller", "refined", "--json", d.file("r.json"), "--csv", d.file("r.csv"), "--svg",
                           d.file("r.svg")});
    INFO("stderr: " << r.err);
    REQUIRE(r.status == 0);
    CHECK(r.out.find("refined     independent  10 deg hill") != std::string::npos);
    const json j = json::parse(hc_test::read_text(d.file("r.json")));
    REQUIRE(j["trials"].size() == 3);
    REQUIRE(j["summary"].size() == 1);
    CHECK(j["summary"][0]["trials"] == 3);
    const std::string csv = hc_test::read_text(d.file("r.csv"));
    CHECK(hc_test::count_lines(csv) == 4);
    for (const json& t : j["trials"]) {
        CHECK(csv.find(t["trajectory_hash"].get<std::string>()) != std::string::npos);
        CHECK(t["ticks"].get<int>() <= 600);
        CHECK(t["success"] == t["failure"].is_null());
    }
    const std::string svg = hc_test::read_text(d.file("r.svg"));
    CHECK(svg.find("</svg>") != std::string::npos);
    // Well-formed XML, if Debian's Python is there to say so.
    if (std::filesystem::exists("/usr/bin/python3")) {
        const hc_test::Run x = hc_test::run("/usr/bin/python3", {"-c", "import sys, xml.etree.ElementTree as E; E.parse(sys.argv[1])",
                                                                 d.file("r.svg")});
        INFO(x.err);
        CHECK(x.status == 0);
    }
    // Only the three outputs: no temporary or probe file left.
    auto entries = d.entries();
    std::sort(entries.begin(), entries.end());
    CHECK(entries == std::vector<std::string>{"r.csv", "r.json", "r.svg"});
}

TEST_CASE("a run streams its --json trials: peak memory does not grow with --trials") {
    hc_test::ScratchDir d;
    long rss[2] = {0, 0};
    const int trials[2] = {500, 5000};  // x 4 scenarios: 2,000 and 20,000 one-tick trials
    for (int k = 0; k < 2; ++k) {
        const hc_test::Run r = hc_test::run(exe, {"--strategy", "basic", "--trials", std::to_string(trials[k]), "--time-limit",
                                                  "0.1", "--jobs", "2", "--controller", "refined", "--json", d.file("m.json")});
        INFO(r.err);
        REQUIRE(r.status == 0);
        rss[k] = r.max_rss_kb;
        CHECK(json::parse(hc_test::read_text(d.file("m.json")))["trials"].size() == 4u * trials[k]);
    }
    // Holding the document took about 4.3 KB a trial: 18,000 more trials would be 77 MB more.
    INFO("peak RSS " << rss[0] << " KB at 2,000 trials, " << rss[1] << " KB at 20,000");
    CHECK(rss[1] - rss[0] < 8 * 1024);
}

TEST_CASE("merge refuses the issue's shard nesting 70,000 arrays in one field: exit 2 naming the file and field") {
    hc_test::ScratchDir d;
    run_json({"--trials", "5", "--time-limit", "40", "--shard", "2/3"}, d.file("s2.json"));
    std::string text = hc_test::read_text(d.file("s2.json"));
    const std::string field = "\"ticks\": ";
    text.insert(text.find(field) + field.size(), std::string(70000, '[') + std::string(70000, ']') + ", \"x\": ");
    { std::ofstream(d.file("s2.json"), std::ios::binary | std::ios::trunc) << text; }
    const hc_test::Run m = hc_test::run(exe, {"merge", d.file("s2.json"), "--json", d.file("merged.json")});
    INFO(m.err);
    CHECK(m.status == 2);  // it was 139, a stack overflow
    CHECK(hc_test::count_lines(m.err) == 1);
    std::string said = d.file("s2.json");  // built by appending: GCC 12 warns falsely (-Wrestrict) on "'" + string
    said += "': trials[0].ticks: nested deeper than 16 levels";
    CHECK(m.err.find(said) != std::string::npos);
    CHECK(d.entries() == std::vector<std::string>{"s2.json"});
}

// SPDX-License-Identifier: MIT
// --svg's layout on synthetic records (no trial runs): every text inside the picture and no two
// texts on one another, by the estimate the layout itself uses (svg_text.hpp), for one cell, the
// default matrix and two controllers over many scenarios; the subtitle names what ran; one
// Wilson 95% whisker per bar, at the bounds computed here from the cell's counts.
#include <catch2/catch.hpp>

#include <cmath>
#include <map>
#include <regex>
#include <string>
#include <vector>

#include "merge_helpers.hpp"
#include "svg_report.hpp"
#include "svg_text.hpp"

// One namespace per test file: helpers stay distinct in a unity build.
namespace hill_crossing_test_svg_layout {

using namespace swarmbot::hill_crossing;
using namespace hc_test;

namespace {

std::string attr(const std::string& element, const std::string& name) {
    std::smatch m;
    if (!std::regex_search(element, m, std::regex("\\s" + name + "=\"([^\"]*)\""))) return "";
    return m[1];
}

std::string unescaped(std::string s) {
    for (auto [from, to] : {std::pair{"&lt;", "<"}, {"&gt;", ">"}, {"&quot;", "\""}, {"&amp;", "&"}})
        for (auto p = s.find(from); p != std::string::npos; p = s.find(from, p + 1)) s.replace(p, std::string(from).size(), to);
    return s;
}

struct SvgText {
    std::string content;
    TextBox box;
};

std::vector<SvgText> texts_of(const std::string& svg) {
    std::vector<SvgText> out;
    const std::regex text_re("<text([^>]*)>([^<]*)</text>");
    for (std::sregex_iterator it(svg.begin(), svg.end(), text_re), end; it != end; ++it) {
        const std::string a = (*it)[1], content = unescaped((*it)[2]);
        const std::string anchor = attr(a, "text-anchor");
        const Anchor an = anchor == "end" ? Anchor::end : anchor == "middle" ? Anchor::middle : Anchor::start;
        const std::string transform = attr(a, "transform");
        const double x = std::stod(attr(a, "x")), y = std::stod(attr(a, "y"));
        if (!transform.empty()) REQUIRE(transform == "rotate(-90 " + attr(a, "x") + " " + attr(a, "y") + ")");
        out.push_back({content, text_box(x, y, content, std::stod(attr(a, "font-size")), an, attr(a, "font-weight") == "bold",
                                         !transform.empty())});
    }
    return out;
}

// Every text inside width x height, and no two texts' boxes meet.
void check_layout(const std::string& svg) {
    std::smatch root;
    REQUIRE(std::regex_search(svg, root, std::regex("<svg [^>]*width=\"([0-9.]+)\" height=\"([0-9.]+)\" viewBox=\"0 0 ([0-9.]+) ([0-9.]+)\"")));
    const double width = std::stod(root[1]), height = std::stod(root[2]);
    CHECK(root[3] == root[1]);
    CHECK(root[4] == root[2]);
    const std::vector<SvgText> texts = texts_of(svg);
    REQUIRE(texts.size() > 10);
    for (const SvgText& t : texts) {
        INFO("'" << t.content << "' [" << t.box.x0 << ", " << t.box.x1 << "] x [" << t.box.y0 << ", " << t.box.y1
                 << "] in " << width << " x " << height);
        CHECK(t.box.x0 >= 0.0);
        CHECK(t.box.y0 >= 0.0);
        CHECK(t.box.x1 <= width);
        CHECK(t.box.y1 <= height);
    }
    for (std::size_t i = 0; i < texts.size(); ++i)
        for (std::size_t j = i + 1; j < texts.size(); ++j) {
            INFO("'" << texts[i].content << "' and '" << texts[j].content << "'");
            CHECK_FALSE(texts[i].box.intersects(texts[j].box));
        }
}

std::string subtitle_of(const std::string& svg) { return texts_of(svg).at(1).content; }

RunConfig one_cell() {
    RunConfig c;
    c.controllers = {ex::ControllerSpec::refined()};
    c.strategies = {ex::StrategyId::basic};
    c.scenarios = {ex::Scenario{30.0, 0.0}};
    c.trials_per_cell = 3;
    return c;
}

// (1 + z^2/n) p^2 - (2 k/n + z^2/n) p + (k/n)^2 = 0: the Wilson bounds are the roots of the
// score test's equation (k/n - p)^2 = z^2 p (1 - p) / n.
std::pair<double, double> wilson_roots(std::size_t k, std::size_t n) {
    const double z = 1.959963984540054, nn = static_cast<double>(n), ph = static_cast<double>(k) / nn;
    const double a = 1.0 + z * z / nn, b = -(2.0 * ph + z * z / nn), c = ph * ph;
    const double root = std::sqrt(b * b - 4.0 * a * c);
    return {(-b - root) / (2.0 * a), (-b + root) / (2.0 * a)};
}

}  // namespace

TEST_CASE("SVG: one cell: every text inside the picture, none on another, and the subtitle says what ran") {
    const RunConfig c = one_cell();
    const std::string svg = svg_report(c, fake_records(c.all_trials()));
    check_layout(svg);
    CHECK(subtitle_of(svg) == "refined controller, basic strategy, 30 deg hill: 3 trials (3 per cell), seed 1");
    CHECK(svg.find("strategies") == std::string::npos);
}

TEST_CASE("SVG: the default matrix and two controllers over many scenarios are laid out to their content") {
    RunConfig matrix;
    matrix.strategies.assign(std::begin(ex::all_strategies), std::end(ex::all_strategies));
    matrix.scenarios.assign(std::begin(ex::default_scenarios), std::end(ex::default_scenarios));
    const std::string svg = svg_report(matrix, fake_records(matrix.all_trials()));
    check_layout(svg);
    CHECK(subtitle_of(svg) == "2 controllers (study, refined), 4 strategies, 4 scenarios: 640 trials (20 per cell), seed 1");

    RunConfig many;
    many.strategies = {ex::StrategyId::coordination};
    for (std::size_t robots = 3; robots <= 10; ++robots) many.scenarios.push_back(ex::Scenario{30.0, 60.0, robots});
    many.trials_per_cell = 2;
    check_layout(svg_report(many, fake_records(many.all_trials())));
}

TEST_CASE("SVG: one Wilson 95% whisker per bar, at the bounds of that cell's counts") {
    RunConfig c = small_config();  // 2 controllers x 2 strategies x 2 scenarios
    c.trials_per_cell = 5;
    std::vector<ex::TrialRecord> records = fake_records(c.all_trials());
    // Cell number k (in the run's order) gets k mod 6 successes: 0 to 5 of 5, distinct per cell.
    std::map<std::string, std::pair<std::size_t, std::size_t>> expected;  // title key -> successes, trials
    for (std::size_t i = 0; i < records.size(); ++i) {
        ex::TrialRecord& r = records[i];
        const std::size_t cell = i / c.trials_per_cell, j = i % c.trials_per_cell;
        r.success = j < cell % 6;
        r.failure = r.success ? ex::Failure::none : ex::Failure::timeout;
        r.toppled = 0;
        r.completion_time_s = r.success ? std::optional<double>(10.0 + static_cast<double>(j)) : std::nullopt;
        const std::string key = controller_label(r.controller, r.refinements, r.strategy) + " " +
                                ex::strategy_name(r.strategy) + ", " + scenario_label(r.scenario);
        expected[key].first += r.success ? 1 : 0;
        expected[key].second += 1;
    }
    REQUIRE(expected.size() == 8);
    const std::string svg = svg_report(c, records);
    CHECK(svg.find("whiskers: Wilson 95% interval") != std::string::npos);

    std::smatch axis;  // the success panel's y axis, drawn first: from 100% (top) to 0%
    REQUIRE(std::regex_search(svg, axis, std::regex("<line x1=\"[0-9.]+\" y1=\"([0-9.]+)\" x2=\"[0-9.]+\" y2=\"([0-9.]+)\"[^>]* class=\"y-axis\"")));
    const double y100 = std::stod(axis[1]), y0 = std::stod(axis[2]);
    auto rate_at = [&](double y) { return (y0 - y) / (y0 - y100); };
    // Coordinates are written to 0.1: the end, the top and the bottom each off by up to 0.05.
    const double tolerance = 0.151 / (y0 - y100);

    const std::regex whisker_re("<g class=\"wilson-interval\"><title>([^<]*): ([0-9]+) of ([0-9]+) succeeded;[^<]*</title>\n"
                                "<line x1=\"([0-9.]+)\" y1=\"([0-9.]+)\" x2=\"([0-9.]+)\" y2=\"([0-9.]+)\"");
    std::size_t whiskers = 0;
    for (std::sregex_iterator it(svg.begin(), svg.end(), whisker_re), end; it != end; ++it) {
        ++whiskers;
        const std::string key = (*it)[1];
        INFO(key);
        REQUIRE(expected.count(key) == 1);
        const auto [k, n] = expected[key];
        CHECK(std::stoul((*it)[2]) == k);
        CHECK(std::stoul((*it)[3]) == n);
        CHECK((*it)[4] == (*it)[6]);  // vertical
        const auto [low, high] = wilson_roots(k, n);
        CHECK(rate_at(std::stod((*it)[5])) == Approx(high).margin(tolerance));
        CHECK(rate_at(std::stod((*it)[7])) == Approx(low).margin(tolerance));
        expected.erase(key);  // each cell once
    }
    CHECK(whiskers == 8);
    std::size_t bars = 0;
    for (auto p = svg.find("class=\"bar\""); p != std::string::npos; p = svg.find("class=\"bar\"", p + 1)) ++bars;
    CHECK(bars == 8);
}

}  // namespace hill_crossing_test_svg_layout

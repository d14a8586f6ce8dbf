// SPDX-License-Identifier: MIT
// The --replay page's labels cannot overlap, checked on the generated HTML (no browser): the
// canvas draws only each s-bot's index, inside its body; the states are in a table with one
// row per s-bot. replay_chromium.sh checks that the page fills that table.
#include <catch2/catch.hpp>

#include <cmath>
#include <string>

#include "json_io.hpp"
#include "replay_html.hpp"
#include "svg_text.hpp"

// One namespace per test file: helpers stay distinct in a unity build.
namespace hill_crossing_test_replay_page {

using namespace swarmbot::hill_crossing;
namespace ex = swarmbot::experiment;

namespace {

std::size_t count(const std::string& s, const std::string& what) {
    std::size_t n = 0;
    for (auto p = s.find(what); p != std::string::npos; p = s.find(what, p + 1)) ++n;
    return n;
}

// A swarm-bot of `robots` s-bots in a row, 0.12 m apart, for 3 ticks.
ex::ReplayLog swarm_bot(std::size_t robots) {
    ex::ReplayLog log;
    log.state_names = {"Lead / Rotate", "Follow / Rotate"};
    log.robots = robots;
    for (int t = 0; t < 3; ++t)
        for (std::size_t i = 0; i < robots; ++i)
            log.frames.push_back(ex::RobotFrame{static_cast<float>(0.5 + 0.12 * static_cast<double>(i)), 1.0f, 0.0f, 0.0f, {},
                                                -1, i == 1, static_cast<std::uint8_t>(i == 0 ? 0 : 1)});
    return log;
}

}  // namespace

TEST_CASE("replay: the canvas draws only indices, inside the bodies, and the states are in a table of one row per s-bot") {
    const ex::TrialSpec spec{};
    ex::TrialRecord record;
    for (std::size_t robots : {3u, 15u}) {
        INFO(robots << " s-bots");
        const ex::ReplayLog log = swarm_bot(robots);
        const std::string html = replay_html(spec, record, log);
        // No state text on the canvas: its one text is String(i), the index.
        CHECK(count(html, "fillText(") == 1);
        CHECK(count(html, "strokeText(") == 1);
        CHECK(count(html, "fillText(String(i), x, y)") == 1);
        CHECK(count(html, "strokeText(String(i), x, y)") == 1);
        // One row per s-bot, its state and toppled cells filled by the page each frame.
        CHECK(count(html, "<table id=\"robot-states\">") == 1);
        CHECK(count(html, "<tr><td>") == robots);
        for (std::size_t i = 0; i < robots; ++i) {
            CHECK(count(html, "id=\"robot-state-" + std::to_string(i) + "\"") == 1);
            CHECK(count(html, "id=\"robot-toppled-" + std::to_string(i) + "\"") == 1);
        }
        CHECK(count(html, "stateCell[i].textContent = name") == 1);

        // The widest index's box, at the page's font size and centred as the page centres it,
        // lies within 0.6 of the body's radius: labels of bodies 2 radii apart cannot meet.
        const json data = json::parse(replay_data_json(spec, record, log));
        const double f = data["label"]["font_per_radius"].get<double>();  // radius 1
        CHECK(data["label"]["ascent"].get<double>() == text_ascent_em);
        CHECK(data["label"]["descent"].get<double>() == text_descent_em);
        const double lift = (text_ascent_em - text_descent_em) / 2 * f;
        const TextBox box = text_box(0.0, lift, std::to_string(robots - 1), f, Anchor::middle);
        CHECK(box.y0 == Approx(-box.y1));
        for (double x : {box.x0, box.x1})
            for (double y : {box.y0, box.y1}) CHECK(std::hypot(x, y) <= 0.6 + 1e-12);
        CHECK(f > 0.5);  // and still legible: over half the radius
    }
}

}  // namespace hill_crossing_test_replay_page

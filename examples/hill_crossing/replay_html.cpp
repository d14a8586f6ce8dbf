// SPDX-License-Identifier: MIT
#include "replay_html.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <vector>

#include "json_io.hpp"
#include "replay_template.hpp"
#include "svg_text.hpp"

namespace swarmbot::hill_crossing {

namespace {

// Delta coding: the first value, then differences; the player takes prefix sums. Positions
// and angles change little per tick and LEDs, grips and states rarely, so this stays small.
json deltas(const std::vector<std::int64_t>& v) {
    json out = json::array();
    std::int64_t prev = 0;
    for (std::int64_t x : v) {
        out.push_back(x - prev);
        prev = x;
    }
    return out;
}

std::int64_t quantise(double v, double unit) { return static_cast<std::int64_t>(std::llround(v / unit)); }

// The terrain sampled on a grid of at most 200 cells a side, heights as 0..100 of the highest
// point, run-length coded row by row from y = 0 ([value, count, value, count, ...]).
json terrain_json(const mock::World& world) {
    const mock::WorldParams& p = world.params();
    const double cell = std::max(0.02, std::max(p.arena_length, p.arena_width) / 200.0);
    const auto nx = static_cast<std::size_t>(std::ceil(p.arena_length / cell));
    const auto ny = static_cast<std::size_t>(std::ceil(p.arena_width / cell));
    std::vector<double> h(nx * ny);
    double max_h = 0.0;
    for (std::size_t j = 0; j < ny; ++j) {
        for (std::size_t i = 0; i < nx; ++i) {
            const double x = (static_cast<double>(i) + 0.5) * cell, y = (static_cast<double>(j) + 0.5) * cell;
            h[j * nx + i] = world.height(x, y);
            max_h = std::max(max_h, h[j * nx + i]);
        }
    }
    json rle = json::array();
    int run_value = -1;
    std::size_t run = 0;
    for (double z : h) {
        const int q = max_h > 0.0 ? static_cast<int>(std::lround(100.0 * z / max_h)) : 0;
        if (q == run_value) {
            ++run;
            continue;
        }
        if (run > 0) {
            rle.push_back(run_value);
            rle.push_back(run);
        }
        run_value = q;
        run = 1;
    }
    if (run > 0) {
        rle.push_back(run_value);
        rle.push_back(run);
    }
    return json{{"nx", nx}, {"ny", ny}, {"cell", cell}, {"max_height", max_h}, {"rle", rle}};
}

// One table row per s-bot; the page fills the state cells each frame.
std::string robot_rows(std::size_t robots) {
    std::string out;
    for (std::size_t i = 0; i < robots; ++i) {
        const std::string n = std::to_string(i);
        out += "<tr><td>" + n + "</td><td id=\"robot-state-" + n + "\"></td><td class=\"toppled\" id=\"robot-toppled-" + n +
               "\"></td></tr>\n";
    }
    return out;
}

}  // namespace

IndexLabel index_label(std::size_t robots) {
    IndexLabel l;
    const std::string widest = std::to_string(robots > 0 ? robots - 1 : 0);
    const double half_w = text_width(widest, 1.0) / 2, half_h = (text_ascent_em + text_descent_em) / 2;
    l.font_per_radius = l.disc / std::hypot(half_w, half_h);
    return l;
}

std::string replay_data_json(const ex::TrialSpec& spec, const ex::TrialRecord& record, const ex::ReplayLog& log) {
    json d;
    auto created = mock::World::create(ex::world_params(spec.scenario, spec.seed));
    if (created.ok()) {
        const mock::World& w = created.world();
        const mock::WorldParams& p = w.params();
        d["arena"] = {p.arena_length, p.arena_width};
        d["light"] = {w.light().x, w.light().y};
        d["target_radius"] = w.target_zone_radius();
        d["start_zone"] = {p.start_zone.centre.x, p.start_zone.centre.y, p.start_zone.length, p.start_zone.width};
        d["radius"] = p.sbot.radius;
        d["gripper_reach"] = p.sbot.gripper_reach;
        d["terrain"] = terrain_json(w);
    }
    d["trial"] = {{"strategy", ex::strategy_name(spec.strategy)},
                  {"scenario", scenario_label(spec.scenario)},
                  {"seed", spec.seed},
                  {"success", record.success},
                  {"failure", record.failure == ex::Failure::none ? json(nullptr) : json(ex::failure_name(record.failure))},
                  {"completion_time_s", record.completion_time_s ? json(*record.completion_time_s) : json(nullptr)},
                  {"time_limit_s", spec.scenario.time_limit_s}};
    json states = json::array();
    for (const char* s : log.state_names) states.push_back(s);
    d["states"] = states;
    d["dt"] = 0.1;
    d["ticks"] = log.ticks();
    d["robots"] = log.robots;
    const IndexLabel label = index_label(log.robots);
    d["label"] = {{"font_per_radius", label.font_per_radius}, {"ascent", text_ascent_em}, {"descent", text_descent_em}};
    json robots = json::array();
    const std::uint64_t ticks = log.ticks();
    for (std::size_t i = 0; i < log.robots; ++i) {
        std::vector<std::int64_t> x, y, heading, track, leds, grips, state;
        for (std::uint64_t t = 0; t < ticks; ++t) {
            const ex::RobotFrame& f = log.frames[t * log.robots + i];
            x.push_back(quantise(f.x, 0.001));
            y.push_back(quantise(f.y, 0.001));
            heading.push_back(quantise(f.heading, 0.001));
            track.push_back(quantise(f.track_angle, 0.001));
            std::int64_t packed = 0;  // 2 bits per LED group, group 0 lowest
            for (std::size_t k = 0; k < f.leds.size(); ++k) packed |= static_cast<std::int64_t>(f.leds[k]) << (2 * k);
            leds.push_back(packed);
            grips.push_back(f.grips);
            state.push_back(static_cast<std::int64_t>(f.state) * 2 + (f.toppled ? 1 : 0));
        }
        robots.push_back(json{{"x", deltas(x)},
                              {"y", deltas(y)},
                              {"heading", deltas(heading)},
                              {"track", deltas(track)},
                              {"leds", deltas(leds)},
                              {"grips", deltas(grips)},
                              {"state", deltas(state)}});
    }
    d["frames"] = robots;
    std::string s = d.dump();
    // Inside <script> the only sequence to avoid is "</" (it could close the element).
    std::string out;
    out.reserve(s.size());
    for (std::size_t k = 0; k < s.size(); ++k) {
        if (s[k] == '<' && k + 1 < s.size() && s[k + 1] == '/') {
            out += "<\\/";
            ++k;
        } else {
            out += s[k];
        }
    }
    return out;
}

std::string replay_html(const ex::TrialSpec& spec, const ex::TrialRecord& record, const ex::ReplayLog& log) {
    std::string html = replay_template;
    const std::string marker = "/*REPLAY_DATA*/";
    const auto at = html.find(marker);
    html.replace(at, marker.size(), replay_data_json(spec, record, log));
    const std::string title_marker = "REPLAY_TITLE";
    const std::string title = std::string("hill_crossing replay: ") + ex::strategy_name(spec.strategy) + ", " +
                              scenario_label(spec.scenario) + ", seed " + std::to_string(spec.seed);
    for (auto p = html.find(title_marker); p != std::string::npos; p = html.find(title_marker))
        html.replace(p, title_marker.size(), title);
    const std::string rows_marker = "/*ROBOT_ROWS*/";
    html.replace(html.find(rows_marker), rows_marker.size(), robot_rows(log.robots));
    return html;
}

}  // namespace swarmbot::hill_crossing

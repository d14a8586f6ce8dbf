// SPDX-License-Identifier: MIT
#include "svg_report.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace swarmbot::hill_crossing {

namespace {

const char* colour_of(ex::StrategyId s) {
    switch (s) {
        case ex::StrategyId::independent: return "#1f77b4";
        case ex::StrategyId::basic: return "#ff7f0e";
        case ex::StrategyId::preemptive: return "#2ca02c";
        case ex::StrategyId::coordination: return "#d62728";
    }
    return "#777777";
}

std::string num(double v) {
    char buf[32];
    std::snprintf(buf, sizeof buf, "%.1f", v);
    return buf;
}

std::string escape(const std::string& s) {
    std::string out;
    for (char c : s) {
        switch (c) {
            case '&': out += "&amp;"; break;
            case '<': out += "&lt;"; break;
            case '>': out += "&gt;"; break;
            case '"': out += "&quot;"; break;
            default: out += c;
        }
    }
    return out;
}

// A round tick step (1, 2 or 5 times a power of ten) giving at most about 6 ticks up to max.
double tick_step(double max) {
    if (!(max > 0.0)) return 1.0;
    const double raw = max / 6.0;
    const double p = std::pow(10.0, std::floor(std::log10(raw)));
    for (double m : {1.0, 2.0, 5.0, 10.0})
        if (m * p >= raw) return m * p;
    return 10.0 * p;
}

std::string tick_label(double v, double step) {
    char buf[32];
    std::snprintf(buf, sizeof buf, step < 1.0 ? "%.1f" : "%.0f", v);
    return buf;
}

struct Svg {
    std::string s;
    void text(double x, double y, const std::string& t, const char* anchor = "middle", int size = 12,
              const char* extra = "") {
        s += "<text x=\"" + num(x) + "\" y=\"" + num(y) + "\" text-anchor=\"" + anchor + "\" font-size=\"" +
             std::to_string(size) + "\"" + extra + ">" + escape(t) + "</text>\n";
    }
    void line(double x1, double y1, double x2, double y2, const char* stroke, double width = 1.0) {
        s += "<line x1=\"" + num(x1) + "\" y1=\"" + num(y1) + "\" x2=\"" + num(x2) + "\" y2=\"" + num(y2) +
             "\" stroke=\"" + stroke + "\" stroke-width=\"" + num(width) + "\"/>\n";
    }
    void rect(double x, double y, double w, double h, const char* fill, const char* stroke = "none",
              const char* extra = "") {
        s += "<rect x=\"" + num(x) + "\" y=\"" + num(y) + "\" width=\"" + num(w) + "\" height=\"" + num(h) +
             "\" fill=\"" + fill + "\" stroke=\"" + stroke + "\"" + extra + "/>\n";
    }
};

// Plot frame shared by both panels.
struct Panel {
    double left, top, width, height;
    double y_of(double v, double max) const { return top + height - v / max * height; }
};

void axes(Svg& g, const Panel& p, double max, double step, const std::string& y_label, bool percent) {
    for (double v = 0.0; v <= max + 1e-9; v += step) {
        const double y = p.y_of(v, max);
        g.line(p.left, y, p.left + p.width, y, "#dddddd");
        g.text(p.left - 6, y + 4, percent ? tick_label(v * 100.0, step * 100.0) + "%" : tick_label(v, step), "end", 11);
    }
    g.line(p.left, p.top, p.left, p.top + p.height, "#333333");
    g.line(p.left, p.top + p.height, p.left + p.width, p.top + p.height, "#333333");
    const double cy = p.top + p.height / 2;
    g.s += "<text x=\"" + num(p.left - 48) + "\" y=\"" + num(cy) + "\" text-anchor=\"middle\" font-size=\"12\" " +
           "transform=\"rotate(-90 " + num(p.left - 48) + " " + num(cy) + ")\">" + escape(y_label) + "</text>\n";
}

// One bar of each scenario group: a controller's strategy.
struct Series {
    ex::ControllerSpec controller;
    ex::StrategyId strategy;
    std::string label;
    const char* opacity;  // the study's controller lighter than the refined
    bool holds(const ex::TrialRecord& r) const {
        return r.controller == controller.family && r.refinements == controller.effective(strategy) && r.strategy == strategy;
    }
};

std::vector<Series> series_of(const RunConfig& config) {
    std::vector<Series> out;
    for (const ex::ControllerSpec& ctl : config.controllers) {
        for (ex::StrategyId s : config.strategies) {
            std::string label = ex::strategy_name(s);
            if (config.controllers.size() > 1 || ctl.family == Family::study)
                label = controller_label(ctl.family, ctl.effective(s), s) + " " + label;
            out.push_back({ctl, s, label, ctl.family == Family::study ? "0.45" : "1"});
        }
    }
    return out;
}

}  // namespace

std::string svg_report(const RunConfig& config, const std::vector<ex::TrialRecord>& records) {
    const std::vector<ex::CellSummary> cells = ex::summarise(records);
    const std::vector<Series> series = series_of(config);
    const std::size_t ns = series.size();
    const std::size_t nc = config.scenarios.size();
    const double group_w = std::max(160.0, 40.0 * static_cast<double>(ns) + 40.0);
    const double plot_w = group_w * static_cast<double>(nc);
    std::size_t longest_label = 8;
    for (const Series& x : series) longest_label = std::max(longest_label, x.label.size());
    const double left = 80, right = 60 + 7.0 * static_cast<double>(longest_label);
    const double width = left + plot_w + right;
    const double panel_h = 260;
    const double top1 = 100, top2 = top1 + panel_h + 120;
    const double height = top2 + panel_h + 80;
    const double bar_w = (group_w - 40.0) / static_cast<double>(ns);

    auto cell_of = [&](const Series& x, const ex::Scenario& sc) -> const ex::CellSummary* {
        for (const ex::CellSummary& c : cells)
            if (c.controller == x.controller.family && c.refinements == x.controller.effective(x.strategy) &&
                c.strategy == x.strategy && c.scenario == sc)
                return &c;
        return nullptr;
    };

    Svg g;
    g.s += "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n";
    g.s += "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"" + num(width) + "\" height=\"" + num(height) +
           "\" viewBox=\"0 0 " + num(width) + " " + num(height) + "\" font-family=\"sans-serif\">\n";
    g.rect(0, 0, width, height, "white");
    std::string subtitle = std::to_string(records.size()) + " trials, " + std::to_string(config.trials_per_cell) +
                           " per cell, seed " + std::to_string(config.seed);
    if (config.sharded())
        subtitle += ", shard " + std::to_string(config.shard_k) + "/" + std::to_string(config.shard_n);
    g.text(width / 2, 26, "Hill crossing on the mock", "middle", 17, " font-weight=\"bold\"");
    g.text(width / 2, 46, subtitle, "middle", 12, " fill=\"#555555\"");

    // Legend.
    for (std::size_t i = 0; i < ns; ++i) {
        const double y = top1 + 10 + 22.0 * static_cast<double>(i);
        g.rect(left + plot_w + 24, y - 10, 14, 14, colour_of(series[i].strategy), "none",
               (std::string(" fill-opacity=\"") + series[i].opacity + "\"").c_str());
        g.text(left + plot_w + 44, y + 2, series[i].label, "start", 12);
    }
    g.text(left + plot_w + 24, top1 - 6, config.controllers.size() > 1 ? "controller, strategy" : "strategy", "start", 12,
           " font-weight=\"bold\"");

    // Panel 1: success rate bars.
    const Panel p1{left, top1, plot_w, panel_h};
    g.text(left + plot_w / 2, top1 - 24, "Success rate per strategy and scenario", "middle", 14, " font-weight=\"bold\"");
    axes(g, p1, 1.0, 0.25, "success rate (all s-bots in the target zone)", true);
    for (std::size_t c = 0; c < nc; ++c) {
        const double gx = left + group_w * static_cast<double>(c);
        g.text(gx + group_w / 2, top1 + panel_h + 18, scenario_label(config.scenarios[c]), "middle", 12);
        for (std::size_t i = 0; i < ns; ++i) {
            const ex::CellSummary* cell = cell_of(series[i], config.scenarios[c]);
            const double x = gx + 20 + bar_w * static_cast<double>(i);
            if (cell == nullptr || cell->trials == 0) {
                g.text(x + bar_w / 2, top1 + panel_h - 4, "n/a", "middle", 10, " fill=\"#777777\"");
                continue;
            }
            const double y = p1.y_of(cell->success_rate, 1.0);
            g.rect(x + 2, y, bar_w - 4, top1 + panel_h - y, colour_of(series[i].strategy), "none",
                   (std::string(" fill-opacity=\"") + series[i].opacity + "\"").c_str());
            g.text(x + bar_w / 2, y - 4, std::to_string(static_cast<int>(std::lround(cell->success_rate * 100))) + "%",
                   "middle", 10);
        }
    }
    g.text(left + plot_w / 2, top1 + panel_h + 40, "scenario", "middle", 12);

    // Panel 2: completion-time box plots (successful trials only).
    double max_t = 0.0;
    for (const ex::TrialRecord& r : records)
        if (r.success) max_t = std::max(max_t, *r.completion_time_s);
    const double step = tick_step(max_t);
    const double axis_max = max_t > 0.0 ? std::ceil(max_t / step) * step : 1.0;
    const Panel p2{left, top2, plot_w, panel_h};
    g.text(left + plot_w / 2, top2 - 24,
           "Completion time of successful trials (box: quartiles, line: median, whiskers: min and max)", "middle", 14,
           " font-weight=\"bold\"");
    axes(g, p2, axis_max, step, "completion time (s)", false);
    for (std::size_t c = 0; c < nc; ++c) {
        const double gx = left + group_w * static_cast<double>(c);
        g.text(gx + group_w / 2, top2 + panel_h + 18, scenario_label(config.scenarios[c]), "middle", 12);
        for (std::size_t i = 0; i < ns; ++i) {
            std::vector<double> t;
            for (const ex::TrialRecord& r : records)
                if (r.success && series[i].holds(r) && r.scenario == config.scenarios[c])
                    t.push_back(*r.completion_time_s);
            const double x = gx + 20 + bar_w * static_cast<double>(i);
            const double cx = x + bar_w / 2;
            if (t.empty()) {
                g.text(cx, top2 + panel_h - 4, "none", "middle", 10, " fill=\"#777777\"");
                continue;
            }
            std::sort(t.begin(), t.end());
            const double q1 = ex::quantile(t, 0.25), med = ex::quantile(t, 0.5), q3 = ex::quantile(t, 0.75);
            const char* col = colour_of(series[i].strategy);
            g.line(cx, p2.y_of(t.front(), axis_max), cx, p2.y_of(t.back(), axis_max), col, 1.5);
            g.line(cx - bar_w / 5, p2.y_of(t.front(), axis_max), cx + bar_w / 5, p2.y_of(t.front(), axis_max), col, 1.5);
            g.line(cx - bar_w / 5, p2.y_of(t.back(), axis_max), cx + bar_w / 5, p2.y_of(t.back(), axis_max), col, 1.5);
            const double yq3 = p2.y_of(q3, axis_max), yq1 = p2.y_of(q1, axis_max);
            g.rect(x + 5, yq3, bar_w - 10, std::max(1.0, yq1 - yq3), col, "#333333", " fill-opacity=\"0.55\"");
            g.line(x + 5, p2.y_of(med, axis_max), x + bar_w - 5, p2.y_of(med, axis_max), "#111111", 2.0);
            g.text(cx, top2 + panel_h - 4, "n=" + std::to_string(t.size()), "middle", 9, " fill=\"#333333\"");
        }
    }
    g.text(left + plot_w / 2, top2 + panel_h + 40, "scenario", "middle", 12);
    g.s += "</svg>\n";
    return g.s;
}

}  // namespace swarmbot::hill_crossing

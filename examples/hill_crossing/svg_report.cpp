// SPDX-License-Identifier: MIT
#include "svg_report.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <initializer_list>

#include "svg_text.hpp"
#include "swarmbot/experiment/wilson_interval.hpp"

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

std::string percent(double rate) { return std::to_string(static_cast<int>(std::lround(rate * 100))) + "%"; }

const char* anchor_name(Anchor a) { return a == Anchor::start ? "start" : a == Anchor::middle ? "middle" : "end"; }

struct Svg {
    std::string s;
    void text(double x, double y, const std::string& t, Anchor anchor, int size, bool bold = false,
              const char* extra = "") {
        s += "<text x=\"" + num(x) + "\" y=\"" + num(y) + "\" text-anchor=\"" + anchor_name(anchor) + "\" font-size=\"" +
             std::to_string(size) + "\"" + (bold ? " font-weight=\"bold\"" : "") + extra + ">" + escape(t) + "</text>\n";
    }
    // Reading upwards, centred on (x, y): text_box(..., Anchor::middle, false, true).
    void vertical_text(double x, double y, const std::string& t, int size) {
        s += "<text x=\"" + num(x) + "\" y=\"" + num(y) + "\" text-anchor=\"middle\" font-size=\"" + std::to_string(size) +
             "\" transform=\"rotate(-90 " + num(x) + " " + num(y) + ")\">" + escape(t) + "</text>\n";
    }
    void line(double x1, double y1, double x2, double y2, const char* stroke, double width = 1.0, const char* extra = "") {
        s += "<line x1=\"" + num(x1) + "\" y1=\"" + num(y1) + "\" x2=\"" + num(x2) + "\" y2=\"" + num(y2) +
             "\" stroke=\"" + stroke + "\" stroke-width=\"" + num(width) + "\"" + extra + "/>\n";
    }
    void rect(double x, double y, double w, double h, const char* fill, const char* stroke = "none",
              const std::string& extra = "") {
        s += "<rect x=\"" + num(x) + "\" y=\"" + num(y) + "\" width=\"" + num(w) + "\" height=\"" + num(h) +
             "\" fill=\"" + fill + "\" stroke=\"" + stroke + "\"" + extra + "/>\n";
    }
};

// Font sizes (px) and the texts every report has.
constexpr int title_size = 17, subtitle_size = 12, panel_title_size = 14, caption_size = 11, label_size = 12,
              tick_size = 11, bar_label_size = 10, count_size = 9;
constexpr double pad = 12;  // outer margin
const std::string title = "Hill crossing on the mock";
const std::string rate_title = "Success rate per strategy and scenario";
const std::string rate_caption = "bars: all s-bots in the target zone; whiskers: Wilson 95% interval";
const std::string time_title = "Completion time of successful trials";
const std::string time_caption = "box: quartiles, line: median, whiskers: min and max";
const std::string rate_axis = "success rate", time_axis = "completion time (s)", scenario_axis = "scenario";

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

bool labels_name_controller(const RunConfig& config) {
    return config.controllers.size() > 1 ||
           std::any_of(config.controllers.begin(), config.controllers.end(),
                       [](const ex::ControllerSpec& c) { return c.family == Family::study; });
}

std::vector<Series> series_of(const RunConfig& config) {
    std::vector<Series> out;
    for (const ex::ControllerSpec& ctl : config.controllers) {
        for (ex::StrategyId s : config.strategies) {
            std::string label = ex::strategy_name(s);
            if (labels_name_controller(config)) label = controller_label(ctl.family, ctl.effective(s), s) + " " + label;
            out.push_back({ctl, s, label, ctl.family == Family::study ? "0.45" : "1"});
        }
    }
    return out;
}

std::string counted(std::size_t n, const char* one, const char* many) {
    return std::to_string(n) + " " + (n == 1 ? one : many);
}

// What ran: "refined controller, basic strategy, 30 deg hill: 3 trials (3 per cell), seed 1".
std::string run_description(const RunConfig& config, std::size_t trials) {
    std::string s;
    if (config.controllers.size() == 1) {
        s = std::string(family_name(config.controllers[0].family)) + " controller";
    } else {
        s = counted(config.controllers.size(), "controller", "controllers") + " (";
        for (std::size_t i = 0; i < config.controllers.size(); ++i)
            s += (i > 0 ? ", " : "") + std::string(family_name(config.controllers[i].family));
        s += ")";
    }
    s += ", " + (config.strategies.size() == 1 ? std::string(ex::strategy_name(config.strategies[0])) + " strategy"
                                               : counted(config.strategies.size(), "strategy", "strategies"));
    s += ", " + (config.scenarios.size() == 1 ? scenario_label(config.scenarios[0])
                                              : counted(config.scenarios.size(), "scenario", "scenarios"));
    s += ": " + counted(trials, "trial", "trials") + " (" + std::to_string(config.trials_per_cell) + " per cell), seed " +
         std::to_string(config.seed);
    if (config.sharded()) s += ", shard " + std::to_string(config.shard_k) + "/" + std::to_string(config.shard_n);
    return s;
}

// The completion-time axis: its top and tick step.
struct TimeAxis {
    double max = 1.0, step = 1.0;
};

TimeAxis time_axis_of(const std::vector<ex::TrialRecord>& records) {
    double max_t = 0.0;
    for (const ex::TrialRecord& r : records)
        if (r.success) max_t = std::max(max_t, *r.completion_time_s);
    const double step = tick_step(max_t);
    return {max_t > 0.0 ? std::ceil(max_t / step) * step : 1.0, step};
}

std::vector<std::string> time_ticks(const TimeAxis& a) {
    std::vector<std::string> out;
    for (double v = 0.0; v <= a.max + 1e-9; v += a.step) out.push_back(tick_label(v, a.step));
    return out;
}

std::vector<std::string> rate_ticks() { return {"0%", "25%", "50%", "75%", "100%"}; }

double widest(const std::vector<std::string>& texts, double size, bool bold = false) {
    double w = 0.0;
    for (const std::string& t : texts) w = std::max(w, text_width(t, size, bold));
    return w;
}

// Every position of the report, from its content: the widest text line, the plot, the legend.
struct Layout {
    double y_label_x = 0, left = 0, group_w = 0, bar_w = 0, plot_w = 0, legend_x = 0, width = 0, height = 0;
    double title_y = 0, subtitle_y = 0;
    double rate_title_y = 0, rate_caption_y = 0, top1 = 0;
    double time_title_y = 0, time_caption_y = 0, top2 = 0;
    double panel_h = 0;
    double legend_heading_y = 0, legend_step = 22;
    double scenario_gap = 6;  // between a panel's bottom and its scenario labels' tops

    double y_of(double top, double v, double max) const { return top + panel_h - v / max * panel_h; }
    // The x of a panel's centred title or caption: over the plot, moved inwards as far as it must to fit.
    double centred_x(const std::string& t, int size, bool bold) const {
        const double half = text_width(t, size, bold) / 2;
        return std::clamp(left + plot_w / 2, pad + half, width - pad - half);
    }
};

// Baselines of lines stacked downwards from y; y ends below the last line's descent.
double next_line(double& y, int size, double gap) {
    y += gap + text_ascent_em * size;
    const double baseline = y;
    y += text_descent_em * size;
    return baseline;
}

Layout layout_of(const RunConfig& config, const std::vector<Series>& series, const std::string& subtitle,
                 const std::string& legend_heading, const TimeAxis& taxis, std::size_t max_count) {
    Layout l;
    const auto ns = static_cast<double>(series.size());
    const double line_h = (text_ascent_em + text_descent_em) * label_size;
    // Horizontal: y-axis label, tick labels, the plot, the legend.
    l.y_label_x = pad + text_ascent_em * label_size;
    const double tick_w = std::max(widest(rate_ticks(), tick_size), widest(time_ticks(taxis), tick_size));
    l.left = l.y_label_x + text_descent_em * label_size + 8 + tick_w + 6;
    std::vector<std::string> scenario_names;
    for (const ex::Scenario& sc : config.scenarios) scenario_names.push_back(scenario_label(sc));
    const double bar_text = std::max(text_width("100%", bar_label_size), text_width("n=" + std::to_string(max_count), count_size));
    l.group_w = std::max({160.0, 40.0 * ns + 40.0, (bar_text + 8.0) * ns + 40.0, widest(scenario_names, label_size) + 16.0});
    l.bar_w = (l.group_w - 40.0) / ns;
    l.plot_w = l.group_w * static_cast<double>(config.scenarios.size());
    l.legend_x = l.left + l.plot_w + 24;
    std::vector<std::string> labels;
    for (const Series& x : series) labels.push_back(x.label);
    const double legend_w = std::max(text_width(legend_heading, label_size, true), 20.0 + widest(labels, label_size));
    l.width = l.legend_x + legend_w + pad;
    for (auto [t, size] : {std::pair{&title, title_size}, {&rate_title, panel_title_size}, {&time_title, panel_title_size}})
        l.width = std::max(l.width, text_width(*t, size, true) + 2 * pad);
    for (auto [t, size] : {std::pair{&subtitle, subtitle_size}, {&rate_caption, caption_size}, {&time_caption, caption_size}})
        l.width = std::max(l.width, text_width(*t, size) + 2 * pad);
    // Vertical: the panels are as tall as their y-axis labels and the legend need.
    l.panel_h = std::max({260.0, text_width(rate_axis, label_size) + 10, text_width(time_axis, label_size) + 10,
                          text_ascent_em * label_size + l.legend_step * ns + text_descent_em * label_size + 8});
    double y = pad;
    l.title_y = next_line(y, title_size, 0);
    l.subtitle_y = next_line(y, subtitle_size, 4);
    l.rate_title_y = next_line(y, panel_title_size, 18);
    l.rate_caption_y = next_line(y, caption_size, 3);
    l.top1 = y + 4 + (text_ascent_em + text_descent_em) * bar_label_size + 4;  // a 100% bar's label above its whisker
    l.legend_heading_y = l.top1 + text_ascent_em * label_size;
    y = l.top1 + l.panel_h + l.scenario_gap + 2 * line_h + 6;  // scenario labels and the axis label
    l.time_title_y = next_line(y, panel_title_size, 22);
    l.time_caption_y = next_line(y, caption_size, 3);
    l.top2 = y + 10;
    l.height = l.top2 + l.panel_h + l.scenario_gap + 2 * line_h + 6 + pad;
    return l;
}

void axes(Svg& g, const Layout& l, double top, const std::vector<std::string>& ticks, double max, double step,
          const std::string& y_label) {
    for (std::size_t i = 0; i < ticks.size(); ++i) {
        const double y = l.y_of(top, step * static_cast<double>(i), max);
        g.line(l.left, y, l.left + l.plot_w, y, "#dddddd");
        g.text(l.left - 6, y + 4, ticks[i], Anchor::end, tick_size);
    }
    g.line(l.left, top, l.left, top + l.panel_h, "#333333", 1.0, " class=\"y-axis\"");
    g.line(l.left, top + l.panel_h, l.left + l.plot_w, top + l.panel_h, "#333333");
    g.vertical_text(l.y_label_x, top + l.panel_h / 2, y_label, label_size);
}

// Under a panel: each group's scenario, then the axis label.
void scenario_labels(Svg& g, const Layout& l, double top, const RunConfig& config) {
    double y = top + l.panel_h;
    const double label_y = next_line(y, label_size, l.scenario_gap);
    for (std::size_t c = 0; c < config.scenarios.size(); ++c)
        g.text(l.left + l.group_w * (static_cast<double>(c) + 0.5), label_y, scenario_label(config.scenarios[c]), Anchor::middle,
               label_size);
    g.text(l.left + l.plot_w / 2, next_line(y, label_size, 6), scenario_axis, Anchor::middle, label_size);
}

void legend(Svg& g, const Layout& l, const std::vector<Series>& series, const std::string& heading) {
    g.text(l.legend_x, l.legend_heading_y, heading, Anchor::start, label_size, true);
    for (std::size_t i = 0; i < series.size(); ++i) {
        const double y = l.legend_heading_y + l.legend_step * static_cast<double>(i + 1);
        g.rect(l.legend_x, y - 11, 14, 14, colour_of(series[i].strategy), "none",
               std::string(" fill-opacity=\"") + series[i].opacity + "\"");
        g.text(l.legend_x + 20, y, series[i].label, Anchor::start, label_size);
    }
}

const ex::CellSummary* cell_of(const std::vector<ex::CellSummary>& cells, const Series& x, const ex::Scenario& sc) {
    for (const ex::CellSummary& c : cells)
        if (c.controller == x.controller.family && c.refinements == x.controller.effective(x.strategy) &&
            c.strategy == x.strategy && c.scenario == sc)
            return &c;
    return nullptr;
}

// One bar with its Wilson 95% interval as a whisker, and its rate above the whisker.
void rate_bar(Svg& g, const Layout& l, double x, const Series& series, const ex::CellSummary& cell) {
    const double bottom = l.top1 + l.panel_h, cx = x + l.bar_w / 2;
    const double y = l.y_of(l.top1, cell.success_rate, 1.0);
    g.rect(x + 2, y, l.bar_w - 4, bottom - y, colour_of(series.strategy), "none",
           std::string(" class=\"bar\" fill-opacity=\"") + series.opacity + "\"");
    const ex::Interval ci = ex::wilson_interval(cell.successes, cell.trials);
    const double y_hi = l.y_of(l.top1, ci.high, 1.0), y_lo = l.y_of(l.top1, ci.low, 1.0), cap = l.bar_w / 6;
    g.s += "<g class=\"wilson-interval\"><title>" +
           escape(series.label + ", " + scenario_label(cell.scenario) + ": " + std::to_string(cell.successes) + " of " +
                  std::to_string(cell.trials) + " succeeded; Wilson 95% interval " + num(100 * ci.low) + "% to " +
                  num(100 * ci.high) + "%") +
           "</title>\n";
    g.line(cx, y_hi, cx, y_lo, "#222222", 1.2);
    g.line(cx - cap, y_hi, cx + cap, y_hi, "#222222", 1.2);
    g.line(cx - cap, y_lo, cx + cap, y_lo, "#222222", 1.2);
    g.s += "</g>\n";
    g.text(cx, y_hi - 4 - text_descent_em * bar_label_size, percent(cell.success_rate), Anchor::middle, bar_label_size);
}

void rate_panel(Svg& g, const Layout& l, const RunConfig& config, const std::vector<Series>& series,
                const std::vector<ex::CellSummary>& cells) {
    g.text(l.centred_x(rate_title, panel_title_size, true), l.rate_title_y, rate_title, Anchor::middle, panel_title_size, true);
    g.text(l.centred_x(rate_caption, caption_size, false), l.rate_caption_y, rate_caption, Anchor::middle, caption_size, false, " fill=\"#555555\"");
    axes(g, l, l.top1, rate_ticks(), 1.0, 0.25, rate_axis);
    for (std::size_t c = 0; c < config.scenarios.size(); ++c) {
        for (std::size_t i = 0; i < series.size(); ++i) {
            const ex::CellSummary* cell = cell_of(cells, series[i], config.scenarios[c]);
            const double x = l.left + l.group_w * static_cast<double>(c) + 20 + l.bar_w * static_cast<double>(i);
            if (cell == nullptr || cell->trials == 0)
                g.text(x + l.bar_w / 2, l.top1 + l.panel_h - 4, "n/a", Anchor::middle, bar_label_size, false, " fill=\"#777777\"");
            else
                rate_bar(g, l, x, series[i], *cell);
        }
    }
    scenario_labels(g, l, l.top1, config);
}

// A box plot of the sorted completion times t.
void time_box(Svg& g, const Layout& l, double x, const TimeAxis& a, const char* col, const std::vector<double>& t) {
    const double cx = x + l.bar_w / 2, w = l.bar_w;
    auto y = [&](double v) { return l.y_of(l.top2, v, a.max); };
    const double q1 = ex::quantile(t, 0.25), med = ex::quantile(t, 0.5), q3 = ex::quantile(t, 0.75);
    g.line(cx, y(t.front()), cx, y(t.back()), col, 1.5);
    g.line(cx - w / 5, y(t.front()), cx + w / 5, y(t.front()), col, 1.5);
    g.line(cx - w / 5, y(t.back()), cx + w / 5, y(t.back()), col, 1.5);
    g.rect(x + 5, y(q3), w - 10, std::max(1.0, y(q1) - y(q3)), col, "#333333", " fill-opacity=\"0.55\"");
    g.line(x + 5, y(med), x + w - 5, y(med), "#111111", 2.0);
    g.text(cx, l.top2 + l.panel_h - 4, "n=" + std::to_string(t.size()), Anchor::middle, count_size, false, " fill=\"#333333\"");
}

void time_panel(Svg& g, const Layout& l, const RunConfig& config, const std::vector<Series>& series,
                const std::vector<ex::TrialRecord>& records, const TimeAxis& a) {
    g.text(l.centred_x(time_title, panel_title_size, true), l.time_title_y, time_title, Anchor::middle, panel_title_size, true);
    g.text(l.centred_x(time_caption, caption_size, false), l.time_caption_y, time_caption, Anchor::middle, caption_size, false, " fill=\"#555555\"");
    axes(g, l, l.top2, time_ticks(a), a.max, a.step, time_axis);
    for (std::size_t c = 0; c < config.scenarios.size(); ++c) {
        for (std::size_t i = 0; i < series.size(); ++i) {
            std::vector<double> t;
            for (const ex::TrialRecord& r : records)
                if (r.success && series[i].holds(r) && r.scenario == config.scenarios[c]) t.push_back(*r.completion_time_s);
            const double x = l.left + l.group_w * static_cast<double>(c) + 20 + l.bar_w * static_cast<double>(i);
            if (t.empty()) {
                g.text(x + l.bar_w / 2, l.top2 + l.panel_h - 4, "none", Anchor::middle, bar_label_size, false, " fill=\"#777777\"");
                continue;
            }
            std::sort(t.begin(), t.end());
            time_box(g, l, x, a, colour_of(series[i].strategy), t);
        }
    }
    scenario_labels(g, l, l.top2, config);
}

}  // namespace

std::string svg_report(const RunConfig& config, const std::vector<ex::TrialRecord>& records) {
    const std::vector<ex::CellSummary> cells = ex::summarise(records);
    const std::vector<Series> series = series_of(config);
    const std::string subtitle = run_description(config, records.size());
    const std::string heading = labels_name_controller(config) ? "controller, strategy" : "strategy";
    const TimeAxis taxis = time_axis_of(records);
    std::size_t max_count = 0;
    for (const ex::CellSummary& c : cells) max_count = std::max(max_count, c.successes);
    const Layout l = layout_of(config, series, subtitle, heading, taxis, max_count);

    Svg g;
    g.s += "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n";
    g.s += "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"" + num(l.width) + "\" height=\"" + num(l.height) +
           "\" viewBox=\"0 0 " + num(l.width) + " " + num(l.height) + "\" font-family=\"sans-serif\">\n";
    g.rect(0, 0, l.width, l.height, "white");
    g.text(l.width / 2, l.title_y, title, Anchor::middle, title_size, true);
    g.text(l.width / 2, l.subtitle_y, subtitle, Anchor::middle, subtitle_size, false, " fill=\"#555555\"");
    legend(g, l, series, heading);
    rate_panel(g, l, config, series, cells);
    time_panel(g, l, config, series, records, taxis);
    g.s += "</svg>\n";
    return g.s;
}

}  // namespace swarmbot::hill_crossing

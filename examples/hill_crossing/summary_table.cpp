#include "summary_table.hpp"

#include <algorithm>
#include <cstdio>

namespace swarmbot::hill_crossing {

namespace {

std::string percent(double rate) {
    char buf[16];
    std::snprintf(buf, sizeof buf, "%.0f%%", 100.0 * rate);
    return buf;
}

std::string times(const ex::CellSummary& c) {
    if (!c.median_time_s) return "-";
    char buf[64];
    std::snprintf(buf, sizeof buf, "%.1f [%.1f, %.1f]", *c.median_time_s, *c.q1_time_s, *c.q3_time_s);
    return buf;
}

}  // namespace

std::string summary_table(const std::vector<ex::CellSummary>& cells) {
    const std::vector<std::string> head = {"strategy",  "scenario", "trials",    "success",
                                           "median [IQR] time (s)", "toppled", "assembled", "retreat cycles"};
    std::vector<std::vector<std::string>> rows;
    for (const ex::CellSummary& c : cells) {
        std::string cycles = "-";
        if (c.strategy == ex::StrategyId::coordination) {
            char buf[16];
            std::snprintf(buf, sizeof buf, "%.1f", c.mean_retreat_cycles);
            cycles = buf;
        }
        rows.push_back({ex::strategy_name(c.strategy), scenario_label(c.scenario), std::to_string(c.trials),
                        percent(c.success_rate), times(c), percent(c.toppled_rate), percent(c.assembly_rate), cycles});
    }
    std::vector<std::size_t> width(head.size());
    for (std::size_t i = 0; i < head.size(); ++i) {
        width[i] = head[i].size();
        for (const auto& r : rows) width[i] = std::max(width[i], r[i].size());
    }
    std::string out;
    auto line = [&](const std::vector<std::string>& cols) {
        std::string l;
        for (std::size_t i = 0; i < cols.size(); ++i) {
            if (i > 0) l += "  ";
            l += cols[i];
            if (i + 1 < cols.size()) l.append(width[i] - cols[i].size(), ' ');
        }
        out += l + "\n";
    };
    line(head);
    std::vector<std::string> rule;
    for (std::size_t w : width) rule.emplace_back(w, '-');
    line(rule);
    for (const auto& r : rows) line(r);
    return out;
}

}  // namespace swarmbot::hill_crossing

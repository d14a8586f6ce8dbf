// SPDX-License-Identifier: MIT
#include "text_table.hpp"

#include <algorithm>
#include <cstddef>

namespace swarmbot::hill_crossing {

std::string text_table(const TableRow& head, const std::vector<TableRow>& rows) {
    std::vector<std::size_t> width(head.size());
    for (std::size_t i = 0; i < head.size(); ++i) {
        width[i] = head[i].size();
        for (const TableRow& r : rows) width[i] = std::max(width[i], i < r.size() ? r[i].size() : 0);
    }
    std::string out;
    auto line = [&](const TableRow& cols) {
        std::string l;
        for (std::size_t i = 0; i < head.size(); ++i) {
            const std::string cell = i < cols.size() ? cols[i] : std::string();
            if (i > 0) l += "  ";
            l += cell;
            if (i + 1 < head.size()) l.append(width[i] - cell.size(), ' ');
        }
        out += l + "\n";
    };
    line(head);
    TableRow rule;
    for (std::size_t w : width) rule.emplace_back(w, '-');
    line(rule);
    for (const TableRow& r : rows) line(r);
    return out;
}

std::string markdown_table(const TableRow& head, const std::vector<TableRow>& rows) {
    auto cell = [](const std::string& text) {
        std::string out;
        for (const char ch : text) {
            if (ch == '|') out += '\\';
            out += ch;
        }
        return out;
    };
    auto line = [&](const TableRow& cols) {
        std::string l = "|";
        for (std::size_t i = 0; i < head.size(); ++i) {
            l += ' ';
            l += cell(i < cols.size() ? cols[i] : std::string());
            l += " |";
        }
        l += '\n';
        return l;
    };
    std::string out = line(head) + "|";
    for (std::size_t i = 0; i < head.size(); ++i) out += "---|";
    out += "\n";
    for (const TableRow& r : rows) out += line(r);
    return out;
}

}  // namespace swarmbot::hill_crossing

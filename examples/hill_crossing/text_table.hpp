// SPDX-License-Identifier: MIT
#pragma once
// Aligned plain-text tables (stdout) and Markdown tables (docs): the one formatter of rows.

#include <string>
#include <vector>

namespace swarmbot::hill_crossing {

using TableRow = std::vector<std::string>;

// Columns padded to their widest cell, two spaces apart, a rule under the head.
std::string text_table(const TableRow& head, const std::vector<TableRow>& rows);
// A GitHub-flavoured Markdown table ('|' in cells escaped).
std::string markdown_table(const TableRow& head, const std::vector<TableRow>& rows);

}  // namespace swarmbot::hill_crossing

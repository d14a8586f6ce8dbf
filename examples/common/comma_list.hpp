// SPDX-License-Identifier: MIT
#pragma once
// Comma-separated lists on the command line (--can, --key-files, --without, --robots-sweep,
// sweep NAME=V1,V2,...): one splitter, so that every program reads them alike.

#include <string>
#include <string_view>
#include <vector>

namespace swarmbot::programs {

// The items of `text` between commas, in order, empty ones included ("a,,b" has three items,
// "" has one empty item); the caller decides which items are valid.
std::vector<std::string> comma_items(std::string_view text);

}  // namespace swarmbot::programs

// SPDX-License-Identifier: MIT
#include "comma_list.hpp"

namespace swarmbot::programs {

std::vector<std::string> comma_items(std::string_view text) {
    std::vector<std::string> out;
    std::size_t start = 0;
    while (true) {
        const std::size_t comma = text.find(',', start);
        out.emplace_back(text.substr(start, comma == std::string_view::npos ? std::string_view::npos : comma - start));
        if (comma == std::string_view::npos) return out;
        start = comma + 1;
    }
}

}  // namespace swarmbot::programs

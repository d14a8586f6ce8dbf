// SPDX-License-Identifier: MIT
#pragma once
// The numbers of a command line or a parameter assignment, read whole: no NaN, no infinity, no
// trailing characters, no wrap-around. Std only, so that the programs' flag table
// (examples/common/flag_table.hpp) reads values with these too.

#include <charconv>
#include <cmath>
#include <cstdint>
#include <optional>
#include <string_view>
#include <system_error>

namespace swarmbot::experiment {

// A finite decimal number, the whole text ('+' allowed).
inline std::optional<double> parse_flag_number(std::string_view s) {
    double v = 0.0;
    const char* first = s.data();
    const char* last = s.data() + s.size();
    if (first != last && *first == '+') ++first;  // from_chars refuses a leading '+'
    auto [end, ec] = std::from_chars(first, last, v, std::chars_format::general);
    if (ec != std::errc{} || end != last || first == last || !std::isfinite(v)) return std::nullopt;
    return v;
}

// A non-negative decimal integer, the whole text ('+' allowed, no other sign), at most max.
inline std::optional<std::uint64_t> parse_flag_integer(std::string_view s, std::uint64_t max) {
    std::uint64_t v = 0;
    const char* first = s.data();
    const char* last = s.data() + s.size();
    if (first != last && *first == '+') ++first;
    if (first == last || *first < '0' || *first > '9') return std::nullopt;
    auto [end, ec] = std::from_chars(first, last, v, 10);
    if (ec != std::errc{} || end != last || v > max) return std::nullopt;
    return v;
}

}  // namespace swarmbot::experiment

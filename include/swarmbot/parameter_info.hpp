// SPDX-License-Identifier: MIT
#pragma once
// The shape of a parameter table: one row per tunable value, with its unit, accepted range,
// where the value comes from, and how to read and write it in its configuration struct.
// parameter_table.hpp (the controller's Parameters) and hal/mock's parameter_table.hpp (the
// mock world) are tables of this shape; programs drive --set, --params, --list-parameters and
// docs/parameters.md from them.

#include <charconv>
#include <cstddef>
#include <cstdint>
#include <string_view>
#include <type_traits>

namespace swarmbot {

// Where a value comes from.
enum class ParameterSource : std::uint8_t {
    seed,        // the study's controller text gives it
    sbot,        // a published s-bot figure (docs/sbot.md)
    choice,      // a modelling or control choice of ours, with its reason
    calibrated,  // chosen by measuring outcomes in the mock, with the command that does it
};

constexpr const char* source_name(ParameterSource s) {
    switch (s) {
        case ParameterSource::seed: return "seed";
        case ParameterSource::sbot: return "sbot";
        case ParameterSource::choice: return "choice";
        case ParameterSource::calibrated: return "calibrated";
    }
    return "?";
}

// The values a parameter accepts, in its table unit.
struct ParameterRange {
    double min = 0.0;
    double max = 0.0;
    bool min_open = false;  // true: min itself is refused
    bool max_open = false;

    constexpr bool contains(double v) const {
        const bool above = min_open ? v > min : v >= min;
        const bool below = max_open ? v < max : v <= max;
        return above && below;  // false for NaN
    }
};

template <class Config>
struct ParameterRow {
    const char* name;         // as --set and --params spell it
    const char* unit;         // the unit of the value as listed and set ("" for a pure number)
    ParameterRange range;
    bool integer;             // only whole values
    ParameterSource source;
    const char* origin;       // seed: where in the text; sbot: the figure; choice: why; calibrated: the command
    const char* meaning;      // one line
    double (*get)(const Config&);
    void (*set)(Config&, double);
};

// The row named `name` in `table`, or nullptr.
template <class Config, std::size_t N>
constexpr const ParameterRow<Config>* find_parameter(const ParameterRow<Config> (&table)[N], std::string_view name) {
    for (const ParameterRow<Config>& row : table) {
        if (name == row.name) return &row;
    }
    return nullptr;
}

// Accessors for rows: a member (or a member of a member) read and written in the table's unit.
namespace parameter_access {
inline constexpr double degrees_per_radian = 57.295779513082320876798154814105;

// A stored value as listed: a float as the double of its shortest decimal form (0.1f lists as
// 0.1, so that listing, reading back and range checks see the value as written).
template <class T>
double as_listed(T v) {
    if constexpr (std::is_same_v<T, float>) {
        char buf[32];
        const auto printed = std::to_chars(buf, buf + sizeof buf, v);
        double d = 0.0;
        std::from_chars(buf, printed.ptr, d);
        return d;
    } else {
        return static_cast<double>(v);
    }
}

template <auto Member, class Config>
double get(const Config& c) {
    return as_listed(c.*Member);
}
template <auto Member, class Config>
void set(Config& c, double v) {
    using T = std::remove_reference_t<decltype(c.*Member)>;
    c.*Member = static_cast<T>(v);
}
// Stored in radians, listed and set in degrees.
template <auto Member, class Config>
double get_degrees(const Config& c) {
    using T = std::remove_cvref_t<decltype(c.*Member)>;
    return as_listed(static_cast<T>(static_cast<double>(c.*Member) * degrees_per_radian));
}
template <auto Member, class Config>
void set_degrees(Config& c, double v) {
    using T = std::remove_reference_t<decltype(c.*Member)>;
    c.*Member = static_cast<T>(v / degrees_per_radian);
}
template <auto Group, auto Member, class Config>
double get_in(const Config& c) {
    return as_listed((c.*Group).*Member);
}
template <auto Group, auto Member, class Config>
void set_in(Config& c, double v) {
    using T = std::remove_reference_t<decltype((c.*Group).*Member)>;
    (c.*Group).*Member = static_cast<T>(v);
}
}  // namespace parameter_access

}  // namespace swarmbot

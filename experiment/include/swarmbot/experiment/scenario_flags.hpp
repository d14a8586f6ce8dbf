// SPDX-License-Identifier: MIT
#pragma once
// The world flags a program takes to describe one trial (--hill-slope, --hill-angle, --robots,
// --seed, --time-limit, --noise), checked against the experiment's limits: each error names its
// flag, the value and what is accepted, in one line. For programs (it uses std::string); the
// framework never includes it.

#include <charconv>
#include <cmath>
#include <cstdio>
#include <cstdint>
#include <limits>
#include <optional>
#include <string>
#include <string_view>
#include <system_error>

#include "swarmbot/experiment/printable_text.hpp"
#include "swarmbot/experiment/scenario.hpp"
#include "swarmbot/hal/mock/validation.hpp"

namespace swarmbot::experiment {

inline constexpr double max_time_limit_s = 86400.0;

// What each flag accepts, as printed in errors and help texts.
inline const char* scenario_flag_accepts(std::string_view flag) {
    if (flag == "--hill-slope") return "a number of degrees in [0, 60)";
    if (flag == "--hill-angle") return "a number of degrees in [-360, 360], the ridge not within 5 deg of parallel to the start->light axis";
    if (flag == "--robots") return "an integer in [1, 1000]";
    if (flag == "--seed") return "an integer in [0, 18446744073709551615]";
    if (flag == "--time-limit") return "a number of seconds in (0, 86400]";
    if (flag == "--noise") return "a number in [0, 1]";
    return "see --help";
}

// A finite decimal number, the whole text (no NaN, no infinity, no trailing characters).
inline std::optional<double> parse_flag_number(std::string_view s) {
    double v = 0.0;
    const char* first = s.data();
    const char* last = s.data() + s.size();
    if (first != last && *first == '+') ++first;  // from_chars refuses a leading '+'
    auto [end, ec] = std::from_chars(first, last, v, std::chars_format::general);
    if (ec != std::errc{} || end != last || first == last || !std::isfinite(v)) return std::nullopt;
    return v;
}

// A non-negative decimal integer, the whole text, at most max.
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

inline std::string bad_flag_value(std::string_view flag, std::string_view value) {
    return std::string(flag) + ": " + quoted_text(value) + " is not valid; expected " + scenario_flag_accepts(flag);
}

// Sets the scenario field of `flag` from `value`: nullopt on success, else the one-line error.
inline std::optional<std::string> apply_scenario_flag(Scenario& sc, std::string_view flag, std::string_view value) {
    if (flag == "--hill-slope") {
        const auto x = parse_flag_number(value);
        if (!x || *x < 0.0 || *x >= max_hill_slope_deg) return bad_flag_value(flag, value);
        sc.hill_slope_deg = *x;
    } else if (flag == "--hill-angle") {
        const auto x = parse_flag_number(value);
        if (!x || !hill_angle_accepted(*x)) return bad_flag_value(flag, value);
        sc.hill_angle_deg = *x;
    } else if (flag == "--robots") {
        const auto n = parse_flag_integer(value, max_robots);
        if (!n || *n < 1) return bad_flag_value(flag, value);
        sc.robots = static_cast<std::size_t>(*n);
    } else if (flag == "--time-limit") {
        const auto x = parse_flag_number(value);
        if (!x || !(*x > 0.0) || *x > max_time_limit_s) return bad_flag_value(flag, value);
        sc.time_limit_s = *x;
    } else if (flag == "--noise") {
        const auto x = parse_flag_number(value);
        if (!x || *x < 0.0 || *x > 1.0) return bad_flag_value(flag, value);
        sc.noise = *x;
    } else {
        return std::string(flag) + ": not a scenario flag";
    }
    return std::nullopt;
}

inline std::optional<std::string> parse_seed_flag(std::string_view value, std::uint64_t& seed) {
    const auto n = parse_flag_integer(value, std::numeric_limits<std::uint64_t>::max());
    if (!n) return bad_flag_value("--seed", value);
    seed = *n;
    return std::nullopt;
}

// The scenario must make a valid mock world (e.g. the s-bots must fit in the start zone).
// `robots_flag` is the flag that set the group size, named in the error.
inline std::optional<std::string> check_scenario_world(const Scenario& sc, std::uint64_t seed,
                                                       const mock::WorldParams& base = {},
                                                       const char* robots_flag = "--robots") {
    const mock::WorldParams wp = world_params(sc, seed, base);
    const auto e = mock::validate(wp);
    if (!e) return std::nullopt;
    if (std::string_view(e->parameter) == "robots") {
        const std::size_t fit = mock::placement_slots(wp.start_zone.length, wp.start_zone.width, mock::placement_pitch(wp));
        return std::string(robots_flag) + ": " + std::to_string(sc.robots) + " s-bots do not fit in the mock's start zone; expected an integer in [1, " +
               std::to_string(fit) + "] (what the start zone holds)";
    }
    if (std::string_view(e->parameter) == "arena_length" && sc.hill_slope_deg > 0.0) {
        // The layout keeps the hill's slopes (height / tan(slope) wide each) clear of both zones,
        // so a very gentle hill, the more so met at a large angle, needs an arena longer than the
        // mock accepts: name the flags that asked for it, not the derived parameter.
        char line[320];
        std::snprintf(line, sizeof line,
                      "--hill-slope: a %g deg hill at --hill-angle %g needs an arena %.0f m long (the layout keeps its "
                      "slopes clear of the start and target zones), beyond the mock's %.0f m; expected a steeper slope, "
                      "0 for flat ground, or a smaller angle",
                      sc.hill_slope_deg, sc.hill_angle_deg, wp.arena_length, mock::max_arena_side);
        return std::string(line);
    }
    return std::string("scenario rejected by the mock: ") + e->parameter + " " + e->reason;
}

}  // namespace swarmbot::experiment

// SPDX-License-Identifier: MIT
#pragma once
// The experiment's limits on the world flags programs take (--time-limit; --hill-slope,
// --hill-angle and --robots are in scenario.hpp) and the check that a scenario makes a valid mock
// world, naming the flags that asked for it. The programs' flag rows are
// examples/common/scenario_rows.hpp. For programs (it uses std::string); the framework never includes it.

#include <charconv>
#include <cmath>
#include <cstdio>
#include <cstdint>
#include <limits>
#include <optional>
#include <string>
#include <string_view>
#include <system_error>

#include "swarmbot/experiment/flag_numbers.hpp"
#include "swarmbot/experiment/printable_text.hpp"
#include "swarmbot/experiment/scenario.hpp"
#include "swarmbot/hal/mock/validation.hpp"

namespace swarmbot::experiment {

inline constexpr double max_time_limit_s = 86400.0;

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

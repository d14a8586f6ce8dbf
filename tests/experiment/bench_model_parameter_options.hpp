// SPDX-License-Identifier: MIT
#pragma once
// bench_model_parameter's command line, checked before any trial runs (programs::Table), and
// the parameters it can sweep.

#include <cstddef>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "flag_table.hpp"
#include "swarmbot/hal/mock/parameters.hpp"

namespace bench_model_parameter {

// A parameter the bench can sweep: its SbotParams field and the values swept by default.
struct Parameter {
    const char* name;
    double swarmbot::mock::SbotParams::*field;
    const char* default_values;
};

struct Options {
    const Parameter* parameter = nullptr;
    std::vector<double> values;  // each one the mock accepts for the parameter
    std::size_t flat_trials = 1000, hill_trials = 200;
    std::uint64_t seed = 1;
    std::size_t jobs = 1;
};

using ParseResult = swarmbot::programs::ParseResult<Options>;  // options, or help (exit 0), or error (exit 2)

ParseResult parse_options(int argc, const char* const* argv);

// The flag table (its rows check each value; --help is its help()).
const swarmbot::programs::Table& options_table();

}  // namespace bench_model_parameter

// SPDX-License-Identifier: MIT
// bench_model_parameter's command line: --help exits 0; every bad argument exits 2 with one line
// on stderr that names it, before any trial runs.
#include <catch2/catch.hpp>

#include <string>
#include <utility>
#include <vector>

#include "process.hpp"
#include "usage_error.hpp"

namespace {
const std::string exe = BENCH_MODEL_PARAMETER_EXE;
}

TEST_CASE("bench_model_parameter cli: --help exits 0 and names both parameters") {
    const hc_test::Run r = hc_test::run(exe, {"--help"});
    CHECK(r.status == 0);
    CHECK(r.out.find("gripper_jaw_speed") != std::string::npos);
    CHECK(r.out.find("connected_drive_efficiency") != std::string::npos);
}

TEST_CASE("bench_model_parameter cli: each bad argument exits 2 with one line naming it") {
    const std::string efficiency = "connected_drive_efficiency";
    const std::vector<std::pair<std::vector<std::string>, std::string>> cases = {
        {{}, "--parameter"},
        {{"--values", "1"}, "--parameter"},
        {{"--parameter"}, "--parameter"},
        {{"--parameter", "track_colour"}, "--parameter"},
        {{"--parameter", efficiency, "--values"}, "--values"},
        {{"--parameter", efficiency, "--values", "nan"}, "--values"},
        {{"--parameter", efficiency, "--values", "1,,0.9"}, "--values"},
        {{"--parameter", efficiency, "--values", "1,0"}, "sbot.connected_drive_efficiency"},
        {{"--parameter", efficiency, "--values", "1.5"}, "sbot.connected_drive_efficiency"},
        {{"--parameter", "gripper_jaw_speed", "--values", "-1"}, "sbot.gripper_jaw_speed"},
        {{"--parameter", efficiency, "--flat-trials", "0"}, "--flat-trials"},
        {{"--parameter", efficiency, "--hill-trials", "x"}, "--hill-trials"},
        {{"--parameter", efficiency, "--seed", "-3"}, "--seed"},
        {{"--parameter", efficiency, "--jobs", "0"}, "--jobs"},
        {{"--parameter", efficiency, "--bogus"}, "--bogus"},
    };
    for (const auto& [args, named] : cases) hc_test::check_usage_error(exe, "bench_model_parameter", args, named);
}

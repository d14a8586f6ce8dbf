#!/bin/sh
# SPDX-License-Identifier: MIT
# CTest `sanitizers.asan`: the unit and integration tests of the core, the mock, the SocketCAN
# backend and the experiment, built in a sub-build with the `asan` preset's flags
# (AddressSanitizer + UndefinedBehaviorSanitizer, -fno-sanitize-recover=all, leak detection)
# and run there. Any report fails the run: ASan and UBSan abort the test program.
# Usage: run_asan.sh <source dir> <sub-build dir> <cmake> <ctest>
set -u
src=$1 bin=$2 cmake=$3 ctest=$4
targets="test_core test_mock_unit test_mock_integration test_socketcan test_experiment_scenario test_closed_loop test_study_findings"
pattern='^(test_core|test_mock_unit|test_mock_integration|test_socketcan|test_experiment_scenario|test_closed_loop|test_study_findings):'

cd "$src" || exit 1
# The preset's cache variables, in this build tree's sub-directory instead of build-asan/.
"$cmake" --preset asan -B "$bin" >/dev/null || exit 1
# shellcheck disable=SC2086
"$cmake" --build "$bin" -j2 --target $targets || exit 1
export ASAN_OPTIONS=detect_leaks=1:abort_on_error=1
export UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1
"$ctest" --test-dir "$bin" -j2 -R "$pattern" --output-on-failure --no-tests=error || exit 1

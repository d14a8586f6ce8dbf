# SPDX-License-Identifier: MIT
# Benchmarks (label `bench`). bench_hsm lands in bin/ with the other programs; its CTest runs
# a short version (the full 10^7 updates: `bin/bench_hsm`).
add_executable(bench_hsm bench_hsm.cpp bench_hsm_options.cpp)
target_link_libraries(bench_hsm PRIVATE swarmbot::core swarmbot_programs)
swarmbot_warnings(bench_hsm)

add_test(NAME bench.hsm COMMAND bench_hsm --updates 100000)
# Passes when both machines agree (exit status 0); the timings are reported, not judged, as a
# short run on a shared machine is too noisy for a threshold.
set_tests_properties(bench.hsm PROPERTIES LABELS bench TIMEOUT 120)
# A bad argument exits 2 before any work (label unit).
add_test(NAME bench.hsm.bad_argument COMMAND sh -c "$<TARGET_FILE:bench_hsm> --only neither; test $? -eq 2")
set_tests_properties(bench.hsm.bad_argument PROPERTIES LABELS unit)

# tools/performance.sh, the one command behind docs/performance.md's figures: its quick sections
# run and print their figures; a build directory without the programs exits 2.
find_program(VALGRIND valgrind)
if(VALGRIND AND TARGET bench_controller AND TARGET bench_mock AND TARGET hill_crossing)
  add_test(NAME bench.performance_script
           COMMAND sh -c "out=$(PERF_SECTIONS='engine argos' bash '${PROJECT_SOURCE_DIR}/tools/performance.sh' '${PROJECT_BINARY_DIR}') || exit 1; echo \"$out\"; echo \"$out\" | grep -q '^engine/switch=[0-9]' && echo \"$out\" | grep -q '^| 3,000 | 40× | 117× |$'")
  set_tests_properties(bench.performance_script PROPERTIES LABELS bench TIMEOUT 300)
  add_test(NAME bench.performance_script.bad_build
           COMMAND sh -c "bash '${PROJECT_SOURCE_DIR}/tools/performance.sh' /nonexistent; test $? -eq 2")
  set_tests_properties(bench.performance_script.bad_build PROPERTIES LABELS unit)
endif()

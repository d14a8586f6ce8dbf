# SPDX-License-Identifier: MIT
# hill_crossing's tests: command line and outputs (unit: no trial runs), runs, shards, merge
# and the replay in headless Chromium (integration: a few short trials), and the benchmark.
if(NOT TARGET hill_crossing)
  return()
endif()

set(hc_exe_define "HILL_CROSSING_EXE=\"$<TARGET_FILE:hill_crossing>\"")

swarmbot_catch_test(test_hill_crossing_cli UNITY LABEL unit
  SOURCES test_cli.cpp test_fsm.cpp test_outputs.cpp test_svg_layout.cpp test_replay_page.cpp test_merge.cpp test_streaming.cpp
  LIBS hill_crossing_lib)
target_compile_definitions(test_hill_crossing_cli PRIVATE ${hc_exe_define})
add_dependencies(test_hill_crossing_cli hill_crossing)

swarmbot_catch_test(test_hill_crossing_runs LABEL integration SOURCES test_runs.cpp LIBS hill_crossing_lib)
target_compile_definitions(test_hill_crossing_runs PRIVATE ${hc_exe_define})
add_dependencies(test_hill_crossing_runs hill_crossing)

swarmbot_catch_test(test_hill_crossing_controls LABEL integration SOURCES test_controls.cpp LIBS hill_crossing_lib)
target_compile_definitions(test_hill_crossing_controls PRIVATE ${hc_exe_define})
add_dependencies(test_hill_crossing_controls hill_crossing)

# Skipped (exit 77) with a message where /usr/bin/chromium is absent.
add_test(NAME hill_crossing:replay_renders_in_headless_chromium
  COMMAND /bin/sh ${CMAKE_CURRENT_SOURCE_DIR}/replay_chromium.sh $<TARGET_FILE:hill_crossing>
          ${CMAKE_CURRENT_SOURCE_DIR}/check_png.py)
set_tests_properties(hill_crossing:replay_renders_in_headless_chromium PROPERTIES
  LABELS integration SKIP_RETURN_CODE 77 TIMEOUT 300)

add_test(NAME hill_crossing:bench_default_matrix
  COMMAND /bin/sh ${CMAKE_CURRENT_SOURCE_DIR}/bench_default_matrix.sh $<TARGET_FILE:hill_crossing>)
set_tests_properties(hill_crossing:bench_default_matrix PROPERTIES LABELS bench TIMEOUT 1800)

# Soak (label soak, not in the default preset): merge of a 100 MB shard set in bounded memory.
add_test(NAME hill_crossing:soak_merge_100mb
  COMMAND /bin/sh ${CMAKE_CURRENT_SOURCE_DIR}/soak_merge.sh $<TARGET_FILE:hill_crossing>)
set_tests_properties(hill_crossing:soak_merge_100mb PROPERTIES LABELS soak TIMEOUT 1800)

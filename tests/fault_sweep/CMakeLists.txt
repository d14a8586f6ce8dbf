# SPDX-License-Identifier: MIT
# fault_sweep's tests: invariant checker, cells and soak draws (unit: no trials), the command
# line (unit: the program as a child process, no trial runs), a short sweep end to end
# (integration), and the 10,000-trial soak (label soak: on demand only, excluded from the
# default test preset; run it with `ctest --test-dir build -L soak`).
if(NOT TARGET fault_sweep)
  return()
endif()

set(fs_exe_define "FAULT_SWEEP_EXE=\"$<TARGET_FILE:fault_sweep>\"")
# The child-process helpers of hill_crossing's tests.
set(fs_test_includes ${CMAKE_CURRENT_SOURCE_DIR}/../hill_crossing)

swarmbot_catch_test(test_fault_sweep_unit UNITY LABEL unit
  SOURCES test_invariants.cpp test_design.cpp test_cli.cpp LIBS fault_sweep_lib)
target_compile_definitions(test_fault_sweep_unit PRIVATE ${fs_exe_define})
target_include_directories(test_fault_sweep_unit PRIVATE ${fs_test_includes})
add_dependencies(test_fault_sweep_unit fault_sweep)

swarmbot_catch_test(test_fault_sweep_runs LABEL integration SOURCES test_runs.cpp LIBS fault_sweep_lib)
target_compile_definitions(test_fault_sweep_runs PRIVATE ${fs_exe_define})
target_include_directories(test_fault_sweep_runs PRIVATE ${fs_test_includes})
add_dependencies(test_fault_sweep_runs fault_sweep)

# The soak: 10,000 random trials on all cores; fails on any crash, NaN, undefined state or
# unended trial (exit status 1), and on a hang (the timeout).
add_test(NAME fault_sweep:soak COMMAND fault_sweep --soak 10000)
set_tests_properties(fault_sweep:soak PROPERTIES LABELS soak TIMEOUT 7200)

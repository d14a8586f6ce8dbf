# SPDX-License-Identifier: MIT
# The programs' shared scaffolding (examples/common, swarmbot_programs): atomic output files and
# their refusals, standard output checks, the flag table and its parser (unit: no trial runs, a few child processes).
if(NOT TARGET swarmbot_programs)
  return()
endif()

swarmbot_catch_test(test_programs UNITY LABEL unit
  SOURCES test_atomic_output.cpp test_flag_table.cpp test_ordered_runs.cpp test_output_target.cpp test_standard_output.cpp LIBS swarmbot_programs)
# The scratch-directory and child-process helpers of hill_crossing's tests.
target_include_directories(test_programs PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/../hill_crossing)

# The programs' output files under hostile conditions, end to end (integration: a few short
# runs of each program as child processes).
if(TARGET hill_crossing AND TARGET fault_sweep AND TARGET evolve_self_assembly)
  find_package(nlohmann_json 3 REQUIRED)
  swarmbot_catch_test(test_file_cases UNITY LABEL integration SOURCES test_file_cases.cpp test_budget.cpp LIBS nlohmann_json::nlohmann_json)
  target_include_directories(test_file_cases PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/../hill_crossing)
  target_compile_definitions(test_file_cases PRIVATE "HILL_CROSSING_EXE=\"$<TARGET_FILE:hill_crossing>\""
    "FAULT_SWEEP_EXE=\"$<TARGET_FILE:fault_sweep>\"" "EVOLVE_EXE=\"$<TARGET_FILE:evolve_self_assembly>\"")
  add_dependencies(test_file_cases hill_crossing fault_sweep evolve_self_assembly)
endif()

# A full disk (a small tmpfs in a private mount namespace): skipped (77) where none can be made.
if(TARGET hill_crossing AND TARGET fault_sweep AND TARGET evolve_self_assembly)
  add_test(NAME programs:outputs_on_a_full_file_system
    COMMAND /bin/sh ${CMAKE_CURRENT_SOURCE_DIR}/full_filesystem.sh $<TARGET_FILE:hill_crossing>
            $<TARGET_FILE:fault_sweep> $<TARGET_FILE:evolve_self_assembly>)
  set_tests_properties(programs:outputs_on_a_full_file_system PROPERTIES LABELS integration SKIP_RETURN_CODE 77 TIMEOUT 120)
endif()

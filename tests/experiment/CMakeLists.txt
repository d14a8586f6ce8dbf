# SPDX-License-Identifier: MIT
# The experiment library's own pieces (scenario layout), without running trials (label unit).
if(NOT TARGET swarmbot::experiment)
  return()
endif()
swarmbot_catch_test(test_experiment_scenario LABEL unit SOURCES test_scenario.cpp LIBS swarmbot::experiment)

# bench_model_parameter: the README's tables of the mock's unmeasured parameters (label bench).
# It lands in bin/ with the other programs; its CTests run short versions.
add_executable(bench_model_parameter bench_model_parameter.cpp bench_model_parameter_options.cpp)
target_link_libraries(bench_model_parameter PRIVATE swarmbot::experiment swarmbot_programs)
swarmbot_warnings(bench_model_parameter)
add_test(NAME bench.gripper_jaws
         COMMAND bench_model_parameter --parameter gripper_jaw_speed --values 10,0.7 --flat-trials 100 --hill-trials 20 --jobs 2)
add_test(NAME bench.connected_drive
         COMMAND bench_model_parameter --parameter connected_drive_efficiency --values 1,0.9 --flat-trials 100
                 --hill-trials 20 --jobs 2)
set_tests_properties(bench.gripper_jaws bench.connected_drive PROPERTIES LABELS bench TIMEOUT 300)
# The command line as a child process (unit: no trial runs).
swarmbot_catch_test(test_bench_model_parameter_cli LABEL unit SOURCES test_bench_cli.cpp LIBS swarmbot::experiment)
target_compile_definitions(test_bench_model_parameter_cli PRIVATE
                           "BENCH_MODEL_PARAMETER_EXE=\"$<TARGET_FILE:bench_model_parameter>\"")
target_include_directories(test_bench_model_parameter_cli PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/../hill_crossing)
add_dependencies(test_bench_model_parameter_cli bench_model_parameter)

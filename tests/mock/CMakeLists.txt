# SPDX-License-Identifier: MIT
# Tests of the kinematic mock backend (swarmbot::hal_mock).
swarmbot_catch_test(test_mock_unit UNITY LABEL unit
  SOURCES test_validation.cpp test_terrain.cpp test_placement.cpp test_kinematics.cpp
          test_gripper.cpp test_sensors.cpp test_mock_hal.cpp test_swarmbot.cpp test_spatial_grid.cpp
          test_camera_reference.cpp test_camera_kernels.cpp
  LIBS swarmbot::hal_mock)
swarmbot_catch_test(test_mock_allocation LABEL unit SOURCES test_no_allocation.cpp LIBS swarmbot::hal_mock)
swarmbot_catch_test(test_mock_integration UNITY LABEL integration
  SOURCES test_toppling.cpp test_collisions.cpp test_determinism.cpp
  LIBS swarmbot::hal_mock)

# The two-phase tick at 1, 2 and 8 threads (label integration; about 2 s).
swarmbot_catch_test(test_mock_two_phase LABEL integration SOURCES test_two_phase.cpp LIBS swarmbot::hal_mock)

# Every public header compiles on its own (one tiny translation unit per header).
file(GLOB mock_headers RELATIVE "${PROJECT_SOURCE_DIR}/hal/mock/include"
     "${PROJECT_SOURCE_DIR}/hal/mock/include/swarmbot/hal/mock/*.hpp")
set(mock_header_tus "")
foreach(header IN LISTS mock_headers)
  string(MAKE_C_IDENTIFIER "${header}" id)
  set(tu "${CMAKE_CURRENT_BINARY_DIR}/header_tus/${id}.cpp")
  set(content "#include <${header}>\n")
  if(EXISTS "${tu}")
    file(READ "${tu}" old)
  else()
    set(old "")
  endif()
  if(NOT old STREQUAL content)
    file(WRITE "${tu}" "${content}")
  endif()
  list(APPEND mock_header_tus "${tu}")
endforeach()
add_library(test_mock_headers OBJECT ${mock_header_tus})
target_link_libraries(test_mock_headers PRIVATE swarmbot::hal_mock)
swarmbot_warnings(test_mock_headers)

# bench_mock: built into build/bin/ (top-level CMAKE_RUNTIME_OUTPUT_DIRECTORY), label bench.
add_executable(bench_mock bench_mock.cpp bench_mock_options.cpp)
target_link_libraries(bench_mock PRIVATE swarmbot::hal_mock swarmbot_programs)
swarmbot_warnings(bench_mock)
add_test(NAME bench_mock COMMAND bench_mock)
set_tests_properties(bench_mock PROPERTIES LABELS bench)
# bench_mock --cpu: pins to a CPU that exists, and rejects one that does not with status 2.
add_test(NAME bench_mock.pinned COMMAND bench_mock --cpu 0 --sizes 3,30 --robot-steps 3000)
add_test(NAME bench_mock.bad_cpu COMMAND sh -c "$<TARGET_FILE:bench_mock> --cpu 4096; test $? -eq 2")
set_tests_properties(bench_mock.pinned bench_mock.bad_cpu PROPERTIES LABELS unit)
# The two-phase tick's flags: the run exits 1 if a thread count changes a hash; --threads 2
# without --sensing previous_tick exits 2; --construction times World::create (each well under 1 s).
add_test(NAME bench_mock.threads COMMAND bench_mock --sensing previous_tick --threads 1,2,8 --sizes 30,300 --robot-steps 3000)
add_test(NAME bench_mock.threads_need_previous_tick COMMAND sh -c "$<TARGET_FILE:bench_mock> --threads 2; test $? -eq 2")
add_test(NAME bench_mock.construction COMMAND bench_mock --construction --sizes 10,1000)
set_tests_properties(bench_mock.threads bench_mock.threads_need_previous_tick bench_mock.construction PROPERTIES LABELS unit)

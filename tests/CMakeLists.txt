# SPDX-License-Identifier: MIT
# swarmbot's tests. Each folder registers its own tests with a CTest label:
# unit, integration, hil, package, cross, fuzz, bench, docs, cluster, soak and armel_tree (on demand,
# not in the default preset).
find_package(Catch2 2 REQUIRED)
include(Catch)

# One Catch2 main, compiled once and linked into every test binary.
add_library(swarmbot_catch_main OBJECT catch_main.cpp)
target_link_libraries(swarmbot_catch_main PUBLIC Catch2::Catch2)

# swarmbot_catch_test(<name> [UNITY] LABEL <label> SOURCES <src>... [LIBS <lib>...])
# A Catch2 test binary; every TEST_CASE becomes a CTest test carrying <label>.
# UNITY: the sources are compiled as a unity build (cmake/SwarmbotUnity.cmake); each must wrap its
# body in a namespace of its own.
function(swarmbot_catch_test name)
  cmake_parse_arguments(arg "UNITY" "LABEL" "SOURCES;LIBS" ${ARGN})
  add_executable(${name} ${arg_SOURCES})
  if(arg_UNITY)
    swarmbot_unity_build(${name})
  endif()
  target_link_libraries(${name} PRIVATE swarmbot_catch_main swarmbot::core ${arg_LIBS})
  swarmbot_warnings(${name})
  set_target_properties(${name} PROPERTIES RUNTIME_OUTPUT_DIRECTORY "${PROJECT_BINARY_DIR}/tests/bin")
  # --warn NoTests: a test name CTest cannot pass through whole (a ";" splits it) matches no test
  # case, and Catch2 then fails instead of passing with nothing run.
  catch_discover_tests(${name} TEST_PREFIX "${name}:" EXTRA_ARGS --warn NoTests PROPERTIES LABELS ${arg_LABEL})
endfunction()

foreach(dir IN ITEMS unit headers firmware mock socketcan experiment integration evolution programs hill_crossing fault_sweep package cross bench hil fuzz sanitizers docs cluster extending)
  # Backend tests only when that backend is built.
  if(dir STREQUAL "mock" AND NOT TARGET swarmbot_hal_mock)
    continue()
  endif()
  if(dir MATCHES "^(socketcan|hil)$" AND NOT TARGET swarmbot_hal_socketcan)
    continue()
  endif()
  if(EXISTS "${CMAKE_CURRENT_SOURCE_DIR}/${dir}/CMakeLists.txt")
    add_subdirectory(${dir})
  endif()
endforeach()

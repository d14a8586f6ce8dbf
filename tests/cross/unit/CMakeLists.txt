# SPDX-License-Identifier: MIT
# Sub-project of the `cross` tests: swarmbot's unit tests (tests/unit/*.cpp) built for the
# s-bot's ARMv5TE Linux and run under qemu. Configured by run_cross_unit.sh with
# -DCMAKE_TOOLCHAIN_FILE=cmake/toolchains/arm-linux-gnueabi.cmake.
cmake_minimum_required(VERSION 3.25)
project(swarmbot_cross_unit LANGUAGES CXX)

set(SWARMBOT_SOURCE_DIR "${CMAKE_CURRENT_LIST_DIR}/../../.." CACHE PATH "swarmbot's source tree")
set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)

# As a sub-project swarmbot adds no tests, examples or install rules of its own.
add_subdirectory(${SWARMBOT_SOURCE_DIR} swarmbot EXCLUDE_FROM_ALL)

find_package(Catch2 2 REQUIRED)
include(Catch)
enable_testing()

file(GLOB unit_sources CONFIGURE_DEPENDS "${SWARMBOT_SOURCE_DIR}/tests/unit/*.cpp")
add_executable(test_core_arm "${SWARMBOT_SOURCE_DIR}/tests/catch_main.cpp" ${unit_sources})
target_link_libraries(test_core_arm PRIVATE swarmbot::core Catch2::Catch2)
swarmbot_warnings(test_core_arm)
swarmbot_unity_build(test_core_arm)
# The Catch2 main defines CATCH_CONFIG_MAIN: its own translation unit.
set_source_files_properties("${SWARMBOT_SOURCE_DIR}/tests/catch_main.cpp"
                            PROPERTIES SKIP_UNITY_BUILD_INCLUSION ON)
# Test discovery runs the binary at build time, through CMAKE_CROSSCOMPILING_EMULATOR.
catch_discover_tests(test_core_arm TEST_PREFIX "arm:" EXTRA_ARGS --warn NoTests)

# The robot's main program for the s-bot (ARMv5TE Linux): built, run with --help under qemu,
# and sized (run_cross_unit.sh prints arm-linux-gnueabi-size of it).
if(TARGET swarmbot::hal_socketcan)
  find_package(CLI11 CONFIG REQUIRED)
  # Its command line is the programs' flag table (examples/common, not built by the sub-project).
  set(common "${SWARMBOT_SOURCE_DIR}/examples/common")
  add_executable(sbot_firmware_arm "${SWARMBOT_SOURCE_DIR}/examples/sbot_firmware/main.cpp"
    "${SWARMBOT_SOURCE_DIR}/examples/sbot_firmware/options.cpp" "${common}/flag_table.cpp" "${common}/comma_list.cpp"
    "${common}/printable.cpp")
  target_include_directories(sbot_firmware_arm PRIVATE "${common}" "${SWARMBOT_SOURCE_DIR}/experiment/include")
  target_link_libraries(sbot_firmware_arm PRIVATE swarmbot::core swarmbot::hal_socketcan CLI11::CLI11)
  swarmbot_warnings(sbot_firmware_arm)
  # Optimised although the sub-build is not (its tests are about the ABI): the size is a release one.
  target_compile_options(sbot_firmware_arm PRIVATE -O2)
  target_compile_definitions(sbot_firmware_arm PRIVATE NDEBUG)
  add_test(NAME arm:sbot_firmware_help COMMAND sbot_firmware_arm --help)
  set_tests_properties(arm:sbot_firmware_help PROPERTIES PASS_REGULAR_EXPRESSION "--can")
endif()

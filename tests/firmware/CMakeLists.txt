# SPDX-License-Identifier: MIT
# Firmware-flavoured tests (label `unit`), built as firmware is: -fno-exceptions -fno-rtti.
#  - test_core_noexcept: every tests/unit/*.cpp (globbed, so new unit tests join on the next
#    build) rebuilt without exceptions and RTTI; tests are prefixed "noexcept:".
#  - test_no_alloc: global operator new/delete and the malloc family are replaced by counting
#    versions; asserts that running machines allocates nothing; prefixed "noalloc:".
set(firmware_flags -fno-exceptions -fno-rtti)

# Catch2 2.13 without exceptions: a failed REQUIRE ends the test program (it fails loudly).
add_library(swarmbot_catch_main_noexcept OBJECT ../catch_main.cpp)
target_link_libraries(swarmbot_catch_main_noexcept PUBLIC Catch2::Catch2)
target_compile_definitions(swarmbot_catch_main_noexcept PUBLIC CATCH_CONFIG_DISABLE_EXCEPTIONS)
target_compile_options(swarmbot_catch_main_noexcept PUBLIC ${firmware_flags})

function(swarmbot_firmware_test name prefix)
  add_executable(${name} ${ARGN})
  target_link_libraries(${name} PRIVATE swarmbot_catch_main_noexcept swarmbot::core)
  swarmbot_warnings(${name})
  set_target_properties(${name} PROPERTIES RUNTIME_OUTPUT_DIRECTORY "${PROJECT_BINARY_DIR}/tests/bin")
  catch_discover_tests(${name} TEST_PREFIX "${prefix}:" EXTRA_ARGS --warn NoTests PROPERTIES LABELS unit)
endfunction()

file(GLOB unit_sources CONFIGURE_DEPENDS "${PROJECT_SOURCE_DIR}/tests/unit/*.cpp")
swarmbot_firmware_test(test_core_noexcept noexcept ${unit_sources})
swarmbot_unity_build(test_core_noexcept)
target_include_directories(test_core_noexcept PRIVATE "${PROJECT_SOURCE_DIR}/tests/unit")

swarmbot_firmware_test(test_no_alloc noalloc test_no_alloc.cpp)
target_include_directories(test_no_alloc PRIVATE "${PROJECT_SOURCE_DIR}/firmware/cortex_m4")

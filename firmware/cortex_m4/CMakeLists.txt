# SPDX-License-Identifier: MIT
# Bare-metal Cortex-M4F program: swarmbot's Controller against a stub HAL, built without
# exceptions, RTTI or heap. Standalone project, configured with the arm-none-eabi toolchain
# (the CTest cross.firmware_cortex_m4 does this in a sub-build):
#
#   cmake -S firmware/cortex_m4 -B build-m4 -DCMAKE_TOOLCHAIN_FILE=cmake/toolchains/arm-none-eabi.cmake
#   cmake --build build-m4 && arm-none-eabi-size build-m4/sbot_cortex_m4_*.elf
cmake_minimum_required(VERSION 3.25)
project(sbot_cortex_m4 LANGUAGES CXX)

set(SWARMBOT_SOURCE_DIR "${CMAKE_CURRENT_LIST_DIR}/../.." CACHE PATH "swarmbot's source tree")
set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE MinSizeRel CACHE STRING "Build type" FORCE)
endif()

# Only the header-only core: no backend is built for a microcontroller.
set(SWARMBOT_BUILD_MOCK OFF)
set(SWARMBOT_BUILD_SOCKETCAN OFF)
add_subdirectory(${SWARMBOT_SOURCE_DIR} swarmbot EXCLUDE_FROM_ALL)

# One image per strategy, sbot_cortex_m4_<strategy>.elf, so the size of each is known.
set(SBOT_STRATEGIES Independent Basic Preemptive Coordination CACHE STRING
    "Strategies to build firmware images for (any of Independent, Basic, Preemptive, Coordination)")

set(linker_script "${CMAKE_CURRENT_SOURCE_DIR}/cortex_m4.ld")
add_library(sbot_cortex_m4_startup OBJECT startup.cpp)
swarmbot_warnings(sbot_cortex_m4_startup)
foreach(strategy IN LISTS SBOT_STRATEGIES)
  string(TOLOWER "${strategy}" lower)
  set(target sbot_cortex_m4_${lower})
  add_executable(${target} main.cpp $<TARGET_OBJECTS:sbot_cortex_m4_startup>)
  set_target_properties(${target} PROPERTIES SUFFIX ".elf" LINK_DEPENDS "${linker_script}")
  target_link_libraries(${target} PRIVATE swarmbot::core)
  target_compile_definitions(${target} PRIVATE SBOT_STRATEGY=${strategy})
  # Own startup code (startup.cpp) instead of newlib's crt0.
  target_link_options(${target} PRIVATE -nostartfiles "-T${linker_script}" "-Wl,-Map=$<TARGET_FILE_DIR:${target}>/${target}.map")
  swarmbot_warnings(${target})
endforeach()

# SPDX-License-Identifier: MIT
cmake_minimum_required(VERSION 3.25)
project(swarmbot VERSION 0.1.0
        DESCRIPTION "Header-only controller framework for s-bot swarm robots (self-assembly hill crossing)"
        LANGUAGES CXX)

# Tests, examples and install rules are on by default only when swarmbot is the top-level project.
option(SWARMBOT_BUILD_TESTS "Build swarmbot's tests" ${PROJECT_IS_TOP_LEVEL})
option(SWARMBOT_BUILD_EXAMPLES "Build swarmbot's example programs" ${PROJECT_IS_TOP_LEVEL})
option(SWARMBOT_INSTALL "Generate swarmbot's install rules" ${PROJECT_IS_TOP_LEVEL})
option(SWARMBOT_BUILD_SOCKETCAN "Build the SocketCAN backend (Linux only)" ${CMAKE_HOST_UNIX})
option(SWARMBOT_BUILD_MOCK "Build the kinematic mock backend" ON)

include(GNUInstallDirs)
list(APPEND CMAKE_MODULE_PATH "${CMAKE_CURRENT_SOURCE_DIR}/cmake")
include(SwarmbotWarnings)
include(SwarmbotUnity)  # swarmbot_unity_build(): unity builds of test targets

if(PROJECT_IS_TOP_LEVEL)
  set(CMAKE_CXX_STANDARD 20)
  set(CMAKE_CXX_STANDARD_REQUIRED ON)
  set(CMAKE_CXX_EXTENSIONS OFF)
  if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
    set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
  endif()
  set(CMAKE_RUNTIME_OUTPUT_DIRECTORY "${PROJECT_BINARY_DIR}/bin")
endif()

find_package(Eigen3 3.3 CONFIG REQUIRED)

# ---- swarmbot::core: the header-only framework --------------------------------------------
add_library(swarmbot_core INTERFACE)
add_library(swarmbot::core ALIAS swarmbot_core)
set_target_properties(swarmbot_core PROPERTIES EXPORT_NAME core)
target_include_directories(swarmbot_core INTERFACE
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_compile_features(swarmbot_core INTERFACE cxx_std_20)
target_link_libraries(swarmbot_core INTERFACE Eigen3::Eigen)
include(SwarmbotVersion)  # swarmbot/version.hpp from this project's VERSION
if(PROJECT_IS_TOP_LEVEL)
  include(SwarmbotDocs)  # target `docs`: the API reference (Doxygen)
endif()

# ---- backends -------------------------------------------------------------------------------
if(SWARMBOT_BUILD_MOCK AND EXISTS "${CMAKE_CURRENT_SOURCE_DIR}/hal/mock/CMakeLists.txt")
  add_subdirectory(hal/mock)
endif()
if(SWARMBOT_BUILD_SOCKETCAN AND EXISTS "${CMAKE_CURRENT_SOURCE_DIR}/hal/socketcan/CMakeLists.txt")
  add_subdirectory(hal/socketcan)
  # The DBC's path under the name the installed package gives it too.
  set(SWARMBOT_DBC_FILE "${SWARMBOT_SBOT_DBC}" CACHE INTERNAL "The s-bot CAN protocol's DBC")
endif()

# The experiment's logic runs on the mock.
if(TARGET swarmbot_hal_mock)
  add_subdirectory(experiment)
endif()

# Before the examples: some of them register their own benchmark tests.
if(SWARMBOT_BUILD_TESTS)
  enable_testing()
endif()

if(SWARMBOT_BUILD_EXAMPLES)
  include(SwarmbotAtomic)  # swarmbot_atomic64: libatomic where 64-bit atomics need it (ARMv5TE)
  add_subdirectory(examples)
endif()

if(SWARMBOT_BUILD_TESTS)
  add_subdirectory(tests)
endif()

if(SWARMBOT_INSTALL)
  include(SwarmbotInstall)
endif()

# SPDX-License-Identifier: MIT
# swarmbot::experiment: the hill-crossing experiment's logic (scenario, trial, outcome,
# aggregation) on the kinematic mock, shared by hill_crossing, the board emulator and tests.
add_library(swarmbot_experiment INTERFACE)
add_library(swarmbot::experiment ALIAS swarmbot_experiment)
set_target_properties(swarmbot_experiment PROPERTIES EXPORT_NAME experiment)
target_include_directories(swarmbot_experiment INTERFACE
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
# The runner runs trials on threads.
find_package(Threads REQUIRED)
target_link_libraries(swarmbot_experiment INTERFACE swarmbot::core swarmbot::hal_mock Threads::Threads)

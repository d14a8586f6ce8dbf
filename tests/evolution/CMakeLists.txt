# SPDX-License-Identifier: MIT
# The evolution of the self-assembly perceptron (examples/evolve_self_assembly): determinism,
# and the committed weights' grip success on held-out approach configurations. Needs the mock.
if(NOT TARGET swarmbot::hal_mock)
  return()
endif()
find_package(Threads REQUIRED)
swarmbot_catch_test(test_evolution LABEL integration SOURCES test_evolution.cpp LIBS swarmbot::hal_mock Threads::Threads)
target_include_directories(test_evolution PRIVATE "${PROJECT_SOURCE_DIR}/examples/evolve_self_assembly")

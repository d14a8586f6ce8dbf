# SPDX-License-Identifier: MIT
# evolve_self_assembly: evolves the self-assembly perceptron in the kinematic mock (needs it).
if(NOT TARGET swarmbot::hal_mock)
  return()
endif()
find_package(Threads REQUIRED)

add_executable(evolve_self_assembly main.cpp cli.cpp)
target_link_libraries(evolve_self_assembly PRIVATE swarmbot::hal_mock Threads::Threads swarmbot_programs)
swarmbot_warnings(evolve_self_assembly)

# SPDX-License-Identifier: MIT
# swarmbot's programs; each folder adds its own executables (landing in build/bin/).
# All but the robot firmware and sbot_monitor run on the mock, through the experiment library built on it.
# common: their shared scaffolding (swarmbot_programs), first so that every program can use it.
add_subdirectory(common)
foreach(dir IN ITEMS hill_crossing evolve_self_assembly bench_controller sbot_board_emulator sbot_firmware sbot_monitor fault_sweep extending)
  if(NOT dir MATCHES "^sbot_(firmware|monitor)$" AND NOT TARGET swarmbot_experiment)
    continue()
  endif()
  if(EXISTS "${CMAKE_CURRENT_SOURCE_DIR}/${dir}/CMakeLists.txt")
    add_subdirectory(${dir})
  endif()
endforeach()

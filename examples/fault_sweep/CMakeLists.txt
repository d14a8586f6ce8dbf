# SPDX-License-Identifier: MIT
# fault_sweep: hill crossing under injected faults (sweep) and random scenarios (soak), with
# invariants checked in every trial. Its pieces are a static library so that tests can call the
# invariant checker and the cell and soak definitions directly. It reuses hill_crossing's JSON
# writer and summary tally (hill_crossing_records, not the whole program) and the programs' flag
# table, progress bar and atomic output (examples/common).
if(NOT TARGET hill_crossing_records)
  return()
endif()

add_library(fault_sweep_lib STATIC
  cells.cpp
  checked_run.cpp
  cli.cpp
  invariants.cpp
  report_json.cpp
  soak.cpp
  sweep.cpp
  sweep_report.cpp)
target_include_directories(fault_sweep_lib PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(fault_sweep_lib PUBLIC hill_crossing_records)
swarmbot_warnings(fault_sweep_lib)

add_executable(fault_sweep main.cpp)
target_link_libraries(fault_sweep PRIVATE fault_sweep_lib)
swarmbot_warnings(fault_sweep)

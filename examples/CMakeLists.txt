# swarmbot's programs; each folder adds its own executables (landing in build/bin/).
# Programs on the mock need it (and the experiment library built on it).
if(NOT TARGET swarmbot_experiment)
  return()
endif()
foreach(dir IN ITEMS hill_crossing evolve_self_assembly bench_controller sbot_board_emulator sbot_firmware fault_sweep)
  if(EXISTS "${CMAKE_CURRENT_SOURCE_DIR}/${dir}/CMakeLists.txt")
    add_subdirectory(${dir})
  endif()
endforeach()

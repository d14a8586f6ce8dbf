# swarmbot's programs; each folder adds its own executables (landing in build/bin/).
foreach(dir IN ITEMS hill_crossing evolve_self_assembly bench_controller sbot_board_emulator sbot_firmware)
  if(EXISTS "${CMAKE_CURRENT_SOURCE_DIR}/${dir}/CMakeLists.txt")
    add_subdirectory(${dir})
  endif()
endforeach()

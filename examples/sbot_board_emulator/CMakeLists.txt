# SPDX-License-Identifier: MIT
# sbot_board_emulator: plays the boards of N s-bots over CAN from one mock world.
if(NOT TARGET swarmbot::hal_socketcan)
  return()
endif()
find_package(CLI11 CONFIG REQUIRED)
find_package(nlohmann_json 3 REQUIRED)
add_executable(sbot_board_emulator main.cpp options.cpp)
target_link_libraries(sbot_board_emulator PRIVATE swarmbot::experiment swarmbot::hal_socketcan
                      nlohmann_json::nlohmann_json swarmbot_programs)
swarmbot_warnings(sbot_board_emulator)

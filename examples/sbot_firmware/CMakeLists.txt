# SPDX-License-Identifier: MIT
# sbot_firmware: the robot's main program, SocketCanHAL + Controller<Strategy>.
if(NOT TARGET swarmbot::hal_socketcan)
  return()
endif()
find_package(CLI11 CONFIG REQUIRED)
add_executable(sbot_firmware main.cpp options.cpp)
target_link_libraries(sbot_firmware PRIVATE swarmbot::core swarmbot::hal_socketcan swarmbot_programs)
swarmbot_warnings(sbot_firmware)

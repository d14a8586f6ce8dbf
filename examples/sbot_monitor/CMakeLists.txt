# SPDX-License-Identifier: MIT
# sbot_monitor: a live table of the s-bots on their CAN buses (listens only). Its decoding and
# table (sbot_monitor_table) are a library that tests/socketcan feeds with the codec's frames.
if(NOT TARGET swarmbot::hal_socketcan)
  return()
endif()
find_package(CLI11 CONFIG REQUIRED)
add_library(sbot_monitor_table STATIC table.cpp)
target_include_directories(sbot_monitor_table PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(sbot_monitor_table PUBLIC swarmbot::core swarmbot::hal_socketcan)
swarmbot_warnings(sbot_monitor_table)
add_executable(sbot_monitor main.cpp options.cpp)
target_link_libraries(sbot_monitor PRIVATE sbot_monitor_table swarmbot_programs)
swarmbot_warnings(sbot_monitor)

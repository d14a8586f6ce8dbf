# SPDX-License-Identifier: MIT
# swarmbot::hal_socketcan: the SocketCAN backend (header-only) and the s-bot CAN protocol.
add_library(swarmbot_hal_socketcan INTERFACE)
add_library(swarmbot::hal_socketcan ALIAS swarmbot_hal_socketcan)
set_target_properties(swarmbot_hal_socketcan PROPERTIES EXPORT_NAME hal_socketcan)
target_include_directories(swarmbot_hal_socketcan INTERFACE
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:include>)
target_link_libraries(swarmbot_hal_socketcan INTERFACE swarmbot_core)
target_compile_features(swarmbot_hal_socketcan INTERFACE cxx_std_20)
# The DBC generated from the message table; tests check that it is up to date.
set(SWARMBOT_SBOT_DBC "${CMAKE_CURRENT_SOURCE_DIR}/sbot.dbc" CACHE INTERNAL "s-bot CAN protocol DBC")

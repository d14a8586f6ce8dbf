# SPDX-License-Identifier: MIT
# Extending swarmbot (docs/extending.md): a user's strategies run by name in a user's program,
# and a user's CAN message with its DBC. tests/extending runs both.
find_package(CLI11 CONFIG REQUIRED)
add_executable(user_hill_crossing user_hill_crossing.cpp)
target_link_libraries(user_hill_crossing PRIVATE swarmbot::experiment CLI11::CLI11)
swarmbot_warnings(user_hill_crossing)
if(TARGET swarmbot::hal_socketcan)
  add_executable(user_can_message user_can_message.cpp)
  target_link_libraries(user_can_message PRIVATE swarmbot::hal_socketcan CLI11::CLI11)
  swarmbot_warnings(user_can_message)
endif()

# SPDX-License-Identifier: MIT
# Extending swarmbot (docs/extending.md): the user examples of examples/extending, compiled and run.
if(NOT TARGET user_hill_crossing OR NOT TARGET user_can_message)
  return()
endif()
swarmbot_catch_test(test_extending LABEL integration SOURCES test_extending.cpp
                    LIBS swarmbot::experiment swarmbot::hal_socketcan)
target_include_directories(test_extending PRIVATE ${PROJECT_SOURCE_DIR}/examples/extending)
add_test(NAME extending.cli COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/cli.sh $<TARGET_FILE:user_hill_crossing>
                                    $<TARGET_FILE:user_can_message>)
add_test(NAME extending.user_message_canmatrix
         COMMAND ${SWARMBOT_SYSTEM_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/check_user_message.py
                 $<TARGET_FILE:user_can_message> ${PROJECT_SOURCE_DIR}/hal/socketcan/sbot.dbc)
set_tests_properties(extending.cli extending.user_message_canmatrix PROPERTIES LABELS unit TIMEOUT 120)
set_tests_properties(extending.user_message_canmatrix PROPERTIES SKIP_RETURN_CODE 77)

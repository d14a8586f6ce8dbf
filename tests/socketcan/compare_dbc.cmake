# SPDX-License-Identifier: MIT
# Fails when the committed sbot.dbc differs from what the message table generates.
execute_process(COMMAND ${TOOL} dbc OUTPUT_VARIABLE generated RESULT_VARIABLE rc)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "can_tool dbc failed (${rc})")
endif()
file(READ ${DBC} committed)
if(NOT generated STREQUAL committed)
  message(FATAL_ERROR "${DBC} is out of date with protocol.hpp: regenerate it with `can_tool dbc > ${DBC}`")
endif()
message(STATUS "sbot.dbc matches the message table")

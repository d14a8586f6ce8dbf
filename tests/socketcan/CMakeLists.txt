# SPDX-License-Identifier: MIT
# Unit tests of the SocketCAN backend: codec, table vs DBC (canmatrix), error decoding,
# snapshot assembly; bench_can (label bench).
add_executable(can_tool can_tool.cpp)
target_link_libraries(can_tool PRIVATE swarmbot::hal_socketcan)
target_include_directories(can_tool PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
swarmbot_warnings(can_tool)
set_target_properties(can_tool PROPERTIES RUNTIME_OUTPUT_DIRECTORY "${PROJECT_BINARY_DIR}/tests/bin")

swarmbot_catch_test(test_socketcan UNITY LABEL unit
  SOURCES test_codec.cpp test_can_error.cpp test_snapshot_assembler.cpp test_socketcan_hal.cpp test_resolution.cpp test_e2e.cpp
          test_state_report.cpp test_messages.cpp test_camera_list.cpp
  LIBS swarmbot::hal_socketcan swarmbot::hal_mock)
target_include_directories(test_socketcan PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})

# The committed DBC is exactly what the table generates (regenerate: can_tool dbc > sbot.dbc).
add_test(NAME socketcan_dbc_up_to_date
  COMMAND ${CMAKE_COMMAND} -DTOOL=$<TARGET_FILE:can_tool> -DDBC=${SWARMBOT_SBOT_DBC}
          -P ${CMAKE_CURRENT_SOURCE_DIR}/compare_dbc.cmake)
set_tests_properties(socketcan_dbc_up_to_date PROPERTIES LABELS unit)

# canmatrix (Debian python3-canmatrix, seen by /usr/bin/python3) reads sbot.dbc independently:
# every message and signal matches the table, and the codec's frames decode to the same values.
set(SWARMBOT_SYSTEM_PYTHON /usr/bin/python3 CACHE FILEPATH "Python that sees Debian's python3-canmatrix")
add_test(NAME socketcan_dbc_canmatrix
  COMMAND ${SWARMBOT_SYSTEM_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/check_dbc.py
          --dbc ${SWARMBOT_SBOT_DBC} --tool $<TARGET_FILE:can_tool>)
set_tests_properties(socketcan_dbc_canmatrix PROPERTIES LABELS unit SKIP_RETURN_CODE 77 TIMEOUT 120)

add_executable(bench_can bench_can.cpp bench_can_options.cpp)
target_link_libraries(bench_can PRIVATE swarmbot::hal_socketcan swarmbot_programs)
target_include_directories(bench_can PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
swarmbot_warnings(bench_can)
add_test(NAME bench_can COMMAND bench_can --ticks 20000)
set_tests_properties(bench_can PROPERTIES LABELS bench TIMEOUT 120)
# A bad argument exits 2 before any work (label unit).
add_test(NAME bench_can.bad_argument COMMAND sh -c "$<TARGET_FILE:bench_can> --ticks 0; test $? -eq 2")
set_tests_properties(bench_can.bad_argument PROPERTIES LABELS unit)

# sbot_board_emulator rejects every bad argument with one line naming it (exit 2), and an absent
# interface with a clear error (exit 1).
if(TARGET sbot_board_emulator)
  add_test(NAME sbot_board_emulator_cli COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/emulator_cli.sh $<TARGET_FILE:sbot_board_emulator>)
  set_tests_properties(sbot_board_emulator_cli PROPERTIES LABELS unit)
endif()
# sbot_firmware likewise (negative, overflowing and over-long values exit 2 instead of wrapping).
if(TARGET sbot_firmware)
  add_test(NAME sbot_firmware_cli COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/firmware_cli.sh $<TARGET_FILE:sbot_firmware>)
  set_tests_properties(sbot_firmware_cli PROPERTIES LABELS unit)
endif()
# sbot_monitor: its table from the codec's frames (no CAN), and its command line (a missing
# interface exits 2 naming --can; checked with if_nametoindex, so no CAN is needed either).
if(TARGET sbot_monitor)
  swarmbot_catch_test(test_sbot_monitor LABEL unit SOURCES test_monitor_table.cpp LIBS sbot_monitor_table)
  add_test(NAME sbot_monitor_cli COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/monitor_cli.sh $<TARGET_FILE:sbot_monitor>)
  set_tests_properties(sbot_monitor_cli PROPERTIES LABELS unit)
endif()

# Signals are addressed by name, looked up when the program is compiled: a name the table does
# not have must not compile (the build of this target fails naming signal_not_in_table).
add_executable(compile_fail_unknown_signal EXCLUDE_FROM_ALL compile_fail_unknown_signal.cpp)
target_link_libraries(compile_fail_unknown_signal PRIVATE swarmbot::hal_socketcan)
add_test(NAME compile_fail:unknown_signal
         COMMAND ${CMAKE_COMMAND} --build ${PROJECT_BINARY_DIR} --target compile_fail_unknown_signal)
set_tests_properties(compile_fail:unknown_signal PROPERTIES LABELS unit PASS_REGULAR_EXPRESSION "signal_not_in_table")

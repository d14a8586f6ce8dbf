# SPDX-License-Identifier: MIT
# Hardware-in-the-loop tests on a real kernel CAN stack (label hil). Each CTest test is one
# boot of user-mode Linux (tools/uml/run-in-uml.sh) running a host-built binary, or a native
# run where the host kernel has vcan; skipped (exit 77) when neither is available.
if(NOT TARGET swarmbot::hal_socketcan)
  return()
endif()
set(SWARMBOT_UML_RUN "${PROJECT_SOURCE_DIR}/tools/uml/run-in-uml.sh")
# The lockstep tests below (hil_emulator, hil_attacks, hil_memcheck) take both cores
# (PROCESSORS 2): a lockstep trial times out on a tick the boards send late, and a test sharing
# the machine made one late under load (the firmware safe-stopped on stale data; docs/hil.md).

add_executable(hil_can hil_can.cpp hil_firmware.cpp)
target_link_libraries(hil_can PRIVATE swarmbot_catch_main swarmbot::hal_socketcan)
target_include_directories(hil_can PRIVATE ${PROJECT_SOURCE_DIR}/tests/socketcan)
swarmbot_warnings(hil_can)
set_target_properties(hil_can PROPERTIES RUNTIME_OUTPUT_DIRECTORY "${PROJECT_BINARY_DIR}/tests/bin")

if(TARGET sbot_firmware)
  add_dependencies(hil_can sbot_firmware)
  set(hil_env env SWARMBOT_FIRMWARE=$<TARGET_FILE:sbot_firmware>
      SWARMBOT_CHECK_DBC=${PROJECT_SOURCE_DIR}/tests/socketcan/check_dbc.py SWARMBOT_DBC=${SWARMBOT_SBOT_DBC})
  set(hil_filter "")
else()
  set(hil_env "")
  set(hil_filter "~[firmware]")  # examples not built: no firmware to run
endif()
add_test(NAME hil_socketcan COMMAND ${SWARMBOT_UML_RUN} --vcan 2 --timeout 200 -- ${hil_env} $<TARGET_FILE:hil_can> ${hil_filter})
# Natively the tests share the host's vcan0/vcan1: never run two at once.
set_tests_properties(hil_socketcan PROPERTIES LABELS hil SKIP_RETURN_CODE 77 TIMEOUT 240 RESOURCE_LOCK swarmbot_vcan)

# HIL 3, 2 (with the emulator) and 4 (the emulator killed): one boot with vcan0..vcan2, three
# firmware processes and the board emulator. HIL 3's trials: a 30 deg hill met straight on, basic
# and connected coordination (with authentication), each with the first seed of 1..20 whose
# in-process trial ends (success preferred, else topple) within 600 ticks; each over CAN must give
# the in-process record, valid.
# HIL 5 (the same boot): HOST_STATUS's ActiveState and Strategy decoded by canmatrix against what
# each firmware logged, and sbot_monitor's table during a run and after the emulator is killed.
if(TARGET sbot_firmware AND TARGET sbot_board_emulator AND TARGET hill_crossing AND TARGET sbot_monitor)
  find_package(nlohmann_json 3 REQUIRED)
  add_executable(hil_emulator hil_emulator.cpp hil_monitor.cpp)
  target_link_libraries(hil_emulator PRIVATE swarmbot_catch_main swarmbot::hal_socketcan nlohmann_json::nlohmann_json)
  swarmbot_warnings(hil_emulator)
  set_target_properties(hil_emulator PROPERTIES RUNTIME_OUTPUT_DIRECTORY "${PROJECT_BINARY_DIR}/tests/bin")
  add_dependencies(hil_emulator sbot_firmware sbot_board_emulator hill_crossing sbot_monitor)
  add_test(NAME hil_emulator
           COMMAND ${SWARMBOT_UML_RUN} --vcan 3 --timeout 200 --
                   env SWARMBOT_FIRMWARE=$<TARGET_FILE:sbot_firmware> SWARMBOT_EMULATOR=$<TARGET_FILE:sbot_board_emulator>
                       SWARMBOT_HILL_CROSSING=$<TARGET_FILE:hill_crossing> SWARMBOT_MONITOR=$<TARGET_FILE:sbot_monitor>
                       SWARMBOT_HOST_STATUS_LOG=${CMAKE_CURRENT_SOURCE_DIR}/host_status_log.py
                       SWARMBOT_CHECK_DBC=${PROJECT_SOURCE_DIR}/tests/socketcan/check_dbc.py SWARMBOT_DBC=${SWARMBOT_SBOT_DBC}
                       SWARMBOT_HIL3_STRATEGIES=basic,coordination SWARMBOT_HIL3_SLOPE=30 SWARMBOT_HIL3_TIME_LIMIT=300
                       SWARMBOT_HIL3_MAX_TICKS=600 SWARMBOT_HIL3_AUTHENTICATE=coordination
                   $<TARGET_FILE:hil_emulator>)
  set_tests_properties(hil_emulator PROPERTIES LABELS hil SKIP_RETURN_CODE 77 TIMEOUT 240 RESOURCE_LOCK swarmbot_vcan PROCESSORS 2)
endif()

# The bus under attack (label hil; docs/bus-protection.md): one boot with vcan0..vcan2 in which a
# 3-s-bot lockstep trial (basic, 30 deg hill, seed 1, the first 20 s of the trial that succeeds at
# tick 359: timeout at tick 200, the swarm-bot of three assembled at 18 s) runs clean and under
# each attack of can_injector (floods, stale, replayed and forged frames, wrong-tick statuses, a
# rogue host) and of the test itself (an emulator stall, a firmware killed and restarted, a second
# firmware), without and with authentication. can_injector is the hostile node.
add_executable(can_injector can_injector.cpp)
target_link_libraries(can_injector PRIVATE swarmbot::hal_socketcan)
swarmbot_warnings(can_injector)
set_target_properties(can_injector PROPERTIES RUNTIME_OUTPUT_DIRECTORY "${PROJECT_BINARY_DIR}/tests/bin")
if(TARGET sbot_firmware AND TARGET sbot_board_emulator AND TARGET hill_crossing)
  add_executable(hil_attacks hil_attacks.cpp)
  target_link_libraries(hil_attacks PRIVATE swarmbot_catch_main swarmbot::hal_socketcan nlohmann_json::nlohmann_json)
  swarmbot_warnings(hil_attacks)
  set_target_properties(hil_attacks PROPERTIES RUNTIME_OUTPUT_DIRECTORY "${PROJECT_BINARY_DIR}/tests/bin")
  add_dependencies(hil_attacks sbot_firmware sbot_board_emulator hill_crossing can_injector)
  add_test(NAME hil_attacks
           COMMAND ${SWARMBOT_UML_RUN} --vcan 3 --timeout 400 --
                   env SWARMBOT_FIRMWARE=$<TARGET_FILE:sbot_firmware> SWARMBOT_EMULATOR=$<TARGET_FILE:sbot_board_emulator>
                       SWARMBOT_HILL_CROSSING=$<TARGET_FILE:hill_crossing> SWARMBOT_INJECTOR=$<TARGET_FILE:can_injector>
                       SWARMBOT_ATTACK_STRATEGY=basic SWARMBOT_ATTACK_SLOPE=30 SWARMBOT_ATTACK_SEED=1 SWARMBOT_ATTACK_TIME_LIMIT=20
                   $<TARGET_FILE:hil_attacks>)
  set_tests_properties(hil_attacks PROPERTIES LABELS hil SKIP_RETURN_CODE 77 TIMEOUT 440 RESOURCE_LOCK swarmbot_vcan PROCESSORS 2)
endif()

# HIL memory check (label hil): HIL 3 again (one trial, connected coordination: the largest
# machine; memcheck in user-mode Linux takes some 130-250 ms per tick, so the trial is the first
# of seeds 1-20 that ends within 450 ticks: seed 11, 410 ticks, about 55 s), every firmware
# process and the board emulator run
# under Valgrind memcheck (invalid reads and writes, uses of uninitialised values, and leaks,
# definite and indirect), each exiting with status 99 on any error, which HIL 3 checks (every
# firmware must exit 0 after SIGTERM, the emulator 0 at the end of its trial). Why Valgrind and
# not LeakSanitizer: inside user-mode Linux a process has 512 GiB of address space, and both
# sanitizer runtimes map fixed ranges above it (ASan's shadow at 0x7fff8000 collides with the
# guest's mappings; the LSan/ASan allocator wants 0x600000000000), so they abort at start-up.
find_program(SWARMBOT_VALGRIND valgrind)
if(SWARMBOT_VALGRIND AND TARGET sbot_firmware AND TARGET sbot_board_emulator AND TARGET hill_crossing)
  set(memcheck_dir "${CMAKE_CURRENT_BINARY_DIR}/memcheck")
  set(memcheck "${SWARMBOT_VALGRIND} --quiet --error-exitcode=99 --leak-check=full --show-leak-kinds=definite,indirect --errors-for-leak-kinds=definite,indirect")
  foreach(program IN ITEMS sbot_firmware sbot_board_emulator)
    file(GENERATE OUTPUT "${memcheck_dir}/${program}"
         CONTENT "#!/bin/sh\n# ${program} under Valgrind memcheck (tests/hil/CMakeLists.txt).\nexec ${memcheck} $<TARGET_FILE:${program}> \"$@\"\n"
         FILE_PERMISSIONS OWNER_READ OWNER_WRITE OWNER_EXECUTE GROUP_READ GROUP_EXECUTE WORLD_READ WORLD_EXECUTE)
  endforeach()
  add_test(NAME hil_memcheck
           COMMAND ${SWARMBOT_UML_RUN} --vcan 3 --timeout 500 --mem 1536M --
                   env SWARMBOT_FIRMWARE=${memcheck_dir}/sbot_firmware SWARMBOT_EMULATOR=${memcheck_dir}/sbot_board_emulator
                       SWARMBOT_HILL_CROSSING=$<TARGET_FILE:hill_crossing>
                       SWARMBOT_HIL3_STRATEGIES=coordination SWARMBOT_HIL3_SLOPE=30 SWARMBOT_HIL3_TIME_LIMIT=300
                       SWARMBOT_HIL3_MAX_TICKS=450 SWARMBOT_HIL3_AUTHENTICATE=coordination
                   $<TARGET_FILE:hil_emulator> "HIL 3*")
  set_tests_properties(hil_memcheck PROPERTIES LABELS hil SKIP_RETURN_CODE 77 TIMEOUT 540 RESOURCE_LOCK swarmbot_vcan PROCESSORS 2)
endif()

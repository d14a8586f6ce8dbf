# SPDX-License-Identifier: MIT
# Sanitizer run (label `integration`): the unit and integration tests rebuilt with the `asan`
# preset's flags in a sub-build of this build tree and run there (run_asan.sh). Skipped when the
# compiler is not GCC or Clang (the flags are theirs). The sub-build takes both cores.
if(NOT CMAKE_CXX_COMPILER_ID MATCHES "GNU|Clang")
  return()
endif()
add_test(NAME sanitizers.asan
  COMMAND sh "${CMAKE_CURRENT_SOURCE_DIR}/run_asan.sh" "${PROJECT_SOURCE_DIR}"
          "${CMAKE_CURRENT_BINARY_DIR}/asan" "${CMAKE_COMMAND}" "${CMAKE_CTEST_COMMAND}")
set_tests_properties(sanitizers.asan PROPERTIES LABELS integration PROCESSORS 2 TIMEOUT 1500)

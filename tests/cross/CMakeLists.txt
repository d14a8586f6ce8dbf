# SPDX-License-Identifier: MIT
# Cross builds (label `cross`), each a sub-build inside this build tree:
#  - cross.unit_armv5te: the unit tests built for the s-bot's ARMv5TE Linux, run under qemu;
#  - cross.firmware_cortex_m4: the bare-metal Cortex-M4 program, one image per strategy,
#    built, sized and checked for heap, exception and RTTI symbols.
# Both are skipped (exit 77) when their toolchain is not installed. Each builds with -j2, so
# CTest gives it both cores (PROCESSORS 2).
set(cross_dir "${CMAKE_CURRENT_BINARY_DIR}")

add_test(NAME cross.unit_armv5te
  COMMAND sh "${CMAKE_CURRENT_SOURCE_DIR}/run_cross_unit.sh" "${PROJECT_SOURCE_DIR}"
          "${cross_dir}/unit-armv5te" "${CMAKE_COMMAND}" "${CMAKE_CTEST_COMMAND}")
set_tests_properties(cross.unit_armv5te PROPERTIES
  LABELS cross SKIP_RETURN_CODE 77 PROCESSORS 2 TIMEOUT 600)

add_test(NAME cross.firmware_cortex_m4
  COMMAND sh "${CMAKE_CURRENT_SOURCE_DIR}/run_firmware_m4.sh" "${PROJECT_SOURCE_DIR}"
          "${cross_dir}/firmware-cortex-m4" "${CMAKE_COMMAND}")
set_tests_properties(cross.firmware_cortex_m4 PROPERTIES
  LABELS cross SKIP_RETURN_CODE 77 PROCESSORS 2 TIMEOUT 600)

# On demand (label armel_tree, excluded from the default and debug test presets): the whole tree
# built with the `armel` configure preset. Run it with `ctest --test-dir build -L armel_tree`.
add_test(NAME armel_tree.build
  COMMAND sh "${CMAKE_CURRENT_SOURCE_DIR}/run_armel_tree.sh" "${PROJECT_SOURCE_DIR}"
          "${cross_dir}/armel-tree" "${CMAKE_COMMAND}")
set_tests_properties(armel_tree.build PROPERTIES
  LABELS armel_tree SKIP_RETURN_CODE 77 PROCESSORS 2 TIMEOUT 7200)

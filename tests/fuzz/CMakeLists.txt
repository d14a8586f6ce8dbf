# SPDX-License-Identifier: MIT
# libFuzzer targets (label fuzz). libFuzzer needs clang (Debian clang-14 + libclang-rt-14-dev),
# whatever compiler builds the rest, so each target is built by a custom command; a short fixed
# run (10 s, seed 1) of each is its CTest test, after the target has executed every committed
# regression input (regressions/<target>/) once.
find_program(SWARMBOT_FUZZ_CXX NAMES clang++-14 clang++ DOC "clang++ with libFuzzer (-fsanitize=fuzzer)")

get_target_property(swarmbot_fuzz_eigen_inc Eigen3::Eigen INTERFACE_INCLUDE_DIRECTORIES)

# swarmbot_fuzz_target(<name> SOURCES <src>... [INCLUDES <dir>...] [DEPENDS_GLOB <glob>...]
#                      MAX_LEN <bytes> [DICT <file>])
# Builds tests/bin/fuzz_<name> from SOURCES (the fuzzer and any program .cpp files it needs) with
# ASan + UBSan, and registers the CTest test fuzz_<name>: the regression inputs of
# regressions/<name>/ once, then 10 s from a build-tree copy of corpus/<name>/ (libFuzzer writes
# new inputs into its first corpus directory; the source tree is never touched).
function(swarmbot_fuzz_target name)
  cmake_parse_arguments(PARSE_ARGV 1 arg "" "MAX_LEN;DICT" "SOURCES;INCLUDES;DEPENDS_GLOB")
  set(target fuzz_${name})
  if(NOT SWARMBOT_FUZZ_CXX)
    add_test(NAME ${target} COMMAND ${CMAKE_COMMAND} -E echo
      "SKIP: clang++-14 with libFuzzer not found (apt-get install clang-14 libclang-rt-14-dev)")
    set_tests_properties(${target} PROPERTIES LABELS fuzz SKIP_REGULAR_EXPRESSION "SKIP:")
    return()
  endif()
  set(bin "${PROJECT_BINARY_DIR}/tests/bin/${target}")
  set(flags)
  foreach(dir IN LISTS arg_INCLUDES)
    list(APPEND flags -I${dir})
  endforeach()
  foreach(dir IN LISTS swarmbot_fuzz_eigen_inc)
    list(APPEND flags -isystem ${dir})
  endforeach()
  set(deps ${arg_SOURCES} ${PROJECT_SOURCE_DIR}/include/swarmbot/hal.hpp)
  foreach(glob IN LISTS arg_DEPENDS_GLOB)
    file(GLOB_RECURSE found CONFIGURE_DEPENDS "${glob}")
    list(APPEND deps ${found})
  endforeach()
  add_custom_command(OUTPUT ${bin}
    COMMAND ${SWARMBOT_FUZZ_CXX} -std=c++20 -O1 -g -fno-omit-frame-pointer
            -fsanitize=fuzzer,address,undefined -fno-sanitize-recover=undefined
            -Wall -Wextra -Wpedantic -Wshadow -Werror
            ${flags} ${arg_SOURCES} -o ${bin}
    DEPENDS ${deps}
    COMMENT "Building libFuzzer target ${target} with ${SWARMBOT_FUZZ_CXX}"
    VERBATIM)
  add_custom_target(${target} ALL DEPENDS ${bin})

  set(src "${CMAKE_CURRENT_SOURCE_DIR}")
  set(work "${PROJECT_BINARY_DIR}/tests/fuzz/${name}")
  set(options "-max_len=${arg_MAX_LEN}")
  if(arg_DICT)
    string(APPEND options " -dict='${src}/${arg_DICT}'")
  endif()
  # Regressions first (libFuzzer given files runs each once and fails on the first crash), then
  # the fixed run; artifacts of a new crash land in the build tree.
  add_test(NAME ${target}
    COMMAND sh -c "rm -rf '${work}' && mkdir -p '${work}/corpus' && cp '${src}/corpus/${name}'/* '${work}/corpus/' && ( test ! -d '${src}/regressions/${name}' || '${bin}' '${src}/regressions/${name}'/* ) && exec '${bin}' -max_total_time=10 -seed=1 ${options} -artifact_prefix='${work}/' '${work}/corpus'")
  set_tests_properties(${target} PROPERTIES LABELS fuzz TIMEOUT 120)
endfunction()

set(hc_dir "${PROJECT_SOURCE_DIR}/examples/hill_crossing")
set(core_includes "${PROJECT_SOURCE_DIR}/include" "${SWARMBOT_GENERATED_INCLUDE_DIR}")

# The CAN frame decoder and snapshot assembler.
if(TARGET swarmbot::hal_socketcan)
  swarmbot_fuzz_target(can SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/fuzz_can.cpp MAX_LEN 8192
    INCLUDES ${core_includes} ${PROJECT_SOURCE_DIR}/hal/socketcan/include
    DEPENDS_GLOB "${PROJECT_SOURCE_DIR}/hal/socketcan/include/*.hpp")
endif()

if(TARGET swarmbot_hal_mock)
  set(mock_includes ${core_includes} ${PROJECT_SOURCE_DIR}/hal/mock/include)
  set(mock_globs "${PROJECT_SOURCE_DIR}/hal/mock/include/*.hpp" "${PROJECT_SOURCE_DIR}/include/*.hpp")
  # The world-parameter validation, and the worlds it accepts.
  swarmbot_fuzz_target(world SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/fuzz_world.cpp MAX_LEN 1024
    INCLUDES ${mock_includes} DEPENDS_GLOB ${mock_globs})

  if(TARGET hill_crossing_lib)
    set(common_dir "${PROJECT_SOURCE_DIR}/examples/common")
    set(hc_includes ${mock_includes} ${PROJECT_SOURCE_DIR}/experiment/include ${hc_dir} ${common_dir})
    set(hc_globs ${mock_globs} "${PROJECT_SOURCE_DIR}/experiment/include/*.hpp" "${hc_dir}/*.hpp" "${common_dir}/*.hpp")
    # Every program's command line (hill_crossing's, and the others' after an "@program" word).
    set(ex_dir "${PROJECT_SOURCE_DIR}/examples")
    set(cli_includes ${hc_includes} ${ex_dir} ${PROJECT_SOURCE_DIR} ${PROJECT_SOURCE_DIR}/hal/socketcan/include)
    swarmbot_fuzz_target(cli SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/fuzz_cli.cpp ${hc_dir}/cli.cpp
      ${ex_dir}/fault_sweep/cli.cpp ${ex_dir}/fault_sweep/cells.cpp ${ex_dir}/evolve_self_assembly/cli.cpp
      ${ex_dir}/sbot_firmware/options.cpp ${ex_dir}/sbot_board_emulator/options.cpp ${ex_dir}/sbot_monitor/options.cpp
      ${ex_dir}/bench_controller/options.cpp ${PROJECT_SOURCE_DIR}/tests/mock/bench_mock_options.cpp
      ${PROJECT_SOURCE_DIR}/tests/experiment/bench_model_parameter_options.cpp
      ${PROJECT_SOURCE_DIR}/tests/socketcan/bench_can_options.cpp ${PROJECT_SOURCE_DIR}/tests/bench/bench_hsm_options.cpp
      ${common_dir}/comma_list.cpp ${common_dir}/flag_table.cpp ${common_dir}/output_target.cpp ${common_dir}/printable.cpp
      ${common_dir}/temporary_file.cpp
      MAX_LEN 512
      DICT cli.dict INCLUDES ${cli_includes} DEPENDS_GLOB ${hc_globs} "${ex_dir}/*.hpp" "${ex_dir}/*.cpp"
      "${PROJECT_SOURCE_DIR}/tests/mock/bench_mock_options.*" "${PROJECT_SOURCE_DIR}/tests/experiment/bench_model_parameter_options.*"
      "${PROJECT_SOURCE_DIR}/tests/socketcan/bench_can_options.*" "${PROJECT_SOURCE_DIR}/tests/bench/bench_hsm_options.*")
    # The merge of hill_crossing --json documents, streamed as merge reads files. Inputs of 8 KB
    # stand for up to 768 KB through fuzz_json's repetition byte (deep nesting, long pieces).
    swarmbot_fuzz_target(json SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/fuzz_json.cpp ${hc_dir}/json_io.cpp
      ${hc_dir}/json_scanner.cpp ${hc_dir}/merge.cpp ${hc_dir}/summary_tally.cpp ${hc_dir}/trial_checks.cpp
      ${common_dir}/printable.cpp MAX_LEN 8192
      DICT json.dict INCLUDES ${hc_includes} DEPENDS_GLOB ${hc_globs})
  endif()
endif()

# libFuzzer target for the CAN decoder and snapshot assembler (label fuzz). libFuzzer needs
# clang (Debian clang-14 + libclang-rt-14-dev), whatever compiler builds the rest, so the
# target is built by a custom command; a short fixed run (10 s, seed 1) is the CTest test.
if(NOT TARGET swarmbot::hal_socketcan)
  return()
endif()
find_program(SWARMBOT_FUZZ_CXX NAMES clang++-14 clang++ DOC "clang++ with libFuzzer (-fsanitize=fuzzer)")
set(fuzz_bin "${PROJECT_BINARY_DIR}/tests/bin/fuzz_can")
set(fuzz_src "${CMAKE_CURRENT_SOURCE_DIR}/fuzz_can.cpp")
if(NOT SWARMBOT_FUZZ_CXX)
  add_test(NAME fuzz_can COMMAND ${CMAKE_COMMAND} -E echo "SKIP: clang++-14 with libFuzzer not found (apt-get install clang-14 libclang-rt-14-dev)")
  set_tests_properties(fuzz_can PROPERTIES LABELS fuzz SKIP_REGULAR_EXPRESSION "SKIP:")
  return()
endif()

get_target_property(eigen_inc Eigen3::Eigen INTERFACE_INCLUDE_DIRECTORIES)
set(fuzz_includes -I${PROJECT_SOURCE_DIR}/include -I${PROJECT_SOURCE_DIR}/hal/socketcan/include)
foreach(dir IN LISTS eigen_inc)
  list(APPEND fuzz_includes -isystem ${dir})
endforeach()
file(GLOB_RECURSE fuzz_deps CONFIGURE_DEPENDS "${PROJECT_SOURCE_DIR}/hal/socketcan/include/*.hpp")
add_custom_command(OUTPUT ${fuzz_bin}
  COMMAND ${SWARMBOT_FUZZ_CXX} -std=c++20 -O1 -g -fno-omit-frame-pointer
          -fsanitize=fuzzer,address,undefined -fno-sanitize-recover=undefined
          -Wall -Wextra -Wpedantic -Wshadow -Werror
          ${fuzz_includes} ${fuzz_src} -o ${fuzz_bin}
  DEPENDS ${fuzz_src} ${fuzz_deps} ${PROJECT_SOURCE_DIR}/include/swarmbot/hal.hpp
  COMMENT "Building libFuzzer target fuzz_can with ${SWARMBOT_FUZZ_CXX}"
  VERBATIM)
add_custom_target(fuzz_can ALL DEPENDS ${fuzz_bin})

# The first corpus directory is written by libFuzzer: a copy in the build tree, seeded from the
# committed corpus, so the run never touches the source tree.
set(work_corpus "${PROJECT_BINARY_DIR}/tests/fuzz/corpus")
add_test(NAME fuzz_can
  COMMAND sh -c "rm -rf '${work_corpus}' && mkdir -p '${work_corpus}' && cp '${CMAKE_CURRENT_SOURCE_DIR}'/corpus/* '${work_corpus}/' && exec '${fuzz_bin}' -max_total_time=10 -seed=1 -max_len=1200 -artifact_prefix='${PROJECT_BINARY_DIR}/tests/fuzz/' '${work_corpus}'")
set_tests_properties(fuzz_can PROPERTIES LABELS fuzz TIMEOUT 120)

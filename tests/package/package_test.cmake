# SPDX-License-Identifier: MIT
# Driver of the package tests (cmake -P). Steps, chosen with -DSTEP=...:
#   install          cmake --install the current build into a fresh prefix PREFIX, and check
#                    what it holds (headers, version.hpp, package files, .pc, DBC, toolchain
#                    files, the PROGRAMS given)
#   find_package     configure, build and run the find_package consumer against PREFIX with the
#                    COMPONENTS given (optionally with TOOLCHAIN, an installed toolchain file, and
#                    no CMAKE_PREFIX_PATH: the toolchain file must find the package itself)
#   add_subdirectory configure, build and run the add_subdirectory consumer on SOURCE_DIR
#   core_only        configure SOURCE_DIR with only the core (no backends, tests or examples)
#                    and install it into WORK/prefix; no Catch2, CLI11 or JSON library needed
#   components       find_package with unknown and missing components must fail cleanly, with
#                    the config's message, and optional ones must not (PREFIX and WORK/../core_only)
#   cortex_m4_preset configure the `cortex-m4` preset (bare metal, core only) and install it
# Common inputs: WORK (scratch dir), CXX (compiler of the host build), BUILD_TYPE (of the
# build being installed). Consumers build without optimisation: they are about compiling and
# linking against the package, and this keeps them fast.
cmake_minimum_required(VERSION 3.25)
# List inputs (PROGRAMS, COMPONENTS) come comma-separated.
string(REPLACE "," ";" PROGRAMS "${PROGRAMS}")
if(NOT BUILD_TYPE)
  set(BUILD_TYPE Release)
endif()

function(run)
  execute_process(COMMAND ${ARGN} RESULT_VARIABLE rc)
  if(NOT rc EQUAL 0)
    string(REPLACE ";" " " cmd "${ARGN}")
    message(FATAL_ERROR "failed (${rc}): ${cmd}")
  endif()
endfunction()

function(configure_build_run source build)
  file(REMOVE_RECURSE "${build}")
  run(${CMAKE_COMMAND} -S "${source}" -B "${build}" -DCMAKE_BUILD_TYPE= ${ARGN})
  run(${CMAKE_COMMAND} --build "${build}" --target consumer -j2)
  # The consumer registers itself as its only CTest, so a cross-built one runs through the
  # toolchain's emulator.
  run(${CMAKE_CTEST_COMMAND} --test-dir "${build}" --output-on-failure --no-tests=error)
endfunction()

# configure_expect(<source> <build> <0|1: should fail> <regex the output must match> <args>...)
function(configure_expect source build should_fail regex)
  file(REMOVE_RECURSE "${build}")
  execute_process(COMMAND ${CMAKE_COMMAND} -S "${source}" -B "${build}" ${ARGN}
                  RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
  set(all "${out}${err}")
  string(REPLACE ";" " " shown "${ARGN}")
  if((should_fail AND rc EQUAL 0) OR (NOT should_fail AND NOT rc EQUAL 0))
    message(FATAL_ERROR "configure with ${shown}: exit ${rc}, expected it to ${should_fail} (1 = fail)\n${all}")
  endif()
  # CMake wraps long messages: match the output as it is or with its white space folded.
  string(REGEX REPLACE "[ \n]+" " " folded "${all}")
  if(NOT all MATCHES "${regex}" AND NOT folded MATCHES "${regex}")
    message(FATAL_ERROR "configure with ${shown}: output does not match '${regex}'\n${all}")
  endif()
  message(STATUS "ok (exit ${rc}, '${regex}'): ${shown}")
endfunction()

function(require_files root)
  foreach(f IN LISTS ARGN)
    if(NOT EXISTS "${root}/${f}")
      message(FATAL_ERROR "not installed: ${root}/${f}")
    endif()
  endforeach()
endfunction()

if(STEP STREQUAL "install")
  file(REMOVE_RECURSE "${PREFIX}")
  run(${CMAKE_COMMAND} --install "${BUILD_DIR}" --prefix "${PREFIX}" --config ${BUILD_TYPE})
  require_files("${PREFIX}" include/swarmbot/hal.hpp include/swarmbot/version.hpp
    include/swarmbot/experiment/experiment.hpp
    share/swarmbot/cmake/swarmbotConfig.cmake share/swarmbot/cmake/swarmbotConfigVersion.cmake
    share/pkgconfig/swarmbot.pc share/swarmbot/sbot.dbc
    share/swarmbot/toolchains/arm-linux-gnueabi.cmake share/swarmbot/toolchains/arm-none-eabi.cmake
    share/swarmbot/toolchains/installed-prefix.cmake share/swarmbot/toolchains/host-packages/host-packages.cmake)
  foreach(program IN LISTS PROGRAMS)
    if(NOT EXISTS "${PREFIX}/bin/${program}")
      message(FATAL_ERROR "program not installed: bin/${program}")
    endif()
    run("${PREFIX}/bin/${program}" --help)
  endforeach()
  file(READ "${PREFIX}/include/swarmbot/version.hpp" version_header)
  if(NOT version_header MATCHES "#define SWARMBOT_VERSION_STRING \"${VERSION}\"")
    message(FATAL_ERROR "installed version.hpp does not say ${VERSION}")
  endif()
  file(READ "${PREFIX}/share/pkgconfig/swarmbot.pc" pc)
  if(pc MATCHES "-std=")
    message(FATAL_ERROR "swarmbot.pc sets a language standard:\n${pc}")
  endif()
  if(NOT pc MATCHES "\nVersion: ${VERSION}\n" OR NOT pc MATCHES "\ndbc_file=")
    message(FATAL_ERROR "swarmbot.pc lacks Version ${VERSION} or dbc_file:\n${pc}")
  endif()

elseif(STEP STREQUAL "find_package")
  set(args -DSWARMBOT_EXPECTED_PREFIX=${PREFIX} -DSWARMBOT_COMPONENTS=${COMPONENTS})
  if(TOOLCHAIN)
    list(APPEND args -DCMAKE_TOOLCHAIN_FILE=${TOOLCHAIN} -DEXPECTED_POINTER_SIZE=4)
  else()
    list(APPEND args -DCMAKE_PREFIX_PATH=${PREFIX} -DCMAKE_CXX_COMPILER=${CXX})
  endif()
  configure_build_run("${SOURCE_DIR}/tests/package/find_package" "${WORK}" ${args})

elseif(STEP STREQUAL "add_subdirectory")
  configure_build_run("${SOURCE_DIR}/tests/package/add_subdirectory" "${WORK}"
    -DCMAKE_CXX_COMPILER=${CXX} -DSWARMBOT_SOURCE_DIR=${SOURCE_DIR})

elseif(STEP STREQUAL "core_only")
  set(core_prefix "${WORK}/prefix")
  file(REMOVE_RECURSE "${core_prefix}")
  # No Catch2, CLI11 or nlohmann_json on the search path: only Eigen is needed.
  run(${CMAKE_COMMAND} -S "${SOURCE_DIR}" -B "${WORK}/build" -DCMAKE_CXX_COMPILER=${CXX}
      -DSWARMBOT_BUILD_TESTS=OFF -DSWARMBOT_BUILD_EXAMPLES=OFF -DSWARMBOT_BUILD_MOCK=OFF
      -DSWARMBOT_BUILD_SOCKETCAN=OFF -DSWARMBOT_INSTALL=ON -DCMAKE_DISABLE_FIND_PACKAGE_Catch2=ON
      -DCMAKE_DISABLE_FIND_PACKAGE_CLI11=ON -DCMAKE_DISABLE_FIND_PACKAGE_nlohmann_json=ON)
  run(${CMAKE_COMMAND} --install "${WORK}/build" --prefix "${core_prefix}")
  require_files("${core_prefix}" include/swarmbot/swarmbot.hpp include/swarmbot/version.hpp
    share/swarmbot/cmake/swarmbotConfig.cmake share/pkgconfig/swarmbot.pc)
  foreach(absent IN ITEMS bin include/swarmbot/hal share/swarmbot/sbot.dbc include/swarmbot/experiment)
    if(EXISTS "${core_prefix}/${absent}")
      message(FATAL_ERROR "core-only install holds ${absent}")
    endif()
  endforeach()

elseif(STEP STREQUAL "components")
  set(project "${SOURCE_DIR}/tests/package/components")
  set(core_prefix "${WORK}/../core_only/prefix")
  set(common -DCMAKE_CXX_COMPILER=${CXX})
  configure_expect("${project}" "${WORK}/all" 0
    "swarmbot components: core=TRUE hal_mock=TRUE hal_socketcan=TRUE experiment=TRUE.*SWARMBOT_DBC_FILE=[^\n]*/share/swarmbot/sbot.dbc"
    ${common} -DCMAKE_PREFIX_PATH=${PREFIX} -DREQUIRED_COMPONENTS=core,hal_mock,hal_socketcan,experiment)
  configure_expect("${project}" "${WORK}/unknown" 1
    "unknown swarmbot component\\(s\\): hal_canopen \\(known: core, hal_mock, hal_socketcan, experiment\\)"
    ${common} -DCMAKE_PREFIX_PATH=${PREFIX} -DREQUIRED_COMPONENTS=core,hal_canopen)
  configure_expect("${project}" "${WORK}/unknown_optional" 0 "swarmbot components: core=TRUE hal_canopen=FALSE"
    ${common} -DCMAKE_PREFIX_PATH=${PREFIX} -DREQUIRED_COMPONENTS=core -DOPTIONAL_COMPONENTS=hal_canopen)
  configure_expect("${project}" "${WORK}/missing" 1
    "swarmbot component hal_socketcan is not in this installation"
    ${common} -DCMAKE_PREFIX_PATH=${core_prefix} -DREQUIRED_COMPONENTS=core,hal_socketcan)
  configure_expect("${project}" "${WORK}/missing_optional" 0 "swarmbot components: core=TRUE hal_socketcan=FALSE.*SWARMBOT_DBC_FILE=\n"
    ${common} -DCMAKE_PREFIX_PATH=${core_prefix} -DREQUIRED_COMPONENTS=core -DOPTIONAL_COMPONENTS=hal_socketcan)

elseif(STEP STREQUAL "cortex_m4_preset")
  set(m4_prefix "${WORK}/prefix")
  file(REMOVE_RECURSE "${WORK}")
  execute_process(COMMAND ${CMAKE_COMMAND} --preset cortex-m4 -B "${WORK}/build"
                  WORKING_DIRECTORY "${SOURCE_DIR}" RESULT_VARIABLE rc)
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "cmake --preset cortex-m4 failed (${rc})")
  endif()
  file(GLOB compiler_files "${WORK}/build/CMakeFiles/*/CMakeCXXCompiler.cmake")
  file(STRINGS "${compiler_files}" compiler REGEX "^set\\(CMAKE_CXX_COMPILER ")
  if(NOT compiler MATCHES "arm-none-eabi-g\\+\\+")
    message(FATAL_ERROR "the cortex-m4 preset did not select arm-none-eabi-g++: ${compiler}")
  endif()
  run(${CMAKE_COMMAND} --install "${WORK}/build" --prefix "${m4_prefix}")
  require_files("${m4_prefix}" include/swarmbot/controller.hpp include/swarmbot/version.hpp
    share/swarmbot/cmake/swarmbotConfig.cmake share/swarmbot/toolchains/arm-none-eabi.cmake)

else()
  message(FATAL_ERROR "unknown STEP '${STEP}'")
endif()

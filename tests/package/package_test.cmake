# Driver of the package tests (cmake -P). Steps, chosen with -DSTEP=...:
#   install          cmake --install the current build into a fresh prefix PREFIX
#   find_package     configure, build and run the find_package consumer against PREFIX
#                    (optionally with TOOLCHAIN, running the consumer through its emulator)
#   add_subdirectory configure, build and run the add_subdirectory consumer on SOURCE_DIR
#   pkg_config       compile and run a consumer with `pkg-config --cflags swarmbot` from PREFIX
# Common inputs: WORK (scratch dir), CXX (compiler of the host build), BUILD_TYPE (of the
# build being installed). Consumers build without optimisation: they are about compiling and
# linking against the package, and this keeps them fast.
cmake_minimum_required(VERSION 3.25)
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

if(STEP STREQUAL "install")
  file(REMOVE_RECURSE "${PREFIX}")
  run(${CMAKE_COMMAND} --install "${BUILD_DIR}" --prefix "${PREFIX}" --config ${BUILD_TYPE})
  foreach(f IN ITEMS include/swarmbot/hal.hpp share/swarmbot/cmake/swarmbotConfig.cmake
                     share/swarmbot/cmake/swarmbotConfigVersion.cmake share/pkgconfig/swarmbot.pc)
    if(NOT EXISTS "${PREFIX}/${f}")
      message(FATAL_ERROR "not installed: ${f}")
    endif()
  endforeach()

elseif(STEP STREQUAL "find_package")
  set(args -DCMAKE_PREFIX_PATH=${PREFIX} -DSWARMBOT_EXPECTED_PREFIX=${PREFIX})
  if(TOOLCHAIN)
    list(APPEND args -DCMAKE_TOOLCHAIN_FILE=${TOOLCHAIN} -DEXPECTED_POINTER_SIZE=4)
  else()
    list(APPEND args -DCMAKE_CXX_COMPILER=${CXX})
  endif()
  configure_build_run("${SOURCE_DIR}/tests/package/find_package" "${WORK}" ${args})

elseif(STEP STREQUAL "add_subdirectory")
  configure_build_run("${SOURCE_DIR}/tests/package/add_subdirectory" "${WORK}"
    -DCMAKE_CXX_COMPILER=${CXX} -DSWARMBOT_SOURCE_DIR=${SOURCE_DIR})

elseif(STEP STREQUAL "pkg_config")
  find_program(PKG_CONFIG pkg-config REQUIRED)
  set(ENV{PKG_CONFIG_PATH} "${PREFIX}/share/pkgconfig")
  # swarmbot.pc records the configure-time CMAKE_INSTALL_PREFIX, not the one given to
  # `cmake --install --prefix`: relocate it with --define-prefix (prefix = the .pc file's
  # location minus share/pkgconfig), which pkgconf applies to each .pc file on its own.
  execute_process(COMMAND ${PKG_CONFIG} --define-prefix --cflags swarmbot
                  OUTPUT_VARIABLE cflags RESULT_VARIABLE rc OUTPUT_STRIP_TRAILING_WHITESPACE)
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "pkg-config --cflags swarmbot failed (${rc})")
  endif()
  message(STATUS "pkg-config --cflags swarmbot: ${cflags}")
  if(NOT cflags MATCHES "-I${PREFIX}/include" OR NOT cflags MATCHES "eigen3")
    message(FATAL_ERROR "unexpected cflags (want -I${PREFIX}/include and Eigen's): ${cflags}")
  endif()
  separate_arguments(cflags UNIX_COMMAND "${cflags}")
  file(REMOVE_RECURSE "${WORK}")
  file(MAKE_DIRECTORY "${WORK}")
  run(${CXX} ${cflags} -fno-exceptions -fno-rtti -Wall -Wextra -Werror
      "${SOURCE_DIR}/tests/package/consumer_main.cpp" -o "${WORK}/consumer")
  run("${WORK}/consumer")

else()
  message(FATAL_ERROR "unknown STEP '${STEP}'")
endif()

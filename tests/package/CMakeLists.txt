# SPDX-License-Identifier: MIT
# Package tests (label `package`): swarmbot as its users get it.
#   package.install            cmake --install of this build into a fresh prefix (fixture), and
#                              what it holds: headers, version.hpp, .pc without -std, DBC,
#                              toolchain files, the programs (each runs --help)
#   package.find_package       consumer with find_package(swarmbot CONFIG REQUIRED COMPONENTS
#                              core hal_mock hal_socketcan experiment) on that prefix
#   package.find_package_32bit the same consumer cross-built for 32-bit ARM with the INSTALLED
#                              toolchain file and no CMAKE_PREFIX_PATH (it finds the package and
#                              Eigen itself); the version file accepts a 32-bit consumer
#   package.core_only          the core alone configured (no Catch2, CLI11, JSON library) and
#                              installed (fixture)
#   package.components         unknown and missing components fail cleanly; optional ones do not
#   package.cortex_m4_preset   the `cortex-m4` configure preset selects arm-none-eabi and installs
#   package.docs_consumer      a fresh project made from docs/embedding.md alone (and the
#                              README's example): find_package, pkg-config, armel, Cortex-M4
#   package.add_subdirectory   consumer that adds the source tree
# Consumers compile with -fno-exceptions -fno-rtti -Werror, as firmware does.
set(work "${CMAKE_CURRENT_BINARY_DIR}")
set(prefix "${work}/prefix")
set(driver ${CMAKE_COMMAND} -DSOURCE_DIR=${PROJECT_SOURCE_DIR} -DBUILD_DIR=${PROJECT_BINARY_DIR}
           -DPREFIX=${prefix} -DCXX=${CMAKE_CXX_COMPILER} -DBUILD_TYPE=${CMAKE_BUILD_TYPE}
           -DVERSION=${PROJECT_VERSION})
set(script "${CMAKE_CURRENT_SOURCE_DIR}/package_test.cmake")
set(package_tests package.add_subdirectory)
set(skip_cross sh -c "echo 'SKIPPED: arm-linux-gnueabi-g++ or qemu-arm-static not found'; exit 77")

find_program(SWARMBOT_ARM_LINUX_CXX arm-linux-gnueabi-g++)
find_program(SWARMBOT_QEMU_ARM qemu-arm-static)
find_program(SWARMBOT_ARM_NONE_EABI_CXX arm-none-eabi-g++)

if(SWARMBOT_INSTALL)
  # Programs that this build makes, hence installs.
  set(programs "")
  foreach(program IN ITEMS hill_crossing fault_sweep evolve_self_assembly sbot_firmware sbot_monitor sbot_board_emulator bench_controller)
    if(TARGET ${program})
      list(APPEND programs ${program})
    endif()
  endforeach()
  # Lists go to the driver comma-separated (a ";" would split the argument).
  string(REPLACE ";" "," programs "${programs}")
  add_test(NAME package.install COMMAND ${driver} -DSTEP=install -DPROGRAMS=${programs} -P ${script})
  set_tests_properties(package.install PROPERTIES FIXTURES_SETUP swarmbot_prefix)

  set(components core)
  foreach(component IN ITEMS hal_mock hal_socketcan experiment)
    if(TARGET swarmbot_${component})
      list(APPEND components ${component})
    endif()
  endforeach()
  string(REPLACE ";" "," components "${components}")
  add_test(NAME package.find_package
           COMMAND ${driver} -DSTEP=find_package -DWORK=${work}/find_package -DCOMPONENTS=${components} -P ${script})

  if(SWARMBOT_ARM_LINUX_CXX AND SWARMBOT_QEMU_ARM)
    add_test(NAME package.find_package_32bit
             COMMAND ${driver} -DSTEP=find_package -DWORK=${work}/find_package_32bit -DCOMPONENTS=${components}
                     -DTOOLCHAIN=${prefix}/share/swarmbot/toolchains/arm-linux-gnueabi.cmake -P ${script})
  else()
    add_test(NAME package.find_package_32bit COMMAND ${skip_cross})
  endif()

  add_test(NAME package.core_only COMMAND ${driver} -DSTEP=core_only -DWORK=${work}/core_only -P ${script})
  set_tests_properties(package.core_only PROPERTIES FIXTURES_SETUP swarmbot_core_prefix)
  add_test(NAME package.components COMMAND ${driver} -DSTEP=components -DWORK=${work}/components -P ${script})
  set_tests_properties(package.components PROPERTIES FIXTURES_REQUIRED "swarmbot_prefix;swarmbot_core_prefix")

  if(SWARMBOT_ARM_NONE_EABI_CXX)
    add_test(NAME package.cortex_m4_preset COMMAND ${driver} -DSTEP=cortex_m4_preset -DWORK=${work}/cortex_m4_preset -P ${script})
  else()
    add_test(NAME package.cortex_m4_preset COMMAND sh -c "echo 'SKIPPED: arm-none-eabi-g++ not found'; exit 77")
  endif()

  find_program(SWARMBOT_PKG_CONFIG pkg-config)
  if(SWARMBOT_ARM_LINUX_CXX AND SWARMBOT_QEMU_ARM AND SWARMBOT_ARM_NONE_EABI_CXX AND SWARMBOT_PKG_CONFIG
     AND TARGET swarmbot_hal_socketcan)
    add_test(NAME package.docs_consumer
             COMMAND /usr/bin/python3 "${PROJECT_SOURCE_DIR}/tests/docs/doc_blocks.py" "${work}/docs_consumer"
                     "consumer test" --fresh --replace /opt/swarmbot "${prefix}"
                     "${PROJECT_SOURCE_DIR}/docs/embedding.md" "${PROJECT_SOURCE_DIR}/README.md")
  else()
    add_test(NAME package.docs_consumer
             COMMAND sh -c "echo 'SKIPPED: needs the armel and arm-none-eabi compilers, qemu-arm-static, pkg-config, SocketCAN'; exit 77")
  endif()

  set_tests_properties(package.find_package package.find_package_32bit package.docs_consumer PROPERTIES
    FIXTURES_REQUIRED swarmbot_prefix)
  list(APPEND package_tests package.install package.find_package package.find_package_32bit package.core_only
       package.components package.cortex_m4_preset package.docs_consumer)
endif()

add_test(NAME package.add_subdirectory
         COMMAND ${driver} -DSTEP=add_subdirectory -DWORK=${work}/add_subdirectory -P ${script})

set_tests_properties(${package_tests} PROPERTIES LABELS package SKIP_RETURN_CODE 77 TIMEOUT 300)

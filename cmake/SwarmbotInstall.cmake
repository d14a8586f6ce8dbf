# SPDX-License-Identifier: MIT
# Install rules: headers (with the generated swarmbot/version.hpp), the exported targets
# (namespace swarmbot::, one per component), the package config with components and version
# file, a pkg-config file, the DBC, the cross toolchain files and the programs.
# Included only when SWARMBOT_INSTALL is on.
include(GNUInstallDirs)
include(CMakePackageConfigHelpers)

set(SWARMBOT_CMAKE_DIR "${CMAKE_INSTALL_DATADIR}/swarmbot/cmake")
set(SWARMBOT_TOOLCHAIN_INSTALL_DIR "${CMAKE_INSTALL_DATADIR}/swarmbot/toolchains")
set(SWARMBOT_DBC_INSTALL_FILE "${CMAKE_INSTALL_DATADIR}/swarmbot/sbot.dbc")

install(DIRECTORY include/ DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
install(FILES "${SWARMBOT_GENERATED_INCLUDE_DIR}/swarmbot/version.hpp"
        DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/swarmbot)
install(TARGETS swarmbot_core EXPORT swarmbotTargets)
foreach(backend IN ITEMS mock socketcan)
  if(TARGET swarmbot_hal_${backend})
    install(DIRECTORY hal/${backend}/include/ DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
    install(TARGETS swarmbot_hal_${backend} EXPORT swarmbotTargets)
  endif()
endforeach()
if(TARGET swarmbot_experiment)
  install(DIRECTORY experiment/include/ DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
  install(TARGETS swarmbot_experiment EXPORT swarmbotTargets)
endif()
if(TARGET swarmbot_hal_socketcan AND EXISTS "${CMAKE_CURRENT_SOURCE_DIR}/hal/socketcan/sbot.dbc")
  install(FILES hal/socketcan/sbot.dbc DESTINATION ${CMAKE_INSTALL_DATADIR}/swarmbot)
endif()
install(DIRECTORY cmake/toolchains/ DESTINATION ${SWARMBOT_TOOLCHAIN_INSTALL_DIR})

# The user-facing programs (those that are built: the examples may be off, or a backend).
foreach(program IN ITEMS hill_crossing fault_sweep evolve_self_assembly sbot_firmware sbot_monitor sbot_board_emulator
                         bench_controller)
  if(TARGET ${program})
    install(TARGETS ${program} RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
  endif()
endforeach()

install(EXPORT swarmbotTargets NAMESPACE swarmbot:: DESTINATION ${SWARMBOT_CMAKE_DIR})
configure_package_config_file(cmake/swarmbotConfig.cmake.in
  "${PROJECT_BINARY_DIR}/swarmbotConfig.cmake"
  INSTALL_DESTINATION ${SWARMBOT_CMAKE_DIR}
  PATH_VARS SWARMBOT_DBC_INSTALL_FILE SWARMBOT_TOOLCHAIN_INSTALL_DIR)
# Header-only and used by 32-bit firmware builds: the version check ignores pointer size.
write_basic_package_version_file("${PROJECT_BINARY_DIR}/swarmbotConfigVersion.cmake"
  VERSION ${PROJECT_VERSION} COMPATIBILITY SameMajorVersion ARCH_INDEPENDENT)
install(FILES "${PROJECT_BINARY_DIR}/swarmbotConfig.cmake" "${PROJECT_BINARY_DIR}/swarmbotConfigVersion.cmake"
  DESTINATION ${SWARMBOT_CMAKE_DIR})

configure_file(cmake/swarmbot.pc.in "${PROJECT_BINARY_DIR}/swarmbot.pc" @ONLY)
install(FILES "${PROJECT_BINARY_DIR}/swarmbot.pc" DESTINATION ${CMAKE_INSTALL_DATADIR}/pkgconfig)

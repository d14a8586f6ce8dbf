# Install rules: headers, exported targets (namespace swarmbot::), package config with version
# file, and a pkg-config file. Included only when SWARMBOT_INSTALL is on.
include(GNUInstallDirs)
include(CMakePackageConfigHelpers)

set(SWARMBOT_CMAKE_DIR "${CMAKE_INSTALL_DATADIR}/swarmbot/cmake")
install(DIRECTORY include/ DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
install(TARGETS swarmbot_core EXPORT swarmbotTargets)
foreach(backend IN ITEMS mock socketcan)
  if(TARGET swarmbot_hal_${backend})
    install(DIRECTORY hal/${backend}/include/ DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
    install(TARGETS swarmbot_hal_${backend} EXPORT swarmbotTargets)
  endif()
endforeach()
if(EXISTS "${CMAKE_CURRENT_SOURCE_DIR}/hal/socketcan/sbot.dbc")
  install(FILES hal/socketcan/sbot.dbc DESTINATION ${CMAKE_INSTALL_DATADIR}/swarmbot)
endif()

install(EXPORT swarmbotTargets NAMESPACE swarmbot:: DESTINATION ${SWARMBOT_CMAKE_DIR})
configure_package_config_file(cmake/swarmbotConfig.cmake.in
  "${PROJECT_BINARY_DIR}/swarmbotConfig.cmake"
  INSTALL_DESTINATION ${SWARMBOT_CMAKE_DIR})
# Header-only and used by 32-bit firmware builds: the version check ignores pointer size.
write_basic_package_version_file("${PROJECT_BINARY_DIR}/swarmbotConfigVersion.cmake"
  VERSION ${PROJECT_VERSION} COMPATIBILITY SameMajorVersion ARCH_INDEPENDENT)
install(FILES "${PROJECT_BINARY_DIR}/swarmbotConfig.cmake" "${PROJECT_BINARY_DIR}/swarmbotConfigVersion.cmake"
  DESTINATION ${SWARMBOT_CMAKE_DIR})

configure_file(cmake/swarmbot.pc.in "${PROJECT_BINARY_DIR}/swarmbot.pc" @ONLY)
install(FILES "${PROJECT_BINARY_DIR}/swarmbot.pc" DESTINATION ${CMAKE_INSTALL_DATADIR}/pkgconfig)

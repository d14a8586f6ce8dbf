# SPDX-License-Identifier: MIT
# swarmbot::hal_mock: the kinematic mock backend (header-only, like the core).
add_library(swarmbot_hal_mock INTERFACE)
add_library(swarmbot::hal_mock ALIAS swarmbot_hal_mock)
set_target_properties(swarmbot_hal_mock PROPERTIES EXPORT_NAME hal_mock)
target_include_directories(swarmbot_hal_mock INTERFACE
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_compile_features(swarmbot_hal_mock INTERFACE cxx_std_20)
target_link_libraries(swarmbot_hal_mock INTERFACE swarmbot::core Eigen3::Eigen)

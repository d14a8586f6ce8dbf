# SPDX-License-Identifier: MIT
# Included by the cross toolchain files. Installed, they live in <prefix>/share/swarmbot/toolchains/:
# a consumer's cross build that uses them then finds the swarmbot package of that prefix with
# no -Dswarmbot_DIR or CMAKE_PREFIX_PATH (Eigen comes from host-packages.cmake). In the source
# tree this finds no package and does nothing.
get_filename_component(SWARMBOT_TOOLCHAIN_PREFIX "${CMAKE_CURRENT_LIST_DIR}/../../.." ABSOLUTE)
if(EXISTS "${SWARMBOT_TOOLCHAIN_PREFIX}/share/swarmbot/cmake/swarmbotConfig.cmake"
   AND NOT SWARMBOT_TOOLCHAIN_PREFIX IN_LIST CMAKE_PREFIX_PATH)
  list(APPEND CMAKE_PREFIX_PATH "${SWARMBOT_TOOLCHAIN_PREFIX}")
endif()

# SPDX-License-Identifier: MIT
# Included by the cross toolchain files: lets find_package() use the host's header-only
# packages (Debian's libeigen3-dev and catch2) in a cross build.
#
# Eigen's imported target adds /usr/include/eigen3, which holds only Eigen: safe as is.
# Catch2's adds /usr/include itself, which would put the host's C library headers in front of
# the target's; Catch2_DIR therefore points at a thin wrapper that loads the host's Catch2
# package and moves /usr/include behind the cross compiler's own system directories.
if(NOT DEFINED Eigen3_DIR AND EXISTS /usr/share/eigen3/cmake/Eigen3Config.cmake)
  set(Eigen3_DIR /usr/share/eigen3/cmake CACHE PATH "Eigen3 package (host, header-only)")
endif()
if(NOT DEFINED Catch2_DIR AND EXISTS /usr/lib/cmake/Catch2/Catch2Config.cmake)
  set(Catch2_DIR ${CMAKE_CURRENT_LIST_DIR}/Catch2 CACHE PATH "Catch2 package (host, header-only, wrapped)")
endif()

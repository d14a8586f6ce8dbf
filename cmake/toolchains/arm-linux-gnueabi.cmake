# SPDX-License-Identifier: MIT
# Cross toolchain for the s-bot's main processor: XScale, ARMv5TE, Linux, soft float
# (Debian's armel ABI; compilers from g++-arm-linux-gnueabi).
#
#   cmake -S . -B build-arm -DCMAKE_TOOLCHAIN_FILE=cmake/toolchains/arm-linux-gnueabi.cmake
#
# Test programs run through qemu-arm-static (qemu-user-static), so `ctest` and Catch2's test
# discovery work in the cross build as on the host.
set(CMAKE_SYSTEM_NAME Linux)
set(CMAKE_SYSTEM_PROCESSOR arm)

set(SWARMBOT_CROSS_TRIPLE arm-linux-gnueabi)
set(CMAKE_C_COMPILER ${SWARMBOT_CROSS_TRIPLE}-gcc)
set(CMAKE_CXX_COMPILER ${SWARMBOT_CROSS_TRIPLE}-g++)
# -Wno-psabi: silences GCC's notes that the ARM argument-passing ABI changed in GCC 7.1 (all
# of a program is built by one compiler here).
set(CMAKE_C_FLAGS_INIT "-march=armv5te -Wno-psabi")
set(CMAKE_CXX_FLAGS_INIT "-march=armv5te -Wno-psabi")

set(SWARMBOT_CROSS_SYSROOT /usr/${SWARMBOT_CROSS_TRIPLE})
set(CMAKE_CROSSCOMPILING_EMULATOR qemu-arm-static -L ${SWARMBOT_CROSS_SYSROOT})

# Libraries and headers come from the target's sysroot only; programs (qemu, pkg-config...)
# from the host.
set(CMAKE_FIND_ROOT_PATH ${SWARMBOT_CROSS_SYSROOT})
set(CMAKE_FIND_ROOT_PATH_MODE_PROGRAM NEVER)
set(CMAKE_FIND_ROOT_PATH_MODE_LIBRARY ONLY)
set(CMAKE_FIND_ROOT_PATH_MODE_INCLUDE ONLY)
# Packages may also come from the host: swarmbot's dependencies (Eigen, Catch2) are header-only
# and Debian installs them for the host only. Host packages with compiled libraries are still
# refused, by their version files' pointer-size check (8 on the host, 4 here).
set(CMAKE_FIND_ROOT_PATH_MODE_PACKAGE BOTH)

include(${CMAKE_CURRENT_LIST_DIR}/host-packages/host-packages.cmake)
include(${CMAKE_CURRENT_LIST_DIR}/installed-prefix.cmake)

# SPDX-License-Identifier: MIT
# Bare-metal toolchain for a Cortex-M4F microcontroller (Debian gcc-arm-none-eabi and
# libstdc++-arm-none-eabi-newlib): Thumb-2, hardware single-precision FPU, newlib-nano, no OS.
#
#   cmake -S firmware/cortex_m4 -B build-m4 -DCMAKE_TOOLCHAIN_FILE=cmake/toolchains/arm-none-eabi.cmake
#
# Firmware is built without exceptions and RTTI, as swarmbot's per-tick code is written to be.
set(CMAKE_SYSTEM_NAME Generic)
set(CMAKE_SYSTEM_PROCESSOR arm)

set(SWARMBOT_CROSS_TRIPLE arm-none-eabi)
set(CMAKE_C_COMPILER ${SWARMBOT_CROSS_TRIPLE}-gcc)
set(CMAKE_CXX_COMPILER ${SWARMBOT_CROSS_TRIPLE}-g++)
set(CMAKE_ASM_COMPILER ${SWARMBOT_CROSS_TRIPLE}-gcc)
find_program(CMAKE_SIZE ${SWARMBOT_CROSS_TRIPLE}-size)
find_program(CMAKE_OBJCOPY ${SWARMBOT_CROSS_TRIPLE}-objcopy)

set(SWARMBOT_M4_ARCH_FLAGS "-mcpu=cortex-m4 -mthumb -mfloat-abi=hard -mfpu=fpv4-sp-d16")
set(CMAKE_C_FLAGS_INIT "${SWARMBOT_M4_ARCH_FLAGS} -ffunction-sections -fdata-sections")
set(CMAKE_CXX_FLAGS_INIT
    "${SWARMBOT_M4_ARCH_FLAGS} -ffunction-sections -fdata-sections -fno-exceptions -fno-rtti -fno-threadsafe-statics")
set(CMAKE_ASM_FLAGS_INIT "${SWARMBOT_M4_ARCH_FLAGS}")
# newlib-nano with stub system calls; unused sections are dropped.
set(CMAKE_EXE_LINKER_FLAGS_INIT "--specs=nano.specs --specs=nosys.specs -Wl,--gc-sections")

# Without an OS there is nothing to run a test executable: check the compiler with a library.
set(CMAKE_TRY_COMPILE_TARGET_TYPE STATIC_LIBRARY)

set(CMAKE_FIND_ROOT_PATH /usr/lib/${SWARMBOT_CROSS_TRIPLE})
set(CMAKE_FIND_ROOT_PATH_MODE_PROGRAM NEVER)
set(CMAKE_FIND_ROOT_PATH_MODE_LIBRARY ONLY)
set(CMAKE_FIND_ROOT_PATH_MODE_INCLUDE ONLY)
set(CMAKE_FIND_ROOT_PATH_MODE_PACKAGE BOTH)  # header-only host packages; see host-packages.cmake

include(${CMAKE_CURRENT_LIST_DIR}/host-packages/host-packages.cmake)
include(${CMAKE_CURRENT_LIST_DIR}/installed-prefix.cmake)

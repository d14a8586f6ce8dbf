#!/bin/sh
# SPDX-License-Identifier: MIT
# CTest `cross.unit_armv5te`: configure, build and run swarmbot's unit tests for ARMv5TE Linux
# (the s-bot's XScale) in a sub-build, the test programs running under qemu-arm-static.
# Usage: run_cross_unit.sh <source dir> <sub-build dir> <cmake> <ctest>
# Exit status 77 (the test's SKIP_RETURN_CODE) when the cross compiler or qemu is missing.
set -u
src=$1 bin=$2 cmake=$3 ctest=$4

for tool in arm-linux-gnueabi-g++ qemu-arm-static; do
  if ! command -v "$tool" >/dev/null 2>&1; then
    echo "SKIPPED: $tool not found (Debian packages g++-arm-linux-gnueabi, qemu-user-static)"
    exit 77
  fi
done

# No optimisation: it halves the compile time (the suite must stay short), and the point here is
# the target's ABI (32-bit pointers, soft float, unsigned char...), not its optimiser.
"$cmake" -S "$src/tests/cross/unit" -B "$bin" -DCMAKE_BUILD_TYPE= \
  -DCMAKE_TOOLCHAIN_FILE="$src/cmake/toolchains/arm-linux-gnueabi.cmake" \
  -DSWARMBOT_SOURCE_DIR="$src" || exit 1
"$cmake" --build "$bin" -j2 || exit 1
# The sub-build registers one CTest per TEST_CASE, each run through qemu-arm-static.
"$ctest" --test-dir "$bin" -j2 --output-on-failure --no-tests=error || exit 1
# The firmware's size for the robot (a figure of the README's performance report).
if [ -x "$bin/sbot_firmware_arm" ]; then
  echo "sbot_firmware for ARMv5TE Linux (-O2, dynamically linked):"
  arm-linux-gnueabi-size "$bin/sbot_firmware_arm" || exit 1
fi

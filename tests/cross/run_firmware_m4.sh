#!/bin/sh
# SPDX-License-Identifier: MIT
# CTest `cross.firmware_cortex_m4`: build the bare-metal program firmware/cortex_m4 (one image
# per strategy) with the arm-none-eabi toolchain in a sub-build, print the sizes, and check
# each image: it links no heap allocator, no exception machinery and no RTTI.
# Usage: run_firmware_m4.sh <source dir> <sub-build dir> <cmake>
# Exit status 77 (the test's SKIP_RETURN_CODE) when the toolchain is missing.
set -u
src=$1 bin=$2 cmake=$3

for tool in arm-none-eabi-g++ arm-none-eabi-size arm-none-eabi-nm; do
  if ! command -v "$tool" >/dev/null 2>&1; then
    echo "SKIPPED: $tool not found (Debian packages gcc-arm-none-eabi, libstdc++-arm-none-eabi-newlib)"
    exit 77
  fi
done
if ! echo '#include <cstdint>' | arm-none-eabi-g++ -x c++ -fsyntax-only - >/dev/null 2>&1; then
  echo "SKIPPED: arm-none-eabi-g++ has no C++ library (Debian package libstdc++-arm-none-eabi-newlib)"
  exit 77
fi

"$cmake" -S "$src/firmware/cortex_m4" -B "$bin" -DCMAKE_BUILD_TYPE=MinSizeRel \
  -DCMAKE_TOOLCHAIN_FILE="$src/cmake/toolchains/arm-none-eabi.cmake" \
  -DSWARMBOT_SOURCE_DIR="$src" || exit 1
"$cmake" --build "$bin" -j2 || exit 1

# One image per strategy. Symbols that must not be in any: heap allocation, exceptions, RTTI.
status=0
images=$(ls "$bin"/sbot_cortex_m4_*.elf 2>/dev/null)
if [ -z "$images" ]; then
  echo "FAILED: no firmware image in $bin"
  exit 1
fi
arm-none-eabi-size $images || exit 1
for elf in $images; do
  name=$(basename "$elf" .elf)
  text=$(arm-none-eabi-size "$elf" | awk 'NR == 2 { print $1 }')
  echo "$name text_bytes=$text"
  forbidden=$(arm-none-eabi-nm "$elf" | awk '{ print $NF }' |
    grep -E '^(malloc|_malloc_r|calloc|realloc|free|_free_r|_sbrk|_Znw.*|_Zna.*|__cxa_allocate_exception|__cxa_throw|__gxx_personality_v0|_ZTI.*)$')
  if [ -n "$forbidden" ]; then
    echo "FAILED: $name links forbidden symbols:" $forbidden
    status=1
  fi
done
[ $status -eq 0 ] && echo "no heap, exception or RTTI symbols in any image"
exit $status

#!/bin/sh
# SPDX-License-Identifier: MIT
# CTest armel_tree.build (label armel_tree, on demand: not in the default preset, it takes
# tens of minutes on 2 cores): configures the `armel` preset (the s-bot's ARMv5TE Linux) into a
# sub-build and builds the whole tree, the programs, examples, benchmarks and tests, then runs
# sbot_firmware and bench_controller (64-bit atomics: libatomic) under qemu.
# Usage: run_armel_tree.sh <source dir> <sub-build dir> <cmake>. Exit 77 without the toolchain.
set -u
src=$1 bin=$2 cmake=$3
for tool in arm-linux-gnueabi-g++ qemu-arm-static; do
  if ! command -v "$tool" >/dev/null 2>&1; then
    echo "SKIPPED: $tool not found (Debian packages g++-arm-linux-gnueabi, qemu-user-static)"
    exit 77
  fi
done
cd "$src" || exit 1
"$cmake" --preset armel -B "$bin" || exit 1
"$cmake" --build "$bin" -j2 || exit 1
qemu="qemu-arm-static -L /usr/arm-linux-gnueabi"
$qemu "$bin/bin/sbot_firmware" --help >/dev/null || exit 1
$qemu "$bin/bin/bench_controller" --strategy basic --ticks 1000 --require-zero-allocations || exit 1
$qemu "$bin/bin/hill_crossing" --strategy basic --hill-slope 30 --trials 2 || exit 1
file "$bin/bin/hill_crossing" | grep -q "ARM, EABI5" || { echo "FAILED: not an ARM program"; exit 1; }
echo "whole tree built for armel"

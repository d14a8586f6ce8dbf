#!/usr/bin/env bash
# SPDX-License-Identifier: MIT
# Installs, from Debian's packages, whatever swarmbot's build and tests need and this machine
# lacks. Runs `apt-get update` once, only when something is missing. Needs root (or sudo).
set -euo pipefail

packages=(
  build-essential cmake pkg-config git
  libeigen3-dev catch2                      # core and unit tests
  libcli11-dev nlohmann-json3-dev           # example programs
  g++-arm-linux-gnueabi qemu-user-static    # ARMv5TE (s-bot XScale) cross tests
  gcc-arm-none-eabi libstdc++-arm-none-eabi-newlib binutils-arm-none-eabi  # Cortex-M4 build
  user-mode-linux kmod iproute2 can-utils   # hardware-in-the-loop: vcan inside user-mode Linux
  python3 python3-canmatrix python3-can     # independent readers of the CAN protocol
  clang-14 libclang-rt-14-dev               # libFuzzer
  graphviz valgrind
  time                                      # peak memory of a run (GNU time), in the merge soak
  chromium                                  # renders hill_crossing --replay in a test
  doxygen                                   # API reference (docs target, docs test)
  slurm-wlm munge parallel                  # the sweep tests: a one-node Slurm cluster, GNU parallel
)

missing=()
for p in "${packages[@]}"; do
  if ! dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed"; then
    missing+=("$p")
  fi
done

if ((${#missing[@]} == 0)); then
  echo "install-deps: all ${#packages[@]} packages present"
  exit 0
fi

sudo=""
if [[ $(id -u) -ne 0 ]]; then sudo="sudo"; fi
echo "install-deps: installing ${missing[*]}"
$sudo apt-get update -qq
DEBIAN_FRONTEND=noninteractive $sudo apt-get install -y -qq "${missing[@]}" >/dev/null
echo "install-deps: done"

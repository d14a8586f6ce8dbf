#!/usr/bin/env bash
# SPDX-License-Identifier: MIT
# Instructions per control tick of one controller, measured with callgrind as the difference
# of two runs (2,000 and 12,000 ticks), so start-up cost cancels out.
# Usage: instructions_per_tick.sh BENCH_CONTROLLER STRATEGY [study|refined]
set -euo pipefail
bench=$1 strategy=$2 controller=${3:-refined}
dir=$(mktemp -d)
trap 'rm -rf "$dir"' EXIT
count() {
  valgrind --tool=callgrind --callgrind-out-file="$dir/out.$1" "$bench" --strategy "$strategy" --controller "$controller" --ticks "$1" >/dev/null 2>"$dir/log.$1"
  sed -n 's/^summary: //p' "$dir/out.$1"
}
a=$(count 2000)
b=$(count 12000)
per_tick=$(( (b - a) / 10000 ))
echo "controller=$controller strategy=$strategy instructions_per_tick=$per_tick (callgrind: ${a} at 2000 ticks, ${b} at 12000)"

#!/usr/bin/env bash
# SPDX-License-Identifier: MIT
# Prints every figure of docs/performance.md's summary table, measured now on this machine:
# instruction counts by callgrind (repeatable), rates as CPU time per logical CPU (noisy).
# Usage: tools/performance.sh [BUILD_DIR]   (default: build; needs valgrind)
# Sections can be chosen with PERF_SECTIONS="controller engine mock rates experiment argos".
set -euo pipefail
build=${1:-build}
bin=$build/bin
sections=${PERF_SECTIONS:-controller engine mock rates experiment argos}
here=$(cd "$(dirname "$0")" && pwd)
dir=$(mktemp -d)
trap 'rm -rf "$dir"' EXIT

for b in bench_controller bench_hsm bench_mock hill_crossing; do
  [ -x "$bin/$b" ] || { echo "performance.sh: $bin/$b: not built (cmake --build $build)" >&2; exit 2; }
done
command -v valgrind >/dev/null || { echo "performance.sh: valgrind: not installed (tools/install-deps.sh)" >&2; exit 2; }

# Total instructions of one command under callgrind.
instructions() {
  local out=$dir/cg.$RANDOM
  valgrind --tool=callgrind --callgrind-out-file="$out" "$@" >/dev/null 2>"$out.log"
  sed -n 's/^summary: //p' "$out"
}

has() { [[ " $sections " == *" $1 "* ]]; }

if has controller; then
  echo "## Controller tick, instructions (callgrind, difference of 2,000 and 12,000 ticks)"
  for family in study refined; do
    for strategy in independent basic preemptive coordination; do
      bash "$here/../examples/bench_controller/instructions_per_tick.sh" "$bin/bench_controller" "$strategy" "$family"
    done
  done
fi

if has engine; then
  echo "## Engine against the hand-written switch, instructions per update (difference of 10^6 and 2x10^6 updates)"
  for m in switch hsm; do
    a=$(instructions "$bin/bench_hsm" --only "$m" --updates 1000000 --repeat 1)
    b=$(instructions "$bin/bench_hsm" --only "$m" --updates 2000000 --repeat 1)
    echo "machine=$m instructions_per_update=$(/usr/bin/python3 -c "print(f'{($b - $a) / 1000000:.2f}')")"
    eval "per_$m=\$(( b - a ))"
  done
  echo "engine/switch=$(/usr/bin/python3 -c "print(f'{$per_hsm / $per_switch:.3f}')")"
fi

if has mock; then
  echo "## Mock, instructions per robot-step with every sensor (difference of two runs)"
  # bench_mock runs T = robot_steps / N + 1 measured ticks after T / 10 + 1 warm-up ticks.
  ticks_run() { local t=$(( $1 / $2 + 1 )); echo $(( t + t / 10 + 1 )); }
  for n in 30 300 3000; do
    a=$(instructions "$bin/bench_mock" --sizes "$n" --robot-steps $((20 * n)))
    b=$(instructions "$bin/bench_mock" --sizes "$n" --robot-steps $((40 * n)))
    ticks=$(( $(ticks_run $((40 * n)) "$n") - $(ticks_run $((20 * n)) "$n") ))
    echo "robots=$n instructions_per_robot_step=$(( (b - a) / (ticks * n) )) (ticks $ticks)"
  done
fi

if has rates; then
  echo "## Mock, robot-steps per second of CPU time, pinned to each logical CPU (the faster is the unshared one)"
  for cpu in 0 1; do
    echo "cpu=$cpu"
    "$bin/bench_mock" --cpu "$cpu"
  done
fi

if has experiment; then
  echo "## Experiment, instructions per robot-tick (hill_crossing, basic, flat ground; difference of 1 and 3 trials per cell)"
  for n in 3 15; do
    a=$(instructions "$bin/hill_crossing" --strategy basic --robots "$n" --trials 1 --jobs 1 --json "$dir/a.json")
    b=$(instructions "$bin/hill_crossing" --strategy basic --robots "$n" --trials 3 --jobs 1 --json "$dir/b.json")
    ticks=$(/usr/bin/python3 - "$dir/a.json" "$dir/b.json" <<'EOF'
import json, sys
def robot_ticks(path):
    return sum(t["ticks"] * t["robots"] for t in json.load(open(path))["trials"])
print(robot_ticks(sys.argv[2]) - robot_ticks(sys.argv[1]))
EOF
)
    echo "robots=$n instructions_per_robot_tick=$(( (b - a) / ticks )) (robot-ticks $ticks)"
  done
fi

if has argos; then
  echo "## ARGoS3 comparison: kept figures, not re-measured (ARGoS is not a dependency; method in docs/performance.md)"
  sed -n '/^<!-- argos-figures -->$/,/^<!-- \/argos-figures -->$/p' "$here/../docs/performance.md" | sed '1d;$d'
fi

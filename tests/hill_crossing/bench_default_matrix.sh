#!/bin/sh
# SPDX-License-Identifier: MIT
# Benchmark (label bench): wall time of hill_crossing's default matrix (4 strategies x 4
# scenarios x 20 trials x 3 s-bots = 320 trials) on 2 jobs; the goal is under 10 s.
# usage: bench_default_matrix.sh HILL_CROSSING
set -u
hc=$1
start=$(date +%s%N)
"$hc" --jobs 2
status=$?
end=$(date +%s%N)
elapsed=$(( (end - start) / 1000000 ))
printf 'hill_crossing default matrix (320 trials, --jobs 2): wall time %d.%03d s (goal: under 10 s)\n' \
    $((elapsed / 1000)) $((elapsed % 1000))
exit $status

#!/bin/sh
# SPDX-License-Identifier: MIT
# Soak (label soak): merge of a 100 MB shard set in bounded memory. Writes 8 shards of a run of
# 250,000 one-tick trials (4 strategies x 4 scenarios x 15,625, about 100 MB of --json), merges
# them, checks the merge is byte for byte the unsharded run's --json, and that merge's peak
# resident memory stays under 64 MB and within 8 MB of merging a tenth of the set (memory
# bounded by a trial per file and the summary, not by the input). About 1 minute on 2 cores.
# usage: soak_merge.sh HILL_CROSSING
set -u
hc=$1
dir=$(mktemp -d "${TMPDIR:-/tmp}/swarmbot-soak-merge.XXXXXX") || exit 1
trap 'rm -rf "$dir"' EXIT

# Peak RSS (KB) of a command, which must exit 0 (GNU time: a small parent, so the child's peak
# is the command's own, not a copy of a large parent's before exec).
peak_kb() {
    /usr/bin/time -f %M -o "$dir/rss" "$@" > /dev/null || { echo "failed: $*" >&2; return 1; }
    tail -n 1 "$dir/rss"
}

run() {  # run TRIALS_PER_CELL PREFIX: 8 shards and the unsharded run
    for k in 1 2 3 4 5 6 7 8; do
        "$hc" --trials "$1" --time-limit 0.1 --seed 1 --shard "$k/8" --jobs 2 --json "$dir/$2-$k.json" > /dev/null || exit 1
    done
    "$hc" --trials "$1" --time-limit 0.1 --seed 1 --jobs 2 --json "$dir/$2-whole.json" > /dev/null || exit 1
}

run 15625 big
run 1563 small
big_mb=$(cat "$dir"/big-[1-8].json | wc -c | awk '{printf "%.1f", $1 / 1e6}')
small_mb=$(cat "$dir"/small-[1-8].json | wc -c | awk '{printf "%.1f", $1 / 1e6}')
small_kb=$(peak_kb "$hc" merge "$dir"/small-[1-8].json --json "$dir/small-merged.json") || exit 1
start=$(date +%s%N)
big_kb=$(peak_kb "$hc" merge "$dir"/big-[1-8].json --json "$dir/big-merged.json") || exit 1
end=$(date +%s%N)
echo "merge of $big_mb MB (8 shards, 250,000 trials): peak RSS $big_kb KB, $(( (end - start) / 1000000 )) ms;" \
     "of $small_mb MB: peak RSS $small_kb KB"
status=0
cmp -s "$dir/big-merged.json" "$dir/big-whole.json" || { echo "FAIL: the merge differs from the unsharded run"; status=1; }
cmp -s "$dir/small-merged.json" "$dir/small-whole.json" || { echo "FAIL: the small merge differs from its unsharded run"; status=1; }
[ "$big_kb" -lt 65536 ] || { echo "FAIL: peak RSS $big_kb KB >= 64 MB"; status=1; }
[ "$big_kb" -lt $((small_kb + 8192)) ] || { echo "FAIL: peak RSS grew by more than 8 MB with the input"; status=1; }
exit $status

#!/bin/sh
# SPDX-License-Identifier: MIT
# CTest cluster.parallel: the GNU parallel sweep of docs/cluster.md (3 shards, 5 trials per cell)
# and the doc's `sweep check` block (cmp against the unsharded run).
# Usage: run_parallel.sh <source dir> <build dir> <scratch dir>. Exit 77 without GNU parallel.
set -u
src=$1 build=$2 scratch=$3
if ! command -v parallel >/dev/null 2>&1; then
  echo "SKIPPED: parallel not found (Debian package parallel)"
  exit 77
fi
rm -rf "$scratch" && mkdir -p "$scratch" && ln -s "$build" "$scratch/build" || exit 1
/usr/bin/python3 "$src/tests/docs/doc_blocks.py" "$scratch" "parallel sweep" \
  --replace "shards=8 trials=5000" "shards=3 trials=5" "$src/docs/cluster.md" || exit 1
/usr/bin/python3 "$src/tests/docs/doc_blocks.py" "$scratch" "sweep check" \
  --replace "trials=5000" "trials=5" "$src/docs/cluster.md" || exit 1
echo "merged parallel shards equal the unsharded run"

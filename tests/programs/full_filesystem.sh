#!/bin/sh
# SPDX-License-Identifier: MIT
# The programs' outputs on a full file system: a small tmpfs, mounted in a private mount
# namespace (unshare; as an ordinary user inside a user namespace too), so nothing outside
# the test sees it. For each program: the old output survives whole, the exit status says
# the write failed, and no temporary is left. Also a hill_crossing run whose --json fills the
# disk part way through stops early, the same way.
# usage: full_filesystem.sh HILL_CROSSING FAULT_SWEEP EVOLVE_SELF_ASSEMBLY
# Exit status 77 (skipped) where no mount namespace can be made.
set -u
if [ "${SWARMBOT_IN_NAMESPACE:-}" != 1 ]; then
    userns=-r
    [ "$(id -u)" = 0 ] && userns=
    unshare $userns -m true 2>/dev/null || { echo "SKIP: unshare -m is not permitted here"; exit 77; }
    SWARMBOT_IN_NAMESPACE=1 exec unshare $userns -m /bin/sh "$0" "$@"
fi
hc=$1 fs=$2 evolve=$3
dir=$(mktemp -d "${TMPDIR:-/tmp}/swarmbot-fullfs.XXXXXX") || exit 1
trap 'umount "$dir" 2>/dev/null; rm -rf "$dir" "$dir.stdout" "$dir.stderr"' EXIT
mount -t tmpfs -o size=256k tmpfs "$dir" || { echo "SKIP: cannot mount a tmpfs"; exit 77; }
failures=0
fail() { echo "FAIL: $*"; failures=$((failures + 1)); }

# check NAME EXPECTED_STATUS FILL(yes|no) COMMAND...: runs COMMAND with the old file in place.
check() {
    name=$1 expected=$2 fill=$3
    shift 3
    rm -f "$dir"/* "$dir"/.[!.]* 2>/dev/null
    printf 'old content\n' > "$dir/out"
    [ "$fill" = yes ] && dd if=/dev/zero of="$dir/filler" bs=4096 2>/dev/null
    "$@" > "$dir.stdout" 2> "$dir.stderr"
    status=$?
    [ "$status" = "$expected" ] || fail "$name: exit status $status, expected $expected ($(cat "$dir.stderr"))"
    [ "$(cat "$dir/out")" = "old content" ] || fail "$name: the old file was changed"
    grep -q "No space left on device" "$dir.stderr" || fail "$name: stderr does not say the disk is full: $(cat "$dir.stderr")"
    left=$(ls -A "$dir" | grep -v -x -e out -e filler)
    [ -z "$left" ] || fail "$name: left behind: $left"
    echo "$name: exit $status, old file intact: $(head -c 200 "$dir.stderr")"
}

check "hill_crossing --json" 1 yes "$hc" --strategy basic --trials 1 --time-limit 5 --jobs 1 --json "$dir/out"
check "hill_crossing --csv" 1 yes "$hc" --strategy basic --trials 1 --time-limit 5 --jobs 1 --csv "$dir/out"
check "fault_sweep --json" 3 yes "$fs" --strategy basic --trials 1 --jobs 2 --json "$dir/out"
check "evolve_self_assembly --output" 1 yes "$evolve" --generations 1 --population 4 --configurations 1 --validation 1 --jobs 2 --output "$dir/out"
# Room at the start, none later: 3,200 trials' JSON (about 5 MB) cannot fit in 256 KB.
check "hill_crossing --json (disk full mid-run)" 1 no "$hc" --strategy basic --trials 800 --time-limit 0.1 --jobs 2 --json "$dir/out"
rm -f "$dir.stdout" "$dir.stderr"
[ "$failures" = 0 ] || exit 1
echo "full file system: all cases passed"

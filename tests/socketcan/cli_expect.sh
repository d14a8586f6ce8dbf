# SPDX-License-Identifier: MIT
# Sourced by the command-line tests: `expect STATUS WORD ARGS...` runs "$prog" ARGS and fails
# (fail=1, one FAIL line) unless it exits STATUS with exactly one stderr line containing WORD.
fail=0
expect() {
    want="$1"; word="$2"; shift 2
    err=$("$prog" "$@" 2>&1 >/dev/null); rc=$?
    lines=$(printf '%s\n' "$err" | grep -c .)
    if [ "$rc" != "$want" ] || [ "$lines" != 1 ] || ! printf '%s' "$err" | grep -q -- "$word"; then
        echo "FAIL: $(basename "$prog") $*: status $rc (want $want), stderr: $err"
        fail=1
    fi
}

#!/bin/sh
# SPDX-License-Identifier: MIT
# The user examples' command lines: bad arguments exit 2 with one line naming them; --help is 0.
. "$(dirname "$0")/../socketcan/cli_expect.sh"
prog="$1"
expect 2 --strategy --strategy independent
expect 2 --trials --trials 0
expect 2 --hill-slope --hill-slope 95
expect 2 --robots --robots 16
"$prog" --help > /dev/null || { echo "FAIL: --help"; fail=1; }
out=$("$prog" --strategy basic-without-anti-phototaxis --trials 2 --hill-slope 30) || fail=1
case "$out" in
    "basic-without-anti-phototaxis: 0 of 2 trials successful"*) ;;
    *) echo "FAIL: unexpected output: $out"; fail=1 ;;
esac
prog="$2"
expect 2 --voltage encode --voltage 20 --temperature 0
expect 2 subcommand
exit $fail

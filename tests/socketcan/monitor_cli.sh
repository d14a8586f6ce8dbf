#!/bin/sh
# SPDX-License-Identifier: MIT
# sbot_monitor's command line: every bad argument exits 2 with one line on stderr that names it,
# an interface that does not exist among them (checked with if_nametoindex before any socket is
# opened, so this needs no CAN); --help exits 0 and lists --can and --duration.
#   monitor_cli.sh PATH/TO/sbot_monitor
prog="$1"
. "$(dirname "$0")/cli_expect.sh"
expect 2 "--can" --duration 1
expect 2 "--can" --can swbnosuch0
expect 2 "swbnosuch0" --can lo,swbnosuch0 --duration 1
expect 2 "--can" --can ""
expect 2 "--can" --can lo,
expect 2 "--can" --can abcdefghijklmnop
expect 2 "--can" --can lo,lo
expect 2 "--duration" --can lo --duration 0
expect 2 "--duration" --can lo --duration -1
expect 2 "--duration" --can lo --duration 86401
expect 2 "--duration" --can lo --duration 1e3
expect 2 "--duration" --can lo --duration ""
expect 2 "--duration" --can lo --duration
expect 2 "--bogus" --can lo --bogus
expect 2 "stray" --can lo stray
"$prog" --help | grep -q -- "--duration" || { echo "FAIL: --help does not list --duration"; fail=1; }
"$prog" --help | grep -q -- "--can" || { echo "FAIL: --help does not list --can"; fail=1; }
[ $fail = 0 ] && echo "sbot_monitor: every bad argument rejected with one line"
exit $fail

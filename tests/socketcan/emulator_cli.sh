#!/bin/sh
# SPDX-License-Identifier: MIT
# sbot_board_emulator's command line: every bad argument exits 2 with one line on stderr that
# names it; --help exits 0; an interface that does not exist exits 1 with a clear message.
#   emulator_cli.sh PATH/TO/sbot_board_emulator
prog="$1"
. "$(dirname "$0")/cli_expect.sh"
expect 2 "--can" 
expect 2 "--hill-slope" --can vcan0 --hill-slope 60
expect 2 "--hill-slope" --can vcan0 --hill-slope nan
expect 2 "--hill-slope" --can vcan0 --hill-slope "$(printf '3\n0')"  # a control byte in the value: still one line
expect 2 "--hill-angle" --can vcan0 --hill-angle 90
expect 2 "--seed" --can vcan0 --seed x
expect 2 "--time-limit" --can vcan0 --time-limit 0
expect 2 "--time-limit" --can vcan0 --time-limit
expect 2 "--noise" --can vcan0 --noise 2
expect 2 "--robots" --can vcan0,vcan1 --robots 3
expect 2 "--can" --can vcan0,,vcan1
expect 2 "--can" --can vcan0,vcan0
expect 2 "--strategy" --can vcan0 --strategy fast
expect 2 "--json" --can vcan0 --json /nonexistent-dir/x.json
expect 2 "--lockstep-timeout-ms" --can vcan0 --lockstep-timeout-ms 0
expect 2 "--key-files" --can vcan0,vcan1 --key-files /nonexistent/k0
expect 2 "--key-files" --can vcan0 --key-files /nonexistent/k0
expect 2 "--allow-invalid" --can vcan0 --allow-invalid=maybe
expect 2 "--bogus" --can vcan0 --bogus
expect 2 "stray" --can vcan0 stray
expect 1 "swbnosuch0" --can swbnosuch0 --time-limit 1
"$prog" --help | grep -q -- "--lockstep" || { echo "FAIL: --help does not list --lockstep"; fail=1; }
# Each value's metavar says its type (N, DEG, SECONDS, ...), never CLI11's generic TEXT.
"$prog" --help | grep -q -- "TEXT" && { echo "FAIL: --help shows a TEXT metavar"; fail=1; }
"$prog" --help | grep -q -- "--hill-slope DEG" || { echo "FAIL: --help does not show --hill-slope DEG"; fail=1; }
[ $fail = 0 ] && echo "sbot_board_emulator: every bad argument rejected with one line"
exit $fail

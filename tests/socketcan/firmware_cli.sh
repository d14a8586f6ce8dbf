#!/bin/sh
# SPDX-License-Identifier: MIT
# sbot_firmware's command line: every bad argument exits 2 with one line on stderr that names it
# (negative or overflowing integers are refused, not wrapped; an interface name longer than the
# kernel's 15 characters is refused, not cut); --help exits 0; an interface that does not exist
# exits 1 with a clear message.
#   firmware_cli.sh PATH/TO/sbot_firmware
prog="$1"
. "$(dirname "$0")/cli_expect.sh"
dir=$(mktemp -d "${TMPDIR:-/tmp}/swarmbot-fwcli.XXXXXX") || exit 1
trap 'rm -rf "$dir"' EXIT
printf 'not a key\n' > "$dir/bad.key"
printf '000102030405060708090a0b0c0d0e0f\n' > "$dir/good.key"
ok="--can vcan0 --strategy basic"
expect 2 "--can" --strategy basic
expect 2 "--strategy" --can vcan0
expect 2 "--strategy" $ok --strategy fast
expect 2 "--seed" $ok --seed -1
expect 2 "--seed" $ok --seed 18446744073709551616
expect 2 "--seed" $ok --seed 1e3
expect 2 "--seed" $ok --seed ""
expect 2 "--robot" $ok --robot 1000
expect 2 "--robot" $ok --robot -1
expect 2 "--ticks" $ok --ticks -5
expect 2 "--lockstep-timeout-ms" $ok --lockstep-timeout-ms 0
expect 2 "--lockstep-timeout-ms" $ok --lockstep-timeout-ms 10001
expect 2 "--lockstep-timeout-ms" $ok --lockstep-timeout-ms 99999999999999999999
expect 2 "--can" --can abcdefghijklmnop --strategy basic
expect 2 "--can" --can "" --strategy basic
expect 2 "--key-file" $ok --key-file "$dir/none.key"
expect 2 "--key-file" $ok --key-file "$dir/bad.key"
expect 2 "stray" $ok stray
expect 2 "--bogus" $ok --bogus
expect 1 "swbnosuch0" --can swbnosuch0 --strategy basic --seed 18446744073709551615 --key-file "$dir/good.key" --ticks 1
"$prog" --help | grep -q -- "--lockstep" || { echo "FAIL: --help does not list --lockstep"; fail=1; }
"$prog" --help | grep -q -- "default 1" || { echo "FAIL: --help does not give --seed's default"; fail=1; }
[ $fail = 0 ] && echo "sbot_firmware: every bad argument rejected with one line"
exit $fail

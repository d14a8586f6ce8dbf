#!/bin/sh
# SPDX-License-Identifier: MIT
# The --replay page renders in headless Chromium: the page reports a successful first draw
# (data-replay="ok" in the DOM) and fills the table of the s-bots' states, the console shows no
# error, and a screenshot is not blank.
# usage: replay_chromium.sh HILL_CROSSING CHECK_PNG_PY. Exit 77 (CTest: skipped) without Chromium.
set -u
hc=$1
check_png=$2
chromium=/usr/bin/chromium
python=/usr/bin/python3
if [ ! -x "$chromium" ]; then echo "SKIP: $chromium is not installed (Debian package chromium)"; exit 77; fi
if [ ! -x "$python" ]; then echo "SKIP: $python is not installed"; exit 77; fi

tmp=$(mktemp -d /tmp/hc-replay-XXXXXX)
trap 'rm -rf "$tmp"' EXIT
fail() { echo "FAIL: $*"; exit 1; }

# A 30 deg hill (so the terrain shading shows), 3 s-bots, 40 s.
"$hc" --strategy basic --hill-slope 30 --hill-angle 60 --trials 1 --time-limit 40 --replay "$tmp/replay.html" \
    > "$tmp/run.out" 2>&1 || fail "hill_crossing --replay failed: $(cat "$tmp/run.out")"
echo "replay: $(wc -c < "$tmp/replay.html") bytes"
# Self-contained: no external resources of any kind.
if grep -Eiq '(src|href)=|https?://|@import|url\(' "$tmp/replay.html"; then fail "the page references an external resource"; fi

chrome() {
    profile=$(mktemp -d "$tmp/profile-XXXXXX")
    timeout 120 "$chromium" --headless --no-sandbox --disable-gpu --disable-quic --no-first-run \
        --disable-background-networking --disable-component-update --disable-sync --user-data-dir="$profile" \
        --enable-logging=stderr --v=0 "$@"
}

chrome --dump-dom "file://$tmp/replay.html" > "$tmp/dom.html" 2> "$tmp/dom.log" || fail "chromium --dump-dom failed"
grep -q 'data-replay="ok"' "$tmp/dom.html" || { cat "$tmp/dom.log"; grep -o 'replay error:[^<]*' "$tmp/dom.html"; fail "the page did not report a successful draw"; }
if grep -q 'data-replay="error"' "$tmp/dom.html"; then fail "the page reported: $(grep -o 'replay error:[^<]*' "$tmp/dom.html")"; fi
# The states are listed beside the arena, not drawn on it: the page fills one row per s-bot.
for i in 0 1 2; do
    grep -q "id=\"robot-state-$i\">[^<][^<]*<" "$tmp/dom.html" || fail "the state of s-bot $i is not in the table"
done

chrome --screenshot="$tmp/shot.png" --window-size=1000,700 --virtual-time-budget=3000 "file://$tmp/replay.html" \
    > "$tmp/shot.out" 2> "$tmp/shot.log" || fail "chromium --screenshot failed"
[ -s "$tmp/shot.png" ] || fail "no screenshot written"

# Console messages appear in Chromium's log as CONSOLE lines; the page logs nothing unless it fails.
if grep -E 'Uncaught|CONSOLE' "$tmp/dom.log" "$tmp/shot.log"; then fail "console errors (above)"; fi

"$python" "$check_png" "$tmp/shot.png" || fail "the screenshot is blank"
echo "OK: the replay renders in headless Chromium"

#!/usr/bin/python3
# SPDX-License-Identifier: MIT
"""Reads examples/extending's BATTERY_STATUS with canmatrix, an independent DBC reader.

  check_user_message.py USER_CAN_MESSAGE SBOT_DBC

The DBC of `user_can_message dbc` must hold every message of the s-bot's sbot.dbc unchanged plus
BATTERY_STATUS, and the frames of `user_can_message encode` must decode to the values encoded.
Exit 0 on success, 1 on a mismatch, 77 (CTest skip) without canmatrix.
"""
import logging
import math
import os
import subprocess
import sys
import tempfile

logging.disable(logging.CRITICAL)
try:
    import canmatrix
    import canmatrix.formats
except ImportError:
    print("SKIP: canmatrix not found (install Debian's python3-canmatrix; run with /usr/bin/python3)")
    sys.exit(77)

tool, sbot_dbc = sys.argv[1], sys.argv[2]
failures = []


def fail(msg):
    failures.append(msg)
    print("FAIL:", msg)


def run(*args):
    return subprocess.run([tool, *args], check=True, capture_output=True, text=True).stdout


with tempfile.TemporaryDirectory() as tmp:
    path = os.path.join(tmp, "user.dbc")
    with open(path, "w") as f:
        f.write(run("dbc"))
    user = canmatrix.formats.loadp_flat(path)
sbot = canmatrix.formats.loadp_flat(sbot_dbc)

sbot_frames = {f.arbitration_id.id: f for f in sbot.frames}
user_frames = {f.arbitration_id.id: f for f in user.frames}
if set(user_frames) != set(sbot_frames) | {0x101}:
    fail(f"identifiers: user DBC {sorted(user_frames)} vs s-bot DBC plus 0x101")
for ident, f in sbot_frames.items():
    u = user_frames.get(ident)
    if u is None:
        continue
    if [(s.name, s.start_bit, s.size, s.is_signed, float(s.factor)) for s in f.signals] != [
            (s.name, s.start_bit, s.size, s.is_signed, float(s.factor)) for s in u.signals]:
        fail(f"{f.name}: signals differ from sbot.dbc")

battery = user_frames.get(0x101)
cases = [(7.4, 31, False), (0.0, -40, True), (16.383, 85, False), (12.0, 0, True)]
for volts, temp, charging in cases:
    args = ["encode", "--voltage", str(volts), "--temperature", str(temp)] + (["--charging"] if charging else [])
    ident, data = run(*args).strip().split("#")
    if battery is None or int(ident, 16) != 0x101:
        fail(f"encode {args}: identifier {ident}")
        continue
    got = {k: float(v.phys_value) for k, v in battery.decode(bytes.fromhex(data)).items()}
    want = {"BatteryVoltage": volts, "BatteryTemperature": float(temp), "Charging": 1.0 if charging else 0.0}
    for name, value in want.items():
        if not math.isclose(got.get(name, math.nan), value, abs_tol=0.0005):
            fail(f"{name} of {ident}#{data}: canmatrix {got.get(name)} vs encoded {value}")

print(f"{len(cases)} BATTERY_STATUS frames decoded by canmatrix; {len(sbot_frames)} s-bot messages unchanged")
sys.exit(1 if failures else 0)

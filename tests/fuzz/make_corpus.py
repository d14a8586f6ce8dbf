#!/usr/bin/python3
"""Writes the seed corpus of fuzz_can from frames the codec produced (`can_tool frames`)."""
import json, os, subprocess, sys

tool, out = sys.argv[1], sys.argv[2]
os.makedirs(out, exist_ok=True)
frames = json.loads(subprocess.run([tool, "frames", "1", "3"], check=True, capture_output=True, text=True).stdout)["frames"]

def rec(flags, ident, data):
    d = bytes.fromhex(data) if isinstance(data, str) else bytes(data)
    return bytes([flags, ident & 0xFF, ident >> 8, len(d)]) + d.ljust(8, b"\0")

def ticks():
    blob = b""
    for f in frames:
        end = 8 if f["id"] == 0x707 else 0  # the camera's status closes a tick
        blob += rec(end, f["id"], f["data"])
    return blob

seeds = {
    "valid_ticks": ticks(),
    "error_frames": rec(4, 0x40, bytes(8)) + rec(4, 0x04, bytes([0, 0x20, 0, 0, 0, 0, 0, 0])) + rec(4, 0x100, bytes(8)),
    "malformed": rec(0, 0x1AB, b"\x11\x22") + rec(0, 0x100, b"\x01\x02") + rec(1, 0x100, bytes(4)) + rec(8, 0x161, bytes(8)),
}
for name, blob in seeds.items():
    with open(os.path.join(out, name), "wb") as fh:
        fh.write(blob)

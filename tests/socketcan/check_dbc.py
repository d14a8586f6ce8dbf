#!/usr/bin/python3
# SPDX-License-Identifier: MIT
"""Checks hal/socketcan/sbot.dbc with canmatrix, an independent DBC reader, against the codec.

  --tool CAN_TOOL      compare every message and signal with the codec's table (`can_tool
                       table`) and decode the codec's frames (`can_tool frames`) through
                       canmatrix: the physical values must equal the codec's own decoding
  --candump LOG        decode every frame of a `candump -L` log with the DBC: no unknown
                       identifier, no wrong length, every value within its range

Exit status 0 on success, 1 on a mismatch, 77 (CTest skip) when canmatrix is not installed.
Run it with /usr/bin/python3: Debian's python3-canmatrix is not seen by other interpreters.
"""
import argparse
import json
import logging
import math
import subprocess
import sys

logging.disable(logging.CRITICAL)  # canmatrix warns about optional formats it cannot load
try:
    import canmatrix
    import canmatrix.formats
except ImportError:
    print("SKIP: canmatrix not found (install Debian's python3-canmatrix; run with /usr/bin/python3)")
    sys.exit(77)

failures = []


def fail(msg):
    failures.append(msg)
    print("FAIL:", msg)


def close(a, b, rel=1e-9, abs_=1e-12):
    return math.isclose(float(a), float(b), rel_tol=rel, abs_tol=abs_)


def load(path):
    return canmatrix.formats.loadp_flat(path)


def frame_of(db, ident):
    return db.frame_by_id(canmatrix.ArbitrationId(ident))


def check_table(db, table):
    names = [e.name for e in db.ecus]
    if names != table["nodes"]:
        fail(f"nodes: DBC {names} vs table {table['nodes']}")
    dbc_ids = sorted(f.arbitration_id.id for f in db.frames)
    tab_ids = sorted(m["id"] for m in table["messages"])
    if dbc_ids != tab_ids:
        fail(f"message identifiers differ: DBC {dbc_ids} vs table {tab_ids}")
    for m in table["messages"]:
        f = frame_of(db, m["id"])
        if f is None:
            continue
        where = f"{m['name']} (0x{m['id']:03X})"
        if f.arbitration_id.extended:
            fail(f"{where}: extended identifier in the DBC")
        for key, dbc_val, tab_val in [
            ("name", f.name, m["name"]),
            ("dlc", f.size, m["dlc"]),
            ("sender", list(f.transmitters), [m["sender"]]),
            ("comment", f.comment, m["comment"]),
            ("GenMsgCycleTime", int(f.attributes.get("GenMsgCycleTime", -1)), m["cycle_ms"]),
        ]:
            if dbc_val != tab_val:
                fail(f"{where}: {key}: DBC {dbc_val!r} vs table {tab_val!r}")
        dbc_sigs = {s.name: s for s in f.signals}
        if sorted(dbc_sigs) != sorted(s["name"] for s in m["signals"]):
            fail(f"{where}: signals differ: DBC {sorted(dbc_sigs)} vs table {[s['name'] for s in m['signals']]}")
        for ts in m["signals"]:
            s = dbc_sigs.get(ts["name"])
            if s is None:
                continue
            sw = f"{where}.{ts['name']}"
            if not s.is_little_endian:
                fail(f"{sw}: not Intel byte order")
            checks = [
                ("start", s.start_bit == ts["start"], s.start_bit, ts["start"]),
                ("length", s.size == ts["length"], s.size, ts["length"]),
                ("signed", bool(s.is_signed) == ts["signed"], s.is_signed, ts["signed"]),
                ("factor", close(s.factor, ts["factor"]), s.factor, ts["factor"]),
                ("offset", close(s.offset, ts["offset"]), s.offset, ts["offset"]),
                ("min", close(s.min, ts["min"]), s.min, ts["min"]),
                ("max", close(s.max, ts["max"]), s.max, ts["max"]),
                ("unit", (s.unit or "") == ts["unit"], s.unit, ts["unit"]),
                ("comment", (s.comment or "") == ts["comment"], s.comment, ts["comment"]),
                ("receivers", sorted(s.receivers) == sorted(m["receivers"]), s.receivers, m["receivers"]),
                ("values", {str(k): v for k, v in s.values.items()} == ts["values"], s.values, ts["values"]),
            ]
            for key, ok, dv, tv in checks:
                if not ok:
                    fail(f"{sw}: {key}: DBC {dv!r} vs table {tv!r}")
    print(f"table: {len(table['messages'])} messages, {sum(len(m['signals']) for m in table['messages'])} signals compared")


def check_frames(db, frames):
    n = 0
    for fr in frames:
        f = frame_of(db, fr["id"])
        if f is None:
            fail(f"codec frame 0x{fr['id']:03X}: unknown to the DBC")
            continue
        data = bytes.fromhex(fr["data"])
        if len(data) != f.size:
            fail(f"codec frame {f.name}: {len(data)} bytes, DBC says {f.size}")
            continue
        decoded = f.decode(data)
        for name, value in fr["signals"].items():
            phys = decoded[name].phys_value
            if not close(phys, value, rel=1e-9, abs_=1e-9):
                fail(f"{f.name}.{name} of {fr['data']}: canmatrix {phys} vs codec {value}")
            s = f.signal_by_name(name)
            if fr["valid"] and not (float(s.min) - 1e-9 <= float(phys) <= float(s.max) + 1e-9):
                fail(f"{f.name}.{name}: valid codec frame decodes out of the DBC range: {phys}")
        n += 1
    print(f"frames: {n} codec frames decoded by canmatrix to the codec's values")


def check_candump(db, path, required=()):
    counts = {}
    n = 0
    with open(path) as log:
        for line in log:
            parts = line.split()
            if len(parts) < 3 or "#" not in parts[2]:
                continue
            ident_s, data_s = parts[2].split("#", 1)
            ident = int(ident_s, 16)
            if len(ident_s) > 3 or data_s.startswith("R"):
                fail(f"{line.strip()}: not a standard data frame")
                continue
            f = frame_of(db, ident)
            if f is None:
                fail(f"{line.strip()}: identifier 0x{ident:03X} unknown to sbot.dbc")
                continue
            data = bytes.fromhex(data_s)
            if len(data) != f.size:
                fail(f"{line.strip()}: {len(data)} bytes, {f.name} has {f.size}")
                continue
            for name, sig in f.decode(data).items():
                s = f.signal_by_name(name)
                if not (float(s.min) - 1e-9 <= float(sig.phys_value) <= float(s.max) + 1e-9):
                    fail(f"{line.strip()}: {f.name}.{name} = {sig.phys_value} outside [{s.min}, {s.max}]")
            counts[f.name] = counts.get(f.name, 0) + 1
            n += 1
    if n == 0:
        fail(f"{path}: no frames")
    for name in required:
        if name not in counts:
            fail(f"{path}: no {name} frame in the log")
    print(f"candump: {n} frames decoded with sbot.dbc: " + ", ".join(f"{k} {v}" for k, v in sorted(counts.items())))


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--dbc", required=True)
    ap.add_argument("--tool")
    ap.add_argument("--candump")
    ap.add_argument("--require", default="", help="with --candump: comma-separated message names the log must hold")
    ap.add_argument("--seed", type=int, default=1)
    ap.add_argument("--ticks", type=int, default=50)
    args = ap.parse_args()
    db = load(args.dbc)
    if db is None:
        print(f"FAIL: canmatrix could not read {args.dbc}")
        return 1
    if args.tool:
        table = json.loads(subprocess.run([args.tool, "table"], check=True, capture_output=True, text=True).stdout)
        check_table(db, table)
        frames = json.loads(subprocess.run([args.tool, "frames", str(args.seed), str(args.ticks)], check=True, capture_output=True, text=True).stdout)
        check_frames(db, frames["frames"])
    if args.candump:
        check_candump(db, args.candump, [m for m in args.require.split(",") if m])
    if failures:
        print(f"{len(failures)} mismatch(es)")
        return 1
    print("OK")
    return 0


if __name__ == "__main__":
    sys.exit(main())

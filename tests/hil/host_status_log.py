#!/usr/bin/python3
# SPDX-License-Identifier: MIT
"""Decodes every HOST_STATUS frame of a `candump -L` log with sbot.dbc through canmatrix, an
independent DBC reader, and prints one line per frame, in the log's order, tab-separated:

  INTERFACE  HostTick  HostState  ActiveState  Strategy

the last three by their names in the DBC's value tables. Exit status 0, 1 when the DBC cannot
be read or the log holds no HOST_STATUS, 77 (CTest skip) when canmatrix is not installed. Run it
with /usr/bin/python3: Debian's python3-canmatrix is not seen by other interpreters.
"""
import argparse
import logging
import sys

logging.disable(logging.CRITICAL)  # canmatrix warns about optional formats it cannot load
try:
    import canmatrix
    import canmatrix.formats
except ImportError:
    print("SKIP: canmatrix not found (install Debian's python3-canmatrix; run with /usr/bin/python3)")
    sys.exit(77)


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--dbc", required=True)
    ap.add_argument("--candump", required=True)
    args = ap.parse_args()
    db = canmatrix.formats.loadp_flat(args.dbc)
    frame = db.frame_by_name("HOST_STATUS") if db is not None else None
    if frame is None:
        print(f"FAIL: no HOST_STATUS in {args.dbc}", file=sys.stderr)
        return 1
    n = 0
    with open(args.candump) as log:
        for line in log:
            parts = line.split()  # (time) interface id#data
            if len(parts) < 3 or "#" not in parts[2]:
                continue
            ident, data = parts[2].split("#", 1)
            if int(ident, 16) != frame.arbitration_id.id:
                continue
            d = frame.decode(bytes.fromhex(data))
            print("\t".join([parts[1], str(int(d["HostTick"].raw_value))] +
                            [str(d[name].named_value) for name in ("HostState", "ActiveState", "Strategy")]))
            n += 1
    if n == 0:
        print(f"FAIL: no HOST_STATUS frame in {args.candump}", file=sys.stderr)
        return 1
    return 0


if __name__ == "__main__":
    sys.exit(main())

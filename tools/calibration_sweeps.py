#!/usr/bin/python3
# SPDX-License-Identifier: MIT
"""Re-runs the sweep of every `calibrated` parameter (its origin in `hill_crossing
--list-parameters`) on the calibration seeds and prints the results as Markdown sections, the
tables of docs/calibration.md. Usage: tools/calibration_sweeps.py [--bin build/bin/hill_crossing]
[--trials 500] [--seed 100001] [--jobs 2]."""
import argparse
import re
import shlex
import subprocess
import sys


def calibrated_rows(program):
    table = subprocess.run([program, "--list-parameters", "--format", "markdown"], check=True,
                           capture_output=True, text=True).stdout
    for line in table.splitlines():
        cells = [c.strip() for c in line.strip().strip("|").split("|")]
        if len(cells) == 7 and cells[4] == "calibrated":
            yield cells[0], cells[2], cells[5]


def command_of(origin, program, trials, seed, jobs):
    words = shlex.split(re.sub(r"\s*\(.*\)\s*$", "", origin))
    if words[:2] != ["hill_crossing", "sweep"]:
        sys.exit(f"calibration origin is not a sweep: {origin}")
    words[0] = program
    if "--trials" not in words:
        words += ["--trials", str(trials)]
    if "--seed" not in words:
        words += ["--seed", str(seed)]
    return words + ["--jobs", str(jobs), "--yes"]


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("--bin", default="build/bin/hill_crossing")
    parser.add_argument("--trials", type=int, default=500)
    parser.add_argument("--seed", type=int, default=100001)
    parser.add_argument("--jobs", type=int, default=2)
    args = parser.parse_args()
    for name, value, origin in calibrated_rows(args.bin):
        command = command_of(origin, args.bin, args.trials, args.seed, args.jobs)
        result = subprocess.run(command, capture_output=True, text=True)
        if result.returncode != 0:
            sys.exit(f"{name}: {shlex.join(command)} exited {result.returncode}: {result.stderr.strip()}")
        print(f"### {name} (default {value})\n\n```sh\n{shlex.join(command)}\n```\n\n```\n{result.stdout.rstrip()}\n```\n")


if __name__ == "__main__":
    main()

#!/usr/bin/python3
# SPDX-License-Identifier: MIT
"""docs.spdx: every source file of the repository (C++, CMake, scripts, linker scripts, Markdown,
Doxyfile) names its licence with an SPDX line among its first five lines. Files come from
`git ls-files` when the tree is a git checkout, else from a walk that skips build folders.
Usage: check_spdx.py ROOT"""
import os
import subprocess
import sys

SUFFIXES = (".hpp", ".cpp", ".h", ".c", ".py", ".sh", ".cmake", ".in", ".md", ".ld", ".txt")
NAMES = ("Doxyfile", "run")
TAG = "SPDX-License-Identifier: MIT"


def tracked(root):
    try:
        out = subprocess.run(["git", "-C", root, "ls-files"], check=True, capture_output=True, text=True).stdout
        return out.splitlines()
    except (OSError, subprocess.CalledProcessError):
        files = []
        for folder, dirs, names in os.walk(root):
            dirs[:] = [d for d in dirs if not d.startswith(("build", ".git"))]
            files += [os.path.relpath(os.path.join(folder, n), root) for n in names]
        return files


def is_source(path):
    name = os.path.basename(path)
    if "/corpus/" in path:
        return False
    if name == "CMakeLists.txt" or name.endswith(SUFFIXES[:-1]) or name in NAMES:
        return True
    return False


def main():
    root = sys.argv[1]
    missing = []
    files = [f for f in tracked(root) if is_source(f) and os.path.isfile(os.path.join(root, f))]
    for f in files:
        with open(os.path.join(root, f), encoding="utf-8", errors="replace") as fh:
            head = [fh.readline() for _ in range(5)]
        if not any(TAG in line for line in head):
            missing.append(f)
    for f in missing:
        print(f"{f}: no '{TAG}' line")
    print(f"{len(files)} source files checked, {len(missing)} without an SPDX line")
    return 1 if missing else 0


if __name__ == "__main__":
    sys.exit(main())

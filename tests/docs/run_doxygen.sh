#!/bin/sh
# SPDX-License-Identifier: MIT
# CTest docs.doxygen (and its check): builds the API reference with the source tree's Doxyfile,
# which fails on any Doxygen warning (WARN_AS_ERROR = FAIL_ON_WARNINGS).
# Usage: run_doxygen.sh <source dir> <output dir> <generated include dir> <version>
#        run_doxygen.sh <source dir> <output dir> <generated include dir> <version> <header> <warning>
# The second form runs the same configuration over <header> alone and passes only when Doxygen
# fails on it with a message containing <warning>. Exit status 77 (skipped) without doxygen.
set -u
src=$1 out=$2 generated=$3 version=$4
if ! command -v doxygen >/dev/null 2>&1; then
  echo "SKIPPED: doxygen not found (Debian package doxygen)"
  exit 77
fi
rm -rf "$out" && mkdir -p "$out" || exit 1
cd "$src" || exit 1
export SWARMBOT_DOXYGEN_OUTPUT="$out" SWARMBOT_GENERATED_INCLUDE="$generated" SWARMBOT_VERSION="$version"
if [ $# -ge 6 ]; then
  log="$out/doxygen.log"
  if { cat Doxyfile; echo "INPUT = $5"; } | doxygen - >"$log" 2>&1; then
    cat "$log"; echo "FAILED: Doxygen passed a header with a warning"; exit 1
  fi
  cat "$log"
  grep -qF -- "$6" "$log" || { echo "FAILED: no '$6' in Doxygen's output"; exit 1; }
  echo "Doxygen failed on the warning, as it must"
  exit 0
else
  doxygen Doxyfile || exit 1
fi
[ -f "$out/html/index.html" ] || { echo "FAILED: no $out/html/index.html"; exit 1; }
echo "API reference: $out/html/index.html"

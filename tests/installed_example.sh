#!/usr/bin/env bash
# The installed-package test: scripts/diff-gate.sh builds examples/tinymesh-adapter against
# `cmake --install` of this build; the clean library must give no finding, the planted bug
# one finding with a short reproducer.
set -euo pipefail
src=$1 build=$2 work=$3
rm -rf "$work"
mkdir -p "$work"
"$src/scripts/diff-gate.sh" "$build" "$src/examples/tinymesh-adapter" 3 "$work/clean"
echo "clean tinymesh: no finding (exit 0)"
set +e
"$src/scripts/diff-gate.sh" "$build" "$src/examples/tinymesh-adapter" 3 "$work/bug" --plant-bug
status=$?
set -e
[[ $status -eq 1 ]] || { echo "planted bug: expected exit 1, got $status" >&2; exit 1; }
repro=$(find "$work/bug/tinymesh" -name '*.ops' | head -n 1)
[[ -n "$repro" ]] || { echo "planted bug: no reproducer written" >&2; exit 1; }
ops=$(grep -c -v -e '^#' -e '^?' -e '^topofuzz-ops' "$repro")
[[ $ops -le 6 ]] || { echo "planted bug: reproducer has $ops operators, expected at most 6" >&2; exit 1; }
python3 -c "import json,sys; j=json.load(open('$work/bug/index.json')); assert j['findings'][0]['library']=='tinymesh', j" 
echo "planted bug: found, reproducer $repro with $ops operators"

#!/usr/bin/env bash
# The installed-package test: scripts/diff-gate.sh builds examples/tinymesh-adapter's plugin
# against `cmake --install` of this build and runs `topofuzz diff --adapter` on it; the clean
# library must give no finding, the planted bug (plugin option plant-bug) one finding with a
# short reproducer, and that reproducer's own `# replay:` line must reproduce it (exit 1).
#
#   tests/installed_example.sh SOURCE_DIR TOPOFUZZ_BUILD WORK_DIR
set -euo pipefail
src=$1 build=$2 work=$3
fail() { echo "$*" >&2; exit 1; }
rm -rf "$work"
mkdir -p "$work"
gate=$src/scripts/diff-gate.sh
"$gate" "$build" "$src/examples/tinymesh-adapter" 3 "$work/clean"
echo "clean tinymesh: no finding (exit 0)"
set +e
TOPOFUZZ_PLUGIN_OPTIONS=plant-bug "$gate" "$build" "$src/examples/tinymesh-adapter" 3 "$work/bug"
status=$?
set -e
[[ $status -eq 1 ]] || fail "planted bug: expected exit 1, got $status"
repro=$(find "$work/bug/tinymesh" -name '*.ops' | head -n 1)
[[ -n "$repro" ]] || fail "planted bug: no reproducer written"
ops=$(grep -c -v -e '^#' -e '^?' -e '^topofuzz-ops' "$repro")
[[ $ops -le 6 ]] || fail "planted bug: reproducer has $ops operators, expected at most 6"
python3 -c "import json,sys; j=json.load(open(sys.argv[1])); assert j['findings'][0]['library']=='tinymesh', j" \
  "$work/bug/index.json"
echo "planted bug: found, reproducer $repro with $ops operators"

# The reproducer's replay line, run with the installed topofuzz the gate made.
line=$(sed -n 's/^# replay: //p' "$repro" | head -n 1)
[[ $line == "topofuzz diff "* ]] || fail "planted bug: no '# replay: topofuzz diff …' line in $repro"
[[ $line == *"--adapter "* ]] ||
  fail "planted bug: the replay line does not load the plugin (--adapter): '$line'"
args=${line#topofuzz diff }
args=${args//THIS_FILE/$(printf '%q' "$repro")}
eval "set -- $args"  # the line is shell words (the engine quotes paths that need it)
set +e
"$work/bug/.gate/prefix/bin/topofuzz" diff "$@"
status=$?
set -e
[[ $status -eq 1 ]] || fail "planted bug: the replay line '$line' gave exit $status, expected 1"
echo "planted bug: its replay line reproduces it (exit 1)"

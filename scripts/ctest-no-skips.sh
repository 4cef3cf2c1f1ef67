#!/usr/bin/env bash
# Runs ctest on a preset's build and fails when any test was skipped or did not run: in CI a
# test that cannot run is a failure, not a pass. Each such test is named with its reason
# (the lines of its output that say why). Usage: scripts/ctest-no-skips.sh PRESET [ctest args]
set -uo pipefail
preset=${1:?usage: scripts/ctest-no-skips.sh PRESET [ctest arguments]}
shift
here=$(cd "$(dirname "$0")/.." && pwd)
cd "$here"
log=build/$preset/ctest.log
mkdir -p "build/$preset"
ctest --preset "$preset" "$@" 2>&1 | tee "$log"
rc=${PIPESTATUS[0]}
[ "$rc" -eq 0 ] || exit "$rc"
# "  12/280 Test  #12: name ....***Skipped" and "(Disabled)" / "***Not Run" lines
mapfile -t skipped < <(grep -E '\*\*\*Skipped|\(Disabled\)|\*\*\*Not Run' "$log" |
                        sed -E 's/^.*Test +#[0-9]+: ([^ ]+) .*$/\1/' | sort -u)
if [ "${#skipped[@]}" -gt 0 ]; then
  echo "ctest-no-skips: ${#skipped[@]} test(s) of preset $preset did not run; CI allows no skip:"
  for t in "${skipped[@]}"; do
    why=$(ctest --preset "$preset" -R "^${t//./\\.}\$" -V 2>&1 | grep -iE 'skip|not run|disabled' |
          grep -v -E 'tests? (passed|failed)|Total Test' | head -3 | sed 's/^/      /')
    echo "  - $t"
    [ -n "$why" ] && echo "$why"
  done
  exit 1
fi

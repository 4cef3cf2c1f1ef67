#!/usr/bin/env bash
# The differential CI gate of a mesh library's own repository, as examples/github-actions
# runs it (and as topofuzz's own CI runs it on examples/tinymesh-adapter):
#   1. install topofuzz as a CMake package from its build tree,
#   2. configure and build the library's adapter project against it (find_package(topofuzz)),
#   3. run the adapter's differential campaign for a set time, findings in OUT.
# Exit status: the campaign's (0 no finding, 1 findings, 2 usage or build error).
#
#   scripts/diff-gate.sh TOPOFUZZ_BUILD ADAPTER_PROJECT SECONDS OUT [campaign arguments…]
set -euo pipefail
if [[ $# -lt 4 ]]; then
  echo "usage: $0 TOPOFUZZ_BUILD ADAPTER_PROJECT SECONDS OUT [campaign arguments…]" >&2
  exit 2
fi
build=$1 project=$2 seconds=$3 out=$4
shift 4
work=$(mkdir -p "$out" && cd "$out" && pwd)/.gate
prefix=$work/prefix
cxx=$(sed -n 's/^CMAKE_CXX_COMPILER:[A-Z]*=//p' "$build/CMakeCache.txt")
cmake --install "$build" --prefix "$prefix" >"$work.install.log" 2>&1 || { cat "$work.install.log" >&2; exit 2; }
cmake -S "$project" -B "$work/build" -G Ninja -DCMAKE_BUILD_TYPE=Release -DCMAKE_PREFIX_PATH="$prefix" \
  -DCMAKE_CXX_COMPILER="$cxx" >"$work.configure.log" 2>&1 || { cat "$work.configure.log" >&2; exit 2; }
cmake --build "$work/build" >"$work.build.log" 2>&1 || { cat "$work.build.log" >&2; exit 2; }
exe=$(find "$work/build" -maxdepth 1 -type f -executable -name '*_diff' | head -n 1)
[[ -n "$exe" ]] || { echo "$project: no *_diff executable was built" >&2; exit 2; }
set +e
"$exe" --seconds "$seconds" --out "$out" "$@"
status=$?
set -e
exit $status

#!/usr/bin/env bash
# The differential CI gate of a mesh library's own repository, as examples/github-actions
# runs it (and as topofuzz's own CI runs it on examples/tinymesh-adapter):
#   1. install topofuzz as a CMake package from its build tree (into OUT/.gate/prefix),
#   2. configure and build the library's adapter project against it (find_package(topofuzz));
#      it must build one adapter plugin, a *.so in the top level of its build folder,
#   3. run `topofuzz diff --adapter PLUGIN` from that prefix for a set time, any finding
#      failing the gate, findings in OUT.
# Exit status: topofuzz diff's (0 no finding, 1 findings, 2 usage, build or plugin error).
#
#   scripts/diff-gate.sh TOPOFUZZ_BUILD ADAPTER_PROJECT SECONDS OUT [diff arguments…]
#
# TOPOFUZZ_PLUGIN_OPTIONS, when set, is passed to the plugin (`--adapter PLUGIN:OPTIONS`),
# e.g. TOPOFUZZ_PLUGIN_OPTIONS=plant-bug for examples/tinymesh-adapter. Paths may be relative
# to the current directory.
set -euo pipefail
if [[ $# -lt 4 ]]; then
  echo "usage: $0 TOPOFUZZ_BUILD ADAPTER_PROJECT SECONDS OUT [diff arguments…]" >&2
  exit 2
fi
build=$1 project=$2 seconds=$3 out=$4
shift 4
[[ -f "$build/CMakeCache.txt" ]] || { echo "$0: $build is not a configured topofuzz build" >&2; exit 2; }
[[ -f "$project/CMakeLists.txt" ]] || { echo "$0: $project has no CMakeLists.txt" >&2; exit 2; }
build=$(cd "$build" && pwd) project=$(cd "$project" && pwd)
out=$(mkdir -p "$out" && cd "$out" && pwd)
work=$out/.gate
prefix=$work/prefix
mkdir -p "$work"
log() { cat "$work/$1.log" >&2; exit 2; }
cxx=$(sed -n 's/^CMAKE_CXX_COMPILER:[A-Z]*=//p' "$build/CMakeCache.txt")
cmake --install "$build" --prefix "$prefix" >"$work/install.log" 2>&1 || log install
cmake -S "$project" -B "$work/build" -G Ninja -DCMAKE_BUILD_TYPE=Release -DCMAKE_PREFIX_PATH="$prefix" \
  -DCMAKE_CXX_COMPILER="$cxx" >"$work/configure.log" 2>&1 || log configure
cmake --build "$work/build" >"$work/build.log" 2>&1 || log build
mapfile -t plugins < <(find "$work/build" -maxdepth 1 -type f -name '*.so' | sort)
if [[ ${#plugins[@]} -ne 1 ]]; then
  echo "$project: expected one adapter plugin (*.so) in the top level of its build folder," \
    "found ${#plugins[@]}: ${plugins[*]:-none}" >&2
  exit 2
fi
plugin=${plugins[0]}
set +e
"$prefix/bin/topofuzz" diff --adapter "$plugin${TOPOFUZZ_PLUGIN_OPTIONS:+:$TOPOFUZZ_PLUGIN_OPTIONS}" \
  --seconds "$seconds" --out "$out" --fail-on-any --no-validators "$@"
status=$?
set -e
exit $status

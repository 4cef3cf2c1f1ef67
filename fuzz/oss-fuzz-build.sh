#!/usr/bin/env bash
# Builds the fuzz targets the OSS-Fuzz / ClusterFuzzLite way: honours $CC $CXX $CFLAGS
# $CXXFLAGS $LIB_FUZZING_ENGINE $OUT (and $SRC, the folder that holds the checkout), and
# puts each target with its seed corpus (<target>_seed_corpus.zip), dictionary and .options
# file into $OUT. .clusterfuzzlite/build.sh calls it; `make fuzz-smoke` runs it locally with
# the variables set the way OSS-Fuzz sets them.
set -euo pipefail
here=$(cd "$(dirname "$0")/.." && pwd)
: "${CXX:?}" "${LIB_FUZZING_ENGINE:?}" "${OUT:?}"
build=${TOPOFUZZ_OSS_BUILD_DIR:-$here/build/oss-fuzz}
# The differential target needs CGAL and OpenMesh headers (Debian: libcgal-dev, libopenmesh-dev).
targets="ops_fuzzer parse_ops_fuzzer parse_off_fuzzer parse_obj_fuzzer parse_ply_fuzzer parse_stl_fuzzer"
adapters=OFF
if [ -f /usr/include/CGAL/Surface_mesh.h ] && [ -d /usr/include/OpenMesh ] &&
  [ -f /usr/include/nlohmann/json.hpp ]; then
  adapters=ON
fi
adapters=${TOPOFUZZ_OSS_ADAPTERS:-$adapters}  # tests force OFF to build as the OSS-Fuzz image does
[ "$adapters" = ON ] && targets="$targets diff_fuzzer native_fuzzer"
# The command-line target needs CLI11 and nlohmann-json (not in the OSS-Fuzz image).
cli=OFF
if [ "$adapters" = ON ] && [ -f /usr/include/CLI/CLI.hpp ]; then
  cli=ON
  targets="$targets cli_fuzzer"
fi
mkdir -p "$(dirname "$build")"  # a fresh checkout has no build/
# shellcheck disable=SC2086 # TOPOFUZZ_OSS_CMAKE_ARGS is a list of words
cmake -S "$here" -B "$build" -G Ninja ${TOPOFUZZ_OSS_CMAKE_ARGS:-} \
  -DCMAKE_BUILD_TYPE=Release \
  -DCMAKE_C_COMPILER="${CC:-clang}" -DCMAKE_CXX_COMPILER="$CXX" \
  -DCMAKE_C_FLAGS="${CFLAGS:-}" -DCMAKE_CXX_FLAGS="${CXXFLAGS:-}" \
  -DTOPOFUZZ_FUZZ=ON -DTOPOFUZZ_FUZZ_INSTRUMENT="" -DTOPOFUZZ_FUZZ_ENGINE="$LIB_FUZZING_ENGINE" \
  -DTOPOFUZZ_BUILD_TESTS=OFF -DTOPOFUZZ_BUILD_CLI=$cli -DTOPOFUZZ_BUILD_ADAPTERS=$adapters \
  -DTOPOFUZZ_BUILD_DIFF=$adapters \
  -DTOPOFUZZ_WERROR=OFF > "$build.configure.log" || { cat "$build.configure.log"; exit 1; }
# shellcheck disable=SC2086
cmake --build "$build" --parallel "$(nproc)" --target $targets
mkdir -p "$OUT"
for target in $targets; do
  cp "$build/fuzz/targets/$target" "$OUT/"
  name=${target#parse_}
  name=${name%_fuzzer}
  [ "$target" = ops_fuzzer ] && name=ops_fuzzer
  [ "$target" = diff_fuzzer ] && name=diff_fuzzer
  [ "$target" = native_fuzzer ] && name=native_fuzzer
  [ "$target" = cli_fuzzer ] && name=cli_fuzzer
  [ -f "$here/fuzz/dict/$name.dict" ] && cp "$here/fuzz/dict/$name.dict" "$OUT/$target.dict"
  [ -f "$here/fuzz/dict/$target.options" ] && cp "$here/fuzz/dict/$target.options" "$OUT/$target.options"
  python3 - "$here" "$name" "$OUT/${target}_seed_corpus.zip" <<'PY'
import os, sys, zipfile
here, name, zip_path = sys.argv[1:4]
with zipfile.ZipFile(zip_path, "w") as z:
    for kind in ("seeds", "regressions"):
        folder = os.path.join(here, "corpus", kind, name)
        if os.path.isdir(folder):
            for f in sorted(os.listdir(folder)):
                z.write(os.path.join(folder, f), f"{kind}-{f}")
PY
done
echo "oss-fuzz-build: targets in $OUT"

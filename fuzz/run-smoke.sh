#!/usr/bin/env bash
# Runs every libFuzzer target of build/fuzz on a scratch copy of its seed corpus plus the
# regression reproducers: a fixed seed and a fixed number of runs (100,000 per parser target,
# 2,000 for ops_fuzzer, diff_fuzzer and native_fuzzer, 3,000 for cli_fuzzer), so a CI verdict reproduces exactly, capped at SECONDS (default 60) per
# target. Any crash, leak, timeout or oracle finding fails, and the reproducer is printed in
# the log (and kept under build/fuzz/findings/). Longer, randomised runs: see the README.
set -euo pipefail
cd "$(dirname "$0")/.."
seconds=${1:-60}
bin=${TOPOFUZZ_FUZZ_BIN:-build/fuzz/fuzz/targets}
out=build/fuzz/findings
mkdir -p "$out"
status=0
summary=""
targets="ops_fuzzer parse_ops_fuzzer parse_off_fuzzer parse_obj_fuzzer parse_ply_fuzzer parse_stl_fuzzer"
[ -x "$bin/diff_fuzzer" ] && targets="$targets diff_fuzzer"
[ -x "$bin/native_fuzzer" ] && targets="$targets native_fuzzer"
[ -x "$bin/cli_fuzzer" ] && targets="$targets cli_fuzzer"
for target in $targets; do
  name=${target#parse_}
  name=${name%_fuzzer}
  [ "$target" = ops_fuzzer ] && name=ops_fuzzer
  [ "$target" = diff_fuzzer ] && name=diff_fuzzer
  [ "$target" = native_fuzzer ] && name=native_fuzzer
  [ "$target" = cli_fuzzer ] && name=cli_fuzzer
  work=$(mktemp -d)
  cp -r corpus/seeds/"$name"/. "$work"/ 2>/dev/null || true
  [ -d corpus/regressions/"$name" ] && cp -r corpus/regressions/"$name"/. "$work"/
  dict=()
  [ -f fuzz/dict/"$name".dict ] && dict=(-dict=fuzz/dict/"$name".dict)
  log="$out/$target.log"
  runs=100000
  [ "$target" = ops_fuzzer ] && runs=2000
  [ "$target" = diff_fuzzer ] && runs=2000
  [ "$target" = native_fuzzer ] && runs=2000
  [ "$target" = cli_fuzzer ] && runs=3000
  if "$bin/$target" "${dict[@]}" -seed=1 -runs="$runs" -max_total_time="$seconds" -max_len=4096 -timeout=10 -rss_limit_mb=2048 \
       -artifact_prefix="$out/$target-" -print_final_stats=1 "$work" > "$log" 2>&1; then
    runs=$(grep -Eo 'stat::number_of_executed_units: *[0-9]+' "$log" | grep -Eo '[0-9]+$' || echo 0)
    summary+=$(printf '%-18s ok   %8s runs' "$target" "$runs")$'\n'
  else
    status=1
    summary+=$(printf '%-18s FINDING (see %s)' "$target" "$log")$'\n'
    echo "== $target found something; its log:"
    tail -n 60 "$log"
    for a in "$out/$target"-*; do
      [ -f "$a" ] && { echo "== reproducer $a (base64):"; base64 "$a"; }
    done
  fi
  rm -rf "$work"
done
printf '%s' "$summary"
exit $status

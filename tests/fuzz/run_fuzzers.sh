#!/usr/bin/env bash
# Runs every libFuzzer target for a bounded time, seeded with the hostile-input corpus (tests/data/bad/).
# A crash, a sanitizer report, a leak or an input taking over 10 s fails the run; libFuzzer writes the input
# (crash-*, timeout-*, leak-*) into the current folder: add it to tests/data/bad/ with its expected message.
# usage: run_fuzzers.sh FUZZ_BIN_DIR SECONDS_PER_TARGET
set -euo pipefail
bin="$1"
seconds="${2:-30}"
here="$(cd "$(dirname "${BASH_SOURCE[0]}")/../.." && pwd)"
bad="$here/tests/data/bad"
work="$(mktemp -d)"
trap 'rm -rf "$work"' EXIT
export ASAN_OPTIONS=detect_leaks=1:abort_on_error=1:halt_on_error=1
export UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1
run() {  # target seed-folders...
  local target="$1"
  shift
  mkdir -p "$work/$target"
  echo "-- $target (${seconds} s)"
  local rc=0
  "$bin/$target" -max_total_time="$seconds" -timeout=10 -rss_limit_mb=2048 -max_len=65536 -print_final_stats=1 \
    "$work/$target" "$@" >"$work/$target.log" 2>&1 || rc=$?
  grep -E "^(stat::number_of_executed_units|stat::peak_rss_mb|stat::new_units_added)" "$work/$target.log" || true
  if [ "$rc" -ne 0 ]; then
    tail -40 "$work/$target.log"
    return "$rc"
  fi
}
run fuzz_mesh_off "$bad/off" "$bad/base"
run fuzz_mesh_obj "$bad/obj"
run fuzz_mesh_ply "$bad/ply"
run fuzz_mesh_stl "$bad/stl"
run fuzz_skeleton "$bad/skeleton"
run fuzz_text_files "$bad/constraints" "$bad/attachment"
run fuzz_project "$bad/zoo"

#!/usr/bin/env bash
# Runs one libFuzzer target of the `fuzz` preset (docs/fuzzing.md):
#   tests/fuzz/run_fuzz.sh TARGET [-runs=N | -max_total_time=S] [libFuzzer flags]
# The working corpus grows in build/fuzz/corpus/TARGET (seeded from the
# committed corpus and the project's own files); a finding lands in
# build/fuzz/findings/TARGET/ — fix it, then copy it into
# tests/fuzz/corpus/TARGET/ as regression-<what>, so ctest replays it.
# A hang is an input over 1 s; an unbounded allocation one over 1 GB.
set -euo pipefail
cd "$(dirname "$0")/../.."
target=$1
shift
bin=build/fuzz/tests/fuzz/$target
[ -x "$bin" ] || { echo "run_fuzz: build it first: cmake --preset fuzz && cmake --build --preset fuzz" >&2; exit 2; }
declare -A seeds=(
  [case_spec_fuzz]="cases client/python/examples"
  [history_csv_fuzz]="cases/histories"
  [plot3d_fuzz]=""
  [daemon_config_fuzz]="deploy"
  [web_query_fuzz]="")
work=build/fuzz/corpus/$target
findings=build/fuzz/findings/$target
mkdir -p "$work" "$findings"
extra=()
[ -f "tests/fuzz/$target.dict" ] && extra+=("-dict=tests/fuzz/$target.dict")
[ "$target" = case_spec_fuzz ] && extra+=("-dict=tests/fuzz/case_spec.dict")
# shellcheck disable=SC2086
exec "$bin" "$work" "tests/fuzz/corpus/$target" ${seeds[$target]} \
  -timeout=1 -rss_limit_mb=2048 -malloc_limit_mb=1024 \
  -artifact_prefix="$findings/" -print_final_stats=1 "${extra[@]}" "$@"

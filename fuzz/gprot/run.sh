#!/usr/bin/env bash
# Fuzzing runs of tkml_fuzz_gprot on one core (N cores with -fork=N): run.sh SECONDS [extra libFuzzer flags]
#   TKML_FUZZ_GPROT_BIN   the target (default: build-fuzz/fuzz/gprot/tkml_fuzz_gprot of this tree)
#   TKML_FUZZ_GPROT_WORK  working directory: the growing corpus and any crash-* file (default: /tmp/tkml-fuzz-gprot)
# Starts from the committed seed corpus (left untouched), prints executions and their rate at the end, and exits
# non-zero on a failed property, a sanitizer report or a crash (the input that found it is kept as $WORK/crash-*;
# `tkml_fuzz_gprot $WORK/crash-*` replays it and prints the options as a gprot command line).
set -euo pipefail
here="$(cd "$(dirname "$0")" && pwd)"
seconds="${1:?usage: run.sh SECONDS [libFuzzer flags]}"
shift
bin="${TKML_FUZZ_GPROT_BIN:-$here/../../build-fuzz/fuzz/gprot/tkml_fuzz_gprot}"
work="${TKML_FUZZ_GPROT_WORK:-/tmp/tkml-fuzz-gprot}"
mkdir -p "$work/corpus"
cp -n "$here"/corpus/* "$work/corpus/" 2>/dev/null || true
log="$work/run-$(date +%Y%m%d-%H%M%S).log"
echo "tkml_fuzz_gprot for ${seconds}s ($*), corpus $work/corpus, log $log"
status=0
# No allocation stacks in ASan's bookkeeping (a sixth of the time per execution goes to recording them); replay a
# crash-* file with ASAN_OPTIONS= to see them in a report.
export ASAN_OPTIONS="${ASAN_OPTIONS:-malloc_context_size=0}"
# Inputs up to 256 bytes: 8 option bytes and a batch file of one to some ten lines (a matrix in %a is about 200
# bytes). Every property is a property of each line and of the run, so short inputs lose none, and they cost a
# third of the time of 1 KiB ones; long lines are reached through the small line limits the options can set.
"$bin" -max_total_time="$seconds" -print_final_stats=1 -max_len=256 -timeout=10 -rss_limit_mb=2048 \
  -artifact_prefix="$work/" "$@" "$work/corpus" >"$log" 2>&1 || status=$?
grep -E '^stat::number_of_executed_units|^stat::average_exec_per_sec|^stat::new_units_added|^Done ' "$log" || true
if [ "$status" -ne 0 ]; then
  echo "tkml_fuzz_gprot FAILED (exit $status); the report:" >&2
  grep -A12 -E 'PROPERTY FAILED|ERROR: |runtime error' "$log" | head -60 >&2 || tail -40 "$log" >&2
  exit "$status"
fi

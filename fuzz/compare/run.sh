#!/usr/bin/env bash
# Longer local fuzzing runs of tkml_fuzz on ONE core: run.sh SECONDS [extra libFuzzer flags]
#   TKML_FUZZ_BIN   the target (default: build-fuzz/fuzz/compare/tkml_fuzz of this tree)
#   TKML_FUZZ_WORK  working directory: the growing corpus and any crash-* file (default: /tmp/tkml-fuzz)
# Starts from the committed seed corpus (left untouched), prints executions and calls at the end, and exits
# non-zero on a difference or a sanitizer report (the input that found it is kept as $WORK/crash-*).
set -euo pipefail
here="$(cd "$(dirname "$0")" && pwd)"
seconds="${1:?usage: run.sh SECONDS [libFuzzer flags]}"
shift
bin="${TKML_FUZZ_BIN:-$here/../../build-fuzz/fuzz/compare/tkml_fuzz}"
work="${TKML_FUZZ_WORK:-/tmp/tkml-fuzz}"
mkdir -p "$work/corpus"
cp -n "$here"/corpus/* "$work/corpus/" 2>/dev/null || true
log="$work/run-$(date +%Y%m%d-%H%M%S).log"
echo "tkml_fuzz for ${seconds}s on one core, corpus $work/corpus, log $log"
# allocator_may_return_null: a request beyond the address space (Standard::Allocate(1 << 62)) or an alignment
# posix_memalign refuses (Standard::AllocateAligned) fails with a null pointer, as without ASan, and the cases
# compare what each side makes of it, instead of ASan ending the run.
export ASAN_OPTIONS="allocator_may_return_null=1${ASAN_OPTIONS:+:$ASAN_OPTIONS}"
status=0
# A record is one call and libFuzzer's own cost per execution is several calls' worth, so inputs are kept
# long: up to 8 KiB at once (-len_control=0) and not cut down when a shorter one gives the same coverage.
"$bin" -max_total_time="$seconds" -print_final_stats=1 -max_len=8192 -len_control=0 -reduce_inputs=0 \
  -timeout=10 -rss_limit_mb=2048 \
  -artifact_prefix="$work/" "$@" "$work/corpus" >"$log" 2>&1 || status=$?
grep -E '^tkml_fuzz (final|at the difference)|^stat::number_of_executed_units|^stat::average_exec_per_sec' "$log" || true
if [ "$status" -ne 0 ]; then
  echo "tkml_fuzz FAILED (exit $status); the report:" >&2
  grep -B2 -A12 -E 'DIFFERENCE|ERROR: |runtime error' "$log" | head -60 >&2 || tail -40 "$log" >&2
  exit "$status"
fi

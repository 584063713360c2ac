#!/usr/bin/env bash
# The batch benchmark in one run: bench/batch/run.sh [--build DIR] [--out DIR] [--update-docs]
#   --build DIR     an existing build tree to build tkml_bench_batch in (default: a Release tree, g++, user code
#                   -O3 as CMake's Release gives it, under --out)
#   --out DIR       where the JSON and the table go (default /tmp/tkml-bench-batch)
#   --update-docs   writes the table into README.md and docs/performance.md (between bench:batch markers)
# Three repetitions of every case (bench/batch/BenchBatch_Arrays.hxx lists them), the medians reported by
# bench/batch/report.py. Run it on a quiet machine: the figures are times.
set -euo pipefail
here="$(cd "$(dirname "$0")" && pwd)"
root="$(cd "$here/../.." && pwd)"
out=/tmp/tkml-bench-batch
build=""
docs=()
while [ $# -gt 0 ]; do
  case "$1" in
    --build) build="$2"; shift 2 ;;
    --out) out="$2"; shift 2 ;;
    --update-docs) docs=(--update-docs "$root/README.md" "$root/docs/performance.md"); shift ;;
    -h|--help) sed -n '2,9p' "$0"; exit 0 ;;
    *) echo "run.sh: unknown argument '$1' (see --help)" >&2; exit 2 ;;
  esac
done
mkdir -p "$out"
if [ -z "$build" ]; then
  build="$out/build"
  cmake -S "$root" -B "$build" -DCMAKE_BUILD_TYPE=Release -DTKMATHLITE_BUILD_BENCH=ON > "$out/configure.log" 2>&1
fi
cmake --build "$build" -j2 --target tkml_bench_batch > "$out/build.log" 2>&1 \
  || { tail -30 "$out/build.log" >&2; exit 1; }
"$build/bench/batch/tkml_bench_batch" --benchmark_repetitions=3 --benchmark_min_time=0.2 \
  --benchmark_report_aggregates_only=true --benchmark_out_format=json --benchmark_out="$out/results.json" \
  > "$out/console.txt" 2>&1 || { tail -30 "$out/console.txt" >&2; exit 1; }
python3 "$here/report.py" "$out/results.json" --markdown "$out/report.md" "${docs[@]}"

#!/usr/bin/env bash
# CI step: build the benchmarks (OCCT and the clone side by side) and run every one of them briefly, as a
# smoke test: each member runs on both sides, the instruction-count driver runs too. No timing is
# asserted here (CI machines are too noisy); compare/bench/run.sh is the measurement.
# Takes about 2 minutes on 2 cores (most of it the LTO build of tkml_bench).
set -euo pipefail
cd "$(dirname "$0")/../.."

export DEBIAN_FRONTEND=noninteractive
apt-get install -y -qq --no-install-recommends libbenchmark-dev >/dev/null

build="${BUILD_DIR:-build}"   # the tree .ci/run configured; BUILD_DIR to try the step elsewhere
cmake -S . -B "$build" -DCMAKE_BUILD_TYPE=Release -DTKMATHLITE_BUILD_BENCH=ON >/dev/null
cmake --build "$build" -j2 --target tkml_bench >/dev/null
bench="$build/compare/bench/tkml_bench"

members=$("$bench" --list | wc -l)
if [ "$members" -lt 100 ]; then
  echo "tkml_bench lists only $members members" >&2
  exit 1
fi
# One short run of every benchmark on both sides (min_time tiny: a handful of iterations each).
"$bench" --benchmark_min_time=0.0001 --benchmark_filter=. --benchmark_format=json > "$build/compare/bench/smoke.json"
runs=$(grep -c '"run_type": "iteration"' "$build/compare/bench/smoke.json")
if [ "$runs" -ne $((2 * members)) ]; then
  echo "expected $((2 * members)) benchmark runs (both sides of $members members), got $runs" >&2
  exit 1
fi
# The instruction-count driver: a few calls of every member on both sides.
"$bench" --icount=16 >/dev/null
echo "benchmarks: $members members, both sides, a few iterations each, and the counting driver"

#!/usr/bin/env bash
# CI step: build the benchmarks (OCCT and the clone side by side; tkml_bench with the "core" cases,
# tkml_bench_coverage with the "coverage" ones) and run every one of them briefly, as a smoke test: each
# member runs on both sides, the instruction-count driver runs too. No timing is asserted here (CI
# machines are too noisy); bench/run.sh is the measurement.
# Takes about 2 minutes on 2 cores (most of it the LTO builds of the two executables).
set -euo pipefail
cd "$(dirname "$0")/../.."

export DEBIAN_FRONTEND=noninteractive
apt-get install -y -qq --no-install-recommends libbenchmark-dev >/dev/null

build="${BUILD_DIR:-build}"   # the tree .ci/run configured; BUILD_DIR to try the step elsewhere
cmake -S . -B "$build" -DCMAKE_BUILD_TYPE=Release -DTKMATHLITE_BUILD_BENCH=ON >/dev/null
dir="$build/bench"
total=0
# Two executables, one per group of cases (bench/Bench_Cases.cxx says why), each smoke-tested;
# each with the least number of members it must list.
for spec in tkml_bench:100 tkml_bench_coverage:50; do
  bench="${spec%:*}"
  cmake --build "$build" -j2 --target "$bench" >/dev/null
  members=$("$dir/$bench" --list | wc -l)
  if [ "$members" -lt "${spec#*:}" ]; then
    echo "$bench lists only $members members" >&2
    exit 1
  fi
  # One short run of every benchmark on both sides (min_time tiny: a handful of iterations each).
  "$dir/$bench" --benchmark_min_time=0.0001 --benchmark_filter=. --benchmark_format=json > "$dir/smoke-$bench.json"
  runs=$(grep -c '"run_type": "iteration"' "$dir/smoke-$bench.json")
  if [ "$runs" -ne $((2 * members)) ]; then
    echo "$bench: expected $((2 * members)) benchmark runs (both sides of $members members), got $runs" >&2
    exit 1
  fi
  # The instruction-count driver: a few calls of every member on both sides.
  "$dir/$bench" --icount=16 >/dev/null
  echo "$bench: $members members, both sides, a few iterations each, and the counting driver"
  total=$((total + members))
done
# Together they cover every member once: no member in both, none lost.
listed=$(for bench in tkml_bench tkml_bench_coverage; do "$dir/$bench" --list; done | cut -f2 | sort -u | wc -l)
if [ "$listed" -ne "$total" ] || [ "$total" -lt 150 ]; then
  echo "the two executables list $total members, $listed distinct" >&2
  exit 1
fi
echo "benchmarks: $total members in both executables"

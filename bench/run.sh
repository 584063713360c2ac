#!/usr/bin/env bash
# TKMath-lite benchmarks: OCCT against the clone, per member, timed and counted.
#
#   bench/run.sh [build-dir]      (default: build-bench at the top of the tree)
#
# 1. builds tkml_bench (the "core" cases) and tkml_bench_coverage (the "coverage" ones; apart so that
#    neither changes how the other is optimised, see Bench_Cases.cxx) in the given build tree (Release,
#    the library's own flags);
# 2. times every member on both sides with Google Benchmark, PASSES whole passes of both executables
#    (the two sides of a member run next to each other), keeping the smallest CPU time per side: the
#    least disturbed run;
# 3. counts instructions per call with callgrind (ICOUNT_CALLS calls per member and side, one valgrind
#    run per executable), which no other load on the machine can disturb;
# 4. prints one table of all the members (time and instruction ratios OCCT/clone, geometric means over
#    all members and over each group: "core" and "coverage") and, with gnuplot, draws the per-member
#    ratio chart into docs/bench-ratio.png.
# Environment: PASSES (3), MIN_TIME (0.1 s per benchmark and pass), ICOUNT_CALLS (2000),
# SKIP_CALLGRIND=1, SKIP_PLOT=1, PNG (docs/bench-ratio.png).
set -euo pipefail
here="$(cd "$(dirname "$0")" && pwd)"
root="$(cd "$here/.." && pwd)"
build="${1:-$root/build-bench}"
passes="${PASSES:-3}"
min_time="${MIN_TIME:-0.1}"
calls="${ICOUNT_CALLS:-2000}"
png="${PNG:-$root/docs/bench-ratio.png}"

if [ ! -f "$build/CMakeCache.txt" ]; then
  cmake -S "$root" -B "$build" -DCMAKE_BUILD_TYPE=Release >/dev/null
fi
benches=(tkml_bench tkml_bench_coverage)
# One target per call: should the first one regenerate the build files, the second is then known.
for bench in "${benches[@]}"; do
  cmake --build "$build" -j2 --target "$bench" >/dev/null
done
dir="$build/bench"
out="$dir/results"
mkdir -p "$out"
rm -f "$out"/pass*.json "$out"/pass*.txt "$out"/callgrind*   # an older run's, which analyse.py must not mix in

: > "$out/members.tsv"
for bench in "${benches[@]}"; do
  "$dir/$bench" --list >> "$out/members.tsv"
done
echo "== $(wc -l < "$out/members.tsv") members, $passes timed passes of ${min_time}s per benchmark, $calls counted calls"

json_args=()
for pass in $(seq 1 "$passes"); do
  for bench in "${benches[@]}"; do
    "$dir/$bench" --benchmark_min_time="$min_time" --benchmark_format=console --benchmark_out_format=json \
                  --benchmark_out="$out/pass$pass-$bench.json" > "$out/pass$pass-$bench.txt" 2>&1
    json_args+=(--json "$out/pass$pass-$bench.json")
  done
done

cg_args=()
if [ "${SKIP_CALLGRIND:-0}" != 1 ] && command -v valgrind >/dev/null; then
  for bench in "${benches[@]}"; do
    valgrind --tool=callgrind --collect-atstart=no --callgrind-out-file="$out/callgrind-$bench.out" \
             "$dir/$bench" --icount="$calls" > "$out/callgrind-$bench.log" 2>&1
    callgrind_annotate --inclusive=yes --threshold=100 "$out/callgrind-$bench.out" > "$out/callgrind-$bench.txt"
    cg_args+=(--callgrind "$out/callgrind-$bench.txt")
  done
  cg_args+=(--calls "$calls")
fi

python3 "$here/analyse.py" --list "$out/members.tsv" "${json_args[@]}" "${cg_args[@]}" \
        --markdown "$out/table.md" --plot-data "$out/ratio.dat"

if [ "${SKIP_PLOT:-0}" != 1 ] && command -v gnuplot >/dev/null; then
  gnuplot -e "datafile='$out/ratio.dat'; outfile='$png'" "$here/ratio.gp"
  echo "chart: $png"
fi
echo "table: $out/table.md"

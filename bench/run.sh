#!/usr/bin/env bash
# TKMath-lite benchmarks: OCCT against the clone (and Eigen where it has the same operation), per member,
# timed and counted, in the builds users make, all of them side by side in one report.
#
#   bench/run.sh [--builds NAME,NAME,...] [--work DIR] [--reuse NAME=BUILD_DIR] [--update-docs]
#              [--check-instructions [--check-builds NAME,...]]
#
# 1. configures and builds tkml_bench once per user build (below; a tree each under --work, default
#    build-bench/ at the top of the tree): the library as it ships (its own flags, no LTO objects), the
#    user-side code (the case files, OCCT's side and the clone's side from the same source, and Eigen's)
#    with the user build's flags; --reuse takes an existing tree for a build (its configuration must match);
# 2. times every member on every side with Google Benchmark, PASSES whole passes, each pass running every
#    build in turn (so that a change of the machine's load falls on all of them alike; the sides of a
#    member run next to each other), keeping the smallest CPU time per side: the least disturbed run;
# 3. counts instructions per call with callgrind (ICOUNT_CALLS calls per member and side), which no other
#    load on the machine can disturb;
# 4. prints the targets per build and writes the report (bench/analyse.py); with --update-docs, the generated
#    blocks of docs/performance.md and README.md; with gnuplot, the charts docs/bench-ratio.png (every member,
#    every build) and docs/bench-eigen.png (OCCT, the clone and Eigen).
# Environment: PASSES (3), MIN_TIME (0.1 s per benchmark and pass), ICOUNT_CALLS (2000), SKIP_TIMING=1,
# SKIP_CALLGRIND=1, SKIP_PLOT=1, DOCS (the docs directory the charts go to).
set -euo pipefail
here="$(cd "$(dirname "$0")" && pwd)"
root="$(cd "$here/.." && pwd)"

# name | C++ compiler | user flags (TKMATHLITE_USER_FLAGS) | user code linked with -flto | what it is |
# target of the geometric mean of OCCT/clone time over the core group ("-": none beyond every member >= 0.95)
builds_table='
gcc-O3|g++||OFF|g++ -O3, plain link (CMake Release)|-
gcc-O2|g++|-O2|OFF|g++ -O2, plain link (as Debian packages and CMake RelWithDebInfo build)|1.2
gcc-O3-flto|g++||ON|g++ -O3 -flto (the user code; the library has no LTO objects)|1.3
clang-O2|clang++|-O2|OFF|clang++ -O2, plain link|-
'

selected=""
work="$root/build-bench"
update_docs=0
check=()
declare -A reuse=()
while [ $# -gt 0 ]; do
  case "$1" in
    --builds) selected="$2"; shift 2 ;;
    --work) work="$2"; shift 2 ;;
    --reuse) reuse["${2%%=*}"]="${2#*=}"; shift 2 ;;
    --update-docs) update_docs=1; shift ;;
    --check-instructions) check+=(--check-instructions); shift ;;
    --check-builds) check+=(--check-builds "$2"); shift 2 ;;
    -h|--help) sed -n '2,22p' "$0"; exit 0 ;;
    *) echo "run.sh: unknown argument '$1' (see --help)" >&2; exit 2 ;;
  esac
done
passes="${PASSES:-3}"
min_time="${MIN_TIME:-0.1}"
calls="${ICOUNT_CALLS:-2000}"
docs="${DOCS:-$root/docs}"
out="$work/results"
mkdir -p "$work"
rm -rf "$out"   # an older run's, which analyse.py must not mix in
mkdir -p "$out"

names=()
declare -A exe=()
: > "$out/builds.tsv"
while IFS='|' read -r name cxx userflags userlto what target; do
  [ -n "$name" ] || continue
  if [ -n "$selected" ] && [[ ",$selected," != *",$name,"* ]]; then
    continue
  fi
  dir="${reuse[$name]:-$work/$name}"
  if [ -z "${reuse[$name]:-}" ]; then
    cmake -S "$root" -B "$dir" -DCMAKE_BUILD_TYPE=Release -DCMAKE_CXX_COMPILER="$cxx" -DTKMATHLITE_COMPARE=ON \
          -DTKMATHLITE_BUILD_TESTS=OFF -DTKMATHLITE_BUILD_BENCH=ON "-DTKMATHLITE_USER_FLAGS=$userflags" \
          -DTKMATHLITE_USER_LTO="$userlto" > "$out/configure-$name.log" 2>&1 \
      || { cat "$out/configure-$name.log" >&2; exit 1; }
  fi
  start=$(date +%s)
  cmake --build "$dir" -j2 --target tkml_bench > "$out/build-$name.log" 2>&1 \
    || { tail -40 "$out/build-$name.log" >&2; echo "$name: build FAILED" >&2; exit 1; }
  echo "== $name: $what, built in $dir ($(( $(date +%s) - start )) s)"
  names+=("$name")
  exe[$name]="$dir/bench/tkml_bench"
  mkdir -p "$out/$name"
  "${exe[$name]}" --list > "$out/$name/members.tsv"
  printf '%s\t%s\t%s\n' "$name" "$what" "$target" >> "$out/builds.tsv"
done <<< "$builds_table"
if [ "${#names[@]}" -eq 0 ]; then
  echo "run.sh: no build selected (--builds $selected)" >&2
  exit 2
fi
echo "== load before timing: $(uptime | sed 's/.*load average: //')"

if [ "${SKIP_TIMING:-0}" != 1 ]; then
  for pass in $(seq 1 "$passes"); do
    for name in "${names[@]}"; do
      "${exe[$name]}" --benchmark_min_time="$min_time" --benchmark_format=console --benchmark_out_format=json \
                      --benchmark_out="$out/$name/pass$pass.json" > "$out/$name/pass$pass.txt" 2>&1
    done
    echo "== timed pass $pass of $passes (${min_time} s per benchmark), load $(uptime | sed 's/.*load average: //')"
  done
fi

if [ "${SKIP_CALLGRIND:-0}" != 1 ] && command -v valgrind >/dev/null; then
  for name in "${names[@]}"; do
    valgrind --tool=callgrind --collect-atstart=no --callgrind-out-file="$out/$name/callgrind.out" \
             "${exe[$name]}" --icount="$calls" > "$out/$name/callgrind.log" 2>&1
    callgrind_annotate --inclusive=yes --threshold=100 "$out/$name/callgrind.out" > "$out/$name/callgrind.txt"
    echo "$calls" > "$out/$name/calls"
  done
  echo "== counted: $calls calls per member and side"
fi

docs_args=()
if [ "$update_docs" = 1 ]; then
  docs_args=(--update-docs "$root/docs/performance.md" "$root/README.md")
fi
status=0
python3 "$here/analyse.py" --results "$out" --markdown "$out/report.md" --plot-dir "$out" "${docs_args[@]}" \
        "${check[@]}" || status=$?

if [ "${SKIP_PLOT:-0}" != 1 ] && [ "${SKIP_TIMING:-0}" != 1 ] && command -v gnuplot >/dev/null; then
  gnuplot -e "datafile='$out/ratio.dat'; buildsfile='$out/builds.dat'; outfile='$docs/bench-ratio.png'" "$here/ratio.gp"
  gnuplot -e "datafile='$out/eigen.dat'; outfile='$docs/bench-eigen.png'" "$here/eigen.gp"
  echo "charts: $docs/bench-ratio.png, $docs/bench-eigen.png"
fi
echo "report: $out/report.md"
exit "$status"

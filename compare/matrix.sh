#!/usr/bin/env bash
# TKMath-lite: the comparison suite in the builds users make (the build matrix).
#
#   compare/matrix.sh [--points NAME,NAME,...] [--reuse NAME=BUILD_DIR] [--work DIR] [--table FILE]
#
# Each point configures the project with one compiler and one set of flags, builds the library with its own
# CMake and the comparison cases (the user-side code) with the same compiler and the point's user flags, runs
# tkml_compare_report, and requires every call bit-identical with 0 outcome mismatches, except in the members
# compare/tools/matrix_known.txt lists for that point with the reason (OCCT's own undefined behaviour). --reuse
# takes the report of an existing build instead of building that point again (CI reuses the main build).
# --table writes the "Verified builds" table (markdown) that README.md shows. Exit status: 0 when every point
# passed, 1 otherwise.
set -euo pipefail
root="$(cd "$(dirname "$0")/.." && pwd)"
cd "$root"

# name | C++ compiler | CMake build type | library and user CMAKE_CXX_FLAGS | user-only flags | user C++ standard |
# user code linked with -flto | what the point shows
points_table='
gcc-release|g++|Release||||OFF|GCC, CMake Release (-O3 -DNDEBUG)
gcc-debug|g++|Debug||||OFF|GCC, CMake Debug (-O0 -g)
gcc-relwithdebinfo-user-O3-flto-cxx11|g++|RelWithDebInfo||-O3|11|ON|GCC, CMake RelWithDebInfo (library -O3 -g), user code -std=c++11 -O3 -flto
gcc-x86-64-v3|g++|Release|-march=x86-64-v3|||OFF|GCC, library and user code -march=x86-64-v3 (FMA, AVX2)
clang-release|clang++|Release||||OFF|clang, CMake Release
clang-x86-64-v3|clang++|Release|-march=x86-64-v3|||OFF|clang, library and user code -march=x86-64-v3 (FMA, AVX2)
'

selected=""
work="$root/build-matrix"
table=""
declare -A reuse=()
while [ $# -gt 0 ]; do
  case "$1" in
    --points) selected="$2"; shift 2 ;;
    --reuse) reuse["${2%%=*}"]="${2#*=}"; shift 2 ;;
    --work) work="$2"; shift 2 ;;
    --table) table="$2"; shift 2 ;;
    -h|--help) sed -n '2,12p' "$0"; exit 0 ;;
    *) echo "matrix.sh: unknown argument '$1' (see --help)" >&2; exit 2 ;;
  esac
done
mkdir -p "$work"

results="$work/results.tsv"
: > "$results"
failed=""
while IFS='|' read -r name cxx type cxxflags userflags userstd userlto what; do
  [ -n "$name" ] || continue
  if [ -n "$selected" ] && [[ ",$selected," != *",$name,"* ]]; then
    continue
  fi
  start=$(date +%s)
  version=$("$cxx" --version | head -1)
  if [ -n "${reuse[$name]:-}" ]; then
    dir="${reuse[$name]}"
    built="reused $dir"
  else
    dir="$work/$name"
    args=(-DCMAKE_BUILD_TYPE="$type" -DCMAKE_CXX_COMPILER="$cxx" -DTKMATHLITE_COMPARE=ON -DTKMATHLITE_BUILD_TESTS=OFF
          -DTKMATHLITE_BUILD_BENCH=OFF "-DCMAKE_CXX_FLAGS=$cxxflags" "-DTKMATHLITE_USER_FLAGS=$userflags"
          -DTKMATHLITE_USER_LTO="$userlto")
    [ -z "$userstd" ] || args+=(-DTKMATHLITE_USER_CXX_STANDARD="$userstd")
    mkdir -p "$dir"
    if ! cmake -S . -B "$dir" "${args[@]}" > "$dir/configure.log" 2>&1 ||
       ! cmake --build "$dir" -j2 --target tkml_compare_report > "$dir/build.log" 2>&1; then
      tail -30 "$dir/configure.log" "$dir/build.log" >&2 || true
      echo "$name: build FAILED" >&2
      failed="$failed $name"
      printf '%s\t%s\t%s\t%s\n' "$name" "$what" "$version" "build failed" >> "$results"
      continue
    fi
    built="built"
  fi
  status=0
  "$dir/compare/tkml_compare_report" --json --expect-differences --no-progress > "$work/$name.report.json" \
    2> "$work/$name.report.err" || status=$?
  verdict=$(python3 compare/tools/matrix_verdict.py "$name" "$work/$name.report.json" compare/tools/matrix_known.txt \
            2>&1) || status=1
  total=$(sed -n 1p <<< "$verdict")
  result=$(sed -n 2p <<< "$verdict")
  if [ "$status" -ne 0 ]; then
    result="FAILED"
    failed="$failed $name"
    sed -n '3,40p' <<< "$verdict" >&2
    tail -5 "$work/$name.report.err" >&2 || true
  fi
  echo "$name ($built, $(( $(date +%s) - start )) s): $total -> $result"
  printf '%s\t%s\t%s\t%s\n' "$name" "$what" "$version" "$result" >> "$results"
done <<< "$points_table"

if [ -n "$table" ]; then
  {
    echo "| build | compiler | result |"
    echo "| --- | --- | --- |"
    while IFS=$'\t' read -r name what version result; do
      echo "| $what | $version | $result |"
    done < "$results"
  } > "$table"
fi

if [ -n "$failed" ]; then
  echo "build matrix: failed:$failed" >&2
  exit 1
fi
echo "build matrix: every point bit-identical to OCCT"

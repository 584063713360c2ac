#!/usr/bin/env bash
# CI step: the differential fuzz target (fuzz/compare/), libFuzzer + ASan + UBSan with Debian's clang,
# 60 seconds from the committed seed corpus. Fails on any difference between OCCT and the clone, on a
# sanitizer report or on a crash. Cost measured here: build 3.2 min of CPU (-j2; 19 min wall on a machine
# loaded by others, about 4 min unloaded), then 61 s of fuzzing (85091 executions, 2785828 calls).
set -euo pipefail
cd "$(dirname "$0")/../.."

export DEBIAN_FRONTEND=noninteractive
apt-get install -y -qq --no-install-recommends clang libclang-rt-14-dev >/dev/null

cmake -S . -B build-fuzz -DCMAKE_BUILD_TYPE=Release -DCMAKE_CXX_COMPILER=clang++ \
  -DTKMATHLITE_BUILD_FUZZ=ON -DTKMATHLITE_BUILD_TESTS=OFF >/dev/null
cmake --build build-fuzz -j2 --target tkml_fuzz

work="$(mktemp -d)"
trap 'rm -rf "$work"' EXIT
TKML_FUZZ_BIN="$PWD/build-fuzz/fuzz/compare/tkml_fuzz" TKML_FUZZ_WORK="$work" fuzz/compare/run.sh 60

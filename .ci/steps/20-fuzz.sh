#!/usr/bin/env bash
# CI step: the two fuzz targets, libFuzzer + ASan + UBSan with Debian's clang, from their committed seed corpora, in
# one build tree, each a fixed number of executions from libFuzzer seed 1 (about 25 and 15 seconds here):
# - fuzz/compare/ (differential): every comparison case, header-inline checks in place, on OCCT and the clone;
#   fails on any difference between them, on a sanitizer report or on a crash.
# - fuzz/gprot/ (gprot's line parser, conversions, formatting and batch loop): fails on a failed property, a
#   sanitizer report or a crash.
# Longer runs with fresh seeds are fuzz/*/run.sh's job; fuzz/*/RUNS.md records them.
set -euo pipefail
cd "$(dirname "$0")/../.."

export DEBIAN_FRONTEND=noninteractive
apt-get install -y -qq --no-install-recommends clang libclang-rt-14-dev >/dev/null

# glibc's setlocale leak (.ci/lsan.supp): the Standard_CString and Standard_Character cases switch the locale.
export LSAN_OPTIONS=suppressions=$PWD/.ci/lsan.supp

cmake -S . -B build-fuzz -DCMAKE_BUILD_TYPE=Release -DCMAKE_CXX_COMPILER=clang++ \
  -DTKMATHLITE_BUILD_FUZZ=ON -DTKMATHLITE_BUILD_TESTS=OFF >/dev/null
cmake --build build-fuzz -j2 --target tkml_fuzz tkml_fuzz_gprot >build-fuzz/build.log 2>&1 ||
  { tail -50 build-fuzz/build.log; exit 1; }

work="$(mktemp -d)"
trap 'rm -rf "$work"' EXIT
TKML_FUZZ_BIN="$PWD/build-fuzz/fuzz/compare/tkml_fuzz" TKML_FUZZ_WORK="$work" \
  fuzz/compare/run.sh 300 -runs=15000 -seed=1
TKML_FUZZ_GPROT_BIN="$PWD/build-fuzz/fuzz/gprot/tkml_fuzz_gprot" TKML_FUZZ_GPROT_WORK="$work/gprot" \
  fuzz/gprot/run.sh 300 -runs=50000 -seed=1

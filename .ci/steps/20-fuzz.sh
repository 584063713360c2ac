#!/usr/bin/env bash
# CI step: the two fuzz targets, libFuzzer + ASan + UBSan with Debian's clang, 60 seconds each from their
# committed seed corpora, in one build tree:
# - fuzz/compare/ (differential): fails on any difference between OCCT and the clone, on a sanitizer report
#   or on a crash. Cost measured here: build 3.2 min of CPU (-j2; 19 min wall on a machine loaded by others,
#   about 4 min unloaded), then 61 s of fuzzing (85091 executions, 2785828 calls).
# - fuzz/gprot/ (gprot's line parser, conversions, formatting and batch loop): fails on a failed property, a
#   sanitizer report or a crash. Cost measured here: its build adds 41 s of CPU (4 min wall under load 20),
#   then 61 s of fuzzing (24362 executions).
set -euo pipefail
cd "$(dirname "$0")/../.."

export DEBIAN_FRONTEND=noninteractive
apt-get install -y -qq --no-install-recommends clang libclang-rt-14-dev >/dev/null

# glibc's setlocale leak (.ci/lsan.supp): the Standard_CString and Standard_Character cases switch the locale.
export LSAN_OPTIONS=suppressions=$PWD/.ci/lsan.supp

cmake -S . -B build-fuzz -DCMAKE_BUILD_TYPE=Release -DCMAKE_CXX_COMPILER=clang++ \
  -DTKMATHLITE_BUILD_FUZZ=ON -DTKMATHLITE_BUILD_TESTS=OFF >/dev/null
cmake --build build-fuzz -j2 --target tkml_fuzz tkml_fuzz_gprot

work="$(mktemp -d)"
trap 'rm -rf "$work"' EXIT
TKML_FUZZ_BIN="$PWD/build-fuzz/fuzz/compare/tkml_fuzz" TKML_FUZZ_WORK="$work" fuzz/compare/run.sh 60
TKML_FUZZ_GPROT_BIN="$PWD/build-fuzz/fuzz/gprot/tkml_fuzz_gprot" TKML_FUZZ_GPROT_WORK="$work/gprot" fuzz/gprot/run.sh 60

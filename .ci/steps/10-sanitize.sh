#!/usr/bin/env bash
# CI step: the test suite built with AddressSanitizer and UndefinedBehaviorSanitizer: the unit tests, the
# No_Exception index tests, gprot, the header and example programs, and the comparison report against OCCT twice:
# - its cases compiled with -DNo_Exception on both sides (OCCT's and the clone's header-inline checks gone alike; the
#   libraries keep theirs, so every bad input still reaches the compiled checks): every call must be identical, and
#   ASan proves that the cases never hand an out-of-range index to an unchecked accessor of either library
#   (undefined behaviour in OCCT, nothing to compare);
# - its cases as users compile them, checks in place (a second tree, only the report built).
# Every report is fatal, so green means 0 reports; the logs are searched for reports anyway and their number printed.
# The gtest programs run once each as a whole instead of one process per test (ctest's way, which costs a sanitized
# process start-up per test); the per-case comparison tests are the report's cases again and are not run here.
# No extra packages: libasan and libubsan come with Debian 12's g++.
set -euo pipefail
cd "$(dirname "$0")/../.."

# halt_on_error: the first report ends the process (UBSan: with -fno-sanitize-recover=all it does already).
# detect_leaks: LeakSanitizer at exit; OCCT's libraries leak nothing a test run reaches.
# allocator_may_return_null: a request beyond the address space (Standard::Allocate(1 << 62), a refused
# posix_memalign alignment) fails with a null pointer, as without ASan, instead of ending the process.
export ASAN_OPTIONS=halt_on_error=1:abort_on_error=1:detect_leaks=1:print_stacktrace=1:strict_string_checks=1:detect_stack_use_after_return=1:check_initialization_order=1:allocator_may_return_null=1
export UBSAN_OPTIONS=halt_on_error=1:print_stacktrace=1
export LSAN_OPTIONS=print_suppressions=0:suppressions=$PWD/.ci/lsan.supp

start=$(date +%s)
dir=build-asan
# -O1 for everything but the library's own sources (which keep their -O3): the sanitizers need no more, and the
# comparison cases build in about half the time (without FMA, the optimisation level changes no result bit).
cmake -S . -B "$dir" -DCMAKE_BUILD_TYPE=Release -DCMAKE_CXX_FLAGS_RELEASE="-O1 -DNDEBUG" -DTKMATHLITE_COMPARE=ON \
  -DTKMATHLITE_SANITIZE=ON -DTKMATHLITE_BUILD_BENCH=OFF -DTKMATHLITE_COMPARE_USER_DEFINES=No_Exception >/dev/null
targets=(tkml_unit_tests tkml_compare_report gprot gprot_fuzz_replay gprot_golden_occt tkml_headers_cxx11
         tkml_dropin_includes tkml_light_headers tkml_threads)
for source in test/NoException_*_test.cxx; do
  name=$(basename "$source" .cxx)
  targets+=("tkml_$name")
done
for source in examples/*.cxx; do
  targets+=("example_$(basename "$source" .cxx)")
done
cmake --build "$dir" -j2 --target "${targets[@]}" >"$dir/build.log" 2>&1 || { tail -50 "$dir/build.log"; exit 1; }
echo "sanitized build: $(( $(date +%s) - start )) s"

log="$dir/sanitized-runs.log"
: >"$log"
failed=""
run() {  # run NAME COMMAND...: one sanitized program; its output goes to the log
  local name=$1 begin=$(date +%s)
  shift
  echo "=== $name" >>"$log"
  if "$@" >>"$log" 2>&1; then
    echo "$name: ok ($(( $(date +%s) - begin )) s)"
  else
    echo "$name: FAILED ($(( $(date +%s) - begin )) s)"
    failed="$failed $name"
  fi
}
run unit-tests "$dir/test/tkml_unit_tests" --gtest_brief=1
for source in test/NoException_*_test.cxx; do
  name=$(basename "$source" .cxx)
  run "$name" "$dir/test/tkml_$name" --gtest_brief=1
done
# The report one process per class, two at a time (each checks its class's coverage): measured on 2 cores, the
# sanitized report takes 7 min 40 s in one process and 56 s this way.
run_report() {  # run_report NAME BUILD_DIR
  local name=$1 tree=$2 begin=$(date +%s)
  local report="$tree/compare/tkml_compare_report" byclass="$tree/report-by-class"
  rm -rf "$byclass" && mkdir "$byclass"
  "$report" --list | sed 's/::.*//' | sort -u |
    xargs -P 2 -I CLASS sh -c '"$1" --summary --no-progress --class "$2" >"$3/$2.log" 2>&1 || echo "$2" >>"$3/failed"' \
      sh "$report" CLASS "$byclass"
  cat "$byclass"/*.log >>"$log"
  if [ -e "$byclass/failed" ]; then
    echo "$name: FAILED for $(tr '\n' ' ' <"$byclass/failed")($(( $(date +%s) - begin )) s)"
    failed="$failed $name"
  else
    echo "$name: $(ls "$byclass"/*.log | wc -l) classes, ok ($(( $(date +%s) - begin )) s)"
  fi
}
run_report "comparison report, -DNo_Exception cases" "$dir"
# The rest of ctest's tests (gprot, headers, examples, threads) as ctest runs them; the gtest programs ran above.
# (A gtest program's tests that were not built show as one test NAME_NOT_BUILT.)
# Skipped: the check that an example links nothing but libstdc++, libm and libc (libasan is linked here).
run other-tests ctest --test-dir "$dir" --output-on-failure -j2 \
  -E '^(unit|noexception|compare)\.|_NOT_BUILT$|_needs_only_libstdcxx_and_libm$'

# The report once more with the cases as users compile them, checks in place (a second tree: the defines are the
# whole tree's), only the report built.
begin=$(date +%s)
checked=build-asan-checked
cmake -S . -B "$checked" -DCMAKE_BUILD_TYPE=Release -DCMAKE_CXX_FLAGS_RELEASE="-O1 -DNDEBUG" -DTKMATHLITE_COMPARE=ON \
  -DTKMATHLITE_SANITIZE=ON -DTKMATHLITE_BUILD_BENCH=OFF -DTKMATHLITE_BUILD_TESTS=OFF >/dev/null
cmake --build "$checked" -j2 --target tkml_compare_report >"$checked/build.log" 2>&1 ||
  { tail -50 "$checked/build.log"; exit 1; }
echo "sanitized build of the report with the checks in place: $(( $(date +%s) - begin )) s"
run_report "comparison report, cases as users compile them" "$checked"

reports=$(grep -c -E 'ERROR: (Address|Leak)Sanitizer|runtime error:' "$log" || true)
echo "sanitizers: ${reports} reports ($(( $(date +%s) - start )) s)"
if [ -n "$failed" ] || [ "$reports" -ne 0 ]; then
  echo "failed:$failed" >&2
  grep -B2 -A30 -E 'ERROR: (Address|Leak)Sanitizer|runtime error:|FAILED|DIFFERS' "$log" | head -150 || true
  exit 1
fi

#!/usr/bin/env bash
# CI step: the comparison suite with OCCT's header-inline checks compiled out of the user-side code.
#
# Two builds: No_Exception, and every No_<Class> macro that the headers in scope use at once: the case objects of both sides
# get the define (OCCT's inline checks and the clone's disappear alike; both libraries stay as built), only the
# report is built, and it must show every call identical to OCCT. The No_Exception build is also instrumented
# with ASan + UBSan and linked with -flto: it proves that the cases never hand an out-of-range index to an
# unchecked accessor of either library (that would be undefined behaviour in OCCT, nothing to compare), and that
# the library's compiled members keep their checks when the user's unchecked inline copies are in the same LTO
# link.
set -euo pipefail
cd "$(dirname "$0")/../.."

# allocator_may_return_null: a request beyond the address space (Standard::Allocate(1 << 62), a refused
# posix_memalign alignment) fails with a null pointer, as without ASan, instead of ending the process.
export ASAN_OPTIONS=halt_on_error=1:abort_on_error=1:detect_leaks=1:print_stacktrace=1:allocator_may_return_null=1
export UBSAN_OPTIONS=halt_on_error=1:print_stacktrace=1
export LSAN_OPTIONS=print_suppressions=0:suppressions=$PWD/.ci/lsan.supp

# No_Exception, and No_<Class> for every exception class whose _Raise_if check appears in the OCCT headers this
# library provides (header-inline checks: compiled code is not reached by user defines).
occt_inc=/usr/include/opencascade
classes=$(for header in inc/*.hxx; do
            [ -e "$occt_inc/$(basename "$header")" ] || continue
            grep -hE '\b[A-Za-z_]+_Raise_if\s*\(' "$occt_inc/$(basename "$header")" | grep -v '^\s*#\s*define' |
              grep -ohE '\b[A-Za-z_]+_Raise_if\b' || true
          done | sed 's/_Raise_if$//' | sort -u)
class_defines=$(for class in $classes; do printf 'No_%s;' "$class"; done)
class_defines=${class_defines%;}
echo "user-side defines: No_Exception; then ${class_defines//;/ } together"

failed=""
for define in No_Exception "$class_defines"; do
  start=$(date +%s)
  # No_Exception: sanitized, and linked with -flto (a user's unchecked copies of inline members must not stand in
  # for the library's checked ones). The No_<Class> macros: one build with all of them, plain link.
  if [ "$define" = No_Exception ]; then
    dir=build-noexc sanitize=ON lto=ON
  else
    dir=build-noexc-class sanitize=OFF lto=OFF
  fi
  # -O1 (CMAKE_CXX_FLAGS_RELEASE) for the cases: the checks are what is compiled out, and without FMA the
  # optimisation level changes no result bit; the library keeps its -O3.
  cmake -S . -B "$dir" -DCMAKE_BUILD_TYPE=Release -DCMAKE_CXX_FLAGS_RELEASE="-O1 -DNDEBUG" -DTKMATHLITE_COMPARE=ON -DTKMATHLITE_BUILD_TESTS=OFF \
    -DTKMATHLITE_BUILD_BENCH=OFF -DTKMATHLITE_BUILD_FUZZ=OFF -DTKMATHLITE_SANITIZE="$sanitize" \
    -DTKMATHLITE_COMPARE_USER_DEFINES="$define" -DTKMATHLITE_USER_LTO="$lto" >/dev/null
  cmake --build "$dir" -j2 --target tkml_compare_report >"$dir/build.log" 2>&1 || { tail -50 "$dir/build.log"; exit 1; }
  if "$dir/compare/tkml_compare_report" --summary >"$dir/report.txt" 2>&1; then
    result=ok
  else
    result=FAILED
    failed="$failed $define"
  fi
  echo "-D${define//;/ -D} (sanitizers $sanitize, -flto $lto): $(grep '^total:' "$dir/report.txt" || echo 'no total line'); $result ($(( $(date +%s) - start )) s)"
  if [ "$result" != ok ]; then
    grep -E 'DIFFERS|harness:|not compared|unknown member|ERROR: |runtime error' "$dir/report.txt" | head -40 || tail -40 "$dir/report.txt"
  fi
done
if [ -n "$failed" ]; then
  echo "comparison with user-side defines failed for:$failed" >&2
  exit 1
fi

#!/usr/bin/env bash
# CI step: the comparison suite with OCCT's header-inline checks compiled out of the user-side code.
#
# One build per macro of the No_Exception family that the headers in scope use: the case objects of both sides
# get the define (OCCT's inline checks and the clone's disappear alike; both libraries stay as built), only the
# report is built, and it must show every call identical to OCCT. The No_Exception build is also instrumented
# with ASan + UBSan: it proves that the cases never hand an out-of-range index to an unchecked accessor of
# either library (that would be undefined behaviour in OCCT, nothing to compare). About 12-15 minutes on 2 cores
# (measured at -j1 on a shared machine: 9 min for the sanitized build, 4.5 min for each other one, 15-30 s a report).
set -euo pipefail
cd "$(dirname "$0")/../.."

export ASAN_OPTIONS=halt_on_error=1:abort_on_error=1:detect_leaks=1:print_stacktrace=1
export UBSAN_OPTIONS=halt_on_error=1:print_stacktrace=1

# No_Exception, and No_<Class> for every exception class whose _Raise_if check appears in the OCCT headers this
# library provides (header-inline checks: compiled code is not reached by user defines).
occt_inc=/usr/include/opencascade
classes=$(for header in inc/*.hxx; do
            [ -e "$occt_inc/$(basename "$header")" ] || continue
            grep -hE '\b[A-Za-z_]+_Raise_if\s*\(' "$occt_inc/$(basename "$header")" | grep -v '^\s*#\s*define' |
              grep -ohE '\b[A-Za-z_]+_Raise_if\b' || true
          done | sed 's/_Raise_if$//' | sort -u)
defines="No_Exception $(for class in $classes; do printf 'No_%s ' "$class"; done)"
echo "user-side defines, one build each: $defines"

failed=""
for define in $defines; do
  start=$(date +%s)
  dir="build-noexc-${define}"
  sanitize=OFF
  [ "$define" = No_Exception ] && sanitize=ON
  cmake -S . -B "$dir" -DCMAKE_BUILD_TYPE=Release -DTKMATHLITE_COMPARE=ON -DTKMATHLITE_BUILD_TESTS=OFF \
    -DTKMATHLITE_BUILD_BENCH=OFF -DTKMATHLITE_BUILD_FUZZ=OFF -DTKMATHLITE_SANITIZE="$sanitize" \
    -DTKMATHLITE_COMPARE_USER_DEFINES="$define" -DTKMATHLITE_USER_LTO=ON >/dev/null
  cmake --build "$dir" -j2 --target tkml_compare_report >"$dir/build.log" 2>&1 || { tail -50 "$dir/build.log"; exit 1; }
  if "$dir/compare/tkml_compare_report" --summary >"$dir/report.txt" 2>&1; then
    result=ok
  else
    result=FAILED
    failed="$failed $define"
  fi
  echo "-D$define (sanitizers $sanitize): $(grep '^total:' "$dir/report.txt" || echo 'no total line'); $result ($(( $(date +%s) - start )) s)"
  if [ "$result" != ok ]; then
    grep -E 'DIFFERS|harness:|not compared|unknown member|ERROR: |runtime error' "$dir/report.txt" | head -40 || tail -40 "$dir/report.txt"
  fi
done
if [ -n "$failed" ]; then
  echo "comparison with user-side defines failed for:$failed" >&2
  exit 1
fi

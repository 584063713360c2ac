#!/usr/bin/env bash
# CI step: the comparison suite with OCCT's header-inline checks compiled out of the user-side code, one macro per
# exception class: every No_<Class> macro that the headers in scope use, all at once. The case objects of both sides
# get the defines (OCCT's inline checks and the clone's disappear alike; both libraries stay as built), only the
# report is built, and it must show every call identical to OCCT. The cases are linked with -flto: the library's
# compiled members keep their checks when the user's unchecked inline copies are in the same LTO link.
# (-DNo_Exception, which removes every check at once, is the sanitizer step's build: .ci/steps/10-sanitize.sh.)
set -euo pipefail
cd "$(dirname "$0")/../.."

# No_<Class> for every exception class whose _Raise_if check appears in the OCCT headers this library provides
# (header-inline checks: compiled code is not reached by user defines).
occt_inc=/usr/include/opencascade
classes=$(for header in inc/*.hxx; do
            [ -e "$occt_inc/$(basename "$header")" ] || continue
            grep -hE '\b[A-Za-z_]+_Raise_if\s*\(' "$occt_inc/$(basename "$header")" | grep -v '^\s*#\s*define' |
              grep -ohE '\b[A-Za-z_]+_Raise_if\b' || true
          done | sed 's/_Raise_if$//' | sort -u)
defines=$(for class in $classes; do printf 'No_%s;' "$class"; done)
defines=${defines%;}
[ -n "$defines" ] || { echo "no _Raise_if check found in $occt_inc" >&2; exit 1; }

start=$(date +%s)
dir=build-noexc-class
# -O1 (CMAKE_CXX_FLAGS_RELEASE) for the cases: the checks are what is compiled out, and without FMA the
# optimisation level changes no result bit; the library keeps its -O3.
cmake -S . -B "$dir" -DCMAKE_BUILD_TYPE=Release -DCMAKE_CXX_FLAGS_RELEASE="-O1 -DNDEBUG" -DTKMATHLITE_COMPARE=ON \
  -DTKMATHLITE_BUILD_TESTS=OFF -DTKMATHLITE_BUILD_BENCH=OFF -DTKMATHLITE_BUILD_FUZZ=OFF \
  -DTKMATHLITE_COMPARE_USER_DEFINES="$defines" -DTKMATHLITE_USER_LTO=ON >/dev/null
cmake --build "$dir" -j2 --target tkml_compare_report >"$dir/build.log" 2>&1 || { tail -50 "$dir/build.log"; exit 1; }
status=0
"$dir/compare/tkml_compare_report" --summary --no-progress >"$dir/report.txt" 2>&1 || status=$?
echo "-D${defines//;/ -D}, -flto: $(grep '^total:' "$dir/report.txt" || echo 'no total line') ($(( $(date +%s) - start )) s)"
if [ "$status" -ne 0 ]; then
  grep -E 'DIFFERS|harness:|not compared|unknown member' "$dir/report.txt" | head -40 || tail -40 "$dir/report.txt"
  echo "the comparison with the No_<Class> defines failed" >&2
  exit 1
fi

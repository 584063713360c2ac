#!/usr/bin/env bash
# CI step: the whole test suite (unit tests, the No_Exception index tests, the comparison suite against OCCT,
# the examples) built with AddressSanitizer and UndefinedBehaviorSanitizer. Every report is fatal, so a green
# ctest run means 0 reports; the logs are searched for reports anyway and their number printed.
# No extra packages: libasan and libubsan come with Debian 12's g++. About 12 minutes on 2 cores (measured on a
# shared machine: build 23 min wall at -j1 under load 6-10, 9 min CPU; ctest 500 s at -j1).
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
# -O1 for everything but the library's own sources (which keep their -O3): the sanitizers need no more, and the
# comparison cases build in about half the time (without FMA, the optimisation level changes no result bit).
cmake -S . -B build-asan -DCMAKE_BUILD_TYPE=Release -DCMAKE_CXX_FLAGS_RELEASE="-O1 -DNDEBUG" -DTKMATHLITE_COMPARE=ON \
  -DTKMATHLITE_SANITIZE=ON -DTKMATHLITE_BUILD_BENCH=OFF >/dev/null
cmake --build build-asan -j2 >build-asan/build.log 2>&1 || { tail -50 build-asan/build.log; exit 1; }
status=0
# Skipped: the check that an example links nothing but libstdc++, libm and libc (libasan is linked here), and the
# check that docs/bad-inputs.md is current (it runs every case once more to write the table: the report and the
# per-case tests above already run them sanitized; 7 minutes here for nothing new).
ctest --test-dir build-asan --output-on-failure -j2 -E '(_needs_only_libstdcxx_and_libm|^compare\.bad_inputs_doc_current)$' \
  >build-asan/ctest.log 2>&1 ||
  status=$?
tail -5 build-asan/ctest.log

reports=$(grep -c -E 'ERROR: (Address|Leak)Sanitizer|runtime error:' build-asan/Testing/Temporary/LastTest.log || true)
echo "sanitizers: ${reports} reports ($(( $(date +%s) - start )) s)"
if [ "$status" -ne 0 ] || [ "$reports" -ne 0 ]; then
  grep -B2 -A30 -E 'ERROR: (Address|Leak)Sanitizer|runtime error:' build-asan/Testing/Temporary/LastTest.log | head -120 || true
  grep -E 'Failed|\*\*\*' build-asan/ctest.log | head -40 || true
  exit 1
fi

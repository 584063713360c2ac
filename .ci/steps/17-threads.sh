#!/usr/bin/env bash
# CI step: ThreadSanitizer. The library and test/TKMathLite_Threads.cxx (members called from 8 threads on shared
# const inputs: the gp:: constants, products, conversions, JSON, members that throw) built with
# -fsanitize=thread; the program must give the single-thread results with 0 reports. About a minute.
set -euo pipefail
cd "$(dirname "$0")/../.."

dir=build-tsan
cmake -S . -B "$dir" -DCMAKE_BUILD_TYPE=RelWithDebInfo -DTKMATHLITE_COMPARE=OFF -DTKMATHLITE_BUILD_BENCH=OFF \
  -DCMAKE_CXX_FLAGS=-fsanitize=thread -DCMAKE_EXE_LINKER_FLAGS=-fsanitize=thread >/dev/null
cmake --build "$dir" -j2 --target tkml_threads >"$dir/build.log" 2>&1 || { tail -30 "$dir/build.log"; exit 1; }
export TSAN_OPTIONS=halt_on_error=1:exitcode=66:second_deadlock_stack=1
"$dir/test/tkml_threads" 2>"$dir/tsan.log" || { cat "$dir/tsan.log"; exit 1; }
reports=$(grep -c 'WARNING: ThreadSanitizer' "$dir/tsan.log" || true)
echo "ThreadSanitizer: $reports reports"
[ "$reports" -eq 0 ] || { cat "$dir/tsan.log"; exit 1; }

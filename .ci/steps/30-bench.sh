#!/usr/bin/env bash
# CI step: the benchmarks in the four user builds bench/run.sh measures (g++ -O3 plain link: the tree .ci/run
# built, reused; g++ -O2 plain link; g++ -O3 -flto; clang++ -O2 plain link), a short pass of each: every
# member runs on every side (OCCT, the clone, Eigen where it has the operation) for a few iterations, and
# callgrind counts the instructions of one cycle of inputs (256 calls per member and side). Instruction
# counts do not depend on the machine's load, so they are held here: no member may run more than 1/0.95
# times OCCT's instructions in the g++ builds. In the clang build a dozen small coverage members (gp_Mat::Row,
# the guard of the gp:: constants) run a few instructions more than OCCT's GCC-built code, and in less time:
# reported, not held (docs/performance.md). Timing is not asserted (CI machines are too noisy); a full
# bench/run.sh is the measurement.
# Takes about 4 minutes on 2 cores, most of it building three more trees.
set -euo pipefail
cd "$(dirname "$0")/../.."

export DEBIAN_FRONTEND=noninteractive
apt-get install -y -qq --no-install-recommends libbenchmark-dev libeigen3-dev valgrind clang >/dev/null

start=$(date +%s)
build="${BUILD_DIR:-build}"   # the tree .ci/run configured; BUILD_DIR to try the step elsewhere
cmake -S . -B "$build" -DCMAKE_BUILD_TYPE=Release -DTKMATHLITE_BUILD_BENCH=ON >/dev/null
work="${BENCH_WORK:-build-bench-ci}"
PASSES=1 MIN_TIME=0.0001 ICOUNT_CALLS=256 SKIP_PLOT=1 \
  bench/run.sh --work "$work" --reuse gcc-O3="$build" --check-instructions --check-builds gcc-O3,gcc-O2,gcc-O3-flto

# Every gp function OCCT compiles out of line has a case.
ctest --test-dir "$build" -R '^bench[.]' --output-on-failure

# Every member of every build ran on each of its sides, and at least as many members as today.
python3 - "$work/results" <<'PY'
import json, os, sys
results = sys.argv[1]
for line in open(os.path.join(results, "builds.tsv")):
    name = line.split("\t")[0]
    members = [l.rstrip("\n").split("\t") for l in open(os.path.join(results, name, "members.tsv")) if l.strip()]
    expected = sum(len(m[3].split(",")) for m in members)
    runs = [r for r in json.load(open(os.path.join(results, name, "pass1.json")))["benchmarks"]
            if r.get("run_type", "iteration") == "iteration"]
    eigen = sum(1 for m in members if "eigen" in m[3])
    if len(members) < 355 or eigen < 70 or len(runs) != expected:
        sys.exit(f"{name}: {len(members)} members ({eigen} with Eigen), {len(runs)} benchmark runs, {expected} expected")
    print(f"{name}: {len(members)} members, {eigen} with Eigen, {len(runs)} benchmark runs, instructions counted")
PY
# The batch benchmark runs every case once (report.py fails when one is missing); its figures are bench/batch/run.sh's.
cmake --build "$build" -j2 --target tkml_bench_batch >/dev/null
"$build/bench/batch/tkml_bench_batch" --benchmark_min_time=0.0001 --benchmark_out_format=json \
  --benchmark_out="$work/batch.json" >/dev/null
python3 bench/batch/report.py "$work/batch.json" >/dev/null

echo "benchmarks: four user builds in $(( $(date +%s) - start )) s"

#!/usr/bin/env bash
# Batch throughput of gprot: lines per second for a few conversions, input from a file, output to
# /dev/null (so the disk and the terminal are not measured), as wall-clock and as CPU time. The input is generated first (awk, fixed seed).
#
# usage: gprot/bench.sh [GPROT] [LINES]      (default: build/gprot/gprot, 1000000 lines)
set -euo pipefail

gprot=${1:-build/gprot/gprot}
lines=${2:-1000000}
[ -x "$gprot" ] || { echo "bench.sh: no gprot at $gprot (build it, or pass its path)" >&2; exit 2; }

work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT

awk -v n="$lines" 'BEGIN { srand(1); for (i = 0; i < n; ++i)
  printf "%.9f %.9f %.9f %.6f\n", 2 * rand() - 1, 2 * rand() - 1, 2 * rand() + 0.001, 720 * rand() - 360 }' \
  > "$work/axis-angle.txt"
awk -v n="$lines" 'BEGIN { srand(2); for (i = 0; i < n; ++i)
  printf "%.6f %.6f %.6f\n", 360 * rand() - 180, 180 * rand() - 90, 360 * rand() - 180 }' > "$work/ypr.txt"
"$gprot" --from axis-angle --deg --to matrix --exact < "$work/axis-angle.txt" > "$work/matrix.txt"

run() { # name, input file, gprot arguments...
  local name=$1 input=$2 times
  shift 2
  # Wall-clock and CPU seconds (user + system) of gprot alone; on a shared machine the CPU figure is
  # the one that says what gprot costs.
  times=$( { TIMEFORMAT='%R %U %S'; time "$gprot" "$@" < "$input" > /dev/null; } 2>&1 )
  awk -v name="$name" -v n="$lines" -v t="$times" 'BEGIN { split(t, f, " "); cpu = f[2] + f[3];
    printf "%-56s %7.2f s wall %9.0f lines/s | %6.2f s CPU %9.0f lines/s\n",
           name, f[1], n / f[1], cpu, (cpu > 0 ? n / cpu : 0) }'
}

echo "gprot batch throughput, $lines lines per run, $(nproc) cores, $(uname -m), load average $(cut -d" " -f1 /proc/loadavg)"
run "axis-angle (deg) -> matrix,euler:gp_YawPitchRoll (text)" "$work/axis-angle.txt" \
  --from axis-angle --deg --to matrix,euler:gp_YawPitchRoll
run "axis-angle (deg) -> quat (--hex)" "$work/axis-angle.txt" --from axis-angle --deg --to quat --hex
run "euler:gp_YawPitchRoll (deg) -> quat (--json)" "$work/ypr.txt" --from YawPitchRoll --deg --to quat --json
run "matrix -> axis-angle (deg, --exact)" "$work/matrix.txt" --from matrix --to axis-angle --deg --exact
run "axis-angle (deg) -> all: 95 numbers a line (--exact)" "$work/axis-angle.txt" --from axis-angle --deg --exact

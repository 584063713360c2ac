#!/usr/bin/env bash
# TKMath-lite: compile weight of the public headers against OCCT's.
#
#   bench/compile_weight.sh [runs]     (default 5 runs, the smallest value of each kept)
#
# Parses (g++ -fsyntax-only, the build's flags: -std=c++17 -O3 -DNDEBUG -ffp-contract=off) one file
# that includes gp_Quaternion.hxx and gp_Trsf.hxx and uses both, once with OCCT's headers and once with
# ours, and reports user+system CPU time and peak memory from /usr/bin/time -v (Debian package `time`).
# Ours are parsed in both modes: the default (drop-in: the standard headers OCCT's headers bring along) and
# -DTKMATHLITE_LIGHT_HEADERS (only <iosfwd> and C headers). It gives the ratios above the compiler's own
# floor (an empty file), and, for the "what dominates" question, measures each standard header on its own.
set -euo pipefail
here="$(cd "$(dirname "$0")" && pwd)"
root="$(cd "$here/.." && pwd)"
runs="${1:-5}"
occt_inc="${OCCT_INC:-/usr/include/opencascade}"
flags=(-std=c++17 -O3 -DNDEBUG -ffp-contract=off -fsyntax-only -w)
work="$(mktemp -d)"
trap 'rm -rf "$work"' EXIT

cat > "$work/user.cxx" <<'CXX'
#include <gp_Quaternion.hxx>
#include <gp_Trsf.hxx>
int main()
{
  gp_Quaternion aQ;
  aQ.SetEulerAngles(gp_YawPitchRoll, 0.1, 0.2, 0.3);
  gp_Trsf aT;
  aT.SetRotation(aQ);
  return aT.Form() == gp_Rotation ? 0 : 1;
}
CXX
: > "$work/empty.cxx"

# measure LABEL FILE [extra g++ args...] -> "LABEL cpu_seconds peak_kb" (smallest of $runs runs each)
measure()
{
  local label="$1" file="$2"
  shift 2
  local best_cpu="" best_mem=""
  for _ in $(seq 1 "$runs"); do
    /usr/bin/time -v -o "$work/time.txt" g++ "${flags[@]}" "$@" "$file"
    local user sys mem cpu
    user=$(sed -n 's/^\s*User time (seconds): //p' "$work/time.txt")
    sys=$(sed -n 's/^\s*System time (seconds): //p' "$work/time.txt")
    mem=$(sed -n 's/^\s*Maximum resident set size (kbytes): //p' "$work/time.txt")
    cpu=$(awk -v u="$user" -v s="$sys" 'BEGIN { printf "%.3f", u + s }')
    if [ -z "$best_cpu" ] || awk -v a="$cpu" -v b="$best_cpu" 'BEGIN { exit !(a < b) }'; then best_cpu="$cpu"; fi
    if [ -z "$best_mem" ] || [ "$mem" -lt "$best_mem" ]; then best_mem="$mem"; fi
  done
  printf '%-34s %8s s %10s KB\n' "$label" "$best_cpu" "$best_mem"
  eval "cpu_${label//[^A-Za-z0-9]/_}=$best_cpu; mem_${label//[^A-Za-z0-9]/_}=$best_mem"
}

echo "== parse cost, smallest of $runs runs (g++ $(g++ -dumpfullversion), ${flags[*]})"
measure "OCCT headers" "$work/user.cxx" -I "$occt_inc"
measure "TKMath-lite headers" "$work/user.cxx" -I "$root/inc"
measure "TKMath-lite, light headers" "$work/user.cxx" -I "$root/inc" -DTKMATHLITE_LIGHT_HEADERS
measure "empty file (compiler floor)" "$work/empty.cxx"
awk -v oc="$cpu_OCCT_headers" -v om="$mem_OCCT_headers" -v tc="$cpu_TKMath_lite_headers" -v tm="$mem_TKMath_lite_headers" \
    -v fc="$cpu_empty_file__compiler_floor_" -v fm="$mem_empty_file__compiler_floor_" \
    -v lc="$cpu_TKMath_lite__light_headers" -v lm="$mem_TKMath_lite__light_headers" 'BEGIN {
  printf "default (drop-in) / OCCT: CPU %.2f, memory above the empty file %.2f\n", tc / oc, (tm - fm) / (om - fm)
  printf "light / OCCT:             CPU %.2f, memory above the empty file %.2f\n", lc / oc, (lm - fm) / (om - fm) }'

echo "== what it is made of"
for header in iosfwd cmath string sstream iostream fstream iomanip type_traits; do
  printf '#include <%s>\n' "$header" > "$work/h_$header.cxx"
  measure "<$header> alone" "$work/h_$header.cxx"
done
printf '#include <iosfwd>\n#include <stddef.h>\n#include <time.h>\n#include <stdint.h>\n#include <inttypes.h>\n#include <float.h>\n#include <limits.h>\n' > "$work/h_all.cxx"
measure "the std headers light ours include" "$work/h_all.cxx"
echo "standard headers our light headers include, for that file (g++ -H, first level below inc/):"
g++ "${flags[@]}" -H -DTKMATHLITE_LIGHT_HEADERS -I "$root/inc" "$work/user.cxx" 2>&1 >/dev/null \
  | awk -v inc="$root/inc/" '/^\.+ / { depth = length($1); if (index($2, inc) == 1) { ours[depth] = 1 }
                                        else if (depth == 1 || ours[depth - 1]) { print "  " $2 }
                                        if (index($2, inc) != 1) { ours[depth] = 0 } }' | sort -u

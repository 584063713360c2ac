#!/usr/bin/env bash
# TKMath-lite: compile weight of the public headers against OCCT's.
#
#   bench/compile_weight.sh [runs] [--update-docs]     (default 5 runs, the smallest value of each kept)
#
# Parses (g++ -fsyntax-only, the build's flags: -std=c++17 -O3 -DNDEBUG -ffp-contract=off) one file that
# includes gp_Quaternion.hxx and gp_Trsf.hxx and uses both, with OCCT's headers and with ours in both modes:
# the default (drop-in: the headers reach every standard header OCCT's reach) and -DTKMATHLITE_LIGHT_HEADERS
# (only <iosfwd> and C headers). Reports user+system CPU time and peak memory (/usr/bin/time -v, Debian
# package `time`), the CPU ratios against OCCT's with their targets (light <= 0.10, default <= 0.70), and
# the memory above the compiler's own floor (an empty file), which is what headers can change. Two more
# floors: the standard headers OCCT's headers reach, parsed alone (what the default mode cannot go below),
# and each heavy standard header alone. --update-docs writes the table into docs/performance.md
# (between <!-- bench:compile-weight:begin --> and <!-- bench:compile-weight:end -->).
set -euo pipefail
here="$(cd "$(dirname "$0")" && pwd)"
root="$(cd "$here/.." && pwd)"
runs=5
update_docs=0
for arg in "$@"; do
  case "$arg" in
    --update-docs) update_docs=1 ;;
    *) runs="$arg" ;;
  esac
done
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

# The standard and C headers a file of headers below DIR includes from outside DIR (g++ -H): for OCCT's, the
# headers our default mode must reach too.
std_headers_of()
{
  local dir="$1"
  shift
  g++ "${flags[@]}" -H "$@" "$work/user.cxx" 2>&1 >/dev/null \
    | awk -v inc="$dir/" '/^\.+ / { depth = length($1); if (index($2, inc) == 1) { ours[depth] = 1 }
                                    else if (depth == 1 || ours[depth - 1]) { print $2 }
                                    if (index($2, inc) != 1) { ours[depth] = 0 } }' | sort -u
}
std_headers_of "$occt_inc" -I "$occt_inc" \
  | sed -E 's|^/usr/include/c\+\+/[0-9]+/||; s|^/usr/lib/gcc/[^/]+/[0-9]+/include/||; s|^/usr/include/||; s|.*|#include <&>|' \
  > "$work/occt_std.cxx"

# measure KEY LABEL FILE [extra g++ args...]: smallest CPU seconds and peak KB of $runs runs, into cpu[KEY],
# mem[KEY]; prints a line.
declare -A cpu=() mem=() label=()
keys=()
measure()
{
  local key="$1" text="$2" file="$3"
  shift 3
  local best_cpu="" best_mem=""
  for _ in $(seq 1 "$runs"); do
    /usr/bin/time -v -o "$work/time.txt" g++ "${flags[@]}" "$@" "$file"
    local user sys m c
    user=$(sed -n 's/^\s*User time (seconds): //p' "$work/time.txt")
    sys=$(sed -n 's/^\s*System time (seconds): //p' "$work/time.txt")
    m=$(sed -n 's/^\s*Maximum resident set size (kbytes): //p' "$work/time.txt")
    c=$(awk -v u="$user" -v s="$sys" 'BEGIN { printf "%.3f", u + s }')
    if [ -z "$best_cpu" ] || awk -v a="$c" -v b="$best_cpu" 'BEGIN { exit !(a < b) }'; then best_cpu="$c"; fi
    if [ -z "$best_mem" ] || [ "$m" -lt "$best_mem" ]; then best_mem="$m"; fi
  done
  cpu[$key]=$best_cpu
  mem[$key]=$best_mem
  label[$key]=$text
  keys+=("$key")
  printf '%-44s %8s s %10s KB\n' "$text" "$best_cpu" "$best_mem"
}

echo "== parse cost, smallest of $runs runs (g++ $(g++ -dumpfullversion), ${flags[*]}), load $(uptime | sed 's/.*load average: //')"
measure occt "OCCT 7.6.3 headers" "$work/user.cxx" -I "$occt_inc"
measure default "TKMath-lite, default (drop-in) headers" "$work/user.cxx" -I "$root/inc"
measure light "TKMath-lite, -DTKMATHLITE_LIGHT_HEADERS" "$work/user.cxx" -I "$root/inc" -DTKMATHLITE_LIGHT_HEADERS
measure occt_std "the standard headers OCCT's reach, alone" "$work/occt_std.cxx"
measure empty "empty file (the compiler's floor)" "$work/empty.cxx"

# The table: CPU and its ratio to OCCT's, peak memory and the memory above the empty file, its ratio.
table="$work/table.md"
{
  echo "| headers | CPU | CPU / OCCT | target | peak memory | above the empty file | above the empty file / OCCT |"
  echo "| --- | ---: | ---: | ---: | ---: | ---: | ---: |"
  for key in "${keys[@]}"; do
    case "$key" in light) target="≤ 0.10" ;; default) target="≤ 0.70" ;; *) target="" ;; esac
    awk -v l="${label[$key]}" -v c="${cpu[$key]}" -v m="${mem[$key]}" -v oc="${cpu[occt]}" -v om="${mem[occt]}" \
        -v fm="${mem[empty]}" -v t="$target" -v k="$key" 'BEGIN {
      above = (m - fm) / 1024.0
      printf "| %s | %.2f s | %s | %s | %.1f MB | %s | %s |\n", l, c, (k == "empty" ? "" : sprintf("%.2f", c / oc)), t,
             m / 1024.0, (k == "empty" ? "" : sprintf("%.1f MB", above)),
             (k == "empty" || k == "occt" ? "" : sprintf("%.2f", (m - fm) / (om - fm))) }'
  done
} > "$table"
cat "$table"
awk -v oc="${cpu[occt]}" -v dc="${cpu[default]}" -v lc="${cpu[light]}" -v sc="${cpu[occt_std]}" 'BEGIN {
  printf "light / OCCT:   CPU %.2f (target 0.10: %s)\n", lc / oc, lc / oc <= 0.10 ? "met" : "NOT met"
  printf "default / OCCT: CPU %.2f (target 0.70: %s); the standard headers alone: %.2f\n", dc / oc,
         dc / oc <= 0.70 ? "met" : "NOT met", sc / oc }'

echo "== what the standard headers cost, each alone"
for header in iosfwd cmath string sstream iostream fstream iomanip type_traits; do
  printf '#include <%s>\n' "$header" > "$work/h_$header.cxx"
  measure "h_$header" "<$header> alone" "$work/h_$header.cxx"
done
echo "standard headers our light headers include, for that file (g++ -H, first level below inc/):"
std_headers_of "$root/inc" -DTKMATHLITE_LIGHT_HEADERS -I "$root/inc" | sed 's/^/  /'

if [ "$update_docs" = 1 ]; then
  python3 - "$root/docs/performance.md" "$table" <<'PY'
import re, sys
path, table = sys.argv[1], open(sys.argv[2]).read()
text = open(path, encoding="utf-8").read()
text, n = re.subn(r"(<!-- bench:compile-weight:begin -->\n).*?(<!-- bench:compile-weight:end -->)",
                  lambda m: m.group(1) + table + m.group(2), text, flags=re.S)
if not n:
    sys.exit(f"{path}: no <!-- bench:compile-weight:begin --> marker")
open(path, "w", encoding="utf-8").write(text)
print(f"updated {path}")
PY
fi

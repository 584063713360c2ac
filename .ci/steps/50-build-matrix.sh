#!/usr/bin/env bash
# CI step: the comparison suite in the builds users make (compare/matrix.sh): GCC Release (the main build of
# .ci/run, reused), GCC Debug, GCC RelWithDebInfo with C++11 user code at -O3 -flto, GCC and clang for
# -march=x86-64-v3 (FMA), clang Release. Each point must be bit-identical with 0 outcome mismatches, except in the
# members compare/tools/matrix_known.txt lists for it; the table README.md shows ("Verified builds") must be the
# one this run writes.
set -euo pipefail
cd "$(dirname "$0")/../.."

export DEBIAN_FRONTEND=noninteractive
apt-get install -y -qq --no-install-recommends clang >/dev/null

start=$(date +%s)
table="$(mktemp)"
trap 'rm -f "$table"' EXIT
compare/matrix.sh --reuse gcc-release="${BUILD_DIR:-build}" --table "$table"
# The README's table, between its markers, must be this run's.
sed -n '/<!-- verified-builds:begin -->/,/<!-- verified-builds:end -->/p' README.md | sed '1d;$d' > "$table.readme"
if ! diff -u "$table.readme" "$table"; then
  echo "README.md's verified-builds table is not this run's: paste the table above between its markers" >&2
  rm -f "$table.readme"
  exit 1
fi
rm -f "$table.readme"
echo "build matrix: $(( $(date +%s) - start )) s"

#!/usr/bin/env bash
# CI step: TKMath-lite as an installed package. Builds the library and gprot alone (no tests), installs
# them to a temporary prefix, builds the consumer project (OCCT user code, examples/consumer) against the
# installed CMake package (both variants) and through pkg-config, and against the real OCCT, and requires
# the same output from all four, and links a clang-built archive plainly and with -flto; then runs the installed
# gprot on the seed example and on a batch file.
# About 75 s on the shared 2-core machine (26 s of CPU), most of it compiling the library once.
set -euo pipefail
cd "$(dirname "$0")/../.."
root=$PWD
started=$(date +%s)

export DEBIAN_FRONTEND=noninteractive
apt-get install -y -qq --no-install-recommends pkg-config >/dev/null

work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
prefix=$work/prefix

echo "--- build the library and gprot, install to $prefix"
cmake -S . -B "$work/build" -DCMAKE_BUILD_TYPE=Release -DTKMATHLITE_BUILD_TESTS=OFF -DBUILD_TESTING=OFF \
  -DTKMATHLITE_COMPARE=OFF >/dev/null
cmake --build "$work/build" -j2 >/dev/null
cmake --install "$work/build" --prefix "$prefix" >/dev/null
for file in include/tkmathlite/gp_Quaternion.hxx include/tkmathlite/Standard_Macro.hxx lib/libTKMathLite.a \
            lib/cmake/TKMathLite/TKMathLiteConfig.cmake lib/cmake/TKMathLite/TKMathLiteConfigVersion.cmake \
            lib/cmake/TKMathLite/TKMathLiteTargets.cmake lib/pkgconfig/tkmathlite.pc bin/gprot \
            share/man/man1/gprot.1; do
  [ -e "$prefix/$file" ] || { echo "not installed: $file" >&2; exit 1; }
done
echo "installed: $(find "$prefix" -type f | wc -l) files"

echo "--- the consumer, built four ways"
consumer=examples/consumer
build_consumer() { # variant
  cmake -S "$consumer" -B "$work/consumer-$1" -DCMAKE_BUILD_TYPE=Release -DGP_BACKEND="$1" \
    -DCMAKE_PREFIX_PATH="$prefix" >/dev/null
  cmake --build "$work/consumer-$1" > "$work/build-$1.log" 2>&1 || { cat "$work/build-$1.log" >&2; exit 1; }
  [ -x "$work/consumer-$1/valve_placement" ] || { echo "consumer ($1) did not build" >&2; exit 1; }
  "$work/consumer-$1/valve_placement" > "$work/out-$1.txt"
}
build_consumer OCCT
build_consumer TKMathLite
build_consumer TKMathLiteOCCTNames
export PKG_CONFIG_PATH="$prefix/lib/pkgconfig"
echo "pkg-config --cflags --libs tkmathlite: $(pkg-config --cflags --libs tkmathlite)"
# shellcheck disable=SC2046
g++ -std=c++11 -O2 "$consumer/main.cxx" $(pkg-config --cflags --libs tkmathlite) -o "$work/consumer-pkgconfig"
"$work/consumer-pkgconfig" > "$work/out-pkgconfig.txt"

for variant in TKMathLite TKMathLiteOCCTNames pkgconfig; do
  if ! cmp -s "$work/out-OCCT.txt" "$work/out-$variant.txt"; then
    echo "the consumer built with $variant prints something else than with OCCT:" >&2
    diff "$work/out-OCCT.txt" "$work/out-$variant.txt" >&2 || true
    exit 1
  fi
done
for program in "$work/consumer-TKMathLite/valve_placement" "$work/consumer-TKMathLiteOCCTNames/valve_placement" \
               "$work/consumer-pkgconfig"; do
  cmake -DPROGRAM="$program" -P cmake/CheckNeeded.cmake >/dev/null
done
cat "$work/out-OCCT.txt"
echo "same output with OCCT, the CMake package (both variants) and pkg-config; no OCCT library needed by the last three"

echo "--- the library built by clang: its archive links plainly and with -flto"
apt-get install -y -qq --no-install-recommends clang >/dev/null
cmake -S . -B "$work/build-clang" -DCMAKE_BUILD_TYPE=Release -DCMAKE_CXX_COMPILER=clang++ -DTKMATHLITE_BUILD_TESTS=OFF \
  -DBUILD_TESTING=OFF -DTKMATHLITE_COMPARE=OFF >/dev/null
cmake --build "$work/build-clang" -j2 --target TKMathLite >/dev/null
for link in plain lto; do
  flags=(-std=c++11 -O2)
  [ "$link" = lto ] && flags+=(-flto)
  clang++ "${flags[@]}" -I inc "$consumer/main.cxx" "$work/build-clang/libTKMathLite.a" -o "$work/consumer-clang-$link"
  "$work/consumer-clang-$link" > "$work/out-clang-$link.txt"
  cmp -s "$work/out-OCCT.txt" "$work/out-clang-$link.txt" || { echo "clang, $link link: other output" >&2; exit 1; }
done
echo "clang-built archive: same output with a plain and an -flto link"

echo "--- the installed gprot: the seed example (a quarter turn about X)"
gprot=$prefix/bin/gprot
"$gprot" --from axis-angle 1 0 0 90 --deg --to matrix,euler:gp_YawPitchRoll
python3 gprot/test/run_seed.py "$gprot" gprot/test/seed_example.expected | grep -E '^(ok|FAIL)'

echo "--- the installed gprot on a batch file"
awk 'BEGIN { srand(7); for (i = 0; i < 200000; ++i)
  printf "%.6f %.6f %.6f\n", 360 * rand() - 180, 160 * rand() - 80, 360 * rand() - 180 }' > "$work/ypr.txt"
"$gprot" --from euler:gp_YawPitchRoll --deg --to quat --hex --progress < "$work/ypr.txt" > "$work/quat.txt"
"$gprot" --from quat --to euler:yawpitchroll --deg --exact < "$work/quat.txt" > "$work/back.txt"
"$gprot" --from axis-angle --deg --json --to matrix,euler:gp_YawPitchRoll < gprot/test/seed_batch.txt \
  > "$work/seed.jsonl"
for file in quat back; do
  count=$(wc -l < "$work/$file.txt")
  [ "$count" -eq 200000 ] || { echo "$file.txt: $count lines, expected 200000" >&2; exit 1; }
done
# The round trip yaw-pitch-roll -> quaternion -> yaw-pitch-roll comes back to within rounding (pitch kept
# within +-80 degrees, away from gimbal lock, where the yaw and roll of the input are not recoverable).
paste -d' ' "$work/ypr.txt" "$work/back.txt" | awk '
  { for (i = 1; i <= 3; ++i) { d = $i - $(i + 3); if (d < 0) d = -d; if (d > worst) worst = d } }
  END { printf "round trip through the quaternion: largest angle change %.3g degrees\n", worst;
        if (worst > 1e-9) exit 1 }'
head -n 3 "$work/seed.jsonl"
echo "step took $(( $(date +%s) - started )) s"

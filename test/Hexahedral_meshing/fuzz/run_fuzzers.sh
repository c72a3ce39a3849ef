#!/usr/bin/env bash
# Builds the libFuzzer targets with clang (Debian: clang, libclang-rt-14-dev) and runs each
# for SECONDS seconds (default 600), seeded with the bad-input corpus and the data models.
# Crashing inputs are left in build-fuzz/findings/<target>/; add each to
# test/Hexahedral_meshing/data/bad/ once fixed.
#   usage: test/Hexahedral_meshing/fuzz/run_fuzzers.sh [SECONDS] [TARGET...]
set -euo pipefail
HERE=$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)
ROOT=$(cd "$HERE/../../.." && pwd)
BUILD=${BUILD_DIR:-$ROOT/build-fuzz}
SECONDS_PER_TARGET=${1:-600}
shift || true
TARGETS=("$@")
[ ${#TARGETS[@]} -eq 0 ] && TARGETS=(off obj stl ply medit vtk hex_medit hex_vtk)
CC=clang CXX=clang++ cmake -S "$HERE" -B "$BUILD" -DCMAKE_BUILD_TYPE=RelWithDebInfo > "$BUILD.configure.log" 2>&1 ||
  { cat "$BUILD.configure.log"; exit 1; }
cmake --build "$BUILD" -j "$(nproc)" --target $(printf 'fuzz_%s ' "${TARGETS[@]}")
status=0
for t in "${TARGETS[@]}"; do
  corpus="$BUILD/corpus/$t"; findings="$BUILD/findings/$t"
  mkdir -p "$corpus" "$findings"
  case $t in
    off|obj|stl|ply) ext=.$t ;; medit|hex_medit) ext=.mesh ;; vtk|hex_vtk) ext=.vtk ;;
  esac
  cp -n "$ROOT"/test/Hexahedral_meshing/data/bad/*"$ext" "$corpus"/ 2>/dev/null || true
  [ "$ext" = .off ] && cp -n "$ROOT"/data/sphere.off "$corpus"/ || true
  echo "== fuzz_$t for ${SECONDS_PER_TARGET}s"
  (cd "$findings" && "$BUILD/fuzz_$t" "$corpus" -max_total_time="$SECONDS_PER_TARGET" -max_len=65536 \
      -rss_limit_mb=4096 -timeout=20 -print_final_stats=1 2>&1 | tail -12) || status=1
done
exit $status

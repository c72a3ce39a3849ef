#!/usr/bin/env bash
# Shared by demo.sh and test.sh: installs the Debian packages that are missing, then
# configures and builds everything (library, tools, tests, benchmarks) in build/.
# Tests need optimisation *and* assertions, so the build uses -O2 without -DNDEBUG.
set -euo pipefail
ROOT=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
BUILD=${BUILD_DIR:-$ROOT/build}
# libopenblas0-serial: CHOLMOD's supernodal factorisation runs its dense blocks through the
# BLAS that Debian's alternatives select; with the reference BLAS it is several times slower
# (measured: fandisk 302k map factor). The serial build keeps runs deterministic.
PACKAGES=(build-essential cmake ccache libcgal-dev libeigen3-dev libboost-dev libgmp-dev libmpfr-dev
          libsuitesparse-dev libopenblas0-serial libtbb-dev python3 python3-vtk9)
missing=()
for p in "${PACKAGES[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if [ ${#missing[@]} -gt 0 ]; then
  echo "== installing: ${missing[*]}"
  SUDO=""
  [ "$(id -u)" -ne 0 ] && SUDO=sudo
  $SUDO apt-get update -qq
  $SUDO env DEBIAN_FRONTEND=noninteractive apt-get install -y -qq --no-install-recommends "${missing[@]}"
fi
echo "== configuring in $BUILD"
cmake -S "$ROOT" -B "$BUILD" -DBUILD_TESTING=ON -DCMAKE_BUILD_TYPE=RelWithDebInfo \
      -DCMAKE_CXX_FLAGS_RELWITHDEBINFO=-O2 > "$BUILD.configure.log" 2>&1 || { cat "$BUILD.configure.log"; exit 1; }
grep -E "CHOLMOD|TBB|ccache" "$BUILD.configure.log" || true
echo "== building (2 cores: the Mesh_3 translation unit alone takes about a minute)"
cmake --build "$BUILD" -j "$(nproc)"

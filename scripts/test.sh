#!/usr/bin/env bash
# The test command: installs what is missing, builds, runs every test (ctest).
set -euo pipefail
ROOT=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
"$ROOT/scripts/common.sh"
BUILD=${BUILD_DIR:-$ROOT/build}
echo "== testing"
ctest --test-dir "$BUILD" -j "$(nproc)" --output-on-failure --timeout 1500

#!/usr/bin/env bash
# The main job: installs what is missing, builds, meshes the default model (fandisk) and
# prints the report.  Extra arguments go to hexmesh (e.g. scripts/demo.sh data/elk.off --repair).
set -uo pipefail
ROOT=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
"$ROOT/scripts/common.sh" || exit 1
BUILD=${BUILD_DIR:-$ROOT/build}
cd "$ROOT"
mkdir -p out
INPUT=data/fandisk.off
if [ $# -gt 0 ] && [ "${1#-}" = "$1" ]; then INPUT=$1; shift; fi
NAME=$(basename "${INPUT#shape:}"); NAME=${NAME%.*}
echo "== meshing $INPUT"
"$BUILD/bin/hexmesh" "$INPUT" -o "out/$NAME" "$@"
status=$?
if [ -f "out/$NAME.report.json" ]; then
  echo "== report (out/$NAME.report.json)"
  python3 "$ROOT/scripts/print_report.py" "out/$NAME.report.json"
fi
exit $status

#!/usr/bin/env bash
# Regenerates the pictures of the user manual (doc/Hexahedral_meshing/fig/) headless.
# Needs a build (scripts/test.sh or scripts/demo.sh), xvfb and python3-vtk9 (Debian: xvfb).
set -euo pipefail
ROOT=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
BIN=${BUILD_DIR:-$ROOT/build}/bin
FIG=$ROOT/doc/Hexahedral_meshing/fig
TMP=$(mktemp -d)
trap 'rm -rf "$TMP"' EXIT
render() { xvfb-run -a /usr/bin/python3 "$ROOT/scripts/render_graph.py" "$@"; }
"$BIN/hexmesh" "$ROOT/data/fandisk.off" -o "$TMP/fandisk" --tet-size 0.015 --stop-after singularities --quiet
render "$TMP/fandisk" "$FIG/fandisk_singularities.png" --azimuth -40 --elevation 30
"$BIN/hexmesh" "$ROOT/data/sphere.off" -o "$TMP/sphere" --tet-size 0.02 --stop-after singularities --quiet
render "$TMP/sphere" "$FIG/sphere_singularities.png" --azimuth 30 --elevation 20
"$BIN/hexmesh" shape:cylinder -o "$TMP/cylinder" --tet-size 0.04 --stop-after singularities --quiet
render "$TMP/cylinder" "$FIG/cylinder_singularities.png" --azimuth 0 --elevation 5
hexes() { xvfb-run -a /usr/bin/python3 "$ROOT/scripts/render_hexes.py" "$@"; }
"$BIN/hexmesh" shape:cylinder -o "$TMP/cylhex" --hex-size 0.05 --quiet
hexes "$TMP/cylhex.hex.vtk" "$FIG/cylinder_hexes.png" --cut 0.55 --azimuth 60 --elevation 35
"$BIN/hexmesh" shape:box-with-hole -o "$TMP/boxhex" --quiet
hexes "$TMP/boxhex.hex.vtk" "$FIG/box_with_hole_hexes.png" --cut 0.7 --azimuth 30 --elevation 35
echo "figures written to $FIG"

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
"$BIN/hexmesh" shape:torus -o "$TMP/torus" --stop-after correction --quiet
render "$TMP/torus" "$FIG/torus_singularities.png" --stage 1 --azimuth 20 --elevation 50
"$BIN/hexmesh" "$ROOT/data/elk.off" --repair -o "$TMP/elk" --stop-after singularities --quiet
render "$TMP/elk" "$FIG/elk_singularities.png" --azimuth 30 --elevation 20
"$BIN/hexmesh" shape:box-with-hole -o "$TMP/box" --stop-after correction --quiet
render "$TMP/box" "$FIG/box_with_hole_singularities.png" --stage 1 --azimuth 30 --elevation 35
"$BIN/hexmesh" shape:torus -o "$TMP/torushex" --quiet
hexes "$TMP/torushex.hex.vtk" "$FIG/torus_hexes.png" --cut 0.6 --axis 1 --azimuth 20 --elevation 45
"$BIN/hexmesh" "$ROOT/data/sphere.off" -o "$TMP/spherehex" --tet-size 0.04 --quiet
hexes "$TMP/spherehex.hex.vtk" "$FIG/sphere_hexes.png" --cut 0.55 --azimuth 30 --elevation 25
render "$TMP/spherehex" "$FIG/sphere_singularities_corrected.png" --stage 1 --azimuth 30 --elevation 20
"$BIN/hexmesh" shape:cube -o "$TMP/cubehex" --quiet
hexes "$TMP/cubehex.hex.vtk" "$FIG/cube_hexes.png" --cut 0.6 --azimuth 30 --elevation 30
# the same tet mesh split into hexes by gmsh (as benchmark/compare_gmsh.py does), for comparison
if command -v gmsh > /dev/null; then
  printf '%s\n' "Merge \"$TMP/cylhex.tets.mesh\";" "Mesh.SubdivisionAlgorithm = 2;" "Mesh.SecondOrderLinear = 1;" \
         "RefineMesh;" "Mesh.Format = 16;" "Mesh.SaveAll = 1;" "Save \"$TMP/cylgmsh.vtk\";" > "$TMP/gmsh.geo"
  gmsh "$TMP/gmsh.geo" -0 -v 1
  hexes "$TMP/cylgmsh.vtk" "$FIG/cylinder_gmsh_hexes.png" --cut 0.55 --azimuth 60 --elevation 35 --sj-min 0
  hexes "$TMP/cylhex.hex.vtk" "$FIG/cylinder_hexes_sj0.png" --cut 0.55 --azimuth 60 --elevation 35 --sj-min 0
fi
echo "figures written to $FIG"

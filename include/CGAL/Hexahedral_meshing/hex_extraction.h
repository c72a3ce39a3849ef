// Copyright (c) 2026 The Hexahedral_meshing developers.
// This file is part of the Hexahedral_meshing package for CGAL.
// SPDX-License-Identifier: GPL-3.0-or-later OR LicenseRef-Commercial
//
// Stage 5 (paper §6, last part): the hexahedra of an integer-grid map.
// Integer points (hex vertices) and half-integer points (hex centres) are found in every
// cell with exact predicates in parameter space and identified with their copies in the
// neighbouring cells through the transitions; each hex is built by walking from its centre
// to its eight corners.
#ifndef CGAL_HEXAHEDRAL_MESHING_HEX_EXTRACTION_H
#define CGAL_HEXAHEDRAL_MESHING_HEX_EXTRACTION_H

#include <CGAL/Hexahedral_meshing/internal/config.h>
#include <CGAL/Hexahedral_meshing/Hex_mesh.h>
#include <CGAL/Hexahedral_meshing/Tetrahedral_mesh.h>
#include <CGAL/Hexahedral_meshing/integer_grid_map.h>
#include <CGAL/Hexahedral_meshing/parameters.h>

namespace CGAL {
namespace Hexahedral_meshing {

/// \ingroup PkgHexahedralMeshingRef
/// Figures of `extract_hexahedra()`.
struct Extraction_info
{
  /// distinct integer points (hex vertices) and half-integer points (hex centres) found
  long grid_points = 0, centres = 0;
  /// hexes built; centres whose walk to a corner left the mesh or did not end
  long hexes = 0, failed_walks = 0;
  /// hexes dropped because two of their corners are the same vertex
  long collapsed_hexes = 0;
  /// merges made by distance instead of combinatorially (this implementation makes none)
  long spatial_merges = 0;
  double seconds = 0;
};

/// \ingroup PkgHexahedralMeshingRef
/// extracts the hex mesh of `map` (see `compute_integer_grid_map()`).  A point of the grid
/// on a facet, edge or vertex of a cell is identified with its copies in the cells around
/// that simplex by applying the transitions -- combinatorially, never by distance.  Each hex
/// centre walks (a visibility walk with exact orientation tests, applying the transition of
/// every facet it crosses) to its corners `(+-1/2, +-1/2, +-1/2)`, listed in VTK order, so
/// that the hexes are positively oriented where the map is.  Cells that are flipped or
/// degenerate in parameter space contribute no point.  Deterministic.  The result is not
/// checked here: use `check_hex_mesh()`.
CGAL_HM_INLINE Hex_mesh extract_hexahedra(const Tetrahedral_mesh& mesh, const Integer_grid_map& map,
                                          Extraction_info* info = nullptr);

/// \ingroup PkgHexahedralMeshingRef
/// the same with named parameters: `stage_info` (an `Extraction_info*` that receives the
/// figures of the extraction)
template <typename NamedParameters>
Hex_mesh extract_hexahedra(const Tetrahedral_mesh& mesh, const Integer_grid_map& map, const NamedParameters& np)
{
  return extract_hexahedra(mesh, map, parameters::choose_parameter(parameters::get_parameter(np, internal_np::stage_info),
                                                                   static_cast<Extraction_info*>(nullptr)));
}

} // namespace Hexahedral_meshing
} // namespace CGAL

#if !defined(CGAL_HEXAHEDRAL_MESHING_SEPARATE_COMPILATION) || \
    defined(CGAL_HEXAHEDRAL_MESHING_COMPILE_HEX_EXTRACTION)
#include <CGAL/Hexahedral_meshing/internal/hex_extraction_impl.h>
#endif

#endif // CGAL_HEXAHEDRAL_MESHING_HEX_EXTRACTION_H

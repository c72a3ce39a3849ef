// Copyright (c) 2026 The Hexahedral_meshing developers.
// This file is part of the Hexahedral_meshing package for CGAL.
// SPDX-License-Identifier: GPL-3.0-or-later OR LicenseRef-Commercial
//
// Local refinement of the compact mesh by edge midpoint splits (the manual's "Introduction"): every cell
// around the edge is split in two, split facets keep their matching (and boundary patch
// and normal axis), the new facets get the identity; frames are copied to both halves.

#ifndef CGAL_HEXAHEDRAL_MESHING_LOCAL_REFINEMENT_H
#define CGAL_HEXAHEDRAL_MESHING_LOCAL_REFINEMENT_H

#include <CGAL/Hexahedral_meshing/internal/config.h>
#include <CGAL/Hexahedral_meshing/Tetrahedral_mesh.h>

#include <vector>

namespace CGAL {
namespace Hexahedral_meshing {

/// \ingroup PkgHexahedralMeshingRef
/// Keeps the vertex -> cells incidence of a mesh up to date across `split_edge()` calls,
/// so that a batch of splits does not rebuild it.
class Vertex_cell_index
{
public:
  explicit Vertex_cell_index(const Tetrahedral_mesh& mesh);
  /// a cell containing both a and b, or -1
  int cell_with_edge(const Tetrahedral_mesh& mesh, int a, int b) const;
  const std::vector<int>& cells_of(int v) const { return cells_[v]; }
  void add(int v, int c)
  {
    if(std::size_t(v) >= cells_.size()) cells_.resize(std::size_t(v) + 1);
    cells_[v].push_back(c);
  }
  void remove(int v, int c)
  {
    std::vector<int>& l = cells_[v];
    for(std::size_t i = 0; i < l.size(); ++i)
      if(l[i] == c) { l[i] = l.back(); l.pop_back(); return; }
  }

private:
  std::vector<std::vector<int> > cells_;
};

/// \ingroup PkgHexahedralMeshingRef
/// splits edge (a, b) at its midpoint.  Each cell c around the edge keeps its index with b
/// replaced by the midpoint, its other half (with a replaced) is appended.  Every new cell
/// is checked to be positively oriented with the exact predicate first; if one would not
/// be, nothing changes and -1 is returned.  Otherwise returns the index of the new vertex
/// (appended).  Keeps `neighbors`, `facet_patches`, `feature_edges`, `frames`, `matchings`
/// and `normal_axes` consistent; `index`, if given, is updated too.
CGAL_HM_INLINE int split_edge(Tetrahedral_mesh& mesh, int a, int b, Vertex_cell_index* index = nullptr);

/// \ingroup PkgHexahedralMeshingRef
/// splits boundary cells whose boundary facets disagree: for each cell with two boundary
/// facets whose normals differ (up to sign) by more than `angle_deg`, the interior edge
/// opposite to their common edge is split, so that each half keeps one of the facets and a
/// frame can align with it exactly.  Returns the number of splits.
CGAL_HM_INLINE std::size_t refine_boundary_cells(Tetrahedral_mesh& mesh, double angle_deg = 25.);

} // namespace Hexahedral_meshing
} // namespace CGAL

#if !defined(CGAL_HEXAHEDRAL_MESHING_SEPARATE_COMPILATION) || \
    defined(CGAL_HEXAHEDRAL_MESHING_COMPILE_LOCAL_REFINEMENT)
#include <CGAL/Hexahedral_meshing/internal/local_refinement_impl.h>
#endif

#endif // CGAL_HEXAHEDRAL_MESHING_LOCAL_REFINEMENT_H

// Copyright (c) 2026 The Hexahedral_meshing developers.
// This file is part of the Hexahedral_meshing package for CGAL.
// SPDX-License-Identifier: GPL-3.0-or-later OR LicenseRef-Commercial
//
// Stage 6 (paper §7): the extracted hexes are snapped to the input surface
// and its feature curves, then the vertices (interior, on faces, on feature curves) are
// smoothed and optimised where that raises the scaled Jacobians around them.  (The paper
// used Mesquite, not available here.)
#ifndef CGAL_HEXAHEDRAL_MESHING_POST_PROCESSING_H
#define CGAL_HEXAHEDRAL_MESHING_POST_PROCESSING_H

#include <CGAL/Hexahedral_meshing/internal/config.h>
#include <CGAL/Hexahedral_meshing/Hex_mesh.h>
#include <CGAL/Hexahedral_meshing/Tetrahedral_mesh.h>
#include <CGAL/Hexahedral_meshing/Triangle_soup.h>
#include <CGAL/Hexahedral_meshing/parameters.h>

#include <type_traits>

namespace CGAL {
namespace Hexahedral_meshing {

/// \ingroup PkgHexahedralMeshingRef
/// Options of `post_process()`.
struct Post_processing_options
{
  /// snap boundary vertices to the surface, feature curves and corners
  bool snap = true;
  /// sweeps of the smoothing of interior vertices (0: none)
  int smoothing_iterations = 20;
  /// sweeps of the pattern search that follows (0: none): each vertex but the corners tries
  /// six axis steps (a tenth of its mean edge length, halved when none is taken) and takes
  /// the best that raises the smallest scaled Jacobian of its hexes, or, inside, keeps it
  /// and raises their sum (the manual's "Post-Processing" gives what it gains over
  /// Laplacian moves)
  int optimization_sweeps = 60;
  /// let the pattern search move boundary vertices too, for the minimum only: face vertices
  /// within the surface, feature-curve vertices along the curves (corners stay)
  bool optimize_boundary_vertices = true;
};

/// \ingroup PkgHexahedralMeshingRef
/// What `post_process()` did.
struct Post_processing_info
{
  /// boundary vertices snapped to a face, a feature curve, a corner; snaps undone because
  /// they inverted a hex
  long snapped_to_surface = 0, snapped_to_features = 0, snapped_to_corners = 0, snaps_undone = 0;
  long smoothing_moves = 0;
  /// smallest scaled Jacobian before and after
  double sj_min_before = 0, sj_min_after = 0;
};

/// \ingroup PkgHexahedralMeshingRef
/// snaps and smooths `hexes` in place.  A boundary vertex (on a boundary quad) whose boundary
/// quads all face one way goes to the closest point of `surface`; one where they face two
/// ways goes to the closest point of the feature curves of `tets` (`feature_edges`), three or
/// more ways to the closest feature corner.  A snap that would invert a hex is undone.  Then
/// each interior vertex moves toward the mean of its neighbours (a face vertex within the
/// surface), a move being kept if it raises the smallest scaled Jacobian of its hexes, or
/// keeps it and raises their sum; then a pattern search on that rule
/// (`Post_processing_options::optimization_sweeps`).  Neither lowers the smallest scaled
/// Jacobian of the mesh.  Deterministic.
CGAL_HM_INLINE void post_process(Hex_mesh& hexes, const Tetrahedral_mesh& tets, const Triangle_soup& surface,
                                 const Post_processing_options& options = Post_processing_options(),
                                 Post_processing_info* info = nullptr);

/// \ingroup PkgHexahedralMeshingRef
/// the same with named parameters: `post_processing_options` (a `Post_processing_options`,
/// default the defaults) and `stage_info` (a `Post_processing_info*`)
template <typename NamedParameters>
void post_process(Hex_mesh& hexes, const Tetrahedral_mesh& tets, const Triangle_soup& surface, const NamedParameters& np,
                  typename std::enable_if<!std::is_same<NamedParameters, Post_processing_options>::value>::type* = nullptr)
{
  using parameters::choose_parameter;
  using parameters::get_parameter;
  post_process(hexes, tets, surface,
               choose_parameter(get_parameter(np, internal_np::post_processing_options), Post_processing_options()),
               choose_parameter(get_parameter(np, internal_np::stage_info), static_cast<Post_processing_info*>(nullptr)));
}

} // namespace Hexahedral_meshing
} // namespace CGAL

#if !defined(CGAL_HEXAHEDRAL_MESHING_SEPARATE_COMPILATION) || \
    defined(CGAL_HEXAHEDRAL_MESHING_COMPILE_HEX_EXTRACTION)
#include <CGAL/Hexahedral_meshing/internal/post_processing_impl.h>
#endif

#endif // CGAL_HEXAHEDRAL_MESHING_POST_PROCESSING_H

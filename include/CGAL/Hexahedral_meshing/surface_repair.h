// Copyright (c) 2026 The Hexahedral_meshing developers.
// This file is part of the Hexahedral_meshing package for CGAL.
// SPDX-License-Identifier: GPL-3.0-or-later OR LicenseRef-Commercial
//
// Does a triangle surface bound a volume?  And if not, can CGAL repair it?

#ifndef CGAL_HEXAHEDRAL_MESHING_SURFACE_REPAIR_H
#define CGAL_HEXAHEDRAL_MESHING_SURFACE_REPAIR_H

#include <CGAL/Hexahedral_meshing/internal/config.h>
#include <CGAL/Hexahedral_meshing/Triangle_soup.h>
#include <CGAL/Hexahedral_meshing/Error_code.h>

#include <string>
#include <vector>

namespace CGAL {
namespace Hexahedral_meshing {

/// \ingroup PkgHexahedralMeshingRef
/// What `check_surface()` found.  `problem` is empty when the surface bounds a volume.
struct Surface_check
{
  /// the first problem found, as a one-line message (empty if none)
  std::string problem;
  /// its code (`SUCCESS` if none)
  Error_code code = SUCCESS;
  std::size_t vertices = 0, edges = 0, triangles = 0, components = 0;
  /// V - E + F
  long euler_characteristic = 0;
  /// number of pairs of intersecting triangles (0 if not tested or none)
  std::size_t self_intersecting_pairs = 0;
  bool self_intersection_tested = false;
  bool ok() const { return code == SUCCESS; }
};

/// \ingroup PkgHexahedralMeshingRef
/// checks that `soup` bounds a volume: at least four triangles, no degenerate
/// (zero-area, exact predicate) or duplicate triangle, every edge in exactly two triangles,
/// every vertex link a single fan, orientable, not flat (exact coplanarity), and, when
/// `test_self_intersections` is set, no self-intersection
/// (`Polygon_mesh_processing::self_intersections()`).  On the way it removes unused
/// vertices, orients the triangles consistently and outward
/// (`Polygon_mesh_processing::orient_to_bound_a_volume()`), noting each change in
/// `soup.warnings`.  Never throws for a bad surface: the result tells.
CGAL_HM_INLINE Surface_check check_surface(Triangle_soup& soup, bool test_self_intersections = true);

/// \ingroup PkgHexahedralMeshingRef
/// Options of `repair_surface()`.
struct Surface_repair_options
{
  /// alpha of the `Alpha_wrap_3` fallback, relative to the bounding-box diagonal
  /// (`tetrahedralize()` sets it to 2/9 of its tet size: 1/150 at the default size)
  double wrap_alpha = 1. / 150.;
  /// offset of the `Alpha_wrap_3` fallback, relative to the bounding-box diagonal
  /// (`tetrahedralize()`: 1/60 of its tet size, 1/2000 at the default size)
  double wrap_offset = 1. / 2000.;
  /// skip the local repair and wrap at once
  bool force_wrap = false;
  /// edge length of the envelope's isotropic remeshing, relative to the bounding-box
  /// diagonal (`tetrahedralize()` sets it to a third of its tet size)
  double envelope_edge_length = 0.01;
  /// steps of implicit mean-curvature flow (`Polygon_mesh_processing::smooth_shape()`)
  /// on the remeshed envelope, so that the creases its alpha balls carve do not read as
  /// features; 0 keeps the envelope as wrapped
  int smoothing_iterations = 3;
  /// the flow's time step, in squared envelope edge lengths, so that the smoothing is the
  /// same at any scale (0.05: the corpus's femur then lies within 1% of the diagonal of its
  /// input, 0.1% on average)
  double smoothing_time = 0.05;
};

/// \ingroup PkgHexahedralMeshingRef
/// repairs `soup` so that `check_surface()` passes.  First, if the surface is a closed
/// oriented manifold whose only fault is self-intersection, it tries
/// `Polygon_mesh_processing::experimental::remove_self_intersections()` (local, keeps the
/// shape); otherwise, or if that fails, it replaces the surface by an `Alpha_wrap_3`
/// envelope (always a closed manifold without self-intersections; slightly larger by
/// the offset, with details below alpha smoothed away), remeshed at
/// `envelope_edge_length` and smoothed (`smoothing_iterations`; the wrapped envelope is
/// kept if the smoothed one fails the checks).  Each step is noted in `log`, the last one
/// the largest and mean distance from the result's vertices to the input.  Throws
/// `Error(REPAIR_FAILED)` if the result still fails the checks.
CGAL_HM_INLINE Triangle_soup repair_surface(const Triangle_soup& soup,
                                            const Surface_repair_options& options = Surface_repair_options(),
                                            std::vector<std::string>* log = nullptr);

} // namespace Hexahedral_meshing
} // namespace CGAL

#if !defined(CGAL_HEXAHEDRAL_MESHING_SEPARATE_COMPILATION) || \
    defined(CGAL_HEXAHEDRAL_MESHING_COMPILE_SURFACE_REPAIR)
#include <CGAL/Hexahedral_meshing/internal/surface_repair_impl.h>
#endif

#endif // CGAL_HEXAHEDRAL_MESHING_SURFACE_REPAIR_H

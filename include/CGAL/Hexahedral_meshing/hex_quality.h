// Copyright (c) 2026 The Hexahedral_meshing developers.
// This file is part of the Hexahedral_meshing package for CGAL.
// SPDX-License-Identifier: GPL-3.0-or-later OR LicenseRef-Commercial
//
// Hex-mesh validity and quality (the manual's "Hex Quality and Validity").

#ifndef CGAL_HEXAHEDRAL_MESHING_HEX_QUALITY_H
#define CGAL_HEXAHEDRAL_MESHING_HEX_QUALITY_H

#include <CGAL/Hexahedral_meshing/internal/config.h>
#include <CGAL/Hexahedral_meshing/Hex_mesh.h>
#include <CGAL/Hexahedral_meshing/Triangle_soup.h>

#include <array>
#include <limits>
#include <string>
#include <vector>

namespace CGAL {
namespace Hexahedral_meshing {

/// \ingroup PkgHexahedralMeshingRef
/// returns the scaled Jacobian of a hex exactly as Verdict (`hex_scaled_jacobian`, used by
/// VTK's `vtkMeshQuality`) defines it: the minimum, over the 8 corners and the centre, of
/// det(a, b, c) / (|a| |b| |c|), where a, b, c are the three edges leaving a corner (in
/// `Hex_mesh::corner_neighbors()` order) or the three principal axes at the centre.
/// 1 for a cube, <= 0 for an inverted hex.  Like Verdict, returns 1e30 if one of the
/// vectors has zero length.
CGAL_HM_INLINE double scaled_jacobian(const std::array<Point_3, 8>& corners);

/// \ingroup PkgHexahedralMeshingRef
/// returns `true` if the hex is positively oriented everywhere Verdict looks: the 8 corner
/// Jacobians and the centre Jacobian are all > 0, decided with exact arithmetic
/// (`CGAL::orientation()` for the corners, a filtered exact determinant for the centre).
CGAL_HM_INLINE bool is_positively_oriented(const std::array<Point_3, 8>& corners);

/// \ingroup PkgHexahedralMeshingRef
/// What `check_hex_mesh()` found.
struct Hex_mesh_check
{
  bool valid = true;
  std::vector<std::string> problems;
  std::size_t repeated_vertex_hexes = 0, non_manifold_quads = 0, misoriented_quads = 0;
  std::size_t inverted_hexes = 0, non_manifold_boundary_edges = 0, non_manifold_vertices = 0;
  std::size_t boundary_quads = 0, interior_quads = 0;
  long euler_characteristic = 0; ///< of the boundary quad surface
  std::string summary() const;
};

/// \ingroup PkgHexahedralMeshingRef
/// checks the validity of a hex mesh: indices in range, 8 distinct vertices per hex, every
/// quad in one or two hexes (two with opposite orientations), the boundary quads a closed
/// 2-manifold (each edge in two boundary quads, each vertex link one cycle), and no hex
/// inverted (`is_positively_oriented()`).
CGAL_HM_INLINE Hex_mesh_check check_hex_mesh(const Hex_mesh& mesh);

/// \ingroup PkgHexahedralMeshingRef
/// Quality figures of a hex mesh (the manual's "Hex Quality and Validity").  Angles in degrees.
struct Hex_quality
{
  std::size_t hexes = 0, vertices = 0;
  /// scaled Jacobian per hex (Verdict definition)
  std::vector<double> scaled_jacobians;
  double sj_min = 0, sj_mean = 0;
  /// fraction of hexes with scaled Jacobian below 0.3
  double sj_below_0_3 = 0;
  /// max/min edge length per hex, averaged, and its maximum
  double edge_ratio_mean = 0, edge_ratio_max = 0;
  /// dihedral angles between the two quads at each hex edge, quad normals averaged over
  /// both triangulations of the quad
  double dihedral_min_deg = 0, dihedral_max_deg = 0;
  /// symmetric Hausdorff distance between the hex boundary and the reference surface,
  /// divided by the reference's bounding-box diagonal; NaN without a reference
  double hausdorff_rel = std::numeric_limits<double>::quiet_NaN();
  /// interior vertices (not on a boundary quad) and the fraction of them with 6 edges
  std::size_t interior_vertices = 0;
  double regular_vertex_fraction = 0;
  /// interior edges not shared by exactly 4 hexes
  std::size_t singular_interior_edges = 0;
};

/// \ingroup PkgHexahedralMeshingRef
/// computes the quality figures of `mesh`.  If `reference` is given, also the Hausdorff
/// distance to it (`hausdorff_distance()`), relative to its bounding-box diagonal.
CGAL_HM_INLINE Hex_quality evaluate_hex_quality(const Hex_mesh& mesh, const Triangle_soup* reference = nullptr);

/// \ingroup PkgHexahedralMeshingRef
/// approximates the symmetric Hausdorff distance between two triangle surfaces: every
/// vertex and a regular barycentric grid of points on every triangle (spacing at most
/// `spacing`) of each surface are projected onto the other with an AABB tree; the largest
/// distance is returned.  Deterministic.
CGAL_HM_INLINE double hausdorff_distance(const Triangle_soup& a, const Triangle_soup& b, double spacing);

/// \ingroup PkgHexahedralMeshingRef
/// the boundary quads of `mesh` (quads in exactly one hex, outward), each split into two
/// triangles
CGAL_HM_INLINE Triangle_soup hex_boundary_surface(const Hex_mesh& mesh);

} // namespace Hexahedral_meshing
} // namespace CGAL

#if !defined(CGAL_HEXAHEDRAL_MESHING_SEPARATE_COMPILATION) || \
    defined(CGAL_HEXAHEDRAL_MESHING_COMPILE_HEX_QUALITY)
#include <CGAL/Hexahedral_meshing/internal/hex_quality_impl.h>
#endif

#endif // CGAL_HEXAHEDRAL_MESHING_HEX_QUALITY_H

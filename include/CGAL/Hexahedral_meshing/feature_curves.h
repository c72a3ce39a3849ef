// Copyright (c) 2026 The Hexahedral_meshing developers.
// This file is part of the Hexahedral_meshing package for CGAL.
// SPDX-License-Identifier: GPL-3.0-or-later OR LicenseRef-Commercial
//
// Feature curves of a closed triangle surface: the creases a hex mesh must follow, told
// apart from the facets of a tessellated smooth surface, chained between feature vertices.
#ifndef CGAL_HEXAHEDRAL_MESHING_FEATURE_CURVES_H
#define CGAL_HEXAHEDRAL_MESHING_FEATURE_CURVES_H

#include <CGAL/Hexahedral_meshing/internal/config.h>
#include <CGAL/Hexahedral_meshing/parameters.h>
#include <CGAL/Hexahedral_meshing/Triangle_soup.h>

#include <string>
#include <vector>

namespace CGAL {
namespace Hexahedral_meshing {

/// \ingroup PkgHexahedralMeshingRef
/// A chain of sharp surface edges between two feature vertices (or a closed loop).
struct Feature_curve
{
  /// why a curve is not a feature of the mesh
  enum Status
  {
    KEPT,     ///< a feature: protected by the tet mesh, followed by the frames
    TOO_SHORT ///< shorter than `Feature_curve_options::minimum_length` with a free end (or closed)
  };
  /// the vertices (indices into the surface's points) in order; a closed curve repeats its
  /// first vertex at the end
  std::vector<int> vertices;
  bool closed = false;
  /// the length of the polyline
  double length = 0;
  /// the angle between the normals of the two sides of its edges (degrees): the smallest,
  /// the mean (weighted by edge length) and the largest
  double angle_min_deg = 0, angle_mean_deg = 0, angle_max_deg = 0;
  /// most of its length is concave (a valley, interior dihedral angle above 180 degrees)
  bool concave = false;
  Status status = KEPT;
};

/// \ingroup PkgHexahedralMeshingRef
/// Options of `detect_feature_curves()`.
struct Feature_curve_options
{
  /// an edge is a candidate when the normals of its two triangles differ by more than this
  /// (degrees, in (0, 180))
  double feature_angle = 30.;
  /// the length scale of the features kept, about one hex edge (absolute; 0 means 0.05
  /// times the bounding-box diagonal).  A candidate edge is a crease only if the turning of
  /// the surface is concentrated on it: the nearly parallel edges within half this length
  /// on either side turn by less than half as much the same way (a tessellated cylinder
  /// turns evenly over its facets and has no crease)
  double scale = 0;
  /// curves shorter than this (absolute; 0 means `scale`) that are closed or have a free
  /// end are dropped
  double minimum_length = 0;
};

/// \ingroup PkgHexahedralMeshingRef
/// What `detect_feature_curves()` found.
struct Feature_curve_info
{
  /// edges whose triangles' normals differ by more than the feature angle, and of those
  /// the ones whose turning the neighbouring edges share (a tessellated smooth surface)
  long candidate_edges = 0, tessellation_edges = 0;
  /// curves kept and dropped (`Feature_curve::TOO_SHORT`), and the edges of the kept ones
  long curves_kept = 0, curves_dropped = 0, feature_edges = 0;
  double seconds = 0;
};

/// \ingroup PkgHexahedralMeshingRef
/// detects the feature curves of a closed, oriented, 2-manifold triangle surface: the
/// candidate edges (normals differing by more than `feature_angle`) whose turning is
/// concentrated at the scale of a hex edge, chained into curves between feature vertices
/// (one or three and more sharp edges, or an acute turn along the chain), the short curves
/// with a free end dropped again and again until none is left.  Returns every curve, the
/// dropped ones with their status.  Throws `Error(INVALID_ARGUMENT)` on a feature angle
/// outside (0, 180) or a negative length.  Deterministic.
CGAL_HM_INLINE std::vector<Feature_curve> detect_feature_curves(const Triangle_soup& surface,
                                                                const Feature_curve_options& options,
                                                                Feature_curve_info* info = nullptr);

/// \ingroup PkgHexahedralMeshingRef
/// the same with named parameters: `feature_angle` (degrees) and `hex_edge_length` (the
/// absolute length scale, `Feature_curve_options::scale`; `hex_size` is always relative to
/// the diagonal in this package)
template <typename NamedParameters = parameters::Default_named_parameters>
std::vector<Feature_curve> detect_feature_curves(const Triangle_soup& surface,
                                                 const NamedParameters& np = parameters::default_values(),
                                                 Feature_curve_info* info = nullptr)
{
  using parameters::choose_parameter;
  using parameters::get_parameter;
  Feature_curve_options o;
  o.feature_angle = choose_parameter(get_parameter(np, internal_np::feature_angle), o.feature_angle);
  o.scale = choose_parameter(get_parameter(np, internal_np::hex_edge_length), o.scale);
  return detect_feature_curves(surface, o, info);
}

} // namespace Hexahedral_meshing
} // namespace CGAL

#if !defined(CGAL_HEXAHEDRAL_MESHING_SEPARATE_COMPILATION) || \
    defined(CGAL_HEXAHEDRAL_MESHING_COMPILE_FEATURE_CURVES)
#include <CGAL/Hexahedral_meshing/internal/feature_curves_impl.h>
#endif

#endif // CGAL_HEXAHEDRAL_MESHING_FEATURE_CURVES_H

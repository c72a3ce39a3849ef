// Copyright (c) 2026 The Hexahedral_meshing developers.
// This file is part of the Hexahedral_meshing package for CGAL.
// SPDX-License-Identifier: GPL-3.0-or-later OR LicenseRef-Commercial
//
// The input surface: indexed triangles, as read from a file.

#ifndef CGAL_HEXAHEDRAL_MESHING_TRIANGLE_SOUP_H
#define CGAL_HEXAHEDRAL_MESHING_TRIANGLE_SOUP_H

#include <CGAL/Hexahedral_meshing/internal/kernel.h>

#include <CGAL/Bbox_3.h>

#include <array>
#include <cmath>
#include <string>
#include <vector>

namespace CGAL {
namespace Hexahedral_meshing {

/// \ingroup PkgHexahedralMeshingRef
/// An indexed triangle surface.  `check_surface()` tells whether it bounds a volume
/// (closed, manifold, consistently oriented, not self-intersecting).
struct Triangle_soup
{
  std::vector<Point_3> points;
  std::vector<std::array<int, 3> > triangles;
  /// where the surface came from (a file name), used in messages
  std::string name;
  /// what the reader or the checks changed (fan-triangulated polygons, merged vertices...)
  std::vector<std::string> warnings;

  std::size_t number_of_vertices() const { return points.size(); }
  /// the bounding box of the points (an empty box without points)
  CGAL::Bbox_3 bbox() const
  {
    CGAL::Bbox_3 b;
    for(const Point_3& p : points) b += p.bbox();
    return b;
  }
  std::size_t number_of_triangles() const { return triangles.size(); }
  /// the length of the bounding box's diagonal (0 without points)
  double bbox_diagonal() const
  {
    if(points.empty()) return 0;
    const CGAL::Bbox_3 b = bbox();
    return std::sqrt(CGAL::square(b.xmax() - b.xmin()) + CGAL::square(b.ymax() - b.ymin()) +
                     CGAL::square(b.zmax() - b.zmin()));
  }
};

} // namespace Hexahedral_meshing
} // namespace CGAL

#endif // CGAL_HEXAHEDRAL_MESHING_TRIANGLE_SOUP_H

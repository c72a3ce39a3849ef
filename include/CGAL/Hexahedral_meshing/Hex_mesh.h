// Copyright (c) 2026 The Hexahedral_meshing developers.
// This file is part of the Hexahedral_meshing package for CGAL.
// SPDX-License-Identifier: GPL-3.0-or-later OR LicenseRef-Commercial
//
// The output: an all-hexahedral mesh with corners in VTK order.

#ifndef CGAL_HEXAHEDRAL_MESHING_HEX_MESH_H
#define CGAL_HEXAHEDRAL_MESHING_HEX_MESH_H

#include <CGAL/Hexahedral_meshing/internal/kernel.h>

#include <array>
#include <vector>

namespace CGAL {
namespace Hexahedral_meshing {

/// \ingroup PkgHexahedralMeshingRef
/// An all-hex mesh.  Corners follow VTK's VTK_HEXAHEDRON order (also Medit's and Gmsh's):
/// 0..3 the bottom quad, 4..7 the top quad with corner 4+i above corner i, and 0,1,3,4
/// a right-handed frame for a positively oriented hex (the unit cube has
/// 0=(0,0,0), 1=(1,0,0), 2=(1,1,0), 3=(0,1,0), 4=(0,0,1), ..., 7=(0,1,1)).
struct Hex_mesh
{
  typedef std::array<int, 8> Hexahedron;

  std::vector<Point_3> points;
  std::vector<Hexahedron> hexes;

  std::size_t number_of_vertices() const { return points.size(); }
  std::size_t number_of_hexes() const { return hexes.size(); }
  /// the eight corner points of hex h
  std::array<Point_3, 8> corners(std::size_t h) const
  {
    std::array<Point_3, 8> p;
    for(int i = 0; i < 8; ++i) p[i] = points[hexes[h][i]];
    return p;
  }

  /// the six quads of a hex (local corners), each ordered so that its normal
  /// `(p2 - p0) x (p3 - p1)` points out of a positively oriented hex
  static const std::array<int, 4>& face_local_vertices(int f)
  {
    static const std::array<int, 4> faces[6] = {
      {{0, 3, 2, 1}}, {{4, 5, 6, 7}}, {{0, 1, 5, 4}}, {{1, 2, 6, 5}}, {{2, 3, 7, 6}}, {{3, 0, 4, 7}}};
    return faces[f];
  }
  /// the twelve edges of a hex (local corners)
  static const std::array<int, 2>& edge_local_vertices(int e)
  {
    static const std::array<int, 2> edges[12] = {
      {{0, 1}}, {{1, 2}}, {{2, 3}}, {{3, 0}}, {{4, 5}}, {{5, 6}},
      {{6, 7}}, {{7, 4}}, {{0, 4}}, {{1, 5}}, {{2, 6}}, {{3, 7}}};
    return edges[e];
  }
  /// the three corners adjacent to corner i, ordered as Verdict orders them for the
  /// corner Jacobian (a right-handed triple for a positively oriented hex)
  static const std::array<int, 3>& corner_neighbors(int i)
  {
    static const std::array<int, 3> n[8] = {
      {{1, 3, 4}}, {{2, 0, 5}}, {{3, 1, 6}}, {{0, 2, 7}},
      {{7, 5, 0}}, {{4, 6, 1}}, {{5, 7, 2}}, {{6, 4, 3}}};
    return n[i];
  }
};

} // namespace Hexahedral_meshing
} // namespace CGAL

#endif // CGAL_HEXAHEDRAL_MESHING_HEX_MESH_H

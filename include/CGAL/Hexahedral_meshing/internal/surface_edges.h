// Copyright (c) 2026 The Hexahedral_meshing developers.
// This file is part of the Hexahedral_meshing package for CGAL.
// SPDX-License-Identifier: GPL-3.0-or-later OR LicenseRef-Commercial
//
// The edges of a triangle surface with their triangles and the angle between them: what
// the feature curves judge and the surface refinement keeps as creases.
#ifndef CGAL_HEXAHEDRAL_MESHING_INTERNAL_SURFACE_EDGES_H
#define CGAL_HEXAHEDRAL_MESHING_INTERNAL_SURFACE_EDGES_H

#include <CGAL/Hexahedral_meshing/Triangle_soup.h>
#include <CGAL/Hexahedral_meshing/internal/kernel.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <unordered_map>
#include <vector>

namespace CGAL {
namespace Hexahedral_meshing {
namespace internal {

inline std::uint64_t undirected_key(int a, int b)
{
  return (std::uint64_t((std::min)(a, b)) << 32) | std::uint64_t((std::max)(a, b));
}

// The edges of a closed triangle surface with their two triangles and their turn
struct Surface_edges
{
  std::vector<std::array<int, 2> > vertices; // a < b
  std::vector<std::array<int, 2> > faces;    // the two triangles (-1 if missing)
  std::vector<double> angle_deg;             // between the two triangles' normals
  std::vector<double> turn;                  // signed: + convex, - concave (radians)
  std::unordered_map<std::uint64_t, int> id; // undirected_key(a, b) -> edge

  // the edge of vertices a and b (which must be one)
  int edge(int a, int b) const { return id.at(undirected_key(a, b)); }
};

inline Vector_3 unit_normal(const Triangle_soup& s, int t)
{
  const auto& f = s.triangles[t];
  const Vector_3 n = CGAL::cross_product(s.points[f[1]] - s.points[f[0]], s.points[f[2]] - s.points[f[0]]);
  const double l = std::sqrt(n.squared_length());
  return l > 0 ? n / l : n;
}

inline Surface_edges surface_edges(const Triangle_soup& s)
{
  Surface_edges E;
  std::unordered_map<std::uint64_t, int>& id = E.id;
  id.reserve(s.triangles.size() * 2);
  for(std::size_t t = 0; t < s.triangles.size(); ++t)
    for(int k = 0; k < 3; ++k)
    {
      const int a = (std::min)(s.triangles[t][k], s.triangles[t][(k + 1) % 3]);
      const int b = (std::max)(s.triangles[t][k], s.triangles[t][(k + 1) % 3]);
      auto it = id.emplace(undirected_key(a, b), int(E.vertices.size()));
      if(it.second)
      {
        E.vertices.push_back({{a, b}});
        E.faces.push_back({{int(t), -1}});
      }
      else
        E.faces[it.first->second][1] = int(t);
    }
  const std::size_t ne = E.vertices.size();
  E.angle_deg.assign(ne, 0.);
  E.turn.assign(ne, 0.);
  for(std::size_t e = 0; e < ne; ++e)
  {
    const int f0 = E.faces[e][0], f1 = E.faces[e][1];
    if(f1 < 0) continue;
    const Vector_3 n0 = unit_normal(s, f0), n1 = unit_normal(s, f1);
    const double c = (std::max)(-1., (std::min)(1., n0 * n1));
    E.angle_deg[e] = std::acos(c) * 180. / CGAL_PI;
    // convex if the far vertex of the second triangle lies below the first one's plane
    int far = -1;
    for(int v : s.triangles[f1])
      if(v != E.vertices[e][0] && v != E.vertices[e][1]) far = v;
    const bool convex = n0 * (s.points[far] - s.points[E.vertices[e][0]]) <= 0;
    E.turn[e] = (convex ? 1. : -1.) * std::acos(c);
  }
  return E;
}

} // namespace internal
} // namespace Hexahedral_meshing
} // namespace CGAL

#endif // CGAL_HEXAHEDRAL_MESHING_INTERNAL_SURFACE_EDGES_H

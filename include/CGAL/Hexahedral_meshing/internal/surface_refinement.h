// Copyright (c) 2026 The Hexahedral_meshing developers.
// This file is part of the Hexahedral_meshing package for CGAL.
// SPDX-License-Identifier: GPL-3.0-or-later OR LicenseRef-Commercial
//
// Refinement of a coarse tessellation of a smooth surface before Mesh_3.  The tet mesh's
// boundary facets lie on the input's triangles, so a coarse smooth input (an organic model
// of a few thousand triangles, whose neighbouring triangles turn by 20 to 40 degrees) gives
// the frame field a boundary whose normal jumps by that much from one facet to the next:
// the frames cannot follow it, the boundary's normal axis switches between neighbouring
// facets and singular lines end on the surface with their axis tangent to it.  Each step is
// one step of Loop subdivision, the feature curves kept as creases: the normal's jumps
// shrink to a fraction, at the price of a surface slightly inside the input's convex parts
// (the distance is reported).  Phong tessellation, which keeps the input's vertices, was
// tried first: it bulges across the sharper facets and folded hand, dino and turbine.
#ifndef CGAL_HEXAHEDRAL_MESHING_INTERNAL_SURFACE_REFINEMENT_H
#define CGAL_HEXAHEDRAL_MESHING_INTERNAL_SURFACE_REFINEMENT_H

#include <CGAL/Hexahedral_meshing/Triangle_soup.h>
#include <CGAL/Hexahedral_meshing/feature_curves.h>
#include <CGAL/Hexahedral_meshing/internal/kernel.h>
#include <CGAL/Hexahedral_meshing/internal/surface_edges.h>

#include <CGAL/AABB_tree.h>
#include <CGAL/AABB_traits.h>
#include <CGAL/AABB_triangle_primitive.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <string>
#include <vector>

namespace CGAL {
namespace Hexahedral_meshing {
namespace internal {

// the largest angle between the normals of two triangles sharing an edge that is not a crease
inline double largest_smooth_turn_deg(const Surface_edges& E, const std::vector<char>& crease)
{
  double largest = 0;
  for(std::size_t e = 0; e < E.vertices.size(); ++e)
    if(!crease[e] && E.faces[e][1] >= 0) largest = (std::max)(largest, E.angle_deg[e]);
  return largest;
}

// one step of Loop subdivision with creases (Hoppe et al., "Piecewise smooth surface
// reconstruction", 1994): every triangle split in four; a new vertex on a crease edge is its
// midpoint, elsewhere 3/8 of its ends and 1/8 of the two opposite vertices; an old vertex on
// two crease edges moves along them (3/4 itself, 1/8 each crease neighbour), one on more is
// a corner and stays, any other takes Warren's weights from all its neighbours.  The
// surface is smooth in the limit except along the creases.  `crease` (per edge of `s`)
// becomes the creases of the result
inline Triangle_soup refine_surface_once(const Triangle_soup& s, std::vector<char>& crease)
{
  const Surface_edges E = surface_edges(s);
  const std::size_t nv = s.points.size();
  std::vector<std::vector<int> > neighbours(nv), crease_neighbours(nv);
  for(std::size_t e = 0; e < E.vertices.size(); ++e)
  {
    const int a = E.vertices[e][0], b = E.vertices[e][1];
    neighbours[a].push_back(b);
    neighbours[b].push_back(a);
    // an edge with one triangle (not in a closed surface) is kept like a crease
    if(crease[e] || E.faces[e][1] < 0)
    {
      crease_neighbours[a].push_back(b);
      crease_neighbours[b].push_back(a);
    }
  }
  Triangle_soup r;
  r.name = s.name;
  r.points.resize(nv);
  for(std::size_t v = 0; v < nv; ++v)
  {
    const Point_3& p = s.points[v];
    const std::size_t k = crease_neighbours[v].size(), n = neighbours[v].size();
    Vector_3 sum = CGAL::NULL_VECTOR;
    if(k == 2)
    {
      for(int w : crease_neighbours[v]) sum = sum + (s.points[w] - p);
      r.points[v] = p + 0.125 * sum;
    }
    else if(k > 2 || n < 3)
      r.points[v] = p;
    else
    {
      const double beta = n == 3 ? 3. / 16. : 3. / (8. * double(n));
      for(int w : neighbours[v]) sum = sum + (s.points[w] - p);
      r.points[v] = p + beta * sum;
    }
  }
  std::vector<int> mid(E.vertices.size());
  for(std::size_t e = 0; e < E.vertices.size(); ++e)
  {
    const int a = E.vertices[e][0], b = E.vertices[e][1];
    Point_3 p = CGAL::midpoint(s.points[a], s.points[b]);
    if(!crease[e] && E.faces[e][1] >= 0)
    {
      Vector_3 opposite = CGAL::NULL_VECTOR;
      for(int t : E.faces[e])
        for(int v : s.triangles[t])
          if(v != a && v != b) opposite = opposite + (s.points[v] - p);
      p = p + 0.125 * opposite; // 3/8 a + 3/8 b + 1/8 c + 1/8 d
    }
    mid[e] = int(r.points.size());
    r.points.push_back(p);
  }
  std::vector<std::uint64_t> crease_keys;
  for(std::size_t e = 0; e < E.vertices.size(); ++e)
    if(crease[e])
    {
      crease_keys.push_back(undirected_key(E.vertices[e][0], mid[e]));
      crease_keys.push_back(undirected_key(mid[e], E.vertices[e][1]));
    }
  r.triangles.reserve(4 * s.triangles.size());
  for(const auto& f : s.triangles)
  {
    const int m01 = mid[E.edge(f[0], f[1])], m12 = mid[E.edge(f[1], f[2])], m20 = mid[E.edge(f[2], f[0])];
    r.triangles.push_back({{f[0], m01, m20}});
    r.triangles.push_back({{m01, f[1], m12}});
    r.triangles.push_back({{m20, m12, f[2]}});
    r.triangles.push_back({{m01, m12, m20}});
  }
  const Surface_edges R = surface_edges(r);
  crease.assign(R.vertices.size(), 0);
  for(std::uint64_t k : crease_keys) crease[R.id.at(k)] = 1;
  return r;
}

// the largest and the mean distance from the vertices of `surface` to the triangles of
// `input`, relative to the diagonal, in words.  One-sided on purpose (not
// hausdorff_distance()): a self-intersecting input has triangles inside the solid, which
// an envelope must not come near
inline std::string surface_distance(const Triangle_soup& surface, const Triangle_soup& input, double diag)
{
  typedef std::vector<Kernel::Triangle_3>::const_iterator Iterator;
  typedef CGAL::AABB_triangle_primitive<Kernel, Iterator> Primitive;
  typedef CGAL::AABB_tree<CGAL::AABB_traits<Kernel, Primitive> > Tree;
  std::vector<Kernel::Triangle_3> triangles;
  for(const auto& t : input.triangles)
    if(t[0] >= 0 && t[1] >= 0 && t[2] >= 0)
    {
      Kernel::Triangle_3 tr(input.points[t[0]], input.points[t[1]], input.points[t[2]]);
      if(!tr.is_degenerate()) triangles.push_back(tr);
    }
  if(triangles.empty() || surface.points.empty() || !(diag > 0)) return "not measured (no triangle)";
  Tree tree(triangles.cbegin(), triangles.cend());
  tree.accelerate_distance_queries();
  double largest = 0, sum = 0;
  for(const Point_3& p : surface.points)
  {
    const double d = std::sqrt(CGAL::to_double(tree.squared_distance(p)));
    largest = (std::max)(largest, d);
    sum += d;
  }
  return "largest " + std::to_string(largest / diag) + ", mean " + std::to_string(sum / double(surface.points.size()) / diag) +
         " x diagonal";
}

// What refine_smooth_surface() did
struct Surface_refinement
{
  int steps = 0;
  double largest_turn_before_deg = 0, largest_turn_after_deg = 0;
};

// Refines `s` (at most `max_steps` times, and not beyond `max_triangles`) until no two
// triangles that meet at an edge outside the kept `curves` turn by more than
// `angle_deg`; edges that turn by more than `crease_angle_deg` stay creases.  A surface that already satisfies it (flat faces between creases) is
// returned as it is.
inline Triangle_soup refine_smooth_surface(const Triangle_soup& s, const std::vector<Feature_curve>& curves,
                                           double angle_deg, double crease_angle_deg, int max_steps, std::size_t max_triangles,
                                           Surface_refinement& info)
{
  info = Surface_refinement();
  Triangle_soup r = s;
  std::vector<char> crease;
  {
    const Surface_edges E = surface_edges(r);
    crease.assign(E.vertices.size(), 0);
    for(const Feature_curve& c : curves)
      if(c.status == Feature_curve::KEPT)
        for(std::size_t k = 0; k + 1 < c.vertices.size(); ++k) crease[E.edge(c.vertices[k], c.vertices[k + 1])] = 1;
    // an edge sharper than `crease_angle_deg` that is not a curve (a crease too short to
    // protect, a sliver's edge) is no facet of a smooth surface either: bending the
    // patches across it would fold them
    for(std::size_t e = 0; e < E.vertices.size(); ++e)
      if(E.faces[e][1] >= 0 && E.angle_deg[e] > crease_angle_deg) crease[e] = 1;
    info.largest_turn_before_deg = info.largest_turn_after_deg = largest_smooth_turn_deg(E, crease);
  }
  while(info.steps < max_steps && info.largest_turn_after_deg > angle_deg && 4 * r.triangles.size() <= max_triangles)
  {
    r = refine_surface_once(r, crease);
    ++info.steps;
    info.largest_turn_after_deg = largest_smooth_turn_deg(surface_edges(r), crease);
  }
  r.warnings = s.warnings;
  return r;
}

} // namespace internal
} // namespace Hexahedral_meshing
} // namespace CGAL

#endif // CGAL_HEXAHEDRAL_MESHING_INTERNAL_SURFACE_REFINEMENT_H

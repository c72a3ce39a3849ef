// Copyright (c) 2026 The Hexahedral_meshing developers.
// This file is part of the Hexahedral_meshing package for CGAL.
// SPDX-License-Identifier: GPL-3.0-or-later OR LicenseRef-Commercial
//
// Implementation of <CGAL/Hexahedral_meshing/post_processing.h>.
#ifndef CGAL_HEXAHEDRAL_MESHING_INTERNAL_POST_PROCESSING_IMPL_H
#define CGAL_HEXAHEDRAL_MESHING_INTERNAL_POST_PROCESSING_IMPL_H

#include <CGAL/Hexahedral_meshing/post_processing.h>
#include <CGAL/Hexahedral_meshing/hex_quality.h>

#include <CGAL/AABB_segment_primitive.h>
#include <CGAL/AABB_traits.h>
#include <CGAL/AABB_tree.h>
#include <CGAL/AABB_triangle_primitive.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>
#include <vector>

namespace CGAL {
namespace Hexahedral_meshing {
namespace internal {

// the smallest and the sum of the scaled Jacobians of some hexes
struct Local_quality
{
  double min = std::numeric_limits<double>::infinity(), sum = 0;
  // the rule of every move: a higher minimum, or the same and (if `sum_counts`) a higher sum
  bool better_than(const Local_quality& o, bool sum_counts) const
  {
    return min > o.min + 1e-12 || (sum_counts && min >= o.min && sum > o.sum + 1e-9);
  }
};

inline Local_quality local_quality(const Hex_mesh& h, const std::vector<int>& hexes)
{
  Local_quality q;
  for(int i : hexes)
  {
    const double sj = scaled_jacobian(h.corners(std::size_t(i)));
    q.min = (std::min)(q.min, sj);
    q.sum += sj;
  }
  return q;
}

} // namespace internal

CGAL_HM_INLINE void post_process(Hex_mesh& h, const Tetrahedral_mesh& tets, const Triangle_soup& surface,
                                 const Post_processing_options& o, Post_processing_info* info_out)
{
  using namespace internal;
  Post_processing_info info;
  const std::size_t nv = h.points.size(), nh = h.hexes.size();
  std::vector<std::vector<int> > hexes_of(nv);
  for(std::size_t i = 0; i < nh; ++i)
    for(int v : h.hexes[i]) hexes_of[v].push_back(int(i));
  std::vector<int> all(nh);
  for(std::size_t i = 0; i < nh; ++i) all[i] = int(i);
  info.sj_min_before = nh ? local_quality(h, all).min : 0;

  // boundary quads: the faces in one hex; their outward normals at their vertices
  // quad (sorted vertices) -> (hex, face) of its last occurrence and its number of hexes
  std::map<std::array<int, 4>, std::pair<std::pair<int, int>, int> > quads;
  for(std::size_t i = 0; i < nh; ++i)
    for(int f = 0; f < 6; ++f)
    {
      std::array<int, 4> k;
      for(int j = 0; j < 4; ++j) k[j] = h.hexes[i][Hex_mesh::face_local_vertices(f)[j]];
      std::sort(k.begin(), k.end());
      auto& q = quads[k];
      q.first = {int(i), f};
      ++q.second;
    }
  std::vector<std::vector<Vector_3> > normals(nv);
  std::vector<char> boundary(nv, 0);
  for(const auto& [k, q] : quads)
  {
    if(q.second != 1) continue;
    const auto [i, f] = q.first;
    const auto& l = Hex_mesh::face_local_vertices(f);
    const Point_3* p[4];
    for(int j = 0; j < 4; ++j) p[j] = &h.points[h.hexes[i][l[j]]];
    Vector_3 nrm = CGAL::cross_product(*p[2] - *p[0], *p[3] - *p[1]);
    const double len = std::sqrt(nrm.squared_length());
    if(len > 0) nrm = nrm / len;
    for(int j = 0; j < 4; ++j)
    {
      boundary[h.hexes[i][l[j]]] = 1;
      normals[h.hexes[i][l[j]]].push_back(nrm);
    }
  }

  typedef Kernel::Triangle_3 Triangle_3;
  typedef Kernel::Segment_3 Segment_3;
  typedef std::vector<Triangle_3>::const_iterator Titer;
  typedef std::vector<Segment_3>::const_iterator Siter;
  typedef CGAL::AABB_tree<CGAL::AABB_traits<Kernel, CGAL::AABB_triangle_primitive<Kernel, Titer> > > Ttree;
  typedef CGAL::AABB_tree<CGAL::AABB_traits<Kernel, CGAL::AABB_segment_primitive<Kernel, Siter> > > Stree;
  std::vector<Triangle_3> tris;
  for(const auto& t : surface.triangles) tris.emplace_back(surface.points[t[0]], surface.points[t[1]], surface.points[t[2]]);
  Ttree ttree(tris.begin(), tris.end());
  if(!tris.empty()) ttree.accelerate_distance_queries();
  std::vector<Segment_3> segs;
  for(const auto& e : tets.feature_edges) segs.emplace_back(tets.points[e[0]], tets.points[e[1]]);
  Stree stree(segs.begin(), segs.end());
  if(!segs.empty()) stree.accelerate_distance_queries();
  // how many ways the boundary quads at a vertex face (greedy clusters of 40 degrees):
  // 1 on a face, 2 on a feature curve, 3 or more at a corner
  std::vector<int> ways(nv, 0);
  for(std::size_t v = 0; v < nv; ++v)
  {
    std::vector<Vector_3> dirs;
    for(const Vector_3& n : normals[v])
    {
      bool found = false;
      for(const Vector_3& d : dirs) found = found || n * d > std::cos(40. * CGAL_PI / 180.);
      if(!found) dirs.push_back(n);
    }
    ways[v] = int(dirs.size());
  }
  if(o.snap && !surface.triangles.empty())
  {
    const std::vector<Point_3> before = h.points;
    for(std::size_t v = 0; v < nv; ++v)
    {
      if(!boundary[v]) continue;
      if(ways[v] >= 3 && !tets.feature_corners.empty())
      {
        double best = std::numeric_limits<double>::infinity();
        Point_3 q = h.points[v];
        for(int c : tets.feature_corners)
          if(CGAL::squared_distance(tets.points[c], h.points[v]) < best)
          {
            best = CGAL::squared_distance(tets.points[c], h.points[v]);
            q = tets.points[c];
          }
        h.points[v] = q;
        ++info.snapped_to_corners;
      }
      else if(ways[v] >= 2 && !segs.empty())
      {
        h.points[v] = stree.closest_point(h.points[v]);
        ++info.snapped_to_features;
      }
      else
      {
        h.points[v] = ttree.closest_point(h.points[v]);
        ++info.snapped_to_surface;
      }
    }
    // undo the snaps of the vertices of hexes they inverted, until none is
    for(int round = 0; round < 10; ++round)
    {
      std::size_t undone = 0;
      for(std::size_t i = 0; i < nh; ++i)
        if(!is_positively_oriented(h.corners(i)))
          for(int v : h.hexes[i])
            if(!(h.points[v] == before[v]))
            {
              h.points[v] = before[v];
              ++undone;
            }
      info.snaps_undone += long(undone);
      if(undone == 0) break;
    }
  }

  // smoothing of interior vertices, a move kept only if it raises the local minimum
  std::vector<std::vector<int> > neighbours(nv);
  for(std::size_t i = 0; i < nh; ++i)
    for(int e = 0; e < 12; ++e)
    {
      const int a = h.hexes[i][Hex_mesh::edge_local_vertices(e)[0]], b = h.hexes[i][Hex_mesh::edge_local_vertices(e)[1]];
      neighbours[a].push_back(b);
      neighbours[b].push_back(a);
    }
  for(auto& n : neighbours)
  {
    std::sort(n.begin(), n.end());
    n.erase(std::unique(n.begin(), n.end()), n.end());
  }
  for(int sweep = 0; sweep < o.smoothing_iterations; ++sweep)
  {
    long moves = 0;
    for(std::size_t v = 0; v < nv; ++v)
    {
      if(neighbours[v].empty()) continue;
      // interior vertices move freely; face vertices within the surface (toward the mean of
      // their boundary neighbours, projected back); feature and corner vertices stay
      const bool on_face = boundary[v] && ways[v] == 1 && !tris.empty();
      if(boundary[v] && !on_face) continue;
      double x = 0, y = 0, z = 0, k = 0;
      for(int u : neighbours[v])
        if(!on_face || boundary[u]) { x += h.points[u].x(); y += h.points[u].y(); z += h.points[u].z(); k += 1; }
      if(k == 0) continue;
      const Point_3 old = h.points[v];
      Point_3 target(x / k, y / k, z / k);
      if(on_face) target = ttree.closest_point(target);
      const Local_quality q0 = local_quality(h, hexes_of[v]);
      for(double t : {1.0, 0.5, 0.25})
      {
        h.points[v] = old + t * (target - old);
        if(on_face && t != 1.0) h.points[v] = ttree.closest_point(h.points[v]);
        if(local_quality(h, hexes_of[v]).better_than(q0, true)) { ++moves; break; }
        h.points[v] = old;
      }
    }
    info.smoothing_moves += moves;
    if(moves == 0) break;
  }
  // then a pattern search per vertex on the same rule (raise the local minimum, or keep
  // it and raise the local sum): the mean of the neighbours is a good move for a regular
  // vertex only, around a singular one the best position is elsewhere.  Steps of a tenth
  // of the vertex's mean edge length, halved each time none of the six is better, until a
  // hundredth of that
  if(o.optimization_sweeps > 0)
  {
    std::vector<double> step(nv, 0.);
    for(std::size_t v = 0; v < nv; ++v)
    {
      double l = 0;
      for(int u : neighbours[v]) l += std::sqrt(CGAL::squared_distance(h.points[u], h.points[v]));
      if(!neighbours[v].empty()) step[v] = 0.1 * l / double(neighbours[v].size());
    }
    const std::vector<double> step0 = step;
    for(int sweep = 0; sweep < o.optimization_sweeps; ++sweep)
    {
      long moves = 0, movable = 0;
      for(std::size_t v = 0; v < nv; ++v)
      {
        if(neighbours[v].empty() || step[v] <= 0) continue;
        // face vertices slide within the surface, feature-curve vertices along the curves
        // (corners stay), both for the minimum only
        const bool on_face = boundary[v] && ways[v] == 1 && !tris.empty() && o.optimize_boundary_vertices;
        const bool on_curve = boundary[v] && ways[v] == 2 && !segs.empty() && o.optimize_boundary_vertices;
        const bool on_surface = on_face || on_curve;
        if(boundary[v] && !on_surface) continue;
        ++movable;
        const Point_3 old = h.points[v];
        Point_3 best = old;
        Local_quality bq = local_quality(h, hexes_of[v]);
        for(int d = 0; d < 6; ++d)
        {
          const double t = (d % 2 ? -1. : 1.) * step[v];
          Point_3 c(old.x() + (d / 2 == 0 ? t : 0.), old.y() + (d / 2 == 1 ? t : 0.), old.z() + (d / 2 == 2 ? t : 0.));
          if(on_face) c = ttree.closest_point(c);
          if(on_curve) c = stree.closest_point(c);
          h.points[v] = c;
          // a boundary vertex moves only for the minimum: sliding face vertices for the sum
          // spread the quads' chords over the curvature (torus at hex size 0.018: Hausdorff
          // 1.93e-3 -> 2.02e-3, over the goal, for +0.0004 in the mean)
          const Local_quality q1 = local_quality(h, hexes_of[v]);
          if(q1.better_than(bq, !on_surface))
          {
            best = c;
            bq = q1;
          }
        }
        h.points[v] = best;
        if(best == old) step[v] *= 0.5;
        else ++moves;
        // converged; going on to a thousandth raised the means measured by at most 0.0011
        // (sphere 0.9347 -> 0.9358) for 35% more time
        if(step[v] < 1e-2 * step0[v]) step[v] = 0;
      }
      info.smoothing_moves += moves;
      if(movable == 0) break;
    }
  }
  info.sj_min_after = nh ? local_quality(h, all).min : 0;
  if(info_out) *info_out = info;
}

} // namespace Hexahedral_meshing
} // namespace CGAL

#endif // CGAL_HEXAHEDRAL_MESHING_INTERNAL_POST_PROCESSING_IMPL_H

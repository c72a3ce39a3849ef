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

// The boundary of a hex mesh: its vertices on boundary quads (the faces in one hex), the
// outward normals of those quads at each, and how many ways they face (greedy clusters of
// 40 degrees): 1 on a face, 2 on a feature curve, 3 or more at a corner
struct Hex_boundary
{
  std::vector<char> boundary;
  std::vector<int> ways;

  explicit Hex_boundary(const Hex_mesh& h)
  {
    const std::size_t nv = h.points.size(), nh = h.hexes.size();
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
    boundary.assign(nv, 0);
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
    ways.assign(nv, 0);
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
  }
};

// The reference surface and the feature curves, for closest-point queries
struct Snap_targets
{
  typedef Kernel::Triangle_3 Triangle_3;
  typedef Kernel::Segment_3 Segment_3;
  typedef std::vector<Triangle_3>::const_iterator Titer;
  typedef std::vector<Segment_3>::const_iterator Siter;
  typedef CGAL::AABB_tree<CGAL::AABB_traits<Kernel, CGAL::AABB_triangle_primitive<Kernel, Titer> > > Ttree;
  typedef CGAL::AABB_tree<CGAL::AABB_traits<Kernel, CGAL::AABB_segment_primitive<Kernel, Siter> > > Stree;
  std::vector<Triangle_3> tris;
  std::vector<Segment_3> segs;
  Ttree ttree;
  Stree stree;

  Snap_targets(const Tetrahedral_mesh& tets, const Triangle_soup& surface)
  {
    for(const auto& t : surface.triangles)
      tris.emplace_back(surface.points[t[0]], surface.points[t[1]], surface.points[t[2]]);
    ttree.insert(tris.begin(), tris.end());
    if(!tris.empty())
    {
      ttree.build();
      ttree.accelerate_distance_queries();
    }
    for(const auto& e : tets.feature_edges) segs.emplace_back(tets.points[e[0]], tets.points[e[1]]);
    stree.insert(segs.begin(), segs.end());
    if(!segs.empty())
    {
      stree.build();
      stree.accelerate_distance_queries();
    }
  }
};

// The quads' normals miss a flat crease (under 40 degrees, crossed by two hexes), and at a
// corner where it ends they see one way fewer: a boundary vertex that the map put on a
// feature curve or corner (to rounding: its crease is an integer iso-line there) is counted
// as such, so that the snapping and the smoothing keep it there
inline void mark_vertices_on_features(const Hex_mesh& h, const Tetrahedral_mesh& tets, const Snap_targets& T,
                                      Hex_boundary& B)
{
  const double tolerance2 = CGAL::square(1e-7 * tets.bbox_diagonal());
  for(std::size_t v = 0; v < h.points.size(); ++v)
  {
    if(!B.boundary[v] || B.ways[v] >= 3) continue;
    for(int c : tets.feature_corners)
      if(CGAL::squared_distance(tets.points[c], h.points[v]) <= tolerance2) B.ways[v] = 3;
    if(B.ways[v] == 1 && !T.segs.empty() && T.stree.squared_distance(h.points[v]) <= tolerance2) B.ways[v] = 2;
  }
}

// boundary vertices snapped to the corners, the feature curves or the surface (by how many
// ways their quads face); the snaps of the vertices of hexes they inverted are undone,
// until none is
inline void snap_boundary(Hex_mesh& h, const Tetrahedral_mesh& tets, const Hex_boundary& B, const Snap_targets& T,
                          Post_processing_info& info)
{
  const std::size_t nv = h.points.size(), nh = h.hexes.size();
  const std::vector<Point_3> before = h.points;
  for(std::size_t v = 0; v < nv; ++v)
  {
    if(!B.boundary[v]) continue;
    if(B.ways[v] >= 3 && !tets.feature_corners.empty())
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
    else if(B.ways[v] >= 2 && !T.segs.empty())
    {
      h.points[v] = T.stree.closest_point(h.points[v]);
      ++info.snapped_to_features;
    }
    else
    {
      h.points[v] = T.ttree.closest_point(h.points[v]);
      ++info.snapped_to_surface;
    }
  }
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

// the vertices joined to each vertex by a hex edge, sorted
inline std::vector<std::vector<int> > hex_vertex_neighbours(const Hex_mesh& h)
{
  std::vector<std::vector<int> > neighbours(h.points.size());
  for(std::size_t i = 0; i < h.hexes.size(); ++i)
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
  return neighbours;
}

// Laplacian smoothing, a move kept only if it raises the local minimum (or keeps it and
// raises the local sum): interior vertices move freely; face vertices within the surface
// (toward the mean of their boundary neighbours, projected back); feature and corner
// vertices stay
inline void smooth_hex_vertices(Hex_mesh& h, const Hex_boundary& B, const Snap_targets& T,
                                const std::vector<std::vector<int> >& neighbours,
                                const std::vector<std::vector<int> >& hexes_of, int iterations,
                                Post_processing_info& info)
{
  const std::size_t nv = h.points.size();
  for(int sweep = 0; sweep < iterations; ++sweep)
  {
    long moves = 0;
    for(std::size_t v = 0; v < nv; ++v)
    {
      if(neighbours[v].empty()) continue;
      const bool on_face = B.boundary[v] && B.ways[v] == 1 && !T.tris.empty();
      if(B.boundary[v] && !on_face) continue;
      double x = 0, y = 0, z = 0, k = 0;
      for(int u : neighbours[v])
        if(!on_face || B.boundary[u]) { x += h.points[u].x(); y += h.points[u].y(); z += h.points[u].z(); k += 1; }
      if(k == 0) continue;
      const Point_3 old = h.points[v];
      Point_3 target(x / k, y / k, z / k);
      if(on_face) target = T.ttree.closest_point(target);
      const Local_quality q0 = local_quality(h, hexes_of[v]);
      for(double t : {1.0, 0.5, 0.25})
      {
        h.points[v] = old + t * (target - old);
        if(on_face && t != 1.0) h.points[v] = T.ttree.closest_point(h.points[v]);
        if(local_quality(h, hexes_of[v]).better_than(q0, true)) { ++moves; break; }
        h.points[v] = old;
      }
    }
    info.smoothing_moves += moves;
    if(moves == 0) break;
  }
}

// a pattern search per vertex on the same rule: the mean of the neighbours is a good move
// for a regular vertex only, around a singular one the best position is elsewhere.  Steps
// of a tenth of the vertex's mean edge length, halved each time none of the six is better,
// until a hundredth of that
inline void pattern_search_hex_vertices(Hex_mesh& h, const Hex_boundary& B, const Snap_targets& T,
                                        const std::vector<std::vector<int> >& neighbours,
                                        const std::vector<std::vector<int> >& hexes_of,
                                        const Post_processing_options& o, Post_processing_info& info)
{
  const std::size_t nv = h.points.size();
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
      const bool on_face = B.boundary[v] && B.ways[v] == 1 && !T.tris.empty() && o.optimize_boundary_vertices;
      const bool on_curve = B.boundary[v] && B.ways[v] == 2 && !T.segs.empty() && o.optimize_boundary_vertices;
      const bool on_surface = on_face || on_curve;
      if(B.boundary[v] && !on_surface) continue;
      ++movable;
      const Point_3 old = h.points[v];
      Point_3 best = old;
      Local_quality bq = local_quality(h, hexes_of[v]);
      for(int d = 0; d < 6; ++d)
      {
        const double t = (d % 2 ? -1. : 1.) * step[v];
        Point_3 c(old.x() + (d / 2 == 0 ? t : 0.), old.y() + (d / 2 == 1 ? t : 0.), old.z() + (d / 2 == 2 ? t : 0.));
        if(on_face) c = T.ttree.closest_point(c);
        if(on_curve) c = T.stree.closest_point(c);
        h.points[v] = c;
        // a boundary vertex moves only for the minimum: sliding face vertices for the sum
        // spreads the quads' chords over the curvature and moves the boundary off the
        // surface by more than it gains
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
      if(step[v] < 1e-2 * step0[v]) step[v] = 0; // converged
    }
    info.smoothing_moves += moves;
    if(movable == 0) break;
  }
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
  Hex_boundary B(h);
  const Snap_targets T(tets, surface);
  mark_vertices_on_features(h, tets, T, B);
  if(o.snap && !surface.triangles.empty()) snap_boundary(h, tets, B, T, info);
  const std::vector<std::vector<int> > neighbours = hex_vertex_neighbours(h);
  smooth_hex_vertices(h, B, T, neighbours, hexes_of, o.smoothing_iterations, info);
  if(o.optimization_sweeps > 0) pattern_search_hex_vertices(h, B, T, neighbours, hexes_of, o, info);
  info.sj_min_after = nh ? local_quality(h, all).min : 0;
  if(info_out) *info_out = info;
}

} // namespace Hexahedral_meshing
} // namespace CGAL

#endif // CGAL_HEXAHEDRAL_MESHING_INTERNAL_POST_PROCESSING_IMPL_H

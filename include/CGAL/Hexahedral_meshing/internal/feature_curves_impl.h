// Copyright (c) 2026 The Hexahedral_meshing developers.
// This file is part of the Hexahedral_meshing package for CGAL.
// SPDX-License-Identifier: GPL-3.0-or-later OR LicenseRef-Commercial
//
// Implementation of <CGAL/Hexahedral_meshing/feature_curves.h>.
#ifndef CGAL_HEXAHEDRAL_MESHING_INTERNAL_FEATURE_CURVES_IMPL_H
#define CGAL_HEXAHEDRAL_MESHING_INTERNAL_FEATURE_CURVES_IMPL_H

#include <CGAL/Hexahedral_meshing/feature_curves.h>
#include <CGAL/Hexahedral_meshing/Error_code.h>
#include <CGAL/Hexahedral_meshing/internal/surface_edges.h>
#include <CGAL/Real_timer.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>
#include <utility>
#include <vector>

namespace CGAL {
namespace Hexahedral_meshing {
namespace internal {

// the distance from p to the segment ab if p lies beside it (its projection strictly
// inside), else infinity: the edges beyond a segment's ends continue its curve, they do
// not share its turning
inline double beside_distance(const Point_3& p, const Point_3& a, const Point_3& b)
{
  const Vector_3 ab = b - a;
  const double l2 = ab.squared_length();
  const double t = l2 > 0 ? ((p - a) * ab) / l2 : -1.;
  if(!(t > 0 && t < 1)) return std::numeric_limits<double>::infinity();
  return std::sqrt(CGAL::squared_distance(p, a + t * ab));
}

// per candidate edge: whether its turning is concentrated on it.  The nearly parallel edges
// (within 30 degrees) beside it, within `radius`, that turn the same way must add up to less
// than half its turn; on a tessellated cylinder every facet edge turns alike and its
// neighbours share its turning
inline std::vector<char> concentrated_turns(const Triangle_soup& s, const Surface_edges& E,
                                            const std::vector<char>& candidate, double radius)
{
  const std::size_t ne = E.vertices.size();
  std::vector<char> crease(ne, 0);
  // a grid of edge midpoints, cell size `radius`
  std::map<std::array<long, 3>, std::vector<int> > grid;
  auto cell_of = [&](const Point_3& p) {
    return std::array<long, 3>{{long(std::floor(p.x() / radius)), long(std::floor(p.y() / radius)),
                                long(std::floor(p.z() / radius))}};
  };
  std::vector<Point_3> mid(ne);
  for(std::size_t e = 0; e < ne; ++e)
  {
    mid[e] = CGAL::midpoint(s.points[E.vertices[e][0]], s.points[E.vertices[e][1]]);
    grid[cell_of(mid[e])].push_back(int(e));
  }
  const double cos_parallel = std::cos(30. * CGAL_PI / 180.);
  for(std::size_t e = 0; e < ne; ++e)
  {
    if(!candidate[e]) continue;
    const Point_3 &a = s.points[E.vertices[e][0]], &b = s.points[E.vertices[e][1]];
    const Vector_3 d = (b - a) / std::sqrt((b - a).squared_length());
    // on a coarse tessellation the next parallel edge is a triangle height away, which may
    // be more than `radius`: below 60 degrees (a facet edge of a smooth surface turns less)
    // the neighbourhood reaches one and a half heights, up to twice `radius`; a sharper
    // edge keeps `radius`, so that the two rims of a plate thinner than a hex stay creases
    double height = 0;
    if(std::abs(E.turn[e]) < CGAL_PI / 3)
      for(int f : E.faces[e])
        if(f >= 0)
          for(int v : s.triangles[f])
            height = (std::max)(height, std::sqrt(CGAL::squared_distance(s.points[v], Kernel::Line_3(a, b))));
    const double reach = (std::max)(radius, (std::min)(1.5 * height, 2 * radius));
    const long span = long(std::ceil(reach / radius));
    // the cells the segment's neighbourhood touches
    const std::array<long, 3> ca = cell_of(a), cb = cell_of(b);
    double shared = 0;
    for(long i = (std::min)(ca[0], cb[0]) - span; i <= (std::max)(ca[0], cb[0]) + span; ++i)
      for(long j = (std::min)(ca[1], cb[1]) - span; j <= (std::max)(ca[1], cb[1]) + span; ++j)
        for(long k = (std::min)(ca[2], cb[2]) - span; k <= (std::max)(ca[2], cb[2]) + span; ++k)
        {
          auto it = grid.find({{i, j, k}});
          if(it == grid.end()) continue;
          for(int f : it->second)
          {
            if(std::size_t(f) == e || E.turn[f] * E.turn[e] <= 0) continue;
            const Vector_3 df = s.points[E.vertices[f][1]] - s.points[E.vertices[f][0]];
            const double lf = std::sqrt(df.squared_length());
            if(!(lf > 0) || std::abs(df * d) < cos_parallel * lf) continue;
            const Point_3 &fa = s.points[E.vertices[f][0]], &fb = s.points[E.vertices[f][1]];
            if((std::min)(beside_distance(mid[f], a, b), beside_distance(mid[e], fa, fb)) > reach) continue;
            shared += std::abs(E.turn[f]);
          }
        }
    crease[e] = shared < 0.5 * std::abs(E.turn[e]);
  }
  return crease;
}

// the sharp edges chained into curves: ends at vertices of degree other than 2 and where
// the chain turns by more than 90 degrees (an acute angle, where Mesh_3 needs a corner)
inline std::vector<Feature_curve> chain_feature_curves(const Triangle_soup& s, const Surface_edges& E,
                                                       const std::vector<char>& sharp)
{
  const std::size_t nv = s.points.size();
  std::vector<std::vector<std::pair<int, int> > > around(nv); // (other vertex, edge)
  for(std::size_t e = 0; e < E.vertices.size(); ++e)
    if(sharp[e])
    {
      around[E.vertices[e][0]].push_back({E.vertices[e][1], int(e)});
      around[E.vertices[e][1]].push_back({E.vertices[e][0], int(e)});
    }
  for(auto& a : around) std::sort(a.begin(), a.end());
  std::vector<char> end(nv, 0);
  for(std::size_t v = 0; v < nv; ++v)
  {
    if(around[v].empty()) continue;
    if(around[v].size() != 2) { end[v] = 1; continue; }
    const Vector_3 u = s.points[v] - s.points[around[v][0].first], w = s.points[around[v][1].first] - s.points[v];
    end[v] = u * w < 0; // the angle at v is acute
  }
  std::vector<char> used(E.vertices.size(), 0);
  std::vector<Feature_curve> curves;
  auto walk = [&](int start, int first_edge) {
    Feature_curve c;
    c.vertices.push_back(start);
    int v = start, e = first_edge;
    while(true)
    {
      used[e] = 1;
      const int w = E.vertices[e][0] == v ? E.vertices[e][1] : E.vertices[e][0];
      c.vertices.push_back(w);
      if(w == start) { c.closed = true; break; }
      if(end[w]) break;
      int next = -1;
      for(const auto& o : around[w])
        if(!used[o.second]) { next = o.second; break; }
      if(next < 0) break;
      v = w;
      e = next;
    }
    return c;
  };
  for(std::size_t v = 0; v < nv; ++v) // open curves from their ends
    if(end[v])
      for(const auto& o : around[v])
        if(!used[o.second]) curves.push_back(walk(int(v), o.second));
  for(std::size_t e = 0; e < E.vertices.size(); ++e) // what is left: closed loops
    if(sharp[e] && !used[e]) curves.push_back(walk(E.vertices[e][0], int(e)));
  return curves;
}

inline void measure_feature_curve(const Triangle_soup& s, const Surface_edges& E,
                                  const std::map<std::pair<int, int>, int>& edge_of, Feature_curve& c)
{
  c.length = 0;
  c.angle_min_deg = 180;
  c.angle_max_deg = 0;
  double weighted = 0, concave = 0;
  for(std::size_t k = 0; k + 1 < c.vertices.size(); ++k)
  {
    const int a = c.vertices[k], b = c.vertices[k + 1];
    const int e = edge_of.at({(std::min)(a, b), (std::max)(a, b)});
    const double l = std::sqrt(CGAL::squared_distance(s.points[a], s.points[b]));
    c.length += l;
    weighted += l * E.angle_deg[e];
    if(E.turn[e] < 0) concave += l;
    c.angle_min_deg = (std::min)(c.angle_min_deg, E.angle_deg[e]);
    c.angle_max_deg = (std::max)(c.angle_max_deg, E.angle_deg[e]);
  }
  c.angle_mean_deg = c.length > 0 ? weighted / c.length : 0;
  c.concave = 2 * concave > c.length;
}

} // namespace internal

CGAL_HM_INLINE std::vector<Feature_curve> detect_feature_curves(const Triangle_soup& s, const Feature_curve_options& o,
                                                                Feature_curve_info* info_ptr)
{
  using namespace internal;
  CGAL::Real_timer timer;
  timer.start();
  if(!(o.feature_angle > 0) || !(o.feature_angle < 180))
    throw Error(INVALID_ARGUMENT, "feature angle must be in (0, 180) degrees");
  if(!(o.scale >= 0) || !(o.minimum_length >= 0))
    throw Error(INVALID_ARGUMENT, "feature curve lengths must not be negative");
  Feature_curve_info local;
  Feature_curve_info& info = info_ptr ? *info_ptr : local;
  info = Feature_curve_info();
  const double scale = o.scale > 0 ? o.scale : 0.05 * s.bbox_diagonal();
  const double minimum = o.minimum_length > 0 ? o.minimum_length : scale;
  const Surface_edges E = surface_edges(s);
  std::vector<char> candidate(E.vertices.size(), 0);
  for(std::size_t e = 0; e < E.vertices.size(); ++e) candidate[e] = E.angle_deg[e] > o.feature_angle;
  std::vector<char> sharp = scale > 0 ? concentrated_turns(s, E, candidate, 0.5 * scale) : candidate;
  for(std::size_t e = 0; e < E.vertices.size(); ++e)
  {
    info.candidate_edges += candidate[e];
    info.tessellation_edges += candidate[e] && !sharp[e];
  }
  std::map<std::pair<int, int>, int> edge_of;
  for(std::size_t e = 0; e < E.vertices.size(); ++e)
    if(candidate[e]) edge_of[{E.vertices[e][0], E.vertices[e][1]}] = int(e);
  // erosion: short curves that are closed or have a free end go, until none is left (a
  // junction may become a plain vertex and join two curves into a longer one)
  std::vector<Feature_curve> dropped, curves;
  while(true)
  {
    curves = chain_feature_curves(s, E, sharp);
    std::vector<int> degree(s.points.size(), 0);
    for(std::size_t e = 0; e < E.vertices.size(); ++e)
      if(sharp[e]) { ++degree[E.vertices[e][0]]; ++degree[E.vertices[e][1]]; }
    bool changed = false;
    for(Feature_curve& c : curves)
    {
      measure_feature_curve(s, E, edge_of, c);
      const bool free_end = c.closed || degree[c.vertices.front()] == 1 || degree[c.vertices.back()] == 1;
      if(c.length >= minimum || !free_end) continue;
      c.status = Feature_curve::TOO_SHORT;
      for(std::size_t k = 0; k + 1 < c.vertices.size(); ++k)
        sharp[edge_of.at({(std::min)(c.vertices[k], c.vertices[k + 1]), (std::max)(c.vertices[k], c.vertices[k + 1])})] = 0;
      dropped.push_back(c);
      changed = true;
    }
    if(!changed) break;
  }
  for(const Feature_curve& c : curves)
  {
    ++info.curves_kept;
    info.feature_edges += long(c.vertices.size()) - 1;
  }
  info.curves_dropped = long(dropped.size());
  curves.insert(curves.end(), dropped.begin(), dropped.end());
  info.seconds = timer.time();
  return curves;
}

} // namespace Hexahedral_meshing
} // namespace CGAL

#endif // CGAL_HEXAHEDRAL_MESHING_INTERNAL_FEATURE_CURVES_IMPL_H

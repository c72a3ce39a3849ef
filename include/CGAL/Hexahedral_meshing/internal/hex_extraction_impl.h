// Copyright (c) 2026 The Hexahedral_meshing developers.
// This file is part of the Hexahedral_meshing package for CGAL.
// SPDX-License-Identifier: GPL-3.0-or-later OR LicenseRef-Commercial
//
// Implementation of <CGAL/Hexahedral_meshing/hex_extraction.h>.
#ifndef CGAL_HEXAHEDRAL_MESHING_INTERNAL_HEX_EXTRACTION_IMPL_H
#define CGAL_HEXAHEDRAL_MESHING_INTERNAL_HEX_EXTRACTION_IMPL_H

#include <CGAL/Hexahedral_meshing/hex_extraction.h>
#include <CGAL/Real_timer.h>

#include <Eigen/Dense>

#include <algorithm>
#include <array>
#include <cmath>
#include <map>
#include <vector>

namespace CGAL {
namespace Hexahedral_meshing {
namespace internal {

// Points of the grid are kept in doubled integer coordinates (2u, 2v, 2w): integer points
// have even, hex centres odd coordinates, and the transitions (signed permutations plus
// integers) act on them exactly.
typedef std::array<long long, 3> Twice;
typedef std::array<long long, 4> Grid_key; // (cell, 2u, 2v, 2w) in that cell's chart

inline Point_3 twice_to_point(const Twice& p) { return Point_3(0.5 * double(p[0]), 0.5 * double(p[1]), 0.5 * double(p[2])); }

inline Twice apply_transition(const Integer_grid_map& map, int c, int i, const Twice& p)
{
  const Octahedral_group::Matrix& R = Octahedral_group::matrix(map.transitions[c][i]);
  Twice q;
  for(int d = 0; d < 3; ++d)
  {
    long long s = 2LL * map.translations[c][i][d];
    for(int e = 0; e < 3; ++e) s += R[e][d] * p[e]; // R^T p
    q[d] = s;
  }
  return q;
}

// the signs of the barycentric coordinates of p in cell c, for a positively oriented cell:
// the orientation of the cell with corner l replaced by p (exact)
inline std::array<CGAL::Orientation, 4> barycentric_signs(const Integer_grid_map& map, int c, const Point_3& p)
{
  const auto& U = map.parameters[c];
  std::array<Point_3, 4> q;
  for(int l = 0; l < 4; ++l) q[l] = Point_3(U[l][0], U[l][1], U[l][2]);
  std::array<CGAL::Orientation, 4> s;
  for(int l = 0; l < 4; ++l)
  {
    std::array<Point_3, 4> r = q;
    r[l] = p;
    s[l] = CGAL::orientation(r[0], r[1], r[2], r[3]);
  }
  return s;
}

// The point p of cell c lies on the simplex spanned by the corners whose barycentric sign
// is positive; its copies are in the cells around that simplex, reached through facets
// that contain it.  The canonical copy is the smallest (cell, point) of them.
inline Grid_key canonical_key(const Tetrahedral_mesh& m, const Integer_grid_map& map, int c, const Twice& p,
                              const std::array<CGAL::Orientation, 4>& signs)
{
  std::array<int, 4> sigma;
  int ns = 0;
  for(int l = 0; l < 4; ++l)
    if(signs[l] == CGAL::POSITIVE) sigma[ns++] = m.cells[c][l];
  Grid_key best = {{c, p[0], p[1], p[2]}};
  if(ns == 4) return best;
  std::vector<std::pair<int, Twice> > stack = {{c, p}};
  std::vector<int> seen = {c};
  while(!stack.empty())
  {
    const auto [x, px] = stack.back();
    stack.pop_back();
    const Grid_key k = {{x, px[0], px[1], px[2]}};
    if(k < best) best = k;
    for(int i = 0; i < 4; ++i)
    {
      // facet i (opposite corner i) contains the simplex iff corner i is not in it
      if(std::find(sigma.begin(), sigma.begin() + ns, m.cells[x][i]) != sigma.begin() + ns) continue;
      const int n = m.neighbors[x][i];
      if(n < 0 || std::find(seen.begin(), seen.end(), n) != seen.end()) continue;
      seen.push_back(n);
      stack.push_back({n, apply_transition(map, x, i, px)});
    }
  }
  return best;
}

// does the line from `from` to `to` (parameter space, cell c's chart) pass through facet i
// of c (closed triangle)?  Exact: the three orientations of the line with the facet's edges
// agree in sign (zeros allowed: through an edge or a vertex)
inline bool segment_crosses_facet(const Integer_grid_map& map, int c, int i, const Twice& from, const Twice& to)
{
  const auto& U = map.parameters[c];
  Point_3 q[3];
  int k = 0;
  for(int l = 0; l < 4; ++l)
    if(l != i) q[k++] = Point_3(U[l][0], U[l][1], U[l][2]);
  const Point_3 p = twice_to_point(from), t = twice_to_point(to);
  bool pos = false, neg = false;
  for(int e = 0; e < 3; ++e)
  {
    const CGAL::Orientation o = CGAL::orientation(p, t, q[e], q[(e + 1) % 3]);
    if(o == CGAL::POSITIVE) pos = true;
    if(o == CGAL::NEGATIVE) neg = true;
  }
  return !(pos && neg);
}

// object-space position of the parameter point p of cell c
inline Point_3 object_position(const Tetrahedral_mesh& m, const Integer_grid_map& map, int c, const Twice& p,
                               const std::array<CGAL::Orientation, 4>& signs)
{
  const auto& U = map.parameters[c];
  Eigen::Matrix3d A;
  for(int k = 0; k < 3; ++k) A.col(k) = U[k + 1] - U[0];
  const Eigen::Vector3d x(0.5 * double(p[0]), 0.5 * double(p[1]), 0.5 * double(p[2]));
  const Eigen::Vector3d l123 = A.partialPivLu().solve(x - U[0]);
  double lambda[4] = {1. - l123.sum(), l123[0], l123[1], l123[2]};
  // corners with a zero sign get exactly zero: the point stays on its simplex
  double sum = 0;
  for(int l = 0; l < 4; ++l)
  {
    if(signs[l] != CGAL::POSITIVE) lambda[l] = 0;
    lambda[l] = (std::max)(lambda[l], 0.);
    sum += lambda[l];
  }
  double X = 0, Y = 0, Z = 0;
  for(int l = 0; l < 4; ++l)
  {
    const Point_3& q = m.points[m.cells[c][l]];
    X += lambda[l] / sum * q.x();
    Y += lambda[l] / sum * q.y();
    Z += lambda[l] / sum * q.z();
  }
  return Point_3(X, Y, Z);
}

// the grid points of parity `odd` (centres) or even (vertices) in the closed cell c
template <typename F>
void for_each_grid_point(const Integer_grid_map& map, int c, bool odd, const F& f)
{
  const auto& U = map.parameters[c];
  long long lo[3], hi[3];
  for(int d = 0; d < 3; ++d)
  {
    double a = U[0][d], b = U[0][d];
    for(int l = 1; l < 4; ++l) { a = (std::min)(a, U[l][d]); b = (std::max)(b, U[l][d]); }
    // doubled coordinates of the right parity in [2a, 2b]
    lo[d] = (long long)std::ceil(2 * a);
    hi[d] = (long long)std::floor(2 * b);
    if((((lo[d] % 2) + 2) % 2 == 1) != odd) ++lo[d];
  }
  for(long long x = lo[0]; x <= hi[0]; x += 2)
    for(long long y = lo[1]; y <= hi[1]; y += 2)
      for(long long z = lo[2]; z <= hi[2]; z += 2)
      {
        const Twice p = {{x, y, z}};
        const std::array<CGAL::Orientation, 4> s = barycentric_signs(map, c, twice_to_point(p));
        if(std::find(s.begin(), s.end(), CGAL::NEGATIVE) != s.end()) continue;
        f(p, s);
      }
}

} // namespace internal

CGAL_HM_INLINE Hex_mesh extract_hexahedra(const Tetrahedral_mesh& m, const Integer_grid_map& map, Extraction_info* info_out)
{
  using namespace internal;
  CGAL::Real_timer timer;
  timer.start();
  Extraction_info info;
  Hex_mesh hex;
  const int nc = int(m.number_of_cells());
  CGAL_precondition(map.parameters.size() == std::size_t(nc));
  std::vector<char> positive(nc);
  for(int c = 0; c < nc; ++c) positive[c] = parameter_orientation(map.parameters[c]) == CGAL::POSITIVE;

  // ---- vertices: integer points, one per canonical copy
  std::map<Grid_key, int> vertex_of;
  for(int c = 0; c < nc; ++c)
  {
    if(!positive[c]) continue;
    for_each_grid_point(map, c, false, [&](const Twice& p, const std::array<CGAL::Orientation, 4>& s) {
      const Grid_key k = canonical_key(m, map, c, p, s);
      if(vertex_of.count(k)) return;
      vertex_of.emplace(k, int(hex.points.size()));
      hex.points.push_back(object_position(m, map, c, p, s));
    });
  }
  info.grid_points = long(hex.points.size());

  // ---- centres, each once, in its canonical cell
  std::map<Grid_key, int> centre_seen;
  std::vector<std::pair<int, Twice> > centres;
  for(int c = 0; c < nc; ++c)
  {
    if(!positive[c]) continue;
    for_each_grid_point(map, c, true, [&](const Twice& p, const std::array<CGAL::Orientation, 4>& s) {
      const Grid_key k = canonical_key(m, map, c, p, s);
      if(centre_seen.emplace(k, int(centres.size())).second) centres.push_back({c, p});
    });
  }
  info.centres = long(centres.size());

  // ---- hexes: walk from the centre to each corner (VTK order: bottom face
  // counter-clockwise seen from above, then the top face)
  static const int offset[8][3] = {{-1, -1, -1}, {1, -1, -1}, {1, 1, -1}, {-1, 1, -1},
                                   {-1, -1, 1},  {1, -1, 1},  {1, 1, 1},  {-1, 1, 1}};
  for(const auto& [c0, centre] : centres)
  {
    Hex_mesh::Hexahedron h;
    bool ok = true;
    for(int k = 0; k < 8 && ok; ++k)
    {
      Twice t = {{centre[0] + offset[k][0], centre[1] + offset[k][1], centre[2] + offset[k][2]}};
      Twice from = centre; // the segment's start, in the current cell's chart
      int c = c0, previous = -1;
      bool found = false;
      for(int step = 0; step < 4096; ++step)
      {
        if(!positive[c])
        {
          // a degenerate cell says nothing about direction: cross it away from where the
          // walk came from
          int i = 0;
          while(i < 4 && (m.neighbors[c][(i + step) % 4] < 0 || m.neighbors[c][(i + step) % 4] == previous)) ++i;
          if(i == 4) break;
          const int f = (i + step) % 4;
          from = apply_transition(map, c, f, from);
          t = apply_transition(map, c, f, t);
          previous = c;
          c = m.neighbors[c][f];
          continue;
        }
        const std::array<CGAL::Orientation, 4> s = barycentric_signs(map, c, twice_to_point(t));
        // follow the segment from the centre to the corner: leave through the facet it
        // crosses.  A walk that only heads for the corner's coordinates may go round a
        // singular line and reach, in the chart beyond the line's cut, another grid point
        // with the same coordinates (two hexes would collapse into one).  The segment cannot meet a singular edge before its end (its points
        // have at most one integer coordinate until then), so crossing an edge or a vertex
        // of the mesh on the way is harmless and taken by the lowest facet.  The visibility
        // rule below is only a fallback (a segment that left through a degenerate cell may
        // no longer pass through the cell it is in).
        int f = -1;
        for(int i = 0; i < 4 && f < 0; ++i)
          if(s[i] == CGAL::NEGATIVE && segment_crosses_facet(map, c, i, from, t)) f = i;
        if(f < 0)
          for(int j = 0; j < 4 && f < 0; ++j)
          {
            const int i = (j + step) % 4; // rotate the first choice: no endless cycle
            if(s[i] == CGAL::NEGATIVE && m.neighbors[c][i] != previous) f = i;
          }
        if(f < 0)
        {
          const auto it = vertex_of.find(canonical_key(m, map, c, t, s));
          if(it != vertex_of.end())
          {
            h[k] = it->second;
            found = true;
          }
          break;
        }
        if(m.neighbors[c][f] < 0) break; // the corner is outside the mesh
        from = apply_transition(map, c, f, from);
        t = apply_transition(map, c, f, t);
        previous = c;
        c = m.neighbors[c][f];
      }
      ok = found;
    }
    if(!ok)
    {
      ++info.failed_walks;
      continue;
    }
    std::array<int, 8> sorted = h;
    std::sort(sorted.begin(), sorted.end());
    if(std::adjacent_find(sorted.begin(), sorted.end()) != sorted.end())
    {
      ++info.collapsed_hexes;
      continue;
    }
    hex.hexes.push_back(h);
  }
  // vertices no hex uses (grid points on parts of the boundary no hex reaches) are dropped
  {
    std::vector<int> remap(hex.points.size(), -1);
    std::vector<Point_3> pts;
    for(auto& h : hex.hexes)
      for(int& v : h)
      {
        if(remap[v] < 0)
        {
          remap[v] = int(pts.size());
          pts.push_back(hex.points[v]);
        }
        v = remap[v];
      }
    hex.points.swap(pts);
  }
  info.hexes = long(hex.hexes.size());
  info.seconds = timer.time();
  if(info_out) *info_out = info;
  return hex;
}

} // namespace Hexahedral_meshing
} // namespace CGAL

#endif // CGAL_HEXAHEDRAL_MESHING_INTERNAL_HEX_EXTRACTION_IMPL_H

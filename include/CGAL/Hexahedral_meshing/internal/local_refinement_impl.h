// Copyright (c) 2026 The Hexahedral_meshing developers.
// This file is part of the Hexahedral_meshing package for CGAL.
// SPDX-License-Identifier: GPL-3.0-or-later OR LicenseRef-Commercial
//
// Implementation of <CGAL/Hexahedral_meshing/local_refinement.h>.

#ifndef CGAL_HEXAHEDRAL_MESHING_INTERNAL_LOCAL_REFINEMENT_IMPL_H
#define CGAL_HEXAHEDRAL_MESHING_INTERNAL_LOCAL_REFINEMENT_IMPL_H

#include <CGAL/Hexahedral_meshing/local_refinement.h>

#include <Eigen/Geometry>

#include <algorithm>
#include <cmath>

namespace CGAL {
namespace Hexahedral_meshing {

CGAL_HM_INLINE Vertex_cell_index::Vertex_cell_index(const Tetrahedral_mesh& m) : cells_(m.points.size())
{
  for(std::size_t c = 0; c < m.cells.size(); ++c)
    for(int v : m.cells[c]) cells_[v].push_back(int(c));
}

CGAL_HM_INLINE int Vertex_cell_index::cell_with_edge(const Tetrahedral_mesh& m, int a, int b) const
{
  if(std::size_t(a) >= cells_.size()) return -1;
  for(int c : cells_[a])
    if(m.local_index(c, b) >= 0) return c;
  return -1;
}

CGAL_HM_INLINE int split_edge(Tetrahedral_mesh& m, int a, int b, Vertex_cell_index* index)
{
  CGAL_precondition(a != b);
  // the cells around the edge (any order), found by walking facets that contain it
  int start = index ? index->cell_with_edge(m, a, b) : -1;
  if(!index)
    for(std::size_t c = 0; c < m.cells.size() && start < 0; ++c)
      if(m.local_index(int(c), a) >= 0 && m.local_index(int(c), b) >= 0) start = int(c);
  if(start < 0) return -1;
  std::vector<int> ring(1, start);
  for(std::size_t k = 0; k < ring.size(); ++k)
  {
    const int c = ring[k];
    for(int i = 0; i < 4; ++i)
    {
      const int v = m.cells[c][i];
      if(v == a || v == b) continue; // facets opposite a or b do not contain the edge
      const int n = m.neighbors[c][i];
      if(n >= 0 && std::find(ring.begin(), ring.end(), n) == ring.end()) ring.push_back(n);
    }
  }
  std::sort(ring.begin(), ring.end()); // deterministic numbering of the new halves
  const Point_3 mid = CGAL::midpoint(m.points[a], m.points[b]);
  // check every half first (exact predicate)
  for(int c : ring)
    for(int side = 0; side < 2; ++side)
    {
      std::array<Point_3, 4> p;
      for(int i = 0; i < 4; ++i)
      {
        const int v = m.cells[c][i];
        p[i] = (v == (side ? a : b)) ? mid : m.points[v];
      }
      if(CGAL::orientation(p[0], p[1], p[2], p[3]) != CGAL::POSITIVE) return -1;
    }
  const int mv = int(m.points.size());
  m.points.push_back(mid);
  const bool has_frames = m.frames.size() == m.cells.size();
  const bool has_matchings = m.matchings.size() == m.cells.size();
  const bool has_axes = m.normal_axes.size() == m.cells.size();
  const bool has_patches = m.facet_patches.size() == m.cells.size();
  // the b-half of ring[k] gets index first_new + k
  const int first_new = int(m.cells.size());
  auto half_b = [&](int c) { return first_new + int(std::lower_bound(ring.begin(), ring.end(), c) - ring.begin()); };
  const std::size_t total = m.cells.size() + ring.size();
  std::vector<Tetrahedral_mesh::Cell> old_cells(ring.size());
  std::vector<std::array<int, 4> > old_neighbors(ring.size());
  for(std::size_t k = 0; k < ring.size(); ++k)
  {
    old_cells[k] = m.cells[ring[k]];
    old_neighbors[k] = m.neighbors[ring[k]];
  }
  m.cells.resize(total);
  m.neighbors.resize(total);
  if(has_frames) m.frames.resize(total);
  if(has_matchings) m.matchings.resize(total);
  if(has_axes) m.normal_axes.resize(total);
  if(has_patches) m.facet_patches.resize(total);
  for(std::size_t k = 0; k < ring.size(); ++k)
  {
    const int c = ring[k], c2 = first_new + int(k);
    const int ia = m.local_index(c, a), ib = m.local_index(c, b);
    // c2: the b-half; c keeps the a-half
    m.cells[c2] = old_cells[k];
    m.cells[c2][ia] = mv;
    m.cells[c][ib] = mv;
    if(has_frames) m.frames[c2] = m.frames[c];
    if(has_matchings) m.matchings[c2] = m.matchings[c];
    if(has_axes) m.normal_axes[c2] = m.normal_axes[c];
    if(has_patches) m.facet_patches[c2] = m.facet_patches[c];
    for(int i = 0; i < 4; ++i)
    {
      const int n = old_neighbors[k][i];
      if(i == ia)
      {
        // facet (b, x, y) now belongs to c2; c gets the new facet (m, x, y) towards c2
        m.neighbors[c2][i] = n;
        if(n >= 0)
          for(int j = 0; j < 4; ++j)
            if(m.neighbors[n][j] == c) m.neighbors[n][j] = c2;
        m.neighbors[c][i] = c2;
        if(has_matchings) m.matchings[c][i] = Octahedral_group::identity;
        if(has_axes) m.normal_axes[c][i] = -1;
        if(has_patches) m.facet_patches[c][i] = -1;
      }
      else if(i == ib)
      {
        // facet (a, x, y) stays with c; c2 gets the new facet towards c
        m.neighbors[c][i] = n;
        m.neighbors[c2][i] = c;
        if(has_matchings) m.matchings[c2][i] = Octahedral_group::identity;
        if(has_axes) m.normal_axes[c2][i] = -1;
        if(has_patches) m.facet_patches[c2][i] = -1;
      }
      else
      {
        // a facet containing the edge, split in two: the halves face the halves of the
        // neighbour (which is in the ring), or both stay on the boundary
        m.neighbors[c][i] = n;
        m.neighbors[c2][i] = n >= 0 ? half_b(n) : -1;
      }
    }
  }
  // features: a split feature edge becomes two
  if(m.is_feature_edge(a, b))
  {
    std::array<int, 2> e = {{std::min(a, b), std::max(a, b)}};
    m.feature_edges.erase(std::lower_bound(m.feature_edges.begin(), m.feature_edges.end(), e));
    m.feature_edges.push_back({{std::min(a, mv), std::max(a, mv)}});
    m.feature_edges.push_back({{std::min(b, mv), std::max(b, mv)}});
    std::sort(m.feature_edges.begin(), m.feature_edges.end());
    if(m.is_two_hex_feature_edge(a, b))
    {
      auto& soft = m.two_hex_feature_edges;
      soft.erase(std::lower_bound(soft.begin(), soft.end(), e));
      soft.push_back({{std::min(a, mv), std::max(a, mv)}});
      soft.push_back({{std::min(b, mv), std::max(b, mv)}});
      std::sort(soft.begin(), soft.end());
    }
  }
  if(index)
    for(std::size_t k = 0; k < ring.size(); ++k)
    {
      const int c = ring[k], c2 = first_new + int(k);
      index->remove(b, c);
      index->add(mv, c);
      for(int v : m.cells[c2]) index->add(v, c2);
    }
  return mv;
}

CGAL_HM_INLINE std::size_t refine_boundary_cells(Tetrahedral_mesh& m, double angle_deg)
{
  const double cos_bound = std::cos(angle_deg * CGAL_PI / 180.);
  auto normal = [&m](int c, int i) {
    const std::array<int, 3> f = m.facet(c, i);
    const Point_3 &p = m.points[f[0]], &q = m.points[f[1]], &r = m.points[f[2]];
    const Eigen::Vector3d u(q.x() - p.x(), q.y() - p.y(), q.z() - p.z()), v(r.x() - p.x(), r.y() - p.y(), r.z() - p.z());
    return Eigen::Vector3d(u.cross(v).normalized());
  };
  std::size_t splits = 0;
  for(int round = 0; round < 4; ++round)
  {
    // the edges to split, as vertex pairs (they stay edges while others are split)
    std::vector<std::array<int, 2> > todo;
    for(std::size_t c = 0; c < m.cells.size(); ++c)
      for(int i = 0; i < 4; ++i)
        for(int j = i + 1; j < 4; ++j)
          if(m.neighbors[c][i] < 0 && m.neighbors[c][j] < 0 &&
             std::abs(normal(int(c), i).dot(normal(int(c), j))) < cos_bound)
          {
            const int a = m.cells[c][i], b = m.cells[c][j];
            todo.push_back({{std::min(a, b), std::max(a, b)}});
          }
    std::sort(todo.begin(), todo.end());
    todo.erase(std::unique(todo.begin(), todo.end()), todo.end());
    if(todo.empty()) break;
    Vertex_cell_index index(m);
    std::size_t done = 0;
    for(const auto& e : todo)
    {
      // only interior edges: splitting a boundary edge would not separate the facets
      const int c = index.cell_with_edge(m, e[0], e[1]);
      if(c < 0) continue;
      bool boundary_edge = false;
      for(int cc : index.cells_of(e[0]))
        if(m.local_index(cc, e[1]) >= 0)
          for(int i = 0; i < 4; ++i)
            if(m.neighbors[cc][i] < 0 && m.cells[cc][i] != e[0] && m.cells[cc][i] != e[1]) boundary_edge = true;
      if(boundary_edge) continue;
      if(split_edge(m, e[0], e[1], &index) >= 0) ++done;
    }
    splits += done;
    if(done == 0) break;
  }
  return splits;
}

} // namespace Hexahedral_meshing
} // namespace CGAL

#endif // CGAL_HEXAHEDRAL_MESHING_INTERNAL_LOCAL_REFINEMENT_IMPL_H

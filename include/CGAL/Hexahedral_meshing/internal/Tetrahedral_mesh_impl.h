// Copyright (c) 2026 The Hexahedral_meshing developers.
// This file is part of the Hexahedral_meshing package for CGAL.
// SPDX-License-Identifier: GPL-3.0-or-later OR LicenseRef-Commercial
//
// Implementation of <CGAL/Hexahedral_meshing/Tetrahedral_mesh.h>.

#ifndef CGAL_HEXAHEDRAL_MESHING_INTERNAL_TETRAHEDRAL_MESH_IMPL_H
#define CGAL_HEXAHEDRAL_MESHING_INTERNAL_TETRAHEDRAL_MESH_IMPL_H

#include <CGAL/Hexahedral_meshing/Tetrahedral_mesh.h>

#include <cmath>
#include <map>
#include <numeric>
#include <sstream>
#include <tuple>

namespace CGAL {
namespace Hexahedral_meshing {
namespace internal {

// Sorts a triple and returns the parity of the permutation (0 even, 1 odd).
inline int sort3(std::array<int, 3>& t)
{
  int parity = 0;
  if(t[0] > t[1]) { std::swap(t[0], t[1]); parity ^= 1; }
  if(t[1] > t[2]) { std::swap(t[1], t[2]); parity ^= 1; }
  if(t[0] > t[1]) { std::swap(t[0], t[1]); parity ^= 1; }
  return parity;
}

// Compressed vertex -> cells incidence (derived on demand).
struct Vertex_cells
{
  std::vector<int> offsets, cells;
  Vertex_cells(const Tetrahedral_mesh& m)
  {
    const std::size_t nv = m.points.size();
    offsets.assign(nv + 1, 0);
    for(const auto& c : m.cells)
      for(int v : c) ++offsets[v + 1];
    for(std::size_t v = 0; v < nv; ++v) offsets[v + 1] += offsets[v];
    cells.resize(offsets[nv]);
    std::vector<int> fill(offsets.begin(), offsets.end() - 1);
    for(std::size_t c = 0; c < m.cells.size(); ++c)
      for(int v : m.cells[c]) cells[fill[v]++] = int(c);
  }
  int begin(int v) const { return offsets[v]; }
  int end(int v) const { return offsets[v + 1]; }
};

struct Boundary_triangle
{
  std::array<int, 3> v; // outward
  int cell, facet;
};

inline std::vector<Boundary_triangle> boundary_triangles(const Tetrahedral_mesh& m)
{
  std::vector<Boundary_triangle> out;
  for(std::size_t c = 0; c < m.cells.size(); ++c)
    for(int i = 0; i < 4; ++i)
      if(m.neighbors[c][i] < 0)
        out.push_back({m.facet(int(c), i), int(c), i});
  return out;
}

// For each boundary triangle and each of its edges (edge k = v[k] -> v[k+1]), the
// triangle on the other side, or -1 if the edge is not shared by exactly two triangles.
// Returns the number of undirected edges with more than two triangles.
inline std::size_t boundary_edge_adjacency(const std::vector<Boundary_triangle>& tris,
                                           std::vector<std::array<int, 3> >& across,
                                           std::size_t* number_of_edges = nullptr,
                                           std::vector<std::array<int, 2> >* bad_edges = nullptr)
{
  struct E { int a, b, t, k; };
  std::vector<E> es;
  es.reserve(3 * tris.size());
  for(std::size_t t = 0; t < tris.size(); ++t)
    for(int k = 0; k < 3; ++k)
    {
      int a = tris[t].v[k], b = tris[t].v[(k + 1) % 3];
      es.push_back({std::min(a, b), std::max(a, b), int(t), k});
    }
  std::sort(es.begin(), es.end(), [](const E& x, const E& y) {
    return std::tie(x.a, x.b, x.t, x.k) < std::tie(y.a, y.b, y.t, y.k);
  });
  across.assign(tris.size(), {{-1, -1, -1}});
  if(bad_edges) bad_edges->clear();
  std::size_t bad = 0, edges = 0;
  for(std::size_t i = 0; i < es.size();)
  {
    std::size_t j = i;
    while(j < es.size() && es[j].a == es[i].a && es[j].b == es[i].b) ++j;
    ++edges;
    if(j - i == 2)
    {
      across[es[i].t][es[i].k] = es[i + 1].t;
      across[es[i + 1].t][es[i + 1].k] = es[i].t;
    }
    else
    {
      ++bad;
      if(bad_edges && bad_edges->size() < 10000) bad_edges->push_back({{es[i].a, es[i].b}});
    }
    i = j;
  }
  if(number_of_edges) *number_of_edges = edges;
  return bad;
}

inline Vector_3 triangle_normal(const Tetrahedral_mesh& m, const std::array<int, 3>& t)
{
  return CGAL::cross_product(m.points[t[1]] - m.points[t[0]], m.points[t[2]] - m.points[t[0]]);
}

} // namespace internal

CGAL_HM_INLINE double Tetrahedral_mesh::bbox_diagonal() const
{
  if(points.empty()) return 0.;
  double lo[3], hi[3];
  for(int k = 0; k < 3; ++k) lo[k] = hi[k] = points[0][k];
  for(const Point_3& p : points)
    for(int k = 0; k < 3; ++k)
    {
      lo[k] = (std::min)(lo[k], p[k]);
      hi[k] = (std::max)(hi[k], p[k]);
    }
  return std::sqrt(CGAL::square(hi[0] - lo[0]) + CGAL::square(hi[1] - lo[1]) +
                   CGAL::square(hi[2] - lo[2]));
}

CGAL_HM_INLINE std::size_t Tetrahedral_mesh::build_adjacency()
{
  struct Key { std::array<int, 3> v; int cell; int facet; int parity; };
  std::vector<Key> keys;
  keys.reserve(4 * cells.size());
  for(std::size_t c = 0; c < cells.size(); ++c)
    for(int i = 0; i < 4; ++i)
    {
      std::array<int, 3> t = facet(int(c), i);
      int parity = internal::sort3(t);
      keys.push_back({t, int(c), i, parity});
    }
  std::sort(keys.begin(), keys.end(), [](const Key& a, const Key& b) {
    return std::tie(a.v, a.cell, a.facet) < std::tie(b.v, b.cell, b.facet);
  });
  neighbors.assign(cells.size(), {{-1, -1, -1, -1}});
  std::size_t folded = 0;
  for(std::size_t i = 0; i < keys.size();)
  {
    std::size_t j = i;
    while(j < keys.size() && keys[j].v == keys[i].v) ++j;
    if(j - i > 2)
    {
      std::ostringstream s;
      s << "facet (" << keys[i].v[0] << ", " << keys[i].v[1] << ", " << keys[i].v[2]
        << ") is shared by " << (j - i) << " tetrahedra (non-manifold)";
      throw Error(INVALID_TOPOLOGY, s.str());
    }
    if(j - i == 2)
    {
      neighbors[keys[i].cell][keys[i].facet] = keys[i + 1].cell;
      neighbors[keys[i + 1].cell][keys[i + 1].facet] = keys[i].cell;
      if(keys[i].parity == keys[i + 1].parity) ++folded;
    }
    i = j;
  }
  return folded;
}

CGAL_HM_INLINE std::string Tetrahedral_mesh_check::summary() const
{
  if(problems.empty()) return "valid";
  std::ostringstream s;
  s << problems.front();
  if(problems.size() > 1) s << " (and " << (problems.size() - 1) << " more problems)";
  return s.str();
}

CGAL_HM_INLINE Tetrahedral_mesh_check check_tetrahedral_mesh(const Tetrahedral_mesh& m)
{
  Tetrahedral_mesh_check r;
  auto problem = [&r](const std::string& s) {
    r.valid = false;
    if(r.problems.size() < 20) r.problems.push_back(s);
  };
  const int nv = int(m.points.size());
  if(m.cells.empty())
  {
    problem("the mesh has no tetrahedra");
    return r;
  }
  for(std::size_t c = 0; c < m.cells.size(); ++c)
  {
    const auto& t = m.cells[c];
    for(int v : t)
      if(v < 0 || v >= nv)
      {
        problem("tetrahedron " + std::to_string(c) + " references vertex " + std::to_string(v) +
                " out of range [0, " + std::to_string(nv) + ")");
        return r;
      }
    if(t[0] == t[1] || t[0] == t[2] || t[0] == t[3] || t[1] == t[2] || t[1] == t[3] || t[2] == t[3])
    {
      problem("tetrahedron " + std::to_string(c) + " has a repeated vertex");
      return r;
    }
  }
  if(m.neighbors.size() != m.cells.size())
  {
    problem("the adjacency is not built");
    return r;
  }

  // orientation, with the exact predicate
  for(std::size_t c = 0; c < m.cells.size(); ++c)
  {
    const auto& t = m.cells[c];
    CGAL::Orientation o = CGAL::orientation(m.points[t[0]], m.points[t[1]], m.points[t[2]], m.points[t[3]]);
    if(o == CGAL::NEGATIVE)
    {
      if(r.inverted_cells++ == 0) problem("tetrahedron " + std::to_string(c) + " is inverted");
    }
    else if(o == CGAL::ZERO)
    {
      if(r.degenerate_cells++ == 0) problem("tetrahedron " + std::to_string(c) + " is degenerate (zero volume)");
    }
  }

  // facets: opposite induced orientations on both sides
  for(std::size_t c = 0; c < m.cells.size(); ++c)
    for(int i = 0; i < 4; ++i)
    {
      const int n = m.neighbors[c][i];
      if(n < 0 || n < int(c)) continue;
      std::array<int, 3> a = m.facet(int(c), i);
      int j = -1;
      for(int k = 0; k < 4; ++k) if(m.neighbors[n][k] == int(c)) j = k;
      if(j < 0) { problem("inconsistent adjacency at tetrahedron " + std::to_string(c)); continue; }
      std::array<int, 3> b = m.facet(n, j);
      int pa = internal::sort3(a), pb = internal::sort3(b);
      if(a != b) { problem("inconsistent adjacency at tetrahedron " + std::to_string(c)); continue; }
      if(pa == pb && r.folded_facets++ == 0)
        problem("tetrahedra " + std::to_string(c) + " and " + std::to_string(n) +
                " overlap (same side of their common facet)");
    }

  // vertex stars: used, and connected through facets that contain the vertex
  internal::Vertex_cells vc(m);
  {
    std::vector<int> mark(m.cells.size(), -1), stack;
    for(int v = 0; v < nv; ++v)
    {
      const int b = vc.begin(v), e = vc.end(v);
      if(b == e)
      {
        if(r.unused_vertices++ == 0) problem("vertex " + std::to_string(v) + " is not used by any tetrahedron");
        continue;
      }
      int seen = 0;
      stack.assign(1, vc.cells[b]);
      mark[vc.cells[b]] = v;
      while(!stack.empty())
      {
        int c = stack.back(); stack.pop_back(); ++seen;
        for(int i = 0; i < 4; ++i)
        {
          if(m.cells[c][i] == v) continue; // the facet opposite v does not contain v
          int n = m.neighbors[c][i];
          if(n >= 0 && mark[n] != v) { mark[n] = v; stack.push_back(n); }
        }
      }
      if(seen != e - b)
      {
        if(r.non_manifold_vertices++ == 0)
          problem("vertex " + std::to_string(v) + " is non-manifold (its tetrahedra form several groups)");
        if(r.non_manifold_vertex_list.size() < 10000) r.non_manifold_vertex_list.push_back(v);
      }
    }
  }

  // boundary surface: closed 2-manifold
  std::vector<internal::Boundary_triangle> tris = internal::boundary_triangles(m);
  r.boundary_facets = tris.size();
  std::vector<std::array<int, 3> > across;
  r.non_manifold_boundary_edges =
    internal::boundary_edge_adjacency(tris, across, &r.boundary_edges, &r.non_manifold_edge_list);
  if(r.non_manifold_boundary_edges > 0)
    problem(std::to_string(r.non_manifold_boundary_edges) +
            " boundary edges are not shared by exactly two boundary facets (non-manifold boundary)");
  {
    // vertex links: the boundary triangles around a vertex must form one cycle
    std::vector<int> count(nv, 0);
    for(const auto& t : tris) for(int v : t.v) ++count[v];
    std::vector<int> first(nv, -1);
    for(std::size_t t = 0; t < tris.size(); ++t) for(int v : tris[t].v) if(first[v] < 0) first[v] = int(t);
    std::size_t nbv = 0;
    for(int v = 0; v < nv; ++v)
    {
      if(count[v] == 0) continue;
      ++nbv;
      // walk around v: from triangle t, cross the edge that leaves v (v -> next)
      int t = first[v], steps = 0;
      bool broken = false;
      do
      {
        const auto& tv = tris[t].v;
        int k = (tv[0] == v) ? 0 : (tv[1] == v) ? 1 : 2;
        int next = across[t][k]; // edge v -> tv[k+1]
        if(next < 0) { broken = true; break; }
        t = next;
        ++steps;
      } while(t != first[v] && steps <= count[v]);
      if((broken || steps != count[v]) && r.non_manifold_boundary_edges == 0)
      {
        if(r.non_manifold_vertices++ == 0)
          problem("boundary vertex " + std::to_string(v) + " is non-manifold (several surface sheets meet there)");
        if(r.non_manifold_vertex_list.size() < 10000) r.non_manifold_vertex_list.push_back(v);
      }
    }
    r.boundary_vertices = nbv;
  }
  r.euler_characteristic = long(r.boundary_vertices) - long(r.boundary_edges) + long(r.boundary_facets);

  // connected components of cells
  {
    std::vector<char> seen(m.cells.size(), 0);
    std::vector<int> stack;
    for(std::size_t s = 0; s < m.cells.size(); ++s)
    {
      if(seen[s]) continue;
      ++r.components;
      seen[s] = 1;
      stack.assign(1, int(s));
      while(!stack.empty())
      {
        int c = stack.back(); stack.pop_back();
        for(int n : m.neighbors[c]) if(n >= 0 && !seen[n]) { seen[n] = 1; stack.push_back(n); }
      }
    }
  }
  return r;
}

namespace internal {
// patches: flood fill of the boundary triangles across the edges not marked sharp,
// numbered in the order of their first triangle
inline void flood_boundary_patches(Tetrahedral_mesh& m, const std::vector<Boundary_triangle>& tris,
                                   const std::vector<std::array<int, 3> >& across,
                                   const std::vector<std::array<char, 3> >& sharp)
{
  m.facet_patches.assign(m.cells.size(), {{-1, -1, -1, -1}});
  std::vector<int> patch(tris.size(), -1), stack;
  int np = 0;
  for(std::size_t s = 0; s < tris.size(); ++s)
  {
    if(patch[s] >= 0) continue;
    patch[s] = np;
    stack.assign(1, int(s));
    while(!stack.empty())
    {
      int t = stack.back(); stack.pop_back();
      for(int k = 0; k < 3; ++k)
      {
        int o = across[t][k];
        if(o >= 0 && !sharp[t][k] && patch[o] < 0) { patch[o] = np; stack.push_back(o); }
      }
    }
    ++np;
  }
  for(std::size_t t = 0; t < tris.size(); ++t)
    m.facet_patches[tris[t].cell][tris[t].facet] = patch[t];
}
} // namespace internal

CGAL_HM_INLINE void segment_boundary_patches(Tetrahedral_mesh& m)
{
  std::vector<internal::Boundary_triangle> tris = internal::boundary_triangles(m);
  std::vector<std::array<int, 3> > across;
  internal::boundary_edge_adjacency(tris, across);
  std::vector<std::array<char, 3> > sharp(tris.size(), {{0, 0, 0}});
  for(std::size_t t = 0; t < tris.size(); ++t)
    for(int k = 0; k < 3; ++k)
      sharp[t][k] = m.is_feature_edge(tris[t].v[k], tris[t].v[(k + 1) % 3]);
  internal::flood_boundary_patches(m, tris, across, sharp);
}

CGAL_HM_INLINE void detect_boundary_features(Tetrahedral_mesh& m, double angle_deg)
{
  std::vector<internal::Boundary_triangle> tris = internal::boundary_triangles(m);
  std::vector<std::array<int, 3> > across;
  internal::boundary_edge_adjacency(tris, across);
  const double cos_bound = std::cos(angle_deg * CGAL_PI / 180.);
  std::vector<Vector_3> normals(tris.size());
  for(std::size_t t = 0; t < tris.size(); ++t)
  {
    Vector_3 n = internal::triangle_normal(m, tris[t].v);
    double l = std::sqrt(n.squared_length());
    normals[t] = (l > 0) ? n / l : n;
  }
  // sharp edges
  std::vector<std::array<char, 3> > sharp(tris.size(), {{0, 0, 0}});
  m.feature_edges.clear();
  for(std::size_t t = 0; t < tris.size(); ++t)
    for(int k = 0; k < 3; ++k)
    {
      int o = across[t][k];
      if(o < 0) continue;
      if(normals[t] * normals[o] < cos_bound)
      {
        sharp[t][k] = 1;
        if(int(t) < o)
        {
          int a = tris[t].v[k], b = tris[t].v[(k + 1) % 3];
          m.feature_edges.push_back({{std::min(a, b), std::max(a, b)}});
        }
      }
    }
  std::sort(m.feature_edges.begin(), m.feature_edges.end());
  internal::flood_boundary_patches(m, tris, across, sharp);
  // corners: feature-edge degree 1 or > 2, or a sharp turn of a feature curve
  std::vector<std::vector<int> > inc(m.points.size());
  for(const auto& e : m.feature_edges) { inc[e[0]].push_back(e[1]); inc[e[1]].push_back(e[0]); }
  m.feature_corners.clear();
  for(std::size_t v = 0; v < inc.size(); ++v)
  {
    const std::size_t d = inc[v].size();
    if(d == 0) continue;
    bool corner = (d != 2);
    if(d == 2)
    {
      Vector_3 a = m.points[v] - m.points[inc[v][0]], b = m.points[inc[v][1]] - m.points[v];
      double la = std::sqrt(a.squared_length()), lb = std::sqrt(b.squared_length());
      if(la > 0 && lb > 0 && (a * b) / (la * lb) < cos_bound) corner = true;
    }
    if(corner) m.feature_corners.push_back(int(v));
  }
}

CGAL_HM_INLINE Tetrahedral_mesh_preparation
prepare_tetrahedral_mesh(Tetrahedral_mesh& m, double feature_angle_deg)
{
  Tetrahedral_mesh_preparation log;
  const std::size_t nv = m.points.size();
  if(m.cells.empty())
    throw Error(INVALID_TOPOLOGY, "the mesh has no tetrahedra");
  for(std::size_t c = 0; c < m.cells.size(); ++c)
  {
    const auto& t = m.cells[c];
    for(int v : t)
      if(v < 0 || std::size_t(v) >= nv)
        throw Error(INVALID_TOPOLOGY, "tetrahedron " + std::to_string(c) + " references vertex " +
                    std::to_string(v) + ", out of range [0, " + std::to_string(nv) + ")");
  }
  for(std::size_t v = 0; v < nv; ++v)
    for(int k = 0; k < 3; ++k)
      if(!std::isfinite(m.points[v][k]))
        throw Error(INVALID_GEOMETRY, "vertex " + std::to_string(v) + " has a non-finite coordinate");

  // merge vertices with identical coordinates (the smallest index survives)
  std::vector<int> order(nv);
  std::iota(order.begin(), order.end(), 0);
  std::sort(order.begin(), order.end(), [&m](int a, int b) {
    const Point_3 &p = m.points[a], &q = m.points[b];
    if(p != q) return CGAL::compare_xyz(p, q) == CGAL::SMALLER;
    return a < b;
  });
  std::vector<int> rep(nv);
  for(std::size_t i = 0; i < nv; ++i)
  {
    if(i > 0 && m.points[order[i]] == m.points[order[i - 1]])
    {
      rep[order[i]] = rep[order[i - 1]];
      ++log.merged_vertices;
    }
    else
      rep[order[i]] = order[i];
  }
  // drop unused vertices, renumber in original order
  std::vector<char> used(nv, 0);
  for(auto& t : m.cells) for(int& v : t) { v = rep[v]; used[v] = 1; }
  std::vector<int> new_index(nv, -1);
  std::vector<Point_3> pts;
  for(std::size_t v = 0; v < nv; ++v)
    if(used[v]) { new_index[v] = int(pts.size()); pts.push_back(m.points[v]); }
  log.removed_unused_vertices = nv - pts.size() - log.merged_vertices;
  m.points.swap(pts);
  for(auto& t : m.cells) for(int& v : t) v = new_index[v];
  if(log.merged_vertices)
    log.warnings.push_back(std::to_string(log.merged_vertices) + " duplicate vertices merged");
  if(log.removed_unused_vertices)
    log.warnings.push_back(std::to_string(log.removed_unused_vertices) + " unused vertices removed");

  // degenerate and inverted cells
  for(std::size_t c = 0; c < m.cells.size(); ++c)
  {
    auto& t = m.cells[c];
    if(t[0] == t[1] || t[0] == t[2] || t[0] == t[3] || t[1] == t[2] || t[1] == t[3] || t[2] == t[3])
      throw Error(INVALID_GEOMETRY, "tetrahedron " + std::to_string(c) + " has a repeated vertex (degenerate)");
    CGAL::Orientation o = CGAL::orientation(m.points[t[0]], m.points[t[1]], m.points[t[2]], m.points[t[3]]);
    if(o == CGAL::ZERO)
      throw Error(INVALID_GEOMETRY, "tetrahedron " + std::to_string(c) + " is degenerate (zero volume)");
    if(o == CGAL::NEGATIVE)
    {
      std::swap(t[2], t[3]);
      ++log.reoriented_cells;
    }
  }
  if(log.reoriented_cells)
    log.warnings.push_back(std::to_string(log.reoriented_cells) + " of " + std::to_string(m.cells.size()) +
                           " tetrahedra were inverted and have been reoriented");

  // duplicate cells
  {
    std::vector<std::pair<std::array<int, 4>, int> > s(m.cells.size());
    for(std::size_t c = 0; c < m.cells.size(); ++c)
    {
      s[c].first = m.cells[c];
      std::sort(s[c].first.begin(), s[c].first.end());
      s[c].second = int(c);
    }
    std::sort(s.begin(), s.end());
    for(std::size_t i = 1; i < s.size(); ++i)
      if(s[i].first == s[i - 1].first)
        throw Error(INVALID_TOPOLOGY, "tetrahedra " + std::to_string(s[i - 1].second) + " and " +
                    std::to_string(s[i].second) + " are duplicates");
  }

  m.build_adjacency();
  Tetrahedral_mesh_check check = check_tetrahedral_mesh(m);
  if(!check.valid)
    throw Error(INVALID_TOPOLOGY, check.summary());
  if(m.facet_patches.size() != m.cells.size())
    detect_boundary_features(m, feature_angle_deg);
  m.frames.clear();
  m.matchings.clear();
  m.normal_axes.clear();
  return log;
}

namespace internal {

CGAL_HM_INLINE void complete_boundary_annotations(Tetrahedral_mesh& m)
{
  std::vector<Boundary_triangle> tris = boundary_triangles(m);
  std::vector<std::array<int, 3> > across;
  boundary_edge_adjacency(tris, across);
  if(m.facet_patches.size() != m.cells.size()) m.facet_patches.assign(m.cells.size(), {{-1, -1, -1, -1}});
  for(std::size_t c = 0; c < m.cells.size(); ++c)
    for(int i = 0; i < 4; ++i)
      if(m.neighbors[c][i] >= 0) m.facet_patches[c][i] = -1;
  // flood the known patches into unlabelled facets, in triangle order (deterministic)
  bool changed = true;
  while(changed)
  {
    changed = false;
    for(std::size_t t = 0; t < tris.size(); ++t)
    {
      int& p = m.facet_patches[tris[t].cell][tris[t].facet];
      if(p >= 0) continue;
      for(int k = 0; k < 3 && p < 0; ++k)
      {
        int o = across[t][k];
        if(o >= 0 && m.facet_patches[tris[o].cell][tris[o].facet] >= 0)
        {
          p = m.facet_patches[tris[o].cell][tris[o].facet];
          changed = true;
        }
      }
    }
  }
  int next = 0;
  for(const auto& t : tris) next = (std::max)(next, m.facet_patches[t.cell][t.facet] + 1);
  for(const auto& t : tris) // a component with no label at all gets a new patch
    if(m.facet_patches[t.cell][t.facet] < 0)
    {
      std::vector<int> stack(1, int(&t - &tris[0]));
      m.facet_patches[t.cell][t.facet] = next;
      while(!stack.empty())
      {
        int u = stack.back(); stack.pop_back();
        for(int o : across[u])
          if(o >= 0 && m.facet_patches[tris[o].cell][tris[o].facet] < 0)
          {
            m.facet_patches[tris[o].cell][tris[o].facet] = next;
            stack.push_back(o);
          }
      }
      ++next;
    }
  // features only on the boundary
  std::vector<std::array<int, 2> > bedges;
  std::vector<char> bvert(m.points.size(), 0);
  for(const auto& t : tris)
    for(int k = 0; k < 3; ++k)
    {
      int a = t.v[k], b = t.v[(k + 1) % 3];
      bvert[a] = 1;
      bedges.push_back({{std::min(a, b), std::max(a, b)}});
    }
  std::sort(bedges.begin(), bedges.end());
  std::sort(m.feature_edges.begin(), m.feature_edges.end());
  m.feature_edges.erase(std::unique(m.feature_edges.begin(), m.feature_edges.end()), m.feature_edges.end());
  m.feature_edges.erase(std::remove_if(m.feature_edges.begin(), m.feature_edges.end(),
                                       [&bedges](const std::array<int, 2>& e) {
                                         return !std::binary_search(bedges.begin(), bedges.end(), e);
                                       }),
                        m.feature_edges.end());
  std::sort(m.feature_corners.begin(), m.feature_corners.end());
  m.feature_corners.erase(std::unique(m.feature_corners.begin(), m.feature_corners.end()), m.feature_corners.end());
  m.feature_corners.erase(std::remove_if(m.feature_corners.begin(), m.feature_corners.end(),
                                         [&bvert](int v) { return !bvert[v]; }),
                          m.feature_corners.end());
}


CGAL_HM_INLINE Boundary_normal_targets boundary_normal_targets(const Tetrahedral_mesh& m)
{
  Boundary_normal_targets t;
  const std::vector<std::array<int, 2> >& soft = m.two_hex_feature_edges;
  if(soft.empty()) return t;
  const std::size_t nf = m.cells.size() * 4;
  std::vector<Eigen::Vector3d> normal(nf, Eigen::Vector3d::Zero());
  std::map<std::array<int, 2>, std::vector<int> > edge_facets; // boundary edge -> facets 4 c + i
  std::vector<std::vector<int> > adjacent(m.points.size());    // boundary vertex neighbours
  for(std::size_t c = 0; c < m.cells.size(); ++c)
    for(int i = 0; i < 4; ++i)
    {
      if(m.neighbors[c][i] >= 0) continue;
      const std::array<int, 3> f = m.facet(int(c), i);
      const Eigen::Vector3d p0 = eigen_point(m.points[f[0]]), p1 = eigen_point(m.points[f[1]]),
                            p2 = eigen_point(m.points[f[2]]);
      const Eigen::Vector3d n = (p1 - p0).cross(p2 - p0);
      if(n.norm() > 0) normal[4 * c + i] = n.normalized();
      for(int k = 0; k < 3; ++k)
      {
        const int a = f[k], b = f[(k + 1) % 3];
        edge_facets[{{(std::min)(a, b), (std::max)(a, b)}}].push_back(int(4 * c + i));
        adjacent[a].push_back(b);
      }
    }
  // per two-hex edge: the bisector and the rings of vertices over which facets turn back
  std::vector<int> rings(soft.size(), 0);
  t.bisector.assign(soft.size(), Eigen::Vector3d::Zero());
  for(std::size_t e = 0; e < soft.size(); ++e)
  {
    const auto it = edge_facets.find(soft[e]);
    if(it == edge_facets.end() || it->second.size() != 2) continue;
    const Eigen::Vector3d n1 = normal[it->second[0]], n2 = normal[it->second[1]];
    if((n1 + n2).norm() < 1e-6) continue; // a cusp: no bisector
    t.bisector[e] = (n1 + n2).normalized();
    const double half_deg = 0.5 * std::acos((std::max)(-1., (std::min)(1., n1.dot(n2)))) * 180. / CGAL_PI;
    rings[e] = (std::max)(1, int(std::ceil(half_deg / 15.)));
  }
  // breadth-first rings over the boundary edges from the two-hex edges' vertices; each
  // vertex remembers the edge it was reached from (the first in order on ties)
  std::vector<int> ring(m.points.size(), -1), source(m.points.size(), -1);
  // the other feature edges keep their own sides' normals: the rings do not cross them
  std::vector<char> hard(m.points.size(), 0);
  for(const auto& e : m.feature_edges)
    if(!m.is_two_hex_feature_edge(e[0], e[1])) hard[e[0]] = hard[e[1]] = 1;
  std::vector<int> queue;
  for(std::size_t e = 0; e < soft.size(); ++e)
    if(rings[e] > 0)
      for(int v : soft[e])
        if(ring[v] < 0) { ring[v] = 0; source[v] = int(e); queue.push_back(v); }
  const int deepest = queue.empty() ? 0 : *std::max_element(rings.begin(), rings.end());
  for(std::size_t q = 0; q < queue.size(); ++q)
  {
    const int v = queue[q];
    if(ring[v] >= deepest) continue;
    std::vector<int> next = adjacent[v];
    std::sort(next.begin(), next.end());
    for(int w : next)
      if(ring[w] < 0 && !hard[w]) { ring[w] = ring[v] + 1; source[w] = source[v]; queue.push_back(w); }
  }
  t.banded.assign(nf, 0);
  t.target.assign(nf, Eigen::Vector3d::Zero());
  for(std::size_t f = 0; f < nf; ++f)
  {
    if(normal[f].squaredNorm() == 0) continue;
    const std::array<int, 3> v = m.facet(int(f / 4), int(f % 4));
    int nearest = -1;
    for(int x : v)
      if(ring[x] >= 0 && (nearest < 0 || ring[x] < ring[nearest])) nearest = x;
    if(nearest < 0) continue;
    bool on_hard_edge = false;
    for(int k = 0; k < 3; ++k)
      on_hard_edge = on_hard_edge || (m.is_feature_edge(v[k], v[(k + 1) % 3]) &&
                                      !m.is_two_hex_feature_edge(v[k], v[(k + 1) % 3]));
    if(on_hard_edge) continue;
    const int e = source[nearest];
    double mean = 0;
    for(int x : v) mean += ring[x] >= 0 ? (std::min)(ring[x], rings[e]) : rings[e];
    const double s = mean / (3. * rings[e]);
    const Eigen::Vector3d& b = t.bisector[e];
    if(s >= 1 || b.dot(normal[f]) <= 0) continue;
    t.banded[f] = 1;
    t.target[f] = ((1 - s) * b + s * normal[f]).normalized();
  }
  return t;
}

CGAL_HM_INLINE std::vector<int> feature_edge_chains(const Tetrahedral_mesh& m, bool through_corners, std::size_t* chains)
{
  const std::size_t n = m.feature_edges.size();
  std::map<int, std::vector<int> > at; // the feature edges at every vertex
  for(std::size_t e = 0; e < n; ++e)
    for(int v : m.feature_edges[e]) at[v].push_back(int(e));
  std::vector<int> parent(n);
  std::iota(parent.begin(), parent.end(), 0);
  auto find = [&](int e) {
    while(parent[e] != e) e = parent[e] = parent[parent[e]];
    return e;
  };
  for(const auto& va : at)
    if(va.second.size() == 2 && (through_corners || !m.is_feature_corner(va.first)))
    {
      const int a = find(va.second[0]), b = find(va.second[1]);
      parent[(std::max)(a, b)] = (std::min)(a, b);
    }
  std::vector<int> chain(n, -1);
  std::map<int, int> number;
  for(std::size_t e = 0; e < n; ++e)
  {
    const int root = find(int(e));
    auto it = number.find(root);
    if(it == number.end()) it = number.emplace(root, int(number.size())).first;
    chain[e] = it->second;
  }
  if(chains) *chains = number.size();
  return chain;
}
} // namespace internal

CGAL_HM_INLINE Triangle_soup boundary_surface(const Tetrahedral_mesh& m)
{
  Triangle_soup s;
  s.name = "tet mesh boundary";
  std::vector<int> id(m.points.size(), -1);
  for(const internal::Boundary_triangle& t : internal::boundary_triangles(m))
  {
    std::array<int, 3> f;
    for(int k = 0; k < 3; ++k)
    {
      int& i = id[t.v[k]];
      if(i < 0) { i = int(s.points.size()); s.points.push_back(m.points[t.v[k]]); }
      f[k] = i;
    }
    s.triangles.push_back(f);
  }
  return s;
}

CGAL_HM_INLINE std::pair<double, double> dihedral_angle_range(const Tetrahedral_mesh& m)
{
  double lo = 180, hi = 0;
  for(std::size_t c = 0; c < m.cells.size(); ++c)
  {
    Vector_3 n[4];
    for(int i = 0; i < 4; ++i)
    {
      n[i] = internal::triangle_normal(m, m.facet(int(c), i));
      const double l = std::sqrt(n[i].squared_length());
      if(l > 0) n[i] = n[i] / l;
    }
    for(int i = 0; i < 4; ++i)
      for(int j = i + 1; j < 4; ++j)
      {
        // the angle at the edge opposite to corners i and j, between outward normals
        const double c2 = (std::max)(-1., (std::min)(1., n[i] * n[j]));
        const double a = 180. - std::acos(c2) * 180. / CGAL_PI;
        lo = (std::min)(lo, a);
        hi = (std::max)(hi, a);
      }
  }
  return {lo, hi};
}

} // namespace Hexahedral_meshing
} // namespace CGAL

#endif // CGAL_HEXAHEDRAL_MESHING_INTERNAL_TETRAHEDRAL_MESH_IMPL_H

// Copyright (c) 2026 The Hexahedral_meshing developers.
// This file is part of the Hexahedral_meshing package for CGAL.
// SPDX-License-Identifier: GPL-3.0-or-later OR LicenseRef-Commercial
//
// The first steps of the integer-grid map: the frames re-expressed along a dual spanning
// tree, the mesh cut open into a ball, and the vertex copies of the cut mesh.
#ifndef CGAL_HEXAHEDRAL_MESHING_INTERNAL_MAP_CUT_H
#define CGAL_HEXAHEDRAL_MESHING_INTERNAL_MAP_CUT_H

#include <CGAL/Hexahedral_meshing/integer_grid_map.h>

#include <algorithm>
#include <array>
#include <cstdint>
#include <deque>
#include <numeric>
#include <vector>

namespace CGAL {
namespace Hexahedral_meshing {
namespace internal {

typedef Octahedral_group OG;

// local edges of a tet and the edges of its facets
inline int tet_local_edge(int a, int b)
{
  if(a > b) std::swap(a, b);
  static const int idx[4][4] = {{-1, 0, 1, 2}, {0, -1, 3, 4}, {1, 3, -1, 5}, {2, 4, 5, -1}};
  return idx[a][b];
}

struct Union_find
{
  std::vector<int> p;
  explicit Union_find(std::size_t n) : p(n) { std::iota(p.begin(), p.end(), 0); }
  int find(int x)
  {
    while(p[x] != x) x = p[x] = p[p[x]];
    return x;
  }
  // the smaller root wins: the result does not depend on the order of the unions
  void unite(int a, int b)
  {
    a = find(a);
    b = find(b);
    if(a == b) return;
    if(a < b) p[b] = a; else p[a] = b;
  }
};

inline OG::Element inverse(OG::Element g) { return OG::inverse(g); }
inline OG::Element mul(OG::Element a, OG::Element b) { return OG::product(a, b); }

// the column of P's row r that is not zero: the aligned index of original axis r
inline int aligned_axis(OG::Element P, int r)
{
  const OG::Matrix& M = OG::matrix(P);
  for(int j = 0; j < 3; ++j)
    if(M[r][j] != 0) return j;
  return r;
}

// R^T x for a signed permutation R (exact)
inline Eigen::Vector3d transpose_apply(OG::Element R, const Eigen::Vector3d& x)
{
  const OG::Matrix& M = OG::matrix(R);
  Eigen::Vector3d y;
  for(int d = 0; d < 3; ++d)
  {
    y[d] = 0;
    for(int e = 0; e < 3; ++e)
      if(M[e][d] != 0) y[d] = M[e][d] > 0 ? x[e] : -x[e];
  }
  return y;
}

// What the cut leaves for the next steps
struct Map_cut
{
  // the cells in breadth-first order of the dual spanning forest, and the seed of each tree
  std::vector<int> order, seeds;
  // per cell and facet: a facet of the spanning forest
  std::vector<std::array<bool, 4> > tree;
  // the interior facets, as (cell, local facet) with cell < neighbour, and whether each is cut
  std::vector<std::array<int, 2> > facets;
  std::vector<char> cut;
  // per cell corner 4 c + l: its vertex copy (corners joined through facets that are not cut)
  std::vector<int> copy_of;
  int copies = 0;
};

// tree alignment: breadth-first over the dual graph, P_n = R_cn^-1 P_c on tree facets, so
// that tree facets get identity transitions; fills `map.alignment`, `map.transitions` and
// `map.boundary_axes`
inline void align_frames_along_tree(const Tetrahedral_mesh& m, Integer_grid_map& map, Map_cut& cut)
{
  const int nc = int(m.number_of_cells());
  std::vector<char> visited(nc, 0);
  cut.order.clear();
  cut.order.reserve(nc);
  cut.seeds.clear();
  cut.tree.assign(nc, {{false, false, false, false}});
  for(int s = 0; s < nc; ++s)
  {
    if(visited[s]) continue;
    cut.seeds.push_back(s);
    visited[s] = 1;
    std::size_t head = cut.order.size();
    cut.order.push_back(s);
    while(head < cut.order.size())
    {
      const int c = cut.order[head++];
      for(int i = 0; i < 4; ++i)
      {
        const int n = m.neighbors[c][i];
        if(n < 0 || visited[n]) continue;
        visited[n] = 1;
        map.alignment[n] = mul(inverse(m.matchings[c][i]), map.alignment[c]);
        cut.tree[c][i] = true;
        cut.tree[n][m.mirror_index(c, i)] = true;
        cut.order.push_back(n);
      }
    }
  }
  for(int c = 0; c < nc; ++c)
    for(int i = 0; i < 4; ++i)
    {
      const int n = m.neighbors[c][i];
      if(n < 0)
      {
        // the constrained parameter axis, re-expressed in the aligned frame
        map.boundary_axes[c][i] = std::int8_t(aligned_axis(map.alignment[c], m.parameter_normal_axis(c, i).first));
        continue;
      }
      map.transitions[c][i] = mul(mul(inverse(map.alignment[c]), m.matchings[c][i]), map.alignment[n]);
      CGAL_assertion(!cut.tree[c][i] || map.transitions[c][i] == OG::identity);
    }
}

// The edges of the mesh with the interior facets around each: what the collapse of the cut
// walks on
struct Map_edges
{
  std::vector<int> cell_edge; // per cell and local edge (6 c + e): the edge
  int count = 0;
  std::vector<char> boundary;
  std::vector<int> start, facets; // the interior facets of edge e: facets[start[e] .. start[e+1])

  std::array<int, 3> of_facet(int c, int i) const
  {
    const std::array<int, 3>& l = Tetrahedral_mesh::facet_local_vertices(i);
    return std::array<int, 3>{{cell_edge[c * 6 + tet_local_edge(l[0], l[1])],
                               cell_edge[c * 6 + tet_local_edge(l[1], l[2])],
                               cell_edge[c * 6 + tet_local_edge(l[2], l[0])]}};
  }
};

inline Map_edges map_edges(const Tetrahedral_mesh& m, const std::vector<std::array<int, 2> >& facets)
{
  const int nc = int(m.number_of_cells());
  Map_edges E;
  // edges: sorted vertex pairs
  std::vector<std::pair<std::uint64_t, int> > ekeys;
  ekeys.reserve(std::size_t(nc) * 6);
  for(int c = 0; c < nc; ++c)
    for(int a = 0; a < 4; ++a)
      for(int b = a + 1; b < 4; ++b)
      {
        const std::uint64_t u = std::uint64_t(std::min(m.cells[c][a], m.cells[c][b]));
        const std::uint64_t v = std::uint64_t(std::max(m.cells[c][a], m.cells[c][b]));
        ekeys.push_back({(u << 32) | v, c * 6 + tet_local_edge(a, b)});
      }
  std::sort(ekeys.begin(), ekeys.end());
  E.cell_edge.resize(std::size_t(nc) * 6);
  int ne = 0;
  for(std::size_t k = 0; k < ekeys.size(); ++k)
  {
    if(k > 0 && ekeys[k].first != ekeys[k - 1].first) ++ne;
    E.cell_edge[ekeys[k].second] = ne;
  }
  ++ne;
  E.count = ne;
  E.boundary.assign(ne, 0);
  for(int c = 0; c < nc; ++c)
    for(int i = 0; i < 4; ++i)
      if(m.neighbors[c][i] < 0)
        for(int e : E.of_facet(c, i)) E.boundary[e] = 1;
  E.start.assign(ne + 1, 0);
  for(const auto& f : facets)
    for(int e : E.of_facet(f[0], f[1])) ++E.start[e + 1];
  for(int e = 0; e < ne; ++e) E.start[e + 1] += E.start[e];
  E.facets.resize(E.start[ne]);
  std::vector<int> fill(E.start.begin(), E.start.end() - 1);
  for(int f = 0; f < int(facets.size()); ++f)
    for(int e : E.of_facet(facets[f][0], facets[f][1])) E.facets[fill[e]++] = f;
  return E;
}

// the cut: every non-tree facet, then identity facets glued back through free interior
// edges (an edge with a single cut facet): gluing such a facet keeps the domain a ball.
// What is left are the jump facets and the facets topology needs.  Fills `map.cut` and the
// cut's figures in `info`
inline void cut_to_ball(const Tetrahedral_mesh& m, Integer_grid_map& map, Map_cut& cut, Map_info& info)
{
  const int nc = int(m.number_of_cells());
  cut.facets.clear();
  for(int c = 0; c < nc; ++c)
    for(int i = 0; i < 4; ++i)
    {
      const int n = m.neighbors[c][i];
      if(n < 0 || n < c) continue;
      cut.facets.push_back({{c, i}});
    }
  const std::vector<std::array<int, 2> >& facets = cut.facets;
  const Map_edges E = map_edges(m, facets);
  cut.cut.assign(facets.size(), 0);
  std::vector<int> cut_count(E.count, 0);
  for(int f = 0; f < int(facets.size()); ++f)
    if(!cut.tree[facets[f][0]][facets[f][1]])
    {
      cut.cut[f] = 1;
      for(int e : E.of_facet(facets[f][0], facets[f][1])) ++cut_count[e];
    }
  std::deque<int> queue;
  for(int e = 0; e < E.count; ++e)
    if(!E.boundary[e] && cut_count[e] == 1) queue.push_back(e);
  while(!queue.empty())
  {
    const int e = queue.front();
    queue.pop_front();
    if(cut_count[e] != 1) continue;
    int f = -1;
    for(int k = E.start[e]; k < E.start[e + 1]; ++k)
      if(cut.cut[E.facets[k]]) f = E.facets[k];
    if(map.transitions[facets[f][0]][facets[f][1]] != OG::identity) continue;
    cut.cut[f] = 0;
    for(int e2 : E.of_facet(facets[f][0], facets[f][1]))
      if(--cut_count[e2] == 1 && !E.boundary[e2]) queue.push_back(e2);
  }
  // patches: cut facets connected through edges where exactly two of them meet
  Union_find uf(facets.size());
  for(int e = 0; e < E.count; ++e)
    if(cut_count[e] == 2)
    {
      int a = -1, b = -1;
      for(int k = E.start[e]; k < E.start[e + 1]; ++k)
        if(cut.cut[E.facets[k]]) (a < 0 ? a : b) = E.facets[k];
      uf.unite(a, b);
    }
  for(int f = 0; f < int(facets.size()); ++f)
    if(cut.cut[f])
    {
      ++info.cut_facets;
      if(uf.find(f) == f) ++info.patches;
      map.cut[facets[f][0]][facets[f][1]] = true;
      const int n = m.neighbors[facets[f][0]][facets[f][1]];
      map.cut[n][m.mirror_index(facets[f][0], facets[f][1])] = true;
    }
}

// vertex copies: the corners of the cells around a vertex, joined through facets that are
// not cut
inline void compute_vertex_copies(const Tetrahedral_mesh& m, Map_cut& cut)
{
  const int nc = int(m.number_of_cells());
  cut.copy_of.assign(std::size_t(nc) * 4, 0);
  cut.copies = 0;
  Union_find uf(std::size_t(nc) * 4);
  for(int f = 0; f < int(cut.facets.size()); ++f)
  {
    if(cut.cut[f]) continue;
    const int c = cut.facets[f][0], i = cut.facets[f][1], n = m.neighbors[c][i];
    for(int l : Tetrahedral_mesh::facet_local_vertices(i))
      uf.unite(c * 4 + l, n * 4 + m.local_index(n, m.cells[c][l]));
  }
  std::vector<int> id(std::size_t(nc) * 4, -1);
  for(std::size_t k = 0; k < id.size(); ++k)
  {
    const int r = uf.find(int(k));
    if(id[r] < 0) id[r] = cut.copies++;
    cut.copy_of[k] = id[r];
  }
}

} // namespace internal
} // namespace Hexahedral_meshing
} // namespace CGAL

#endif // CGAL_HEXAHEDRAL_MESHING_INTERNAL_MAP_CUT_H

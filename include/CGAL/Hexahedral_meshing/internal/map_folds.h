// Copyright (c) 2026 The Hexahedral_meshing developers.
// This file is part of the Hexahedral_meshing package for CGAL.
// SPDX-License-Identifier: GPL-3.0-or-later OR LicenseRef-Commercial
//
// Where a map folds: the clusters of its flipped cells and the singular line and feature
// edge nearest to each, for the report (`Map_info::folds`).
#ifndef CGAL_HEXAHEDRAL_MESHING_INTERNAL_MAP_FOLDS_H
#define CGAL_HEXAHEDRAL_MESHING_INTERNAL_MAP_FOLDS_H

#include <CGAL/Hexahedral_meshing/integer_grid_map.h>
#include <CGAL/Hexahedral_meshing/internal/map_energy.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <numeric>
#include <vector>

namespace CGAL {
namespace Hexahedral_meshing {
namespace internal {

// The clusters of flipped cells of `par` (cells sharing a vertex), largest first (at most
// `count`), each with the singular edge and the feature edge nearest to its centre
inline std::vector<Map_fold> map_folds(const Tetrahedral_mesh& m, const Singularity_graph& graph,
                                       const Corner_parameters& par, std::size_t count)
{
  const std::size_t nc = m.cells.size();
  std::vector<int> parent(m.points.size());
  std::iota(parent.begin(), parent.end(), 0);
  auto find = [&](int v) {
    while(parent[v] != v) v = parent[v] = parent[parent[v]];
    return v;
  };
  std::vector<int> flipped;
  for(std::size_t c = 0; c < nc; ++c)
    if(parameter_orientation(par[c]) == CGAL::NEGATIVE)
    {
      flipped.push_back(int(c));
      for(int l = 1; l < 4; ++l)
      {
        const int a = find(m.cells[c][0]), b = find(m.cells[c][l]);
        parent[(std::max)(a, b)] = (std::min)(a, b);
      }
    }
  std::map<int, Map_fold> by_root;
  for(int c : flipped)
  {
    Map_fold& f = by_root[find(m.cells[c][0])];
    ++f.cells;
    for(int v : m.cells[c])
      for(int d = 0; d < 3; ++d) f.centre[d] += 0.25 * m.points[v][d];
  }
  std::vector<Map_fold> folds;
  for(auto& rf : by_root)
  {
    for(double& x : rf.second.centre) x /= double(rf.second.cells);
    folds.push_back(rf.second);
  }
  std::stable_sort(folds.begin(), folds.end(), [](const Map_fold& a, const Map_fold& b) { return a.cells > b.cells; });
  if(folds.size() > count) folds.resize(count);
  // the polyline of every singular edge, for its ends
  std::vector<int> polyline(graph.edges.size(), -1);
  for(std::size_t p = 0; p < graph.polylines.size(); ++p)
    for(int e : graph.polylines[p].edges)
      if(e >= 0 && std::size_t(e) < polyline.size()) polyline[e] = int(p); // a graph edited by hand may lag
  auto distance_to_midpoint = [&](const Map_fold& f, int a, int b) {
    double d2 = 0;
    for(int d = 0; d < 3; ++d)
    {
      const double x = 0.5 * (m.points[a][d] + m.points[b][d]) - f.centre[d];
      d2 += x * x;
    }
    return std::sqrt(d2);
  };
  for(Map_fold& f : folds)
  {
    for(std::size_t e = 0; e < graph.edges.size(); ++e)
    {
      const double d = distance_to_midpoint(f, graph.edges[e].vertices[0], graph.edges[e].vertices[1]);
      if(f.nearest_edge < 0 || d < f.edge_distance) { f.nearest_edge = int(e); f.edge_distance = d; }
    }
    if(f.nearest_edge >= 0 && polyline[f.nearest_edge] >= 0)
    {
      const Singular_polyline& p = graph.polylines[polyline[f.nearest_edge]];
      f.line_ends = {{p.vertices.front(), p.vertices.back()}};
    }
    for(const auto& fe : m.feature_edges)
    {
      const double d = distance_to_midpoint(f, fe[0], fe[1]);
      if(f.nearest_feature_edge[0] < 0 || d < f.feature_distance) { f.nearest_feature_edge = fe; f.feature_distance = d; }
    }
  }
  return folds;
}

} // namespace internal
} // namespace Hexahedral_meshing
} // namespace CGAL

#endif // CGAL_HEXAHEDRAL_MESHING_INTERNAL_MAP_FOLDS_H

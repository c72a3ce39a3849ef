// Copyright (c) 2026 The Hexahedral_meshing developers.
// This file is part of the Hexahedral_meshing package for CGAL.
// SPDX-License-Identifier: GPL-3.0-or-later OR LicenseRef-Commercial
//
// Implementation of <CGAL/Hexahedral_meshing/integer_grid_map.h>.
#ifndef CGAL_HEXAHEDRAL_MESHING_INTERNAL_INTEGER_GRID_MAP_IMPL_H
#define CGAL_HEXAHEDRAL_MESHING_INTERNAL_INTEGER_GRID_MAP_IMPL_H

#include <CGAL/Hexahedral_meshing/integer_grid_map.h>
#include <CGAL/Hexahedral_meshing/internal/map_untangling.h>
#include <CGAL/Hexahedral_meshing/local_refinement.h>
#include <CGAL/Hexahedral_meshing/Error_code.h>
#include <CGAL/Hexahedral_meshing/internal/kernel.h>
#include <CGAL/Hexahedral_meshing/internal/sparse_cholesky.h>
#include <CGAL/Real_timer.h>

#include <Eigen/Dense>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <deque>
#include <fstream>
#include <limits>
#include <map>
#include <numeric>
#include <set>
#include <sstream>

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

// ---------------------------------------------------------------------------------------
// Linear constraints eliminated by substitution (DESIGN.md §7): every constraint row
// sum_k c_k x_k + c0 = 0 is rewritten in the variables still free, one of them (the pivot)
// becomes a dependent variable and is substituted everywhere it occurs.  Continuous
// pivots are preferred; an integer variable is eliminated only with a unit coefficient
// when the rest of the row is integral, so that the remaining integer variables being
// integers makes it an integer too.  Rows that vanish are redundant and dropped.
struct Term
{
  int var;
  double c;
};
struct Expression
{
  std::vector<Term> terms; // sorted by variable, no zero coefficient
  double constant = 0;
};

inline bool is_integral(double x) { return std::floor(x) == x; }

class Eliminator
{
public:
  Eliminator(std::size_t n, const std::vector<char>& is_integer)
    : integer_(is_integer), expr_(n), eliminated_(n, 0), occurrences_(n)
  {}

  long redundant = 0, relaxed = 0, rows = 0;

  // adds the row sum terms + constant = 0; throws if it contradicts the previous ones
  void add_row(const std::vector<Term>& row, double constant)
  {
    ++rows;
    std::vector<Term> acc;
    double c0 = constant;
    for(const Term& t : row)
    {
      if(eliminated_[t.var])
      {
        for(const Term& u : expr_[t.var].terms) acc.push_back({u.var, t.c * u.c});
        c0 += t.c * expr_[t.var].constant;
      }
      else
        acc.push_back(t);
    }
    normalize(acc);
    if(acc.empty())
    {
      if(std::abs(c0) > 1e-9)
        throw Error(MAP_FAILED, "integer-grid map: contradictory constraints (a transition or an integer "
                                "constraint cannot hold; residual " + std::to_string(c0) + ")");
      ++redundant;
      return;
    }
    // pivot: a continuous variable with the fewest occurrences, else an integer one with a
    // unit coefficient in an integral row
    int best = -1;
    bool only_integers = true;
    for(const Term& t : acc) only_integers = only_integers && integer_[t.var];
    // an integer row may carry fractions (around a singular edge a transverse coordinate
    // is half a sum of translations): scale it to integral coefficients first
    // (and divide by the gcd of the coefficients: 2a - 2b = 0 is a = b)
    if(only_integers)
      for(double f : {1., 2., 4., 8., 3., 6., 12., 16., 24., 32., 48., 64.})
      {
        bool integral = true;
        for(const Term& t : acc) integral = integral && is_integral(f * t.c) && std::abs(f * t.c) < 1e9;
        if(!integral) continue;
        long long g = 0;
        for(const Term& t : acc) g = std::gcd(g, static_cast<long long>(std::llabs(std::llround(f * t.c))));
        if(g > 1 && !is_integral(f * c0 / double(g))) break; // no integer solution: left to the relaxation
        for(Term& t : acc) t.c = f * t.c / double(g);
        c0 = f * c0 / double(g);
        break;
      }
    for(int pass = 0; pass < 2 && best < 0; ++pass)
    {
      bool integral_rest = is_integral(c0) && only_integers;
      if(pass == 1)
        for(const Term& t : acc) integral_rest = integral_rest && is_integral(t.c);
      for(std::size_t k = 0; k < acc.size(); ++k)
      {
        const Term& t = acc[k];
        if(pass == 0 && integer_[t.var]) continue;
        if(pass == 1 && !(integral_rest && std::abs(t.c) == 1.)) continue;
        if(best < 0 || occurrences_[t.var].size() < occurrences_[acc[best].var].size() ||
           (occurrences_[t.var].size() == occurrences_[acc[best].var].size() && t.var > acc[best].var))
          best = int(k);
      }
    }
    if(best < 0)
    {
      // no integrality-preserving pivot: eliminate the integer variable with the largest
      // coefficient; its integrality is no longer enforced (counted)
      ++relaxed;
      best = 0;
      for(std::size_t k = 1; k < acc.size(); ++k)
        if(std::abs(acc[k].c) > std::abs(acc[best].c)) best = int(k);
    }
    const int p = acc[best].var;
    const double a = acc[best].c;
    Expression e;
    for(std::size_t k = 0; k < acc.size(); ++k)
      if(int(k) != best) e.terms.push_back({acc[k].var, -acc[k].c / a});
    e.constant = -c0 / a;
    // substitute p wherever it occurs
    for(int q : occurrences_[p])
    {
      if(!eliminated_[q]) continue;
      Expression& f = expr_[q];
      auto it = std::lower_bound(f.terms.begin(), f.terms.end(), p,
                                 [](const Term& t, int v) { return t.var < v; });
      if(it == f.terms.end() || it->var != p) continue; // stale entry
      const double cp = it->c;
      f.terms.erase(it);
      for(const Term& u : e.terms)
      {
        f.terms.push_back({u.var, cp * u.c});
        occurrences_[u.var].push_back(q);
      }
      f.constant += cp * e.constant;
      normalize(f.terms);
    }
    std::vector<int>().swap(occurrences_[p]);
    for(const Term& u : e.terms) occurrences_[u.var].push_back(p);
    expr_[p] = std::move(e);
    eliminated_[p] = 1;
  }

  bool eliminated(int v) const { return eliminated_[v] != 0; }
  const Expression& expression(int v) const { return expr_[v]; }

private:
  static void normalize(std::vector<Term>& t)
  {
    std::sort(t.begin(), t.end(), [](const Term& a, const Term& b) { return a.var < b.var; });
    std::size_t w = 0;
    for(std::size_t r = 0; r < t.size();)
    {
      Term s = t[r];
      std::size_t q = r + 1;
      for(; q < t.size() && t[q].var == s.var; ++q) s.c += t[q].c;
      r = q;
      if(std::abs(s.c) > 1e-12) t[w++] = s;
    }
    t.resize(w);
  }

  const std::vector<char>& integer_;
  std::vector<Expression> expr_;
  std::vector<char> eliminated_;
  std::vector<std::vector<int> > occurrences_;
};

// the rows of the barycentric gradients of a tet and its volume
inline double tet_gradients(const Tetrahedral_mesh& m, int c, Eigen::Matrix<double, 4, 3>& G)
{
  const auto& cell = m.cells[c];
  Eigen::Vector3d p[4];
  for(int i = 0; i < 4; ++i)
    p[i] = Eigen::Vector3d(m.points[cell[i]].x(), m.points[cell[i]].y(), m.points[cell[i]].z());
  Eigen::Matrix3d D;
  D.col(0) = p[1] - p[0];
  D.col(1) = p[2] - p[0];
  D.col(2) = p[3] - p[0];
  const double det = D.determinant();
  const Eigen::Matrix3d Di = D.inverse();
  G.row(1) = Di.row(0);
  G.row(2) = Di.row(1);
  G.row(3) = Di.row(2);
  G.row(0) = -(G.row(1) + G.row(2) + G.row(3));
  return det / 6.;
}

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

} // namespace internal

CGAL_HM_INLINE Integer_grid_map compute_integer_grid_map(const Tetrahedral_mesh& m, const Singularity_graph& graph,
                                                         const Map_options& options, Map_info* info_out)
{
  using namespace internal;
  CGAL::Real_timer total, timer;
  total.start();
  timer.start();
  Map_info info;
  info.solver = Sparse_cholesky::name;
  const int nc = int(m.number_of_cells());
  if(nc == 0) throw Error(MAP_FAILED, "integer-grid map: the mesh has no cells");
  if(m.frames.size() != std::size_t(nc) || m.matchings.size() != std::size_t(nc) ||
     m.normal_axes.size() != std::size_t(nc))
    throw Error(MAP_FAILED, "integer-grid map: the mesh has no frames or matchings (run the field stage first)");
  const double h = options.hex_size > 0 ? options.hex_size : 0.05 * m.bbox_diagonal();
  if(!(h > 0) || !std::isfinite(h)) throw Error(INVALID_ARGUMENT, "integer-grid map: the hex size must be positive");

  Integer_grid_map map;
  map.hex_size = h;
  map.alignment.assign(nc, OG::identity);
  map.transitions.assign(nc, {{OG::identity, OG::identity, OG::identity, OG::identity}});
  map.translations.assign(nc, {});
  map.cut.assign(nc, {{false, false, false, false}});
  map.boundary_axes.assign(nc, {{-1, -1, -1, -1}});

  // ---- 1. tree alignment: BFS over the dual graph, P_n = R_cn^-1 P_c on tree facets
  std::vector<char> visited(nc, 0);
  std::vector<int> order;
  order.reserve(nc);
  std::vector<int> seeds;
  std::vector<std::array<bool, 4> > tree(nc, {{false, false, false, false}});
  for(int s = 0; s < nc; ++s)
  {
    if(visited[s]) continue;
    seeds.push_back(s);
    visited[s] = 1;
    std::size_t head = order.size();
    order.push_back(s);
    while(head < order.size())
    {
      const int c = order[head++];
      for(int i = 0; i < 4; ++i)
      {
        const int n = m.neighbors[c][i];
        if(n < 0 || visited[n]) continue;
        visited[n] = 1;
        map.alignment[n] = mul(inverse(m.matchings[c][i]), map.alignment[c]);
        tree[c][i] = true;
        tree[n][m.mirror_index(c, i)] = true;
        order.push_back(n);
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
      CGAL_assertion(!tree[c][i] || map.transitions[c][i] == OG::identity);
    }

  // ---- 2. the cut: every non-tree facet, then collapse identity facets through free
  // interior edges (an edge with a single cut facet): gluing such a facet keeps the
  // domain a ball.  What is left are the jump facets and the facets topology needs.
  std::vector<std::array<int, 4> > facet_id(nc, {{-1, -1, -1, -1}});
  std::vector<std::array<int, 2> > facets; // (cell, local facet) with cell < neighbour
  for(int c = 0; c < nc; ++c)
    for(int i = 0; i < 4; ++i)
    {
      const int n = m.neighbors[c][i];
      if(n < 0 || n < c) continue;
      facet_id[c][i] = facet_id[n][m.mirror_index(c, i)] = int(facets.size());
      facets.push_back({{c, i}});
    }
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
  std::vector<int> cell_edge(std::size_t(nc) * 6);
  int ne = 0;
  for(std::size_t k = 0; k < ekeys.size(); ++k)
  {
    if(k > 0 && ekeys[k].first != ekeys[k - 1].first) ++ne;
    cell_edge[ekeys[k].second] = ne;
  }
  ++ne;
  std::vector<char> boundary_edge(ne, 0);
  auto facet_edges = [&](int c, int i) {
    const std::array<int, 3>& l = Tetrahedral_mesh::facet_local_vertices(i);
    return std::array<int, 3>{{cell_edge[c * 6 + tet_local_edge(l[0], l[1])],
                               cell_edge[c * 6 + tet_local_edge(l[1], l[2])],
                               cell_edge[c * 6 + tet_local_edge(l[2], l[0])]}};
  };
  for(int c = 0; c < nc; ++c)
    for(int i = 0; i < 4; ++i)
      if(m.neighbors[c][i] < 0)
        for(int e : facet_edges(c, i)) boundary_edge[e] = 1;
  std::vector<int> estart(ne + 1, 0), efacets;
  for(const auto& f : facets)
    for(int e : facet_edges(f[0], f[1])) ++estart[e + 1];
  for(int e = 0; e < ne; ++e) estart[e + 1] += estart[e];
  efacets.resize(estart[ne]);
  {
    std::vector<int> fill(estart.begin(), estart.end() - 1);
    for(int f = 0; f < int(facets.size()); ++f)
      for(int e : facet_edges(facets[f][0], facets[f][1])) efacets[fill[e]++] = f;
  }
  std::vector<char> cut(facets.size(), 0);
  std::vector<int> cut_count(ne, 0);
  for(int f = 0; f < int(facets.size()); ++f)
    if(!tree[facets[f][0]][facets[f][1]])
    {
      cut[f] = 1;
      for(int e : facet_edges(facets[f][0], facets[f][1])) ++cut_count[e];
    }
  {
    std::deque<int> queue;
    for(int e = 0; e < ne; ++e)
      if(!boundary_edge[e] && cut_count[e] == 1) queue.push_back(e);
    while(!queue.empty())
    {
      const int e = queue.front();
      queue.pop_front();
      if(cut_count[e] != 1) continue;
      int f = -1;
      for(int k = estart[e]; k < estart[e + 1]; ++k)
        if(cut[efacets[k]]) f = efacets[k];
      if(map.transitions[facets[f][0]][facets[f][1]] != OG::identity) continue;
      cut[f] = 0;
      for(int e2 : facet_edges(facets[f][0], facets[f][1]))
        if(--cut_count[e2] == 1 && !boundary_edge[e2]) queue.push_back(e2);
    }
  }
  {
    // patches: cut facets connected through edges where exactly two of them meet
    Union_find uf(facets.size());
    for(int e = 0; e < ne; ++e)
      if(cut_count[e] == 2)
      {
        int a = -1, b = -1;
        for(int k = estart[e]; k < estart[e + 1]; ++k)
          if(cut[efacets[k]]) (a < 0 ? a : b) = efacets[k];
        uf.unite(a, b);
      }
    for(int f = 0; f < int(facets.size()); ++f)
      if(cut[f])
      {
        ++info.cut_facets;
        if(uf.find(f) == f) ++info.patches;
        map.cut[facets[f][0]][facets[f][1]] = true;
        const int n = m.neighbors[facets[f][0]][facets[f][1]];
        map.cut[n][m.mirror_index(facets[f][0], facets[f][1])] = true;
      }
  }

  // ---- 3. vertex copies: the corners of the cells around a vertex, joined through
  // facets that are not cut
  std::vector<int> copy_of(std::size_t(nc) * 4);
  int ncopies = 0;
  {
    Union_find uf(std::size_t(nc) * 4);
    for(int f = 0; f < int(facets.size()); ++f)
    {
      if(cut[f]) continue;
      const int c = facets[f][0], i = facets[f][1], n = m.neighbors[c][i];
      for(int l : Tetrahedral_mesh::facet_local_vertices(i))
        uf.unite(c * 4 + l, n * 4 + m.local_index(n, m.cells[c][l]));
    }
    std::vector<int> id(std::size_t(nc) * 4, -1);
    for(std::size_t k = 0; k < id.size(); ++k)
    {
      const int r = uf.find(int(k));
      if(id[r] < 0) id[r] = ncopies++;
      copy_of[k] = id[r];
    }
  }
  info.vertex_copies = ncopies;
  info.seconds_cut = timer.time();
  timer.reset();

  // ---- 4. variables and constraints
  // layout: 3 per copy | 3 per cut facet (g) | 1 per boundary facet | 2 per singular edge
  std::vector<int> cut_index(facets.size(), -1);
  int ncut = 0;
  for(std::size_t f = 0; f < facets.size(); ++f)
    if(cut[f]) cut_index[f] = ncut++;
  std::vector<std::array<int, 2> > bfacets;
  for(int c = 0; c < nc; ++c)
    for(int i = 0; i < 4; ++i)
      if(m.neighbors[c][i] < 0) bfacets.push_back({{c, i}});
  std::vector<const Singular_edge*> sedges;
  for(const Singular_edge& e : graph.edges)
  {
    if(e.surface) continue;
    const OG::Class k = e.type_class;
    if(k != OG::AXIS_QUARTER_TURN && k != OG::AXIS_HALF_TURN)
      throw Error(MAP_FAILED, "integer-grid map: interior singular edge " + std::to_string(e.vertices[0]) + "-" +
                                std::to_string(e.vertices[1]) + " is not admissible (correct the singularities first)");
    if(e.cell < 0 || e.cell >= nc || m.local_index(e.cell, e.vertices[0]) < 0 ||
       m.local_index(e.cell, e.vertices[1]) < 0)
      throw Error(MAP_FAILED, "integer-grid map: the singularity graph does not belong to this mesh");
    sedges.push_back(&e);
  }
  const int base_g = 3 * ncopies, base_b = base_g + 3 * ncut, base_s = base_b + int(bfacets.size());
  const int nvars = base_s + 2 * int(sedges.size());
  std::vector<char> is_integer(nvars, 0);
  std::fill(is_integer.begin() + base_g, is_integer.end(), 1);
  info.variables = nvars;
  Eliminator elim(nvars, is_integer);
  auto xvar = [&](int c, int l, int d) { return 3 * copy_of[std::size_t(c) * 4 + l] + d; };
  // the map is defined up to a translation.  An integer translation is a symmetry of the
  // constraints, so one boundary-facet integer per axis and connected component is set to
  // 0; pinning a vertex instead would put it on the grid and distort the map.  The facets
  // are in one chart (the aligned frames), so their axes name the same coordinates.
  {
    std::vector<int> component(nc, -1);
    for(std::size_t k = 0, s = 0; k < order.size(); ++k)
    {
      if(s + 1 < seeds.size() && order[k] == seeds[s + 1]) ++s;
      component[order[k]] = int(s);
    }
    std::vector<std::array<int, 3> > pinned(seeds.size(), {{-1, -1, -1}});
    for(std::size_t b = 0; b < bfacets.size(); ++b)
    {
      int& p = pinned[component[bfacets[b][0]]][map.boundary_axes[bfacets[b][0]][bfacets[b][1]]];
      if(p < 0) p = int(b);
    }
    for(std::size_t s = 0; s < seeds.size(); ++s)
      for(int d = 0; d < 3; ++d)
      {
        if(pinned[s][d] >= 0 && options.boundary_constraints) elim.add_row({{base_b + pinned[s][d], 1.}}, 0.);
        else elim.add_row({{xvar(seeds[s], 0, d), 1.}}, 0.); // no boundary along d: pin a corner
      }
  }
  // transitions, in BFS order of the cells so that substitution chains stay short
  std::vector<int> rank(nc);
  for(int k = 0; k < nc; ++k) rank[order[k]] = k;
  std::vector<int> cut_order;
  for(int f = 0; f < int(facets.size()); ++f)
    if(cut[f]) cut_order.push_back(f);
  std::stable_sort(cut_order.begin(), cut_order.end(), [&](int a, int b) {
    return std::min(rank[facets[a][0]], rank[m.neighbors[facets[a][0]][facets[a][1]]]) <
           std::min(rank[facets[b][0]], rank[m.neighbors[facets[b][0]][facets[b][1]]]);
  });
  std::vector<Term> row;
  for(int f : cut_order)
  {
    const int c = facets[f][0], i = facets[f][1], n = m.neighbors[c][i];
    const OG::Matrix& R = OG::matrix(map.transitions[c][i]);
    for(int l : Tetrahedral_mesh::facet_local_vertices(i))
    {
      const int ln = m.local_index(n, m.cells[c][l]);
      for(int d = 0; d < 3; ++d)
      {
        // x_n[d] - sum_e R[e][d] x_c[e] - g[d] = 0
        row.clear();
        row.push_back({xvar(n, ln, d), 1.});
        for(int e = 0; e < 3; ++e)
          if(R[e][d] != 0) row.push_back({xvar(c, l, e), -double(R[e][d])});
        row.push_back({base_g + 3 * cut_index[f] + d, -1.});
        elim.add_row(row, 0.);
      }
    }
  }
  // boundary facets: the constrained coordinate is one integer
  for(std::size_t b = 0; b < bfacets.size() && options.boundary_constraints; ++b)
  {
    const int c = bfacets[b][0], i = bfacets[b][1];
    const int r = map.boundary_axes[c][i];
    for(int l : Tetrahedral_mesh::facet_local_vertices(i))
      elim.add_row({{xvar(c, l, r), 1.}, {base_b + int(b), -1.}}, 0.);
  }
  // interior singular edges: the two coordinates transverse to the axis are integers
  for(std::size_t s = 0; s < sedges.size(); ++s)
  {
    const Singular_edge& e = *sedges[s];
    const int k = aligned_axis(map.alignment[e.cell], OG::axis(e.type));
    int j = 0;
    for(int d = 0; d < 3; ++d)
    {
      if(d == k) continue;
      for(int v : e.vertices)
        elim.add_row({{xvar(e.cell, m.local_index(e.cell, v), d), 1.}, {base_s + 2 * int(s) + j, -1.}}, 0.);
      ++j;
    }
  }
  info.constraints = elim.rows;
  info.redundant_constraints = elim.redundant;
  info.relaxed_integer_constraints = elim.relaxed;

  // free variables that matter: those of copies (always in the energy) and those that
  // occur in an eliminated copy coordinate
  std::vector<int> free_index(nvars, -1);
  std::vector<int> free_vars;
  std::vector<char> used(nvars, 0);
  for(int v = 0; v < 3 * ncopies; ++v)
  {
    if(!elim.eliminated(v))
      used[v] = 1;
    else
      for(const Term& t : elim.expression(v).terms) used[t.var] = 1;
  }
  for(int v = 0; v < nvars; ++v)
    if(!elim.eliminated(v) && used[v])
    {
      free_index[v] = int(free_vars.size());
      free_vars.push_back(v);
    }
  const int nfree = int(free_vars.size());
  std::vector<int> int_free; // reduced indices of the integer free variables
  for(int k = 0; k < nfree; ++k)
    if(is_integer[free_vars[k]]) int_free.push_back(k);
  info.free_variables = nfree;
  info.integer_variables = long(int_free.size());

  // every copy coordinate in the reduced variables, flattened once: the map is evaluated
  // for every candidate (stiffening, integer search, untangling), and a copy coordinate is
  // shared by all the corners of its copy
  std::vector<int> xstart(std::size_t(3) * ncopies + 1, 0);
  std::vector<Term> xterms;
  std::vector<double> xconstant(std::size_t(3) * ncopies, 0.);
  for(int v = 0; v < 3 * ncopies; ++v)
  {
    if(!elim.eliminated(v))
      xterms.push_back({free_index[v], 1.});
    else
    {
      for(const Term& t : elim.expression(v).terms) xterms.push_back({free_index[t.var], t.c});
      xconstant[v] = elim.expression(v).constant;
    }
    xstart[v + 1] = int(xterms.size());
  }
  // x of a corner coordinate in terms of the reduced variables
  auto corner_expression = [&](int c, int l, int d, std::vector<Term>& terms, double& constant) {
    const int v = xvar(c, l, d);
    terms.assign(xterms.begin() + xstart[v], xterms.begin() + xstart[v + 1]);
    constant = xconstant[v];
  };
  // cells that the constraints alone make flat: one coordinate with the same expression on
  // all four corners (a singular line pinned to a boundary plane, for instance); no
  // rounding, stiffening or untangling can give them volume
  {
    auto same = [&](int v, int w) {
      if(v == w) return true;
      if(xconstant[v] != xconstant[w] || xstart[v + 1] - xstart[v] != xstart[w + 1] - xstart[w]) return false;
      for(int k = 0; k < xstart[v + 1] - xstart[v]; ++k)
      {
        const Term &s1 = xterms[xstart[v] + k], &s2 = xterms[xstart[w] + k];
        if(s1.var != s2.var || s1.c != s2.c) return false;
      }
      return true;
    };
    std::vector<char> in_pinned(m.number_of_vertices(), 0);
    for(int c = 0; c < nc; ++c)
    {
      bool pinned = false;
      for(int d = 0; d < 3 && !pinned; ++d)
      {
        const int v0 = xvar(c, 0, d);
        pinned = same(v0, xvar(c, 1, d)) && same(v0, xvar(c, 2, d)) && same(v0, xvar(c, 3, d));
      }
      info.pinned_cells += pinned;
      if(pinned)
        for(int v : m.cells[c]) in_pinned[v] = 1;
    }
    // the interior lines through pinned cells, and where they reach the surface.  A line is
    // straight in parameter space: its two transverse coordinates are the same along it.  An
    // end on a boundary vertex whose facets are labelled with an axis transverse to the line
    // (a crease vertex, whose two faces have different axes, or a smooth vertex without angle
    // defect, where the line is tangent) gives one of them the boundary's integer: the whole
    // line lies in that boundary plane, and the cells between it and the surface are flat
    if(info.pinned_cells > 0)
    {
      const std::vector<char> on_boundary = boundary_vertex_flags(m);
      const std::vector<char> proper = proper_line_ends(m, graph);
      for(const Singular_polyline& pl : graph.polylines)
      {
        if(pl.surface || pl.vertices.empty()) continue;
        bool through = false;
        for(int v : pl.vertices) through = through || in_pinned[v];
        if(!through) continue;
        bool improper = false;
        for(int v : {pl.vertices.front(), pl.vertices.back()})
          if(on_boundary[v] && !proper[v])
          {
            info.pinning_line_ends.push_back(v);
            improper = true;
          }
        info.pinning_lines += improper; // a line with proper ends only is not in a boundary plane
      }
      std::sort(info.pinning_line_ends.begin(), info.pinning_line_ends.end());
      info.pinning_line_ends.erase(std::unique(info.pinning_line_ends.begin(), info.pinning_line_ends.end()),
                                   info.pinning_line_ends.end());
    }
  }
  // a line in a boundary plane with cells between it and the surface: those are flat, and
  // the other cells around the line must make its whole turn (270 or 450 degrees) from that
  // plane, which has flipped cells on every map measured (fandisk: 24 to 516 over the hex
  // sizes, tet sizes and feature angles tried, with the repairs).  Unless asked, the repairs
  // below (stiffening, integer search, untangling: 96% of the failing map's time on
  // fandisk) are skipped and the rounded map is the result.
  // Pinned cells without such a line (a tet with its four corners on one patch) are flat
  // but need not flip anything: the repairs run (the torus has 3, and maps)
  const bool repairs = info.pinning_lines == 0 || options.repair_when_pinned;
  info.seconds_elimination = timer.time();
  timer.reset();

  // ---- 5. energy sum_t w_t vol_t |J_t - F_t^T/h|^2 in the reduced variables; variables
  // with a known value (`fixed`, not NaN) are moved to the right-hand side
  std::vector<Eigen::Matrix<double, 4, 3> > grads(nc);
  std::vector<double> vols(nc);
  double total_volume = 0;
  for(int c = 0; c < nc; ++c)
  {
    vols[c] = tet_gradients(m, c, grads[c]);
    total_volume += vols[c];
  }
  std::vector<Eigen::Matrix3d> targets(nc); // rows: target gradients of u, v, w
  for(int c = 0; c < nc; ++c)
    targets[c] = (m.frames[c] * OG::to_matrix3d(map.alignment[c])).transpose() / h;

  auto assemble = [&](const std::vector<double>& weights, const std::vector<double>& fixed,
                      const std::vector<int>& reduced, int nred, Eigen::SparseMatrix<double>& K,
                      Eigen::VectorXd& rhs, const std::vector<int>* only_cells = nullptr) {
    std::vector<Eigen::Triplet<double> > trip;
    trip.reserve((only_cells ? only_cells->size() : std::size_t(nc)) * 3 * 10 * 2);
    rhs = Eigen::VectorXd::Zero(nred);
    std::vector<Term> ex[4];
    double ec[4];
    const int ncells = only_cells ? int(only_cells->size()) : nc;
    for(int ci = 0; ci < ncells; ++ci)
    {
      const int c = only_cells ? (*only_cells)[ci] : ci;
      const double w = weights[c] * vols[c];
      const Eigen::Matrix4d L = w * grads[c] * grads[c].transpose();
      for(int d = 0; d < 3; ++d)
      {
        const Eigen::Vector4d b = w * grads[c] * targets[c].row(d).transpose();
        for(int l = 0; l < 4; ++l)
        {
          corner_expression(c, l, d, ex[l], ec[l]);
          // fixed variables become constants
          std::size_t k = 0;
          for(const Term& t : ex[l])
          {
            if(!std::isnan(fixed[t.var])) ec[l] += t.c * fixed[t.var];
            else ex[l][k++] = {reduced[t.var], t.c};
          }
          ex[l].resize(k);
        }
        for(int i = 0; i < 4; ++i)
        {
          double ri = b[i];
          for(int j = 0; j < 4; ++j) ri -= L(i, j) * ec[j];
          for(const Term& t : ex[i]) rhs[t.var] += t.c * ri;
          for(int j = 0; j < 4; ++j)
            for(const Term& s : ex[i])
              for(const Term& t : ex[j])
                if(s.var >= t.var) trip.emplace_back(s.var, t.var, s.c * L(i, j) * t.c);
        }
      }
    }
    K.resize(nred, nred);
    K.setFromTriplets(trip.begin(), trip.end());
  };

  // evaluates the map's energy and corner parameters from full reduced values y, each
  // copy coordinate once
  std::vector<double> xvalue(std::size_t(3) * ncopies);
  auto evaluate = [&](const std::vector<double>& y, std::vector<std::array<Eigen::Vector3d, 4> >& par) {
    par.resize(nc);
    for(int v = 0; v < 3 * ncopies; ++v)
    {
      double x = xconstant[v];
      for(int k = xstart[v]; k < xstart[v + 1]; ++k) x += xterms[k].c * y[xterms[k].var];
      xvalue[v] = x;
    }
    double energy = 0;
    for(int c = 0; c < nc; ++c)
    {
      Eigen::Matrix<double, 3, 4> X;
      for(int l = 0; l < 4; ++l)
        for(int d = 0; d < 3; ++d)
        {
          const double x = xvalue[xvar(c, l, d)];
          X(d, l) = x;
          par[c][l][d] = x;
        }
      const Eigen::Matrix3d J = X * grads[c];
      energy += vols[c] * (J - targets[c]).squaredNorm();
    }
    return energy * h * h / (3. * total_volume);
  };

  std::vector<double> weights(nc, 1.);
  const std::vector<double> nothing_fixed(nfree, std::numeric_limits<double>::quiet_NaN());
  std::vector<int> identity_map(nfree);
  std::iota(identity_map.begin(), identity_map.end(), 0);
  Eigen::SparseMatrix<double> K;
  Eigen::VectorXd rhs;
  assemble(weights, nothing_fixed, identity_map, nfree, K, rhs);
  info.seconds_assembly = timer.time();
  info.system_nonzeros = long(K.nonZeros());
  Sparse_cholesky chol;
  if(!chol.factorize(K))
    throw Error(MAP_FAILED, "integer-grid map: the reduced system is not positive definite (" +
                              std::to_string(nfree) + " unknowns)");
  const Eigen::VectorXd y0 = chol.solve(rhs);
  info.seconds_factor = timer.time();
  timer.reset();

  std::vector<double> y(y0.data(), y0.data() + nfree);
  std::vector<std::array<Eigen::Vector3d, 4> > par;
  info.energy_continuous = evaluate(y, par);

  // ---- 6. greedy rounding on the Schur complement S = E^T K^-1 E of the integer
  // variables: fixing one to z moves the others by S_.u (z - y_u) / S_uu, and S loses
  // the rank one S_.u S_u. / S_uu.  One factorisation, m solves (in blocks), no refactor.
  const int mi = int(int_free.size());
  std::vector<double> z(mi, 0);
  Eigen::LDLT<Eigen::MatrixXd> S0_ldlt;
  Eigen::VectorXd yI0(mi);
  // the minimiser with the integers set to zi: y = y0 + K^-1 E lambda, S lambda = zi - y0_I
  auto solution_for = [&](const std::vector<double>& zi) {
    Eigen::VectorXd zz(mi);
    for(int i = 0; i < mi; ++i) zz[i] = zi[i] - yI0[i];
    const Eigen::VectorXd lambda = S0_ldlt.solve(zz);
    Eigen::VectorXd El = Eigen::VectorXd::Zero(nfree);
    for(int i = 0; i < mi; ++i) El[int_free[i]] = lambda[i];
    const Eigen::VectorXd dy = chol.solve(El);
    std::vector<double> yy(nfree);
    for(int k = 0; k < nfree; ++k) yy[k] = y0[k] + dy[k];
    for(int i = 0; i < mi; ++i) yy[int_free[i]] = zi[i];
    return yy;
  };
  std::vector<double> z_guarded; // the guarded rounding, if it differs from the plain one
  long guard_moves = 0;
  if(options.round && mi > 0)
  {
    Eigen::MatrixXd S(mi, mi);
    const int block = 64;
    for(int b0 = 0; b0 < mi; b0 += block)
    {
      const int nb = std::min(block, mi - b0);
      Eigen::MatrixXd B = Eigen::MatrixXd::Zero(nfree, nb);
      for(int k = 0; k < nb; ++k) B(int_free[b0 + k], k) = 1.;
      const Eigen::MatrixXd X = chol.solve(B);
      for(int i = 0; i < mi; ++i)
        for(int k = 0; k < nb; ++k) S(i, b0 + k) = X(int_free[i], k);
    }
    S0_ldlt.compute(S);
    Eigen::VectorXd v(mi);
    for(int i = 0; i < mi; ++i) yI0[i] = v[i] = y0[int_free[i]];
    // separation guards: where the extent of a cell along one coordinate depends on
    // integer variables alone (its four corners on a boundary plane and a singular line,
    // say), rounding those integers alike flattens the cell.  The corner difference that
    // is largest in the continuous minimiser keeps its sign and becomes at least 1.
    struct Guard { std::vector<std::pair<int, double> > terms; double constant; double sign; };
    std::vector<Guard> guards;
    std::vector<std::vector<int> > guards_of(mi);
    if(options.separation_guards)
    {
      std::vector<int> int_pos(nfree, -1);
      for(int i = 0; i < mi; ++i) int_pos[int_free[i]] = i;
      std::set<std::vector<double> > seen;
      std::vector<Term> e0, el;
      double c0, cl;
      for(int c = 0; c < nc; ++c)
        for(int d = 0; d < 3; ++d)
        {
          corner_expression(c, 0, d, e0, c0);
          Guard best;
          double best_value = 0;
          bool integral = true;
          for(int l = 1; l < 4 && integral; ++l)
          {
            corner_expression(c, l, d, el, cl);
            std::map<int, double> diff;
            for(const Term& t : el) diff[t.var] += t.c;
            for(const Term& t : e0) diff[t.var] -= t.c;
            Guard gd;
            gd.constant = cl - c0;
            for(const auto& t : diff)
            {
              if(std::abs(t.second) < 1e-12) continue;
              if(int_pos[t.first] < 0) { integral = false; break; }
              gd.terms.push_back({int_pos[t.first], t.second});
            }
            double value = gd.constant;
            for(const auto& t : gd.terms) value += t.second * y0[int_free[t.first]];
            if(integral && !gd.terms.empty() && std::abs(value) > std::abs(best_value))
            {
              best_value = value;
              best = std::move(gd);
            }
          }
          if(!integral || best.terms.empty() || std::abs(best_value) < 1e-6) continue; // no side to keep
          best.sign = best_value > 0 ? 1. : -1.;
          std::vector<double> key(1, best.sign * best.constant);
          for(const auto& t : best.terms) { key.push_back(t.first); key.push_back(best.sign * t.second); }
          if(!seen.insert(key).second) continue;
          for(const auto& t : best.terms) guards_of[t.first].push_back(int(guards.size()));
          guards.push_back(std::move(best));
        }
    }
    info.separation_guards = long(guards.size());
    // greedy rounding on a copy of S; with `moved`, a rounding that would break a
    // separation guard whose other integers are rounded takes the nearest integer that
    // keeps them (counted in *moved)
    auto greedy = [&](long* moved) {
      const bool guarded = moved != nullptr;
      Eigen::MatrixXd Sg = S;
      Eigen::VectorXd vg = v;
      std::vector<double> zg(mi, 0);
      std::vector<char> rounded(mi, 0);
      auto violates = [&](int u, double zu) {
        for(int k : guards_of[u])
        {
          const Guard& gd = guards[k];
          double value = gd.constant;
          bool complete = true;
          for(const auto& t : gd.terms)
          {
            if(t.first == u) value += t.second * zu;
            else if(rounded[t.first]) value += t.second * zg[t.first];
            else { complete = false; break; }
          }
          if(complete && gd.sign * value < 1 - 1e-9) return true;
        }
        return false;
      };
      if(moved) *moved = 0;
      std::vector<int> remaining(mi);
      std::iota(remaining.begin(), remaining.end(), 0);
      while(!remaining.empty())
      {
        // the variable closest to an integer (lowest index on ties: deterministic)
        std::size_t best = 0;
        double best_d = 2;
        for(std::size_t k = 0; k < remaining.size(); ++k)
        {
          const double d = std::abs(vg[remaining[k]] - std::round(vg[remaining[k]]));
          if(d < best_d - 1e-12) { best_d = d; best = k; }
        }
        const int u = remaining[best];
        remaining.erase(remaining.begin() + best);
        zg[u] = std::round(vg[u]);
        if(guarded && violates(u, zg[u]))
        {
          // the nearest integers on either side, nearest first
          const double lo = std::floor(vg[u]), hi = lo + 1;
          const bool low_first = vg[u] - lo < hi - vg[u];
          const double order[4] = {low_first ? lo : hi, low_first ? hi : lo, low_first ? lo - 1 : hi + 1,
                                   low_first ? hi + 1 : lo - 1};
          for(double cand : order)
            if(cand != zg[u] && !violates(u, cand)) { zg[u] = cand; ++*moved; break; }
        }
        rounded[u] = 1;
        const double suu = Sg(u, u);
        if(!(suu > 1e-14)) { vg[u] = zg[u]; continue; }
        const double step = (zg[u] - vg[u]) / suu;
        for(int k : remaining) vg[k] += Sg(k, u) * step;
        vg[u] = zg[u];
        for(int a : remaining)
        {
          const double sa = Sg(a, u) / suu;
          for(int b : remaining) Sg(a, b) -= sa * Sg(u, b);
        }
      }
      return zg;
    };
    z = greedy(nullptr);
    info.rounding_steps = mi;
    if(!guards.empty())
    {
      z_guarded = greedy(&guard_moves);
      if(z_guarded == z) z_guarded.clear();
    }
    y = solution_for(z);
  }
  info.seconds_rounding = timer.time();
  timer.reset();

  // ---- 7. sanitisation: continuous variables on a dyadic grid fine enough for the
  // mesh, so that the dependent values (sums of +-1 and dyadic multiples) and the
  // transitions (signed permutations plus integers) are exact in floating point
  auto sanitize = [&](std::vector<double>& yy) {
    double mx = 1;
    for(int k = 0; k < nfree; ++k) mx = std::max(mx, std::abs(yy[k]));
    const int q = 40 - std::ilogb(mx);
    for(int k = 0; k < nfree; ++k)
      if(!is_integer[free_vars[k]]) yy[k] = std::ldexp(std::round(std::ldexp(yy[k], q)), -q);
  };
  auto count_orientation = [&](const std::vector<std::array<Eigen::Vector3d, 4> >& p, long& flipped, long& degenerate,
                               std::vector<char>* bad) {
    flipped = degenerate = 0;
    for(int c = 0; c < nc; ++c)
    {
      const CGAL::Orientation o = parameter_orientation(p[c]);
      if(o == CGAL::NEGATIVE) ++flipped;
      if(o == CGAL::ZERO) ++degenerate;
      if(bad) (*bad)[c] = (o == CGAL::NEGATIVE);
    }
  };
  // a candidate: sanitised, then its corner parameters, orientation counts and energy
  auto assess = [&](std::vector<double>& yy, std::vector<std::array<Eigen::Vector3d, 4> >& p, long& flipped,
                    long& degenerate, std::vector<char>* bad) {
    sanitize(yy);
    const double e = evaluate(yy, p);
    count_orientation(p, flipped, degenerate, bad);
    return e;
  };
  std::vector<char> bad(nc, 0);
  info.energy = assess(y, par, info.flipped_cells, info.degenerate_cells, &bad);
  if(!z_guarded.empty())
  {
    // the guards are a heuristic: where the geometry leaves no room for a unit of
    // separation they distort more than they save, so the better of the two roundings is
    // kept (fewer flipped cells, then fewer degenerate ones; the plain one on ties)
    std::vector<double> yy = solution_for(z_guarded);
    std::vector<std::array<Eigen::Vector3d, 4> > p2;
    std::vector<char> bad2(nc, 0);
    long fl, dg;
    const double e = assess(yy, p2, fl, dg, &bad2);
    if(fl < info.flipped_cells || (fl == info.flipped_cells && dg < info.degenerate_cells))
    {
      y.swap(yy);
      par.swap(p2);
      bad.swap(bad2);
      z = z_guarded;
      info.energy = e;
      info.flipped_cells = fl;
      info.degenerate_cells = dg;
      info.guarded_roundings = guard_moves;
    }
  }

  // ---- 8. stiffening (Bommes et al. 2009): raise the weight of flipped cells and their
  // neighbours and re-solve the continuous variables with the integers kept, at most
  // `stiffening_rounds` rounds per pass, stopping after two in a row without gain (measured:
  // later ones never did better).  The first pass is local: only the variables of the
  // cells within three facet rings of the flipped ones are re-solved, the others kept -- a
  // small system instead of a refactorisation of the whole one; a variable that many cells
  // share (a patch's translation) stays fixed, freeing it would bring in its whole patch.
  // The global pass (every continuous variable, one symbolic analysis for all its rounds)
  // runs only if cells are still flipped after it.
  if(options.round && repairs && info.flipped_cells > 0 && options.stiffening_rounds > 0)
  {
    const int rings = 3;
    const std::size_t shared_cap = 256;
    // the cells of every variable, up to shared_cap + 1 of them
    std::vector<std::vector<int> > var_cells(nfree);
    for(int c = 0; c < nc; ++c)
      for(int l = 0; l < 4; ++l)
        for(int d = 0; d < 3; ++d)
        {
          const int v = xvar(c, l, d);
          for(int k = xstart[v]; k < xstart[v + 1]; ++k)
          {
            std::vector<int>& cells = var_cells[xterms[k].var];
            if((cells.empty() || cells.back() != c) && cells.size() <= shared_cap) cells.push_back(c);
          }
        }
    std::vector<int> reduced(nfree), ring_of(nc), assembled;
    std::vector<char> in_assembly(nc, 0);
    Sparse_cholesky global_chol;
    for(int pass = 0; pass < 2 && info.flipped_cells > 0; ++pass)
    {
      const bool local = pass == 0;
      // each pass starts from the plain weights and the flipped cells of the best map
      std::fill(weights.begin(), weights.end(), 1.);
      long fl, dg;
      count_orientation(par, fl, dg, &bad);
      int rounds_without_gain = 0;
      for(int round = 0; round < options.stiffening_rounds && info.flipped_cells > 0; ++round)
      {
        ++(local ? info.local_stiffening_rounds : info.stiffening_rounds);
        for(int c = 0; c < nc; ++c)
          if(bad[c])
          {
            weights[c] *= 8;
            for(int i = 0; i < 4; ++i)
              if(m.neighbors[c][i] >= 0) weights[m.neighbors[c][i]] *= 2;
          }
        // the variables solved for (reduced index) and the values of the others
        std::vector<double> fixed = y;
        std::fill(reduced.begin(), reduced.end(), -1);
        int nred = 0;
        if(local)
        {
          // the region: breadth-first from the flipped cells through facets
          std::fill(ring_of.begin(), ring_of.end(), -1);
          std::vector<int> region;
          for(int c = 0; c < nc; ++c)
            if(bad[c]) { ring_of[c] = 0; region.push_back(c); }
          for(std::size_t k = 0; k < region.size(); ++k)
            if(ring_of[region[k]] < rings)
              for(int nb : m.neighbors[region[k]])
                if(nb >= 0 && ring_of[nb] < 0) { ring_of[nb] = ring_of[region[k]] + 1; region.push_back(nb); }
          for(int c : region)
            for(int l = 0; l < 4; ++l)
              for(int d = 0; d < 3; ++d)
              {
                const int v = xvar(c, l, d);
                for(int k = xstart[v]; k < xstart[v + 1]; ++k)
                {
                  const int x = xterms[k].var;
                  if(reduced[x] < 0 && !is_integer[free_vars[x]] && var_cells[x].size() <= shared_cap) reduced[x] = nred++;
                }
              }
          // every cell that has one of those variables is assembled
          assembled.clear();
          for(int x = 0; x < nfree; ++x)
            if(reduced[x] >= 0)
              for(int c : var_cells[x])
                if(!in_assembly[c]) { in_assembly[c] = 1; assembled.push_back(c); }
          for(int c : assembled) in_assembly[c] = 0;
          std::sort(assembled.begin(), assembled.end());
        }
        else
          for(int k = 0; k < nfree; ++k)
            if(!is_integer[free_vars[k]]) reduced[k] = nred++;
        if(nred == 0) break;
        for(int k = 0; k < nfree; ++k)
          if(reduced[k] >= 0) fixed[k] = std::numeric_limits<double>::quiet_NaN();
        Eigen::SparseMatrix<double> K2;
        Eigen::VectorXd r2;
        assemble(weights, fixed, reduced, nred, K2, r2, local ? &assembled : nullptr);
        Sparse_cholesky local_chol; // a new pattern every local round
        Sparse_cholesky& chol2 = local ? local_chol : global_chol;
        if(!chol2.factorize(K2)) break;
        const Eigen::VectorXd yc = chol2.solve(r2);
        std::vector<double> yy = y;
        for(int k = 0; k < nfree; ++k)
          if(reduced[k] >= 0) yy[k] = yc[reduced[k]];
        std::vector<std::array<Eigen::Vector3d, 4> > p2;
        const double e = assess(yy, p2, fl, dg, &bad);
        if(fl < info.flipped_cells)
        {
          y.swap(yy);
          par.swap(p2);
          info.energy = e;
          info.flipped_cells = fl;
          info.degenerate_cells = dg;
          rounds_without_gain = 0;
        }
        else if(++rounds_without_gain == 2)
          break;
      }
    }
  }
  info.seconds_stiffening = timer.time();
  timer.reset();
  // ---- 8b. greedy rounding fixes each integer for good; where cells are still flipped,
  // a neighbouring integer vector may not flip them: one step per variable, kept if it
  // lowers the count (each try is two solves with the factorisation already made)
  if(options.round && repairs && mi > 0 && info.flipped_cells > 0)
  {
    std::vector<double> best_y = y;
    long best = info.flipped_cells;
    for(int pass = 0; pass < options.integer_search_passes && best > 0; ++pass)
    {
      bool improved = false;
      for(int u = 0; u < mi && best > 0; ++u)
        for(const double d : {1., -1.})
        {
          std::vector<double> zt = z;
          zt[u] += d;
          std::vector<double> yy = solution_for(zt);
          std::vector<std::array<Eigen::Vector3d, 4> > p2;
          long fl, dg;
          assess(yy, p2, fl, dg, nullptr);
          if(fl < best)
          {
            best = fl;
            best_y = yy;
            z = zt;
            improved = true;
            ++info.integer_search_moves;
            break;
          }
        }
      if(!improved) break;
    }
    if(best < info.flipped_cells)
    {
      y = best_y;
      info.energy = evaluate(y, par);
      count_orientation(par, info.flipped_cells, info.degenerate_cells, nullptr);
    }
  }
  info.seconds_integer_search = timer.time();
  timer.reset();

  // ---- 8c. untangling: the quadratic energy does not resist inversion; with the integers
  // kept, the continuous variables minimise a barrier energy that does (map_untangling.h).
  // Cells with a coordinate fixed on all four corners cannot change volume and are left out.
  if(options.round && repairs && info.flipped_cells > 0 && options.untangling_iterations > 0)
  {
    std::vector<int> cont(nfree, -1), cont_vars;
    for(int k = 0; k < nfree; ++k)
      if(!is_integer[free_vars[k]])
      {
        cont[k] = int(cont_vars.size());
        cont_vars.push_back(k);
      }
    Untangling_problem up;
    up.variables = int(cont_vars.size());
    up.start.reserve(std::size_t(12) * nc + 1);
    up.constant.reserve(std::size_t(12) * nc);
    up.G.resize(nc);
    up.weight.resize(nc);
    up.active.assign(nc, 1);
    std::vector<Term> ex;
    double ec;
    for(int c = 0; c < nc; ++c)
    {
      std::array<bool, 3> fixed_axis = {{true, true, true}};
      std::array<double, 3> value = {{0, 0, 0}};
      for(int l = 0; l < 4; ++l)
        for(int d = 0; d < 3; ++d)
        {
          corner_expression(c, l, d, ex, ec);
          up.start.push_back(int(up.var.size()));
          for(const Term& t : ex)
          {
            if(cont[t.var] < 0) ec += t.c * y[t.var];
            else
            {
              up.var.push_back(cont[t.var]);
              up.coef.push_back(t.c);
            }
          }
          up.constant.push_back(ec);
          if(int(up.var.size()) > up.start.back() || (l > 0 && ec != value[d])) fixed_axis[d] = false;
          value[d] = ec;
        }
      if(fixed_axis[0] || fixed_axis[1] || fixed_axis[2]) up.active[c] = 0;
      up.G[c] = grads[c] * targets[c].inverse();
      up.weight[c] = vols[c] / total_volume;
    }
    up.start.push_back(int(up.var.size()));
    std::vector<double> yc(cont_vars.size());
    for(std::size_t k = 0; k < cont_vars.size(); ++k) yc[k] = y[cont_vars[k]];
    // the budget shrinks on large meshes: at most ~3e7 cell evaluations (about 10 s here),
    // so a map that cannot be untangled does not cost minutes
    const long active = std::max(1L, long(std::count(up.active.begin(), up.active.end(), char(1))));
    const int budget = int(std::min<long>(options.untangling_iterations, std::max(1L, 30000000L / active)));
    const Untangling_info ui = untangle_map(up, yc, budget);
    info.untangling_iterations = ui.lbfgs_iterations;
    std::vector<double> yy = y;
    for(std::size_t k = 0; k < cont_vars.size(); ++k) yy[cont_vars[k]] = yc[k];
    std::vector<std::array<Eigen::Vector3d, 4> > p2;
    long fl, dg;
    const double e = assess(yy, p2, fl, dg, nullptr);
    if(fl < info.flipped_cells)
    {
      info.untangled_cells = info.flipped_cells - fl;
      y.swap(yy);
      par.swap(p2);
      info.energy = e;
      info.flipped_cells = fl;
      info.degenerate_cells = dg;
    }
  }
  info.seconds_untangling = timer.time();

  // ---- 9. the map: corner parameters, transitions and translations read off them
  map.parameters = par;
  for(int c = 0; c < nc; ++c)
  {
    Eigen::Matrix<double, 3, 4> X;
    for(int l = 0; l < 4; ++l) X.col(l) = par[c][l];
    info.parameter_volume += std::abs((X * grads[c]).determinant()) * std::abs(vols[c]);
    for(int i = 0; i < 4; ++i)
    {
      const int n = m.neighbors[c][i];
      if(n < 0) continue;
      const int l = Tetrahedral_mesh::facet_local_vertices(i)[0];
      const Eigen::Vector3d g =
        par[n][m.local_index(n, m.cells[c][l])] - transpose_apply(map.transitions[c][i], par[c][l]);
      for(int d = 0; d < 3; ++d) map.translations[c][i][d] = int(std::lround(g[d]));
    }
  }
  info.seconds = total.time();
  if(info_out) *info_out = info;
  return map;
}

namespace internal {
// mean-ratio-like shape of a tet: 6 sqrt(2) V / l_rms^3 (1 for the regular tet)
inline double tet_shape(const Point_3& a, const Point_3& b, const Point_3& c, const Point_3& d)
{
  const double v = CGAL::volume(a, b, c, d);
  const double l2 = (CGAL::squared_distance(a, b) + CGAL::squared_distance(a, c) + CGAL::squared_distance(a, d) +
                     CGAL::squared_distance(b, c) + CGAL::squared_distance(b, d) + CGAL::squared_distance(c, d)) / 6.;
  return 6. * std::sqrt(2.) * v / (l2 * std::sqrt(l2));
}
} // namespace internal

CGAL_HM_INLINE std::size_t separate_singular_lines(Tetrahedral_mesh& m, Singularity_graph& graph)
{
  std::vector<char> on_line(m.number_of_vertices(), 0);
  std::vector<std::array<int, 2> > singular;
  for(const Singular_edge& e : graph.edges)
  {
    singular.push_back({{(std::min)(e.vertices[0], e.vertices[1]), (std::max)(e.vertices[0], e.vertices[1])}});
    if(!e.surface) on_line[e.vertices[0]] = on_line[e.vertices[1]] = 1;
  }
  std::sort(singular.begin(), singular.end());
  // the edges to split, as sorted vertex pairs: they stay edges while the others are split
  // (a split only adds edges to its midpoint, which is on no line)
  std::vector<std::array<int, 2> > todo;
  for(const auto& t : m.cells)
    for(int i = 0; i < 4; ++i)
      for(int j = i + 1; j < 4; ++j)
        if(on_line[t[i]] && on_line[t[j]])
        {
          const std::array<int, 2> e{{(std::min)(t[i], t[j]), (std::max)(t[i], t[j])}};
          if(!std::binary_search(singular.begin(), singular.end(), e)) todo.push_back(e);
        }
  std::sort(todo.begin(), todo.end());
  todo.erase(std::unique(todo.begin(), todo.end()), todo.end());
  if(todo.empty()) return 0;
  Vertex_cell_index index(m);
  std::size_t splits = 0;
  for(const auto& e : todo)
    if(split_edge(m, e[0], e[1], &index) >= 0) ++splits;
  if(splits > 0) graph = compute_singularity_graph(m);
  return splits;
}

CGAL_HM_INLINE std::size_t straighten_singular_lines(Tetrahedral_mesh& m, const Singularity_graph& graph, int iterations)
{
  using namespace internal;
  const std::size_t nv = m.number_of_vertices();
  std::vector<std::array<int, 2> > chain(nv, {{-1, -1}});
  std::vector<int> degree(nv, 0);
  for(const Singular_edge& e : graph.edges)
  {
    if(e.surface) continue;
    for(int k = 0; k < 2; ++k)
    {
      const int v = e.vertices[k];
      if(degree[v] < 2) chain[v][degree[v]] = e.vertices[1 - k];
      ++degree[v];
    }
  }
  const std::vector<char> on_boundary = boundary_vertex_flags(m);
  std::vector<int> movable;
  for(std::size_t v = 0; v < nv; ++v)
    if(degree[v] == 2 && !on_boundary[v]) movable.push_back(int(v));
  if(movable.empty()) return 0;
  std::vector<int> slot(nv, -1);
  for(std::size_t k = 0; k < movable.size(); ++k) slot[movable[k]] = int(k);
  std::vector<std::vector<int> > ring(movable.size());
  for(std::size_t c = 0; c < m.number_of_cells(); ++c)
    for(int v : m.cells[c])
      if(slot[v] >= 0) ring[slot[v]].push_back(int(c));
  auto min_shape = [&](const std::vector<int>& cells) {
    double q = std::numeric_limits<double>::infinity();
    for(int c : cells)
    {
      const auto& t = m.cells[c];
      if(CGAL::orientation(m.points[t[0]], m.points[t[1]], m.points[t[2]], m.points[t[3]]) != CGAL::POSITIVE)
        return -1.;
      q = std::min(q, tet_shape(m.points[t[0]], m.points[t[1]], m.points[t[2]], m.points[t[3]]));
    }
    return q;
  };
  std::size_t moves = 0;
  for(int it = 0; it < iterations; ++it)
  {
    std::size_t moved = 0;
    for(std::size_t k = 0; k < movable.size(); ++k)
    {
      const int v = movable[k];
      const Point_3 old = m.points[v];
      const Point_3 target = CGAL::midpoint(m.points[chain[v][0]], m.points[chain[v][1]]);
      if(CGAL::squared_distance(old, target) < 1e-4 * CGAL::squared_distance(m.points[chain[v][0]], m.points[chain[v][1]]))
        continue;
      const double q0 = min_shape(ring[k]);
      // try the full step, then half of it
      for(double t : {1.0, 0.5, 0.25})
      {
        m.points[v] = old + t * (target - old);
        const double q1 = min_shape(ring[k]);
        if(q1 > 0 && q1 >= std::min(q0, 0.2)) { ++moved; break; }
        m.points[v] = old;
      }
    }
    moves += moved;
    if(moved == 0) break;
  }
  return moves;
}

CGAL_HM_INLINE Map_check check_integer_grid_map(const Tetrahedral_mesh& m, const Singularity_graph& graph,
                                                const Integer_grid_map& map)
{
  using namespace internal;
  Map_check r;
  const int nc = int(m.number_of_cells());
  CGAL_precondition(map.parameters.size() == std::size_t(nc));
  for(int c = 0; c < nc; ++c)
  {
    const CGAL::Orientation o = parameter_orientation(map.parameters[c]);
    if(o == CGAL::NEGATIVE) ++r.flipped_cells;
    if(o == CGAL::ZERO) ++r.degenerate_cells;
    for(int i = 0; i < 4; ++i)
    {
      const int n = m.neighbors[c][i];
      if(n < 0)
      {
        const int a = map.boundary_axes[c][i];
        const std::array<int, 3>& l = Tetrahedral_mesh::facet_local_vertices(i);
        const double x0 = map.parameters[c][l[0]][a];
        for(int k = 0; k < 3; ++k)
        {
          const double x = map.parameters[c][l[k]][a];
          if(x != x0 || !is_integral(x)) ++r.boundary_violations;
        }
        continue;
      }
      const auto& g = map.translations[c][i];
      for(int l : Tetrahedral_mesh::facet_local_vertices(i))
      {
        const Eigen::Vector3d xt = transpose_apply(map.transitions[c][i], map.parameters[c][l]);
        const Eigen::Vector3d& xn = map.parameters[n][m.local_index(n, m.cells[c][l])];
        for(int d = 0; d < 3; ++d)
          if(xn[d] != xt[d] + double(g[d])) { ++r.transition_violations; break; }
      }
    }
  }
  for(const Singular_edge& e : graph.edges)
  {
    if(e.surface) continue;
    if(e.type_class != OG::AXIS_QUARTER_TURN && e.type_class != OG::AXIS_HALF_TURN)
    {
      r.singular_violations += 2;
      continue;
    }
    const int k = aligned_axis(map.alignment[e.cell], OG::axis(e.type));
    for(int v : e.vertices)
    {
      const Eigen::Vector3d& x = map.parameters[e.cell][m.local_index(e.cell, v)];
      for(int d = 0; d < 3; ++d)
        if(d != k && !is_integral(x[d])) { ++r.singular_violations; break; }
    }
  }
  return r;
}

namespace IO {
CGAL_HM_INLINE void write_integer_grid_map(const std::string& filename, const Tetrahedral_mesh& m,
                                           const Integer_grid_map& map)
{
  const std::size_t nc = m.number_of_cells();
  std::ostringstream s;
  s.precision(17);
  s << "# vtk DataFile Version 4.2\nHexahedral_meshing integer-grid map (exploded, uvw per corner)\nASCII\n"
       "DATASET UNSTRUCTURED_GRID\nPOINTS "
    << 4 * nc << " double\n";
  for(std::size_t c = 0; c < nc; ++c)
    for(int l = 0; l < 4; ++l)
    {
      const Point_3& p = m.points[m.cells[c][l]];
      s << p.x() << ' ' << p.y() << ' ' << p.z() << '\n';
    }
  s << "CELLS " << nc << ' ' << 5 * nc << '\n';
  for(std::size_t c = 0; c < nc; ++c)
    s << "4 " << 4 * c << ' ' << 4 * c + 1 << ' ' << 4 * c + 2 << ' ' << 4 * c + 3 << '\n';
  s << "CELL_TYPES " << nc << '\n';
  for(std::size_t c = 0; c < nc; ++c) s << "10\n";
  s << "CELL_DATA " << nc << "\nSCALARS orientation int 1\nLOOKUP_TABLE default\n";
  for(std::size_t c = 0; c < nc; ++c) s << int(internal::parameter_orientation(map.parameters[c])) << '\n';
  s << "SCALARS cut_facets int 1\nLOOKUP_TABLE default\n";
  for(std::size_t c = 0; c < nc; ++c)
    s << int(map.cut[c][0]) + int(map.cut[c][1]) + int(map.cut[c][2]) + int(map.cut[c][3]) << '\n';
  s << "POINT_DATA " << 4 * nc << "\nVECTORS uvw double\n";
  for(std::size_t c = 0; c < nc; ++c)
    for(int l = 0; l < 4; ++l)
      s << map.parameters[c][l][0] << ' ' << map.parameters[c][l][1] << ' ' << map.parameters[c][l][2] << '\n';
  std::ofstream out(filename, std::ios::binary);
  if(!out) throw Error(FILE_NOT_FOUND, "cannot write " + filename);
  out << s.str();
  if(!out) throw Error(FILE_NOT_FOUND, "error while writing " + filename);
}
} // namespace IO

} // namespace Hexahedral_meshing
} // namespace CGAL

#endif // CGAL_HEXAHEDRAL_MESHING_INTERNAL_INTEGER_GRID_MAP_IMPL_H

// Copyright (c) 2026 The Hexahedral_meshing developers.
// This file is part of the Hexahedral_meshing package for CGAL.
// SPDX-License-Identifier: GPL-3.0-or-later OR LicenseRef-Commercial
//
// The integer-grid map's variables and hard constraints: transitions across the cut,
// boundary planes and singular lines, eliminated by substitution, and what the
// elimination tells before any solve (the cells it makes flat).
#ifndef CGAL_HEXAHEDRAL_MESHING_INTERNAL_MAP_CONSTRAINTS_H
#define CGAL_HEXAHEDRAL_MESHING_INTERNAL_MAP_CONSTRAINTS_H

#include <CGAL/Hexahedral_meshing/internal/map_cut.h>
#include <CGAL/Hexahedral_meshing/Error_code.h>

#include <algorithm>
#include <cmath>
#include <numeric>
#include <set>
#include <string>
#include <vector>

namespace CGAL {
namespace Hexahedral_meshing {
namespace internal {

// Linear constraints eliminated by substitution: every constraint row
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
    bool only_integers = true;
    for(const Term& t : acc) only_integers = only_integers && integer_[t.var];
    if(only_integers) make_integral(acc, c0);
    const int best = pivot(acc, c0, only_integers);
    substitute(acc, c0, best);
  }

  bool eliminated(int v) const { return eliminated_[v] != 0; }
  const Expression& expression(int v) const { return expr_[v]; }

private:
  // an integer row may carry fractions (around a singular edge a transverse coordinate
  // is half a sum of translations): scaled to integral coefficients first, and divided by
  // the gcd of the coefficients (2a - 2b = 0 is a = b)
  static void make_integral(std::vector<Term>& acc, double& c0)
  {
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
  }

  // a continuous variable with the fewest occurrences, else an integer one with a unit
  // coefficient in an integral row; else (counted in `relaxed`) the integer variable with
  // the largest coefficient, whose integrality is then no longer enforced
  int pivot(const std::vector<Term>& acc, double c0, bool only_integers)
  {
    int best = -1;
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
      ++relaxed;
      best = 0;
      for(std::size_t k = 1; k < acc.size(); ++k)
        if(std::abs(acc[k].c) > std::abs(acc[best].c)) best = int(k);
    }
    return best;
  }

  // the pivot becomes dependent: substituted wherever it occurs
  void substitute(const std::vector<Term>& acc, double c0, int best)
  {
    const int p = acc[best].var;
    const double a = acc[best].c;
    Expression e;
    for(std::size_t k = 0; k < acc.size(); ++k)
      if(int(k) != best) e.terms.push_back({acc[k].var, -acc[k].c / a});
    e.constant = -c0 / a;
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

// The map's unknowns after the elimination.  Every corner coordinate (cell c, corner l,
// axis d) is the coordinate of its vertex copy, `x = constant + sum_k coefficient_k y_k`
// in the reduced (free) variables y, some of which are integers.
struct Map_variables
{
  const std::vector<int>* copy_of = nullptr; // `Map_cut::copy_of`
  int copies = 0;
  int free = 0;                 // reduced variables
  std::vector<char> integer;    // per reduced variable
  std::vector<int> integers;    // the reduced indices of the integer ones, in order
  // the copy coordinates 3 copy + d, flattened: terms[start[v] .. start[v+1]) + constant[v]
  std::vector<int> start;
  std::vector<Term> terms;
  std::vector<double> constant;

  int coordinate(int c, int l, int d) const { return 3 * (*copy_of)[std::size_t(c) * 4 + l] + d; }
  void expression(int c, int l, int d, std::vector<Term>& t, double& c0) const
  {
    const int v = coordinate(c, l, d);
    t.assign(terms.begin() + start[v], terms.begin() + start[v + 1]);
    c0 = constant[v];
  }
  // whether two copy coordinates have the same expression (exactly)
  bool same(int v, int w) const
  {
    if(v == w) return true;
    if(constant[v] != constant[w] || start[v + 1] - start[v] != start[w + 1] - start[w]) return false;
    for(int k = 0; k < start[v + 1] - start[v]; ++k)
    {
      const Term &s1 = terms[start[v] + k], &s2 = terms[start[w] + k];
      if(s1.var != s2.var || s1.c != s2.c) return false;
    }
    return true;
  }
  // x of every copy coordinate from the reduced values y
  void evaluate(const std::vector<double>& y, std::vector<double>& x) const
  {
    x.resize(std::size_t(3) * copies);
    for(int v = 0; v < 3 * copies; ++v)
    {
      double s = constant[v];
      for(int k = start[v]; k < start[v + 1]; ++k) s += terms[k].c * y[terms[k].var];
      x[v] = s;
    }
  }
};

// The rows of the map's constraints, added to `elim`.  Layout of the variables: 3 per
// copy | 3 per cut facet (g) | 1 per boundary facet | 2 per interior singular edge | 1 per
// two-hex crease edge; all but the copies are integers
struct Map_layout
{
  std::vector<int> cut_index;                 // per interior facet of the cut: its g block
  std::vector<std::array<int, 2> > bfacets;   // boundary facets (cell, local facet)
  std::vector<const Singular_edge*> sedges;   // interior singular edges
  // two-hex crease edges: (cell, local vertex, local vertex, aligned axis across the crease)
  std::vector<std::array<int, 4> > creases;
  long free_creases = 0;                      // crease edges no frame axis follows
  int base_g = 0, base_b = 0, base_s = 0, base_k = 0, variables = 0;
};

// the edges of the flat creases crossed by two hexes, each in a cell with a boundary facet
// on it: there the facet's plane gives the normal coordinate, the frame axis nearest to the
// edge its tangent, and the third coordinate is the one across the crease in the plane
inline void find_crease_lines(const Tetrahedral_mesh& m, const Integer_grid_map& map, Map_layout& L)
{
  if(m.two_hex_feature_edges.empty() || m.frames.size() != m.number_of_cells()) return;
  std::set<std::array<int, 2> > done;
  const double cos30 = std::cos(CGAL_PI / 6);
  for(const auto& bf : L.bfacets)
  {
    const int c = bf[0], i = bf[1];
    const std::array<int, 3>& f = Tetrahedral_mesh::facet_local_vertices(i);
    for(int k = 0; k < 3; ++k)
    {
      const int la = f[k], lb = f[(k + 1) % 3], a = m.cells[c][la], b = m.cells[c][lb];
      const std::array<int, 2> e = {{(std::min)(a, b), (std::max)(a, b)}};
      if(!m.is_two_hex_feature_edge(a, b) || !done.insert(e).second) continue;
      const Point_3 &pa = m.points[a], &pb = m.points[b];
      Eigen::Vector3d t(pb.x() - pa.x(), pb.y() - pa.y(), pb.z() - pa.z());
      if(!(t.norm() > 0)) { ++L.free_creases; continue; }
      t.normalize();
      int j = 0;
      for(int d = 1; d < 3; ++d)
        if(std::abs(m.frames[c].col(d).dot(t)) > std::abs(m.frames[c].col(j).dot(t))) j = d;
      const int tangent = aligned_axis(map.alignment[c], j), normal = map.boundary_axes[c][i];
      if(tangent == normal || std::abs(m.frames[c].col(j).dot(t)) < cos30 * m.frames[c].col(j).norm())
      {
        ++L.free_creases;
        continue;
      }
      L.creases.push_back({{c, la, lb, 3 - tangent - normal}});
    }
  }
}

inline Map_layout map_layout(const Tetrahedral_mesh& m, const Singularity_graph& graph, const Integer_grid_map& map,
                             const Map_cut& cut, const Map_options& options)
{
  const int nc = int(m.number_of_cells());
  Map_layout L;
  L.cut_index.assign(cut.facets.size(), -1);
  int ncut = 0;
  for(std::size_t f = 0; f < cut.facets.size(); ++f)
    if(cut.cut[f]) L.cut_index[f] = ncut++;
  for(int c = 0; c < nc; ++c)
    for(int i = 0; i < 4; ++i)
      if(m.neighbors[c][i] < 0) L.bfacets.push_back({{c, i}});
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
    L.sedges.push_back(&e);
  }
  L.base_g = 3 * cut.copies;
  L.base_b = L.base_g + 3 * ncut;
  L.base_s = L.base_b + int(L.bfacets.size());
  if(options.two_hex_crease_lines && options.boundary_constraints) find_crease_lines(m, map, L);
  L.base_k = L.base_s + 2 * int(L.sedges.size());
  L.variables = L.base_k + int(L.creases.size());
  return L;
}

// the map is defined up to a translation.  An integer translation is a symmetry of the
// constraints, so one boundary-facet integer per axis and connected component is set to
// 0; pinning a vertex instead would put it on the grid and distort the map.  The facets
// are in one chart (the aligned frames), so their axes name the same coordinates.
inline void fix_translation(const Integer_grid_map& map, const Map_cut& cut, const Map_layout& L,
                            const Map_options& options, Eliminator& elim)
{
  const int nc = int(map.alignment.size());
  auto xvar = [&](int c, int l, int d) { return 3 * cut.copy_of[std::size_t(c) * 4 + l] + d; };
  std::vector<int> component(nc, -1);
  for(std::size_t k = 0, s = 0; k < cut.order.size(); ++k)
  {
    if(s + 1 < cut.seeds.size() && cut.order[k] == cut.seeds[s + 1]) ++s;
    component[cut.order[k]] = int(s);
  }
  std::vector<std::array<int, 3> > pinned(cut.seeds.size(), {{-1, -1, -1}});
  for(std::size_t b = 0; b < L.bfacets.size(); ++b)
  {
    int& p = pinned[component[L.bfacets[b][0]]][map.boundary_axes[L.bfacets[b][0]][L.bfacets[b][1]]];
    if(p < 0) p = int(b);
  }
  for(std::size_t s = 0; s < cut.seeds.size(); ++s)
    for(int d = 0; d < 3; ++d)
    {
      if(pinned[s][d] >= 0 && options.boundary_constraints) elim.add_row({{L.base_b + pinned[s][d], 1.}}, 0.);
      else elim.add_row({{xvar(cut.seeds[s], 0, d), 1.}}, 0.); // no boundary along d: pin a corner
    }
}

// the transitions across the cut (x_n = R^T x_c + g), the boundary planes (the constrained
// coordinate of a boundary facet is one integer) and the singular lines (the two
// coordinates transverse to an interior singular edge's axis are integers)
inline void add_map_constraints(const Tetrahedral_mesh& m, const Integer_grid_map& map, const Map_cut& cut,
                                const Map_layout& L, const Map_options& options, Eliminator& elim)
{
  const int nc = int(m.number_of_cells());
  auto xvar = [&](int c, int l, int d) { return 3 * cut.copy_of[std::size_t(c) * 4 + l] + d; };
  // transitions, in breadth-first order of the cells so that substitution chains stay short
  std::vector<int> rank(nc);
  for(int k = 0; k < nc; ++k) rank[cut.order[k]] = k;
  const std::vector<std::array<int, 2> >& facets = cut.facets;
  std::vector<int> cut_order;
  for(int f = 0; f < int(facets.size()); ++f)
    if(cut.cut[f]) cut_order.push_back(f);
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
        row.push_back({L.base_g + 3 * L.cut_index[f] + d, -1.});
        elim.add_row(row, 0.);
      }
    }
  }
  for(std::size_t b = 0; b < L.bfacets.size() && options.boundary_constraints; ++b)
  {
    const int c = L.bfacets[b][0], i = L.bfacets[b][1];
    const int r = map.boundary_axes[c][i];
    for(int l : Tetrahedral_mesh::facet_local_vertices(i))
      elim.add_row({{xvar(c, l, r), 1.}, {L.base_b + int(b), -1.}}, 0.);
  }
  for(std::size_t s = 0; s < L.sedges.size(); ++s)
  {
    const Singular_edge& e = *L.sedges[s];
    const int k = aligned_axis(map.alignment[e.cell], OG::axis(e.type));
    int j = 0;
    for(int d = 0; d < 3; ++d)
    {
      if(d == k) continue;
      for(int v : e.vertices)
        elim.add_row({{xvar(e.cell, m.local_index(e.cell, v), d), 1.}, {L.base_s + 2 * int(s) + j, -1.}}, 0.);
      ++j;
    }
  }
  // two-hex creases: the coordinate across the crease is one integer at both ends
  for(std::size_t k = 0; k < L.creases.size(); ++k)
  {
    const std::array<int, 4>& e = L.creases[k];
    for(int l : {e[1], e[2]}) elim.add_row({{xvar(e[0], l, e[3]), 1.}, {L.base_k + int(k), -1.}}, 0.);
  }
}

// the reduced variables: the free variables that matter -- those of copies (always in the
// energy) and those that occur in an eliminated copy coordinate -- and every copy
// coordinate flattened in them once (the map is evaluated for every candidate)
inline Map_variables reduce_variables(const Eliminator& elim, const std::vector<char>& is_integer, const Map_cut& cut,
                                      int nvars)
{
  const int ncopies = cut.copies;
  Map_variables X;
  X.copy_of = &cut.copy_of;
  X.copies = ncopies;
  std::vector<int> free_index(nvars, -1);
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
      free_index[v] = X.free++;
      X.integer.push_back(is_integer[v]);
    }
  for(int k = 0; k < X.free; ++k)
    if(X.integer[k]) X.integers.push_back(k);
  X.start.assign(std::size_t(3) * ncopies + 1, 0);
  X.constant.assign(std::size_t(3) * ncopies, 0.);
  for(int v = 0; v < 3 * ncopies; ++v)
  {
    if(!elim.eliminated(v))
      X.terms.push_back({free_index[v], 1.});
    else
    {
      for(const Term& t : elim.expression(v).terms) X.terms.push_back({free_index[t.var], t.c});
      X.constant[v] = elim.expression(v).constant;
    }
    X.start[v + 1] = int(X.terms.size());
  }
  return X;
}

// variables, constraints and their elimination; the figures go to `info`
inline Map_variables eliminate_map_constraints(const Tetrahedral_mesh& m, const Singularity_graph& graph,
                                               const Integer_grid_map& map, const Map_cut& cut,
                                               const Map_options& options, Map_info& info)
{
  const Map_layout L = map_layout(m, graph, map, cut, options);
  info.crease_line_edges = long(L.creases.size());
  info.crease_line_edges_free = L.free_creases;
  std::vector<char> is_integer(L.variables, 0);
  std::fill(is_integer.begin() + L.base_g, is_integer.end(), 1);
  info.variables = L.variables;
  Eliminator elim(L.variables, is_integer);
  fix_translation(map, cut, L, options, elim);
  add_map_constraints(m, map, cut, L, options, elim);
  info.constraints = elim.rows;
  info.redundant_constraints = elim.redundant;
  info.relaxed_integer_constraints = elim.relaxed;
  Map_variables X = reduce_variables(elim, is_integer, cut, L.variables);
  info.free_variables = X.free;
  info.integer_variables = long(X.integers.size());
  return X;
}

// cells that the constraints alone make flat: one coordinate with the same expression on
// all four corners (a singular line pinned to a boundary plane, for instance); no rounding,
// stiffening or untangling can give them volume.  Also names the interior lines through
// them that reach the surface at an improper end: a line is straight in parameter space,
// its two transverse coordinates the same along it, and an end on a boundary vertex whose
// facets carry an axis transverse to it (a crease vertex, or a smooth vertex without angle
// defect, where the line is tangent) gives one of them the boundary's integer: the whole
// line lies in that boundary plane, and the cells between it and the surface are flat
// `pinned` receives the flag of every cell
inline void find_pinned_cells(const Tetrahedral_mesh& m, const Singularity_graph& graph, const Map_variables& X,
                              Map_info& info, std::vector<char>& pinned_cell)
{
  const int nc = int(m.number_of_cells());
  pinned_cell.assign(nc, 0);
  std::vector<char> in_pinned(m.number_of_vertices(), 0);
  for(int c = 0; c < nc; ++c)
  {
    bool pinned = false;
    for(int d = 0; d < 3 && !pinned; ++d)
    {
      const int v0 = X.coordinate(c, 0, d);
      pinned = X.same(v0, X.coordinate(c, 1, d)) && X.same(v0, X.coordinate(c, 2, d)) &&
               X.same(v0, X.coordinate(c, 3, d));
    }
    info.pinned_cells += pinned;
    pinned_cell[c] = pinned;
    if(pinned)
      for(int v : m.cells[c]) in_pinned[v] = 1;
  }
  if(info.pinned_cells == 0) return;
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

// the exact form of a copy coordinate's expression, for comparisons
inline std::vector<double> expression_key(const Map_variables& X, int v)
{
  std::vector<double> key(1, X.constant[v]);
  for(int k = X.start[v]; k < X.start[v + 1]; ++k)
  {
    key.push_back(double(X.terms[k].var));
    key.push_back(X.terms[k].c);
  }
  return key;
}

// the interior singular lines with a transverse coordinate whose expression is exactly
// that of a boundary plane's constrained coordinate: whatever the solve and the rounding,
// such a line lies in that boundary plane (an end where its axis is tangent to the surface,
// or a chain of constraints to one, ties it there).  Their number and, per line, the
// vertex where the tie was found go to `info`
inline void find_tied_lines(const Tetrahedral_mesh& m, const Singularity_graph& graph, const Integer_grid_map& map,
                            const Map_variables& X, Map_info& info)
{
  std::set<std::vector<double> > planes;
  for(std::size_t c = 0; c < m.number_of_cells(); ++c)
    for(int i = 0; i < 4; ++i)
      if(m.neighbors[c][i] < 0)
      {
        const int l = Tetrahedral_mesh::facet_local_vertices(i)[0];
        planes.insert(expression_key(X, X.coordinate(int(c), l, map.boundary_axes[c][i])));
      }
  for(const Singular_polyline& pl : graph.polylines)
  {
    if(pl.surface) continue;
    int tie = -1;
    for(std::size_t j = 0; j < pl.edges.size() && tie < 0; ++j)
    {
      const Singular_edge& e = graph.edges[pl.edges[j]];
      if(e.surface) continue;
      const int k = aligned_axis(map.alignment[e.cell], OG::axis(e.type));
      for(int d = 0; d < 3 && tie < 0; ++d)
        for(int v : e.vertices)
          if(d != k && planes.count(expression_key(X, X.coordinate(e.cell, m.local_index(e.cell, v), d))))
          {
            tie = v;
            break;
          }
    }
    if(tie < 0) continue;
    ++info.tied_lines;
    info.tied_line_vertices.push_back(tie);
  }
}

} // namespace internal
} // namespace Hexahedral_meshing
} // namespace CGAL

#endif // CGAL_HEXAHEDRAL_MESHING_INTERNAL_MAP_CONSTRAINTS_H

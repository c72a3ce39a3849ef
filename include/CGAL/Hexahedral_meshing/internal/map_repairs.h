// Copyright (c) 2026 The Hexahedral_meshing developers.
// This file is part of the Hexahedral_meshing package for CGAL.
// SPDX-License-Identifier: GPL-3.0-or-later OR LicenseRef-Commercial
//
// What the integer-grid map tries when its rounded map has flipped cells: stiffening
// (Bommes et al. 2009), a search over neighbouring integer vectors, and untangling with a
// foldover-free energy.  Each keeps its result only if it flips fewer cells.
#ifndef CGAL_HEXAHEDRAL_MESHING_INTERNAL_MAP_REPAIRS_H
#define CGAL_HEXAHEDRAL_MESHING_INTERNAL_MAP_REPAIRS_H

#include <CGAL/Hexahedral_meshing/internal/map_rounding.h>
#include <CGAL/Hexahedral_meshing/internal/map_untangling.h>

#include <algorithm>
#include <limits>
#include <vector>

namespace CGAL {
namespace Hexahedral_meshing {
namespace internal {

// the cells of every reduced variable, up to cap + 1 of them
inline std::vector<std::vector<int> > cells_of_variables(const Map_variables& X, int cells, std::size_t cap)
{
  std::vector<std::vector<int> > var_cells(X.free);
  for(int c = 0; c < cells; ++c)
    for(int l = 0; l < 4; ++l)
      for(int d = 0; d < 3; ++d)
      {
        const int v = X.coordinate(c, l, d);
        for(int k = X.start[v]; k < X.start[v + 1]; ++k)
        {
          std::vector<int>& cs = var_cells[X.terms[k].var];
          if((cs.empty() || cs.back() != c) && cs.size() <= cap) cs.push_back(c);
        }
      }
  return var_cells;
}

// the `movable` variables of the cells within `rings` facet rings of the flipped ones
// (`reduced`, numbered from 0; a variable that more than `cap` cells share -- a patch's
// translation -- stays fixed, freeing it would bring in its whole patch) and every cell that
// has one of them (`assembled`, sorted); returns their number
inline int local_region(const Tetrahedral_mesh& m, const Map_variables& X,
                        const std::vector<std::vector<int> >& var_cells, const std::vector<char>& bad, int rings,
                        std::size_t cap, const std::vector<char>& movable, std::vector<int>& reduced,
                        std::vector<int>& assembled)
{
  const int nc = int(m.number_of_cells());
  std::vector<int> ring_of(nc, -1), region;
  for(int c = 0; c < nc; ++c)
    if(bad[c]) { ring_of[c] = 0; region.push_back(c); }
  for(std::size_t k = 0; k < region.size(); ++k)
    if(ring_of[region[k]] < rings)
      for(int nb : m.neighbors[region[k]])
        if(nb >= 0 && ring_of[nb] < 0) { ring_of[nb] = ring_of[region[k]] + 1; region.push_back(nb); }
  int nred = 0;
  for(int c : region)
    for(int l = 0; l < 4; ++l)
      for(int d = 0; d < 3; ++d)
      {
        const int v = X.coordinate(c, l, d);
        for(int k = X.start[v]; k < X.start[v + 1]; ++k)
        {
          const int x = X.terms[k].var;
          if(reduced[x] < 0 && movable[x] && var_cells[x].size() <= cap) reduced[x] = nred++;
        }
      }
  std::vector<char> in_assembly(nc, 0);
  assembled.clear();
  for(int x = 0; x < X.free; ++x)
    if(reduced[x] >= 0)
      for(int c : var_cells[x])
        if(!in_assembly[c]) { in_assembly[c] = 1; assembled.push_back(c); }
  std::sort(assembled.begin(), assembled.end());
  return nred;
}

// stiffening: raise the weight of flipped cells and their neighbours and re-solve the
// continuous variables with the integers kept, at most `rounds` rounds per pass, stopping
// after two in a row without gain (measured: later ones never did better).  The first pass
// is local: only the variables of the cells within three facet rings of the flipped ones
// are re-solved, the others kept -- a small system instead of a refactorisation of the
// whole one.  The global pass (every continuous variable, one symbolic analysis for all its
// rounds) runs only if cells are still flipped after it.
inline void stiffen_map(const Tetrahedral_mesh& m, const Map_energy& E, int rounds, Map_candidate& best,
                        Map_info& info)
{
  const Map_variables& X = *E.X;
  const int nc = E.cells(), nfree = X.free;
  const int rings = 3;
  const std::size_t shared_cap = 256;
  const std::vector<std::vector<int> > var_cells = cells_of_variables(X, nc, shared_cap);
  std::vector<int> reduced(nfree), assembled;
  std::vector<char> continuous(nfree, 0);
  for(int k = 0; k < nfree; ++k) continuous[k] = !X.integer[k];
  std::vector<double> weights(nc, 1.);
  std::vector<char> bad(nc, 0);
  Sparse_cholesky global_chol;
  for(int pass = 0; pass < 2 && best.flipped > 0; ++pass)
  {
    const bool local = pass == 0;
    // each pass starts from the plain weights and the flipped cells of the best map
    std::fill(weights.begin(), weights.end(), 1.);
    long fl, dg;
    count_map_orientation(best.par, fl, dg, &bad);
    int rounds_without_gain = 0;
    for(int round = 0; round < rounds && best.flipped > 0; ++round)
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
      std::vector<double> fixed = best.y;
      std::fill(reduced.begin(), reduced.end(), -1);
      int nred = 0;
      if(local)
        nred = local_region(m, X, var_cells, bad, rings, shared_cap, continuous, reduced, assembled);
      else
        for(int k = 0; k < nfree; ++k)
          if(!X.integer[k]) reduced[k] = nred++;
      if(nred == 0) break;
      for(int k = 0; k < nfree; ++k)
        if(reduced[k] >= 0) fixed[k] = std::numeric_limits<double>::quiet_NaN();
      Eigen::SparseMatrix<double> K2;
      Eigen::VectorXd r2;
      E.assemble(weights, fixed, reduced, nred, K2, r2, local ? &assembled : nullptr);
      Sparse_cholesky local_chol; // a new pattern every local round
      Sparse_cholesky& chol2 = local ? local_chol : global_chol;
      if(!chol2.factorize(K2)) break;
      const Eigen::VectorXd yc = chol2.solve(r2);
      Map_candidate k;
      k.y = best.y;
      for(int j = 0; j < nfree; ++j)
        if(reduced[j] >= 0) k.y[j] = yc[reduced[j]];
      assess_map(E, k, &bad);
      if(k.flipped < best.flipped)
      {
        best = std::move(k);
        rounds_without_gain = 0;
      }
      else if(++rounds_without_gain == 2)
        break;
    }
  }
}

// greedy rounding fixes each integer for good; where cells are still flipped, a
// neighbouring integer vector may not flip them: one step per variable, kept if it lowers
// the count (each try is two solves with the factorisation already made)
inline void search_integer_steps(const Map_energy& E, const Integer_solutions& solutions, int passes,
                                 std::vector<double>& z, Map_candidate& best, Map_info& info)
{
  const int mi = int(z.size());
  for(int pass = 0; pass < passes && best.flipped > 0; ++pass)
  {
    bool improved = false;
    for(int u = 0; u < mi && best.flipped > 0; ++u)
      for(const double d : {1., -1.})
      {
        std::vector<double> zt = z;
        zt[u] += d;
        Map_candidate k;
        k.y = solutions.solution_for(zt);
        assess_map(E, k);
        if(k.flipped < best.flipped)
        {
          best = std::move(k);
          z = zt;
          improved = true;
          ++info.integer_search_moves;
          break;
        }
      }
    if(!improved) break;
  }
}

// the untangling problem of the map in the reduced variables that `free_variable` marks
// (the others keep their values in y): every corner coordinate affine in them.  Cells with a
// coordinate fixed on all four corners cannot change volume and are left out, and so are
// the cells `inactive` flags (those the constraints make flat whatever the variables)
inline Untangling_problem map_untangling_problem(const Map_energy& E, const std::vector<double>& y,
                                                 const std::vector<char>& free_variable, std::vector<int>& variables,
                                                 const std::vector<char>* inactive = nullptr,
                                                 const std::vector<int>* cells = nullptr)
{
  const Map_variables& X = *E.X;
  const int nc = cells ? int(cells->size()) : E.cells();
  std::vector<int> index(X.free, -1);
  variables.clear();
  for(int k = 0; k < X.free; ++k)
    if(free_variable[k])
    {
      index[k] = int(variables.size());
      variables.push_back(k);
    }
  Untangling_problem up;
  up.variables = int(variables.size());
  up.start.reserve(std::size_t(12) * nc + 1);
  up.constant.reserve(std::size_t(12) * nc);
  up.G.resize(nc);
  up.weight.resize(nc);
  up.active.assign(nc, 1);
  std::vector<Term> ex;
  double ec;
  for(int k = 0; k < nc; ++k)
  {
    const int c = cells ? (*cells)[k] : k;
    std::array<bool, 3> fixed_axis = {{true, true, true}};
    std::array<double, 3> value = {{0, 0, 0}};
    for(int l = 0; l < 4; ++l)
      for(int d = 0; d < 3; ++d)
      {
        X.expression(c, l, d, ex, ec);
        up.start.push_back(int(up.var.size()));
        for(const Term& t : ex)
        {
          if(index[t.var] < 0) ec += t.c * y[t.var];
          else
          {
            up.var.push_back(index[t.var]);
            up.coef.push_back(t.c);
          }
        }
        up.constant.push_back(ec);
        if(int(up.var.size()) > up.start.back() || (l > 0 && ec != value[d])) fixed_axis[d] = false;
        value[d] = ec;
      }
    if(fixed_axis[0] || fixed_axis[1] || fixed_axis[2] || (inactive && (*inactive)[c])) up.active[k] = 0;
    up.G[k] = E.grads[c] * E.targets[c].inverse();
    up.weight[k] = E.vols[c] / E.total_volume;
  }
  up.start.push_back(int(up.var.size()));
  return up;
}

// the untangling restricted to the cells around the flipped ones: the `movable` variables
// of the cells within `rings` facet rings of them (those shared by more than 256 cells stay
// fixed) and every cell that has one of them; the result is kept if it flips fewer cells.
// A few flipped cells in a large mesh cost a small problem instead of the whole one
inline bool untangle_region(const Tetrahedral_mesh& m, const Map_energy& E,
                            const std::vector<std::vector<int> >& var_cells, const std::vector<char>& movable,
                            const std::vector<char>* inactive, int rings, int iterations, Map_candidate& best,
                            long& lbfgs_iterations)
{
  const Map_variables& X = *E.X;
  std::vector<char> bad(E.cells(), 0);
  long fl, dg;
  count_map_orientation(best.par, fl, dg, &bad);
  std::vector<int> reduced(X.free, -1), cells;
  const int n = local_region(m, X, var_cells, bad, rings, 256, movable, reduced, cells);
  if(n == 0) return false;
  std::vector<char> free_variable(X.free, 0);
  for(int k = 0; k < X.free; ++k) free_variable[k] = reduced[k] >= 0;
  std::vector<int> vars;
  const Untangling_problem up = map_untangling_problem(E, best.y, free_variable, vars, inactive, &cells);
  std::vector<double> yc(vars.size());
  for(std::size_t k = 0; k < vars.size(); ++k) yc[k] = best.y[vars[k]];
  lbfgs_iterations += untangle_map(up, yc, iterations).lbfgs_iterations;
  Map_candidate k;
  k.y = best.y;
  for(std::size_t j = 0; j < vars.size(); ++j) k.y[vars[j]] = yc[j];
  assess_map(E, k);
  if(k.flipped >= best.flipped) return false;
  best = std::move(k);
  return true;
}

// local untangling, in regions of 2, 4, 8 and 16 facet rings around the flipped cells (each
// pass from the best map so far, with a quarter of the iterations); the callers then
// untangle the whole map if cells are still flipped
inline void untangle_locally(const Tetrahedral_mesh& m, const Map_energy& E, const std::vector<char>& movable,
                             const std::vector<char>* inactive, int iterations, Map_candidate& best, long& lbfgs)
{
  const std::vector<std::vector<int> > var_cells = cells_of_variables(*E.X, E.cells(), 256);
  for(int rings = 2; rings <= 16 && best.flipped > 0; rings *= 2)
    untangle_region(m, E, var_cells, movable, inactive, rings, (std::max)(1, iterations / 4), best, lbfgs);
}

// the continuous map (integers still free) untangled: every reduced variable moves and every
// constraint -- transitions, boundary planes, singular lines -- holds by construction (the
// elimination); the cells the constraints make flat (`pinned`) are left out
inline Untangling_info untangle_continuous_map(const Tetrahedral_mesh& m, const Map_energy& E,
                                               const std::vector<char>& pinned, int iterations, Map_candidate& u)
{
  const std::vector<char> all(E.X->free, 1);
  std::vector<int> vars; // every reduced variable, in order
  const Untangling_problem up = map_untangling_problem(E, u.y, all, vars, &pinned);
  Untangling_info info;
  double md;
  untangling_energy(up, u.y, 1., nullptr, info.min_det_before);
  long lbfgs = 0;
  untangle_locally(m, E, all, &pinned, iterations, u, lbfgs);
  if(u.flipped > 0)
  {
    const long active = std::max(1L, long(std::count(up.active.begin(), up.active.end(), char(1))));
    const int budget = int(std::min<long>(iterations, std::max(1L, 30000000L / active)));
    Map_candidate k;
    k.y = u.y;
    lbfgs += untangle_map(up, k.y, budget).lbfgs_iterations;
    assess_map(E, k);
    if(k.flipped < u.flipped) u = std::move(k);
  }
  info.lbfgs_iterations = int(lbfgs);
  untangling_energy(up, u.y, 1., nullptr, md);
  info.min_det_after = md;
  return info;
}

// untangling: the quadratic energy does not resist inversion; with the integers kept, the
// continuous variables minimise a barrier energy that does (map_untangling.h).  The budget
// shrinks on large meshes: at most ~3e7 cell evaluations (about 10 s here), so that a map
// that cannot be untangled does not cost minutes
inline void untangle_rounded_map(const Tetrahedral_mesh& m, const Map_energy& E, int iterations, Map_candidate& best,
                                 Map_info& info)
{
  const Map_variables& X = *E.X;
  std::vector<char> continuous(X.free, 0);
  for(int k = 0; k < X.free; ++k) continuous[k] = !X.integer[k];
  const long before = best.flipped;
  long lbfgs = 0;
  untangle_locally(m, E, continuous, nullptr, iterations, best, lbfgs);
  info.untangling_iterations = lbfgs;
  info.untangled_cells = before - best.flipped;
  if(best.flipped == 0) return;
  std::vector<int> cont_vars;
  const Untangling_problem up = map_untangling_problem(E, best.y, continuous, cont_vars);
  std::vector<double> yc(cont_vars.size());
  for(std::size_t k = 0; k < cont_vars.size(); ++k) yc[k] = best.y[cont_vars[k]];
  const long active = std::max(1L, long(std::count(up.active.begin(), up.active.end(), char(1))));
  const int budget = int(std::min<long>(iterations, std::max(1L, 30000000L / active)));
  const Untangling_info ui = untangle_map(up, yc, budget);
  info.untangling_iterations += ui.lbfgs_iterations;
  Map_candidate k;
  k.y = best.y;
  for(std::size_t j = 0; j < cont_vars.size(); ++j) k.y[cont_vars[j]] = yc[j];
  assess_map(E, k);
  if(k.flipped < best.flipped) best = std::move(k);
  info.untangled_cells = before - best.flipped;
}

// The rounded map re-solved by least squares may fold where the continuous map, once
// untangled, did not: the quadratic energy pulls the cells near a moved integer across
// each other.  Start instead from that fold-free map with the integers set to their
// rounded values (each entity moves by at most half a unit) and untangle with the integers
// kept; where cells stay flipped, the same from each integer vector one step away (a
// rounding to the other side), untangled around the flipped cells only (on maps of at most
// 32 integers: each try is an untangling).  The first map with fewer flipped cells than
// `best` replaces it (and `z`), the search stops at none
inline void untangle_from_continuous(const Tetrahedral_mesh& m, const Map_energy& E, const Map_candidate& untangled,
                                     std::vector<double>& z, int iterations, Map_candidate& best, Map_info& info)
{
  const Map_variables& X = *E.X;
  std::vector<char> continuous(X.free, 0);
  for(int k = 0; k < X.free; ++k) continuous[k] = !X.integer[k];
  auto attempt = [&](const std::vector<double>& zt, bool whole) {
    Map_candidate k;
    k.y = untangled.y;
    for(std::size_t i = 0; i < X.integers.size(); ++i) k.y[X.integers[i]] = zt[i];
    assess_map(E, k);
    if(whole)
    {
      Map_info local;
      untangle_rounded_map(m, E, iterations, k, local);
      info.untangling_iterations += local.untangling_iterations;
    }
    else if(k.flipped > 0)
      untangle_locally(m, E, continuous, nullptr, iterations, k, info.untangling_iterations);
    if(k.flipped >= best.flipped) return false;
    best = std::move(k);
    z = zt;
    ++info.continuous_restarts;
    return true;
  };
  attempt(z, true);
  const std::vector<double> z0 = z;
  for(std::size_t u = 0; z0.size() <= 32 && u < z0.size() && best.flipped > 0; ++u)
    for(const double d : {1., -1.})
    {
      std::vector<double> zt = z0;
      zt[u] += d;
      if(attempt(zt, false)) break;
    }
}

} // namespace internal
} // namespace Hexahedral_meshing
} // namespace CGAL

#endif // CGAL_HEXAHEDRAL_MESHING_INTERNAL_MAP_REPAIRS_H

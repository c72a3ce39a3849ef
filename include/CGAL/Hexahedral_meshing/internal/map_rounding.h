// Copyright (c) 2026 The Hexahedral_meshing developers.
// This file is part of the Hexahedral_meshing package for CGAL.
// SPDX-License-Identifier: GPL-3.0-or-later OR LicenseRef-Commercial
//
// Greedy rounding of the integer-grid map's integer variables on the Schur complement of
// the integers (one factorisation of the whole system, no refactorisation), with
// separation guards against roundings that flatten cells.
#ifndef CGAL_HEXAHEDRAL_MESHING_INTERNAL_MAP_ROUNDING_H
#define CGAL_HEXAHEDRAL_MESHING_INTERNAL_MAP_ROUNDING_H

#include <CGAL/Hexahedral_meshing/internal/map_energy.h>
#include <CGAL/Hexahedral_meshing/internal/sparse_cholesky.h>

#include <Eigen/Dense>

#include <algorithm>
#include <cmath>
#include <map>
#include <numeric>
#include <set>
#include <utility>
#include <vector>

namespace CGAL {
namespace Hexahedral_meshing {
namespace internal {

// The minimiser of the energy with the integers set to given values, from the one
// factorisation: with S = E^T K^-1 E the Schur complement of the integers,
// y = y0 + K^-1 E lambda where S lambda = z - y0_I
class Integer_solutions
{
public:
  Integer_solutions(const Sparse_cholesky& chol, const Eigen::VectorXd& y0, const std::vector<int>& integers)
    : chol_(chol), y0_(y0), int_(integers)
  {
    const int mi = int(int_.size()), nfree = int(y0.size());
    S_.resize(mi, mi);
    const int block = 64;
    for(int b0 = 0; b0 < mi; b0 += block)
    {
      const int nb = std::min(block, mi - b0);
      Eigen::MatrixXd B = Eigen::MatrixXd::Zero(nfree, nb);
      for(int k = 0; k < nb; ++k) B(int_[b0 + k], k) = 1.;
      const Eigen::MatrixXd X = chol_.solve(B);
      for(int i = 0; i < mi; ++i)
        for(int k = 0; k < nb; ++k) S_(i, b0 + k) = X(int_[i], k);
    }
    ldlt_.compute(S_);
    yI0_.resize(mi);
    for(int i = 0; i < mi; ++i) yI0_[i] = y0[int_[i]];
  }

  const Eigen::MatrixXd& schur_complement() const { return S_; }
  // the integers' values in the continuous minimiser
  const Eigen::VectorXd& continuous_integers() const { return yI0_; }

  std::vector<double> solution_for(const std::vector<double>& zi) const
  {
    const int mi = int(int_.size()), nfree = int(y0_.size());
    Eigen::VectorXd zz(mi);
    for(int i = 0; i < mi; ++i) zz[i] = zi[i] - yI0_[i];
    const Eigen::VectorXd lambda = ldlt_.solve(zz);
    Eigen::VectorXd El = Eigen::VectorXd::Zero(nfree);
    for(int i = 0; i < mi; ++i) El[int_[i]] = lambda[i];
    const Eigen::VectorXd dy = chol_.solve(El);
    std::vector<double> yy(nfree);
    for(int k = 0; k < nfree; ++k) yy[k] = y0_[k] + dy[k];
    for(int i = 0; i < mi; ++i) yy[int_[i]] = zi[i];
    return yy;
  }

private:
  const Sparse_cholesky& chol_;
  const Eigen::VectorXd& y0_;
  const std::vector<int>& int_;
  Eigen::MatrixXd S_;
  Eigen::LDLT<Eigen::MatrixXd> ldlt_;
  Eigen::VectorXd yI0_;
};

// A separation guard: sign * (constant + sum terms z) >= 1 over integer positions
struct Separation_guard
{
  std::vector<std::pair<int, double> > terms;
  double constant;
  double sign;
};

struct Separation_guards
{
  std::vector<Separation_guard> guards;
  std::vector<std::vector<int> > of_integer; // the guards each integer position occurs in
};

// where the extent of a cell along one coordinate depends on integer variables alone (its
// four corners on a boundary plane and a singular line, say), rounding those integers
// alike flattens the cell.  The corner difference that is largest in the continuous
// minimiser y0 keeps its sign and becomes at least 1.
inline Separation_guards separation_guards(const Map_variables& X, int cells, const Eigen::VectorXd& y0)
{
  const int mi = int(X.integers.size());
  Separation_guards G;
  G.of_integer.resize(mi);
  std::vector<int> int_pos(X.free, -1);
  for(int i = 0; i < mi; ++i) int_pos[X.integers[i]] = i;
  std::set<std::vector<double> > seen;
  std::vector<Term> e0, el;
  double c0, cl;
  for(int c = 0; c < cells; ++c)
    for(int d = 0; d < 3; ++d)
    {
      X.expression(c, 0, d, e0, c0);
      Separation_guard best;
      double best_value = 0;
      bool integral = true;
      for(int l = 1; l < 4 && integral; ++l)
      {
        X.expression(c, l, d, el, cl);
        std::map<int, double> diff;
        for(const Term& t : el) diff[t.var] += t.c;
        for(const Term& t : e0) diff[t.var] -= t.c;
        Separation_guard gd;
        gd.constant = cl - c0;
        for(const auto& t : diff)
        {
          if(std::abs(t.second) < 1e-12) continue;
          if(int_pos[t.first] < 0) { integral = false; break; }
          gd.terms.push_back({int_pos[t.first], t.second});
        }
        double value = gd.constant;
        for(const auto& t : gd.terms) value += t.second * y0[X.integers[t.first]];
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
      for(const auto& t : best.terms) G.of_integer[t.first].push_back(int(G.guards.size()));
      G.guards.push_back(std::move(best));
    }
  return G;
}

// greedy rounding on a copy of the Schur complement S: the variable closest to an integer
// is fixed, the others move by S_.u (z - y_u) / S_uu and S loses the rank one
// S_.u S_u. / S_uu.  With `guards`, a rounding that would break a separation guard whose
// other integers are rounded takes the nearest integer that keeps them (counted in *moved)
inline std::vector<double> greedy_rounding(const Eigen::MatrixXd& S, const Eigen::VectorXd& v,
                                           const Separation_guards* guards, long* moved)
{
  const int mi = int(v.size());
  Eigen::MatrixXd Sg = S;
  Eigen::VectorXd vg = v;
  std::vector<double> zg(mi, 0);
  std::vector<char> rounded(mi, 0);
  auto violates = [&](int u, double zu) {
    for(int k : guards->of_integer[u])
    {
      const Separation_guard& gd = guards->guards[k];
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
    if(guards && violates(u, zg[u]))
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
}

} // namespace internal
} // namespace Hexahedral_meshing
} // namespace CGAL

#endif // CGAL_HEXAHEDRAL_MESHING_INTERNAL_MAP_ROUNDING_H

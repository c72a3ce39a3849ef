// Copyright (c) 2026 The Hexahedral_meshing developers.
// This file is part of the Hexahedral_meshing package for CGAL.
// SPDX-License-Identifier: GPL-3.0-or-later OR LicenseRef-Commercial
//
// Untangling of a tet map whose corner coordinates are affine in a set of variables
// (the continuous variables of the integer-grid map once the integers are fixed).  The
// quadratic energy of the map has no term against inversion, so a map that rounding and
// stiffening leave with flipped cells is handed to a barrier energy instead: the
// regularised shape + volume energy of Garanzha et al., "Foldover-free maps in 50 lines
// of code" (ACM TOG 2021), minimised by L-BFGS while the regularisation eps of the
// determinant shrinks.  It is smooth and finite for every eps > 0, so flipped cells are
// a legal starting point, and as eps -> 0 it becomes infinite on them.
#ifndef CGAL_HEXAHEDRAL_MESHING_INTERNAL_MAP_UNTANGLING_H
#define CGAL_HEXAHEDRAL_MESHING_INTERNAL_MAP_UNTANGLING_H

#include <Eigen/Core>
#include <Eigen/LU>

#include <algorithm>
#include <cmath>
#include <deque>
#include <limits>
#include <vector>

namespace CGAL {
namespace Hexahedral_meshing {
namespace internal {

// the map: corner coordinate (c, l, d), stored at e = 12 c + 3 l + d, is
// constant[e] + sum_{k in [start[e], start[e+1])} coef[k] * y[var[k]]
struct Untangling_problem
{
  int variables = 0;
  std::vector<int> start, var;
  std::vector<double> coef, constant;
  // per cell: the barycentric gradients times the inverse target Jacobian (4 x 3), so
  // that K = X G is the identity for an ideal cell, and the cell's weight (its volume)
  std::vector<Eigen::Matrix<double, 4, 3> > G;
  std::vector<double> weight;
  // cells whose determinant cannot change (a coordinate constant on all four corners)
  std::vector<char> active;
};

struct Untangling_info
{
  int outer_iterations = 0, lbfgs_iterations = 0;
  double min_det_before = 0, min_det_after = 0;
};

inline double untangling_chi(double D, double eps) { return 0.5 * (D + std::sqrt(eps * eps + D * D)); }

// the energy sum_c w_c f(K_c), f = (1-theta) tr(K^T K) / chi^(2/3) + theta (D^2 + 1) / chi,
// its gradient in y, and the smallest determinant over active cells
inline double untangling_energy(const Untangling_problem& p, const std::vector<double>& y, double eps,
                                std::vector<double>* grad, double& min_det)
{
  const double theta = 0.5;
  const int nc = int(p.G.size());
  double E = 0;
  min_det = std::numeric_limits<double>::infinity();
  if(grad) grad->assign(p.variables, 0.);
  for(int c = 0; c < nc; ++c)
  {
    if(!p.active[c]) continue;
    Eigen::Matrix<double, 3, 4> X;
    for(int l = 0; l < 4; ++l)
      for(int d = 0; d < 3; ++d)
      {
        const int e = 12 * c + 3 * l + d;
        double x = p.constant[e];
        for(int k = p.start[e]; k < p.start[e + 1]; ++k) x += p.coef[k] * y[p.var[k]];
        X(d, l) = x;
      }
    const Eigen::Matrix3d K = X * p.G[c];
    const double D = K.determinant();
    min_det = std::min(min_det, D);
    const double root = std::sqrt(eps * eps + D * D);
    const double chi = 0.5 * (D + root);
    const double dchi = 0.5 * (1. + D / root);
    const double S = K.squaredNorm();
    const double cr = std::cbrt(chi), c23 = 1. / (cr * cr);
    E += p.weight[c] * ((1 - theta) * S * c23 + theta * (D * D + 1) / chi);
    if(!grad) continue;
    // dD/dK is the cofactor matrix
    Eigen::Matrix3d cof;
    cof.row(0) = K.row(1).cross(K.row(2));
    cof.row(1) = K.row(2).cross(K.row(0));
    cof.row(2) = K.row(0).cross(K.row(1));
    const double dfdD = (1 - theta) * S * (-2. / 3.) * c23 / chi * dchi +
                        theta * (2 * D / chi - (D * D + 1) * dchi / (chi * chi));
    const Eigen::Matrix3d dK = p.weight[c] * ((1 - theta) * 2 * c23 * K + dfdD * cof);
    const Eigen::Matrix<double, 3, 4> dX = dK * p.G[c].transpose();
    for(int l = 0; l < 4; ++l)
      for(int d = 0; d < 3; ++d)
      {
        const int e = 12 * c + 3 * l + d;
        for(int k = p.start[e]; k < p.start[e + 1]; ++k) (*grad)[p.var[k]] += p.coef[k] * dX(d, l);
      }
  }
  return E;
}

// minimises the energy at fixed eps by L-BFGS (memory 10, backtracking Armijo line search);
// returns the iterations done
inline int untangling_lbfgs(const Untangling_problem& p, std::vector<double>& y, double eps, int max_iterations)
{
  const int n = p.variables;
  const int memory = 10;
  std::deque<std::vector<double> > S, Yd;
  std::deque<double> rho;
  std::vector<double> g, gn, yn(n), dir(n);
  double md;
  double E = untangling_energy(p, y, eps, &g, md);
  int it = 0;
  for(; it < max_iterations; ++it)
  {
    // two-loop recursion
    dir = g;
    std::vector<double> alpha(S.size());
    for(int k = int(S.size()) - 1; k >= 0; --k)
    {
      double a = 0;
      for(int i = 0; i < n; ++i) a += S[k][i] * dir[i];
      alpha[k] = a * rho[k];
      for(int i = 0; i < n; ++i) dir[i] -= alpha[k] * Yd[k][i];
    }
    double gamma = 1;
    if(!S.empty())
    {
      double sy = 0, yy = 0;
      for(int i = 0; i < n; ++i) { sy += S.back()[i] * Yd.back()[i]; yy += Yd.back()[i] * Yd.back()[i]; }
      gamma = sy / yy;
    }
    else
    {
      double gg = 0;
      for(int i = 0; i < n; ++i) gg += g[i] * g[i];
      gamma = 1e-3 / std::max(std::sqrt(gg), 1e-300);
    }
    for(int i = 0; i < n; ++i) dir[i] *= gamma;
    for(std::size_t k = 0; k < S.size(); ++k)
    {
      double b = 0;
      for(int i = 0; i < n; ++i) b += Yd[k][i] * dir[i];
      b *= rho[k];
      for(int i = 0; i < n; ++i) dir[i] += S[k][i] * (alpha[k] - b);
    }
    double slope = 0;
    for(int i = 0; i < n; ++i) slope -= g[i] * dir[i];
    if(!(slope < 0))
    {
      if(S.empty()) break; // the gradient itself vanishes: a minimum
      // not a descent direction: restart from the gradient
      S.clear(); Yd.clear(); rho.clear();
      continue;
    }
    double step = 1, En = 0;
    bool accepted = false;
    for(int ls = 0; ls < 40; ++ls, step *= 0.5)
    {
      for(int i = 0; i < n; ++i) yn[i] = y[i] - step * dir[i];
      En = untangling_energy(p, yn, eps, nullptr, md);
      if(En <= E + 1e-4 * step * slope) { accepted = true; break; }
    }
    if(!accepted) break;
    untangling_energy(p, yn, eps, &gn, md);
    std::vector<double> s(n), yd(n);
    double sy = 0;
    for(int i = 0; i < n; ++i) { s[i] = yn[i] - y[i]; yd[i] = gn[i] - g[i]; sy += s[i] * yd[i]; }
    const double decrease = E - En;
    y.swap(yn);
    g.swap(gn);
    E = En;
    if(sy > 1e-300)
    {
      S.push_back(s); Yd.push_back(yd); rho.push_back(1. / sy);
      if(int(S.size()) > memory) { S.pop_front(); Yd.pop_front(); rho.pop_front(); }
    }
    if(decrease <= 1e-12 * std::abs(E)) break;
  }
  return it;
}

// untangles y in place: eps shrinks as in Garanzha et al. (2021, Algorithm 1) until every
// active cell has a positive determinant and the energy has settled, or the budget of
// L-BFGS iterations is spent
inline Untangling_info untangle_map(const Untangling_problem& p, std::vector<double>& y, int max_lbfgs_iterations)
{
  Untangling_info info;
  double md;
  untangling_energy(p, y, 1., nullptr, md);
  info.min_det_before = md;
  if(!(md < std::numeric_limits<double>::infinity())) return info; // no active cell
  double eps = md > 0 ? 1e-10 : std::sqrt(1e-8 + 0.04 * md * md);
  double E_prev = untangling_energy(p, y, eps, nullptr, md);
  while(info.lbfgs_iterations < max_lbfgs_iterations)
  {
    ++info.outer_iterations;
    // an outer step counts at least one iteration, so that the loop ends within the budget
    const int budget = std::min(200, max_lbfgs_iterations - info.lbfgs_iterations);
    info.lbfgs_iterations += std::max(1, untangling_lbfgs(p, y, eps, budget));
    const double E = untangling_energy(p, y, eps, nullptr, md);
    const double sigma = std::max(1. - E / E_prev, 0.1);
    const double mu = (1 - sigma) * untangling_chi(md, eps);
    const bool settled = md > 0 && std::abs(E_prev - E) <= 1e-3 * E;
    eps = md < mu ? 2 * std::sqrt(mu * (mu - md)) : 1e-10;
    E_prev = untangling_energy(p, y, eps, nullptr, md);
    if(settled) break;
  }
  untangling_energy(p, y, eps, nullptr, md);
  info.min_det_after = md;
  return info;
}

} // namespace internal
} // namespace Hexahedral_meshing
} // namespace CGAL

#endif // CGAL_HEXAHEDRAL_MESHING_INTERNAL_MAP_UNTANGLING_H

// Copyright (c) 2026 The Hexahedral_meshing developers.
// This file is part of the Hexahedral_meshing package for CGAL.
// SPDX-License-Identifier: GPL-3.0-or-later OR LicenseRef-Commercial
//
// The integer-grid map's energy sum_t w_t vol_t |J_t - F_t^T / h|^2 in the reduced
// variables: its sparse normal equations, and the map (corner parameters) and energy of
// given reduced values.
#ifndef CGAL_HEXAHEDRAL_MESHING_INTERNAL_MAP_ENERGY_H
#define CGAL_HEXAHEDRAL_MESHING_INTERNAL_MAP_ENERGY_H

#include <CGAL/Hexahedral_meshing/internal/map_constraints.h>

#include <Eigen/Dense>
#include <Eigen/Sparse>

#include <cmath>
#include <vector>

namespace CGAL {
namespace Hexahedral_meshing {
namespace internal {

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

typedef std::vector<std::array<Eigen::Vector3d, 4> > Corner_parameters;

// What the energy needs of the mesh: per cell the barycentric gradients, the volume and
// the target gradients of u, v, w (rows of (F P)^T / h)
struct Map_energy
{
  std::vector<Eigen::Matrix<double, 4, 3> > grads;
  std::vector<double> vols;
  std::vector<Eigen::Matrix3d> targets;
  double total_volume = 0, h = 1;
  const Map_variables* X = nullptr;
  mutable std::vector<double> xvalue; // scratch: every copy coordinate of the last evaluation

  // `sizes`, if not empty, the target edge length of every cell (else `hex_size` for all)
  Map_energy(const Tetrahedral_mesh& m, const Integer_grid_map& map, const Map_variables& vars, double hex_size,
             const std::vector<double>& sizes = std::vector<double>())
    : h(hex_size), X(&vars)
  {
    const int nc = int(m.number_of_cells());
    grads.resize(nc);
    vols.resize(nc);
    targets.resize(nc);
    for(int c = 0; c < nc; ++c)
    {
      vols[c] = tet_gradients(m, c, grads[c]);
      total_volume += vols[c];
    }
    for(int c = 0; c < nc; ++c)
      targets[c] = (m.frames[c] * Octahedral_group::to_matrix3d(map.alignment[c])).transpose() /
                   (sizes.empty() ? h : sizes[c]);
  }

  int cells() const { return int(vols.size()); }

  // the normal equations K y = rhs of the weighted energy in the variables with reduced
  // index `reduced[k] >= 0` (nred of them); variables with a known value (`fixed`, not
  // NaN) are moved to the right-hand side.  Only the cells `only_cells`, if given
  void assemble(const std::vector<double>& weights, const std::vector<double>& fixed, const std::vector<int>& reduced,
                int nred, Eigen::SparseMatrix<double>& K, Eigen::VectorXd& rhs,
                const std::vector<int>* only_cells = nullptr) const
  {
    const int nc = cells();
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
          X->expression(c, l, d, ex[l], ec[l]);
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
  }

  // the map's corner parameters and its energy, normalised so that 0 is perfect and the
  // identity-free map (J = 0) gives 1, from full reduced values y
  double evaluate(const std::vector<double>& y, Corner_parameters& par) const
  {
    const int nc = cells();
    par.resize(nc);
    X->evaluate(y, xvalue);
    double energy = 0;
    for(int c = 0; c < nc; ++c)
    {
      Eigen::Matrix<double, 3, 4> P;
      for(int l = 0; l < 4; ++l)
        for(int d = 0; d < 3; ++d)
        {
          const double x = xvalue[X->coordinate(c, l, d)];
          P(d, l) = x;
          par[c][l][d] = x;
        }
      const Eigen::Matrix3d J = P * grads[c];
      energy += vols[c] * (J - targets[c]).squaredNorm();
    }
    return energy * h * h / (3. * total_volume);
  }
};

// sanitisation: continuous variables on a dyadic grid fine enough for the mesh, so that the
// dependent values (sums of +-1 and dyadic multiples) and the transitions (signed
// permutations plus integers) are exact in floating point
inline void sanitize_map_variables(const Map_variables& X, std::vector<double>& y)
{
  double mx = 1;
  for(int k = 0; k < X.free; ++k) mx = std::max(mx, std::abs(y[k]));
  const int q = 40 - std::ilogb(mx);
  for(int k = 0; k < X.free; ++k)
    if(!X.integer[k]) y[k] = std::ldexp(std::round(std::ldexp(y[k], q)), -q);
}

// cells with negative and zero orientation in parameter space (exact predicate); `bad`, if
// given, flags the negative ones
inline void count_map_orientation(const Corner_parameters& p, long& flipped, long& degenerate, std::vector<char>* bad)
{
  flipped = degenerate = 0;
  for(std::size_t c = 0; c < p.size(); ++c)
  {
    const CGAL::Orientation o = parameter_orientation(p[c]);
    if(o == CGAL::NEGATIVE) ++flipped;
    if(o == CGAL::ZERO) ++degenerate;
    if(bad) (*bad)[c] = (o == CGAL::NEGATIVE);
  }
}

// the degenerate cells that no continuous variable can give volume again: along one axis
// their four corners depend on integer variables alone and take one value (a singular line
// rounded onto a boundary plane, two lines onto one grid line)
inline long count_collapsed_cells(const Map_variables& X, const Corner_parameters& p)
{
  long collapsed = 0;
  for(std::size_t c = 0; c < p.size(); ++c)
  {
    if(parameter_orientation(p[c]) != CGAL::ZERO) continue;
    bool found = false;
    for(int d = 0; d < 3 && !found; ++d)
    {
      bool integers_only = p[c][1][d] == p[c][0][d] && p[c][2][d] == p[c][0][d] && p[c][3][d] == p[c][0][d];
      for(int l = 0; l < 4 && integers_only; ++l)
      {
        const int v = X.coordinate(int(c), l, d);
        for(int k = X.start[v]; k < X.start[v + 1] && integers_only; ++k) integers_only = X.integer[X.terms[k].var] != 0;
      }
      found = integers_only;
    }
    collapsed += found;
  }
  return collapsed;
}

// A map candidate: reduced values, corner parameters, counts and energy
struct Map_candidate
{
  std::vector<double> y;
  Corner_parameters par;
  long flipped = 0, degenerate = 0;
  double energy = 0;
};

// a candidate from reduced values: sanitised, then its corner parameters, orientation
// counts and energy
inline void assess_map(const Map_energy& E, Map_candidate& k, std::vector<char>* bad = nullptr)
{
  sanitize_map_variables(*E.X, k.y);
  k.energy = E.evaluate(k.y, k.par);
  count_map_orientation(k.par, k.flipped, k.degenerate, bad);
}

} // namespace internal
} // namespace Hexahedral_meshing
} // namespace CGAL

#endif // CGAL_HEXAHEDRAL_MESHING_INTERNAL_MAP_ENERGY_H

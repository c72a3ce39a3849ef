// Copyright (c) 2026 The Hexahedral_meshing developers.
// This file is part of the Hexahedral_meshing package for CGAL.
// SPDX-License-Identifier: GPL-3.0-or-later OR LicenseRef-Commercial
//
// Frame re-smoothing with the corrected matchings fixed (the manual's "Singularity Correction"), part of
// <CGAL/Hexahedral_meshing/singularity_correction.h>: the linear least squares, then
// either the paper's Gauss-Newton with an orthonormality penalty and a final solve in ZYZ
// Euler angles, or Gauss-Seidel sweeps of polar projections.

#ifndef CGAL_HEXAHEDRAL_MESHING_INTERNAL_FRAME_RESMOOTHING_IMPL_H
#define CGAL_HEXAHEDRAL_MESHING_INTERNAL_FRAME_RESMOOTHING_IMPL_H

#include <CGAL/Hexahedral_meshing/singularity_correction.h>
#include <CGAL/Hexahedral_meshing/Error_code.h>
#include <CGAL/Hexahedral_meshing/internal/parallel.h>
#include <CGAL/Hexahedral_meshing/internal/block_conjugate_gradients.h>

#include <Eigen/Geometry>
#include <Eigen/SVD>
#include <Eigen/LU>
#include <Eigen/Cholesky>
#include <Eigen/Sparse>
#include <Eigen/IterativeLinearSolvers>

#include <algorithm>
#include <array>
#include <cmath>
#include <vector>

namespace CGAL {
namespace Hexahedral_meshing {
namespace internal {

inline Eigen::Matrix3d polar_rotation(const Eigen::Matrix3d& M)
{
  // Newton's iteration X <- (X + X^-T) / 2 converges quadratically to the rotation of a
  // well-conditioned M with positive determinant (the re-smoothing's sums of matched
  // neighbour frames nearly always are): cheaper than an SVD; anything else, or no
  // convergence, takes the SVD
  const double scale = M.norm();
  if(scale > 0 && M.determinant() > 0.05 * scale * scale * scale)
  {
    Eigen::Matrix3d X = M * (std::sqrt(3.) / scale);
    for(int k = 0; k < 20; ++k)
    {
      const Eigen::Matrix3d Y = 0.5 * (X + X.inverse().transpose());
      const double change = (Y - X).squaredNorm();
      X = Y;
      if(change < 1e-26) return X;
    }
  }
  Eigen::JacobiSVD<Eigen::Matrix3d> svd(M, Eigen::ComputeFullU | Eigen::ComputeFullV);
  Eigen::Matrix3d U = svd.matrixU(), V = svd.matrixV();
  if((U * V.transpose()).determinant() < 0) U.col(2) = -U.col(2);
  return U * V.transpose();
}

inline Eigen::Vector3d point_vector(const Point_3& p) { return Eigen::Vector3d(p.x(), p.y(), p.z()); }

inline Eigen::Vector3d facet_normal_vector(const Tetrahedral_mesh& m, int c, int i)
{
  const std::array<int, 3> f = m.facet(c, i);
  const Eigen::Vector3d p = point_vector(m.points[f[0]]);
  return (point_vector(m.points[f[1]]) - p).cross(point_vector(m.points[f[2]]) - p);
}

// the inner product of per-cell blocks (3x1 or 3x3), added in a fixed order
template <typename Block>
double block_dot(const std::vector<Block>& u, const std::vector<Block>& v)
{
  return deterministic_sum(u.size(), [&](std::size_t i) { return u[i].cwiseProduct(v[i]).sum(); });
}

// axial vector of the skew part of M, times two: <[w]x, M> = w . axial(M)
inline Eigen::Vector3d axial(const Eigen::Matrix3d& M)
{
  return Eigen::Vector3d(M(2, 1) - M(1, 2), M(0, 2) - M(2, 0), M(1, 0) - M(0, 1));
}

// A R for a signed permutation matrix R (an octahedral element): column j of A R is
// column k of A times R_kj, k the one non-zero row of column j
inline Eigen::Matrix3d times_signed_permutation(const Eigen::Matrix3d& A, const Octahedral_group::Matrix& R)
{
  Eigen::Matrix3d B;
  for(int j = 0; j < 3; ++j)
    for(int k = 0; k < 3; ++k)
      if(R[k][j] != 0) B.col(j) = double(R[k][j]) * A.col(k);
  return B;
}

// The terms of the re-smoothing energy
//   E(F) = sum over interior facets w ||F_t - F_s R_st||^2
//        + sum over boundary facets lambda ||F a - n||^2     (a the parameter normal axis)
//        + sum over cells p_t ||F_t^T F_t - I||^2            (the Gauss-Newton penalty)
// with the boundary terms of a cell gathered as <F bAA, F> - 2 <bNa, F> + bC.
struct Resmoothing_terms
{
  const Tetrahedral_mesh& m;
  std::vector<std::array<double, 4> > w;
  std::vector<Eigen::Matrix3d> bNa, bAA;
  std::vector<double> bC;
  std::vector<int> single_axis; // the one boundary facet of a cell, -1 none, -2 several
  std::vector<Eigen::Vector3d> single_normal, single_a;

  explicit Resmoothing_terms(const Tetrahedral_mesh& mesh, double boundary_weight)
    : m(mesh), w(mesh.cells.size(), {{0, 0, 0, 0}}), bNa(mesh.cells.size(), Eigen::Matrix3d::Zero()),
      bAA(mesh.cells.size(), Eigen::Matrix3d::Zero()), bC(mesh.cells.size(), 0.), single_axis(mesh.cells.size(), -1),
      single_normal(mesh.cells.size()), single_a(mesh.cells.size())
  {
    const std::size_t n = m.cells.size();
    const Boundary_normal_targets targets = boundary_normal_targets(m);
    // weights: area / centroid distance, as for the field
    std::vector<Eigen::Vector3d> centroid(n);
    for(std::size_t c = 0; c < n; ++c)
    {
      Eigen::Vector3d s = Eigen::Vector3d::Zero();
      for(int v : m.cells[c]) s += point_vector(m.points[v]);
      centroid[c] = s / 4.;
    }
    for(std::size_t c = 0; c < n; ++c)
    {
      int nb = 0;
      for(int i = 0; i < 4; ++i)
      {
        const Eigen::Vector3d nv = facet_normal_vector(m, int(c), i);
        const double area = 0.5 * nv.norm();
        const int t = m.neighbors[c][i];
        if(t >= 0)
          w[c][i] = area / (std::max)((centroid[c] - centroid[t]).norm(), 1e-300);
        else
        {
          const std::pair<int, int> ax = m.parameter_normal_axis(int(c), i);
          const Eigen::Vector3d a = double(ax.second) * Eigen::Vector3d::Unit(ax.first);
          const Eigen::Vector3d normal = targets(int(c), i, Eigen::Vector3d(nv.normalized()));
          const double lambda = boundary_weight * area /
                                (std::max)((centroid[c] - point_vector(m.points[m.facet(int(c), i)[0]])).norm(), 1e-300);
          bNa[c] += lambda * normal * a.transpose();
          bAA[c] += lambda * a * a.transpose();
          bC[c] += lambda;
          ++nb;
          single_axis[c] = nb == 1 ? i : -2;
          single_normal[c] = normal;
          single_a[c] = a;
        }
      }
    }
  }

  // R_st: the matching from the neighbour s across facet i of t to t
  Eigen::Matrix3d matching_into(std::size_t t, int i) const
  {
    return Octahedral_group::to_matrix3d(Octahedral_group::inverse(m.matchings[t][i]));
  }

  double weight_sum(std::size_t t) const { return w[t][0] + w[t][1] + w[t][2] + w[t][3]; }

  // an energy at which the frames agree to about 1e-6 radians everywhere: below it a
  // Gauss-Newton step would chase rounding errors (the cube: 500 CG iterations per step)
  double negligible_energy() const
  {
    double W = 0;
    for(std::size_t t = 0; t < w.size(); ++t) W += 0.5 * weight_sum(t) + bC[t];
    return 1e-12 * W;
  }

  // E(F), each interior facet counted once (half from either side)
  double energy(const std::vector<Eigen::Matrix3d>& F, const std::vector<double>* penalty) const
  {
    return deterministic_sum(F.size(), [&](std::size_t t) {
      double e = (F[t] * bAA[t]).cwiseProduct(F[t]).sum() - 2. * bNa[t].cwiseProduct(F[t]).sum() + bC[t];
      for(int i = 0; i < 4; ++i)
      {
        const int s = m.neighbors[t][i];
        if(s >= 0) e += 0.5 * w[t][i] * (F[t] - F[s] * matching_into(t, i)).squaredNorm();
      }
      if(penalty) e += (*penalty)[t] * (F[t].transpose() * F[t] - Eigen::Matrix3d::Identity()).squaredNorm();
      return e;
    });
  }
};

// Gauss-Newton on unconstrained 3x3 frames with the penalty p_t ||F^T F - I||^2 (the paper's
// w = 100, times the cell's mean facet weight so that it scales as the other terms).  Each
// step solves (A + J^T J) d = -g by block conjugate gradients; its preconditioner is the
// cell's own block, exact on boundary cells and, inside, written in the frame's
// coordinates X = F^T d where the penalty only acts on the symmetric part.  Returns the
// steps taken.
inline int resmooth_gauss_newton(std::vector<Eigen::Matrix3d>& F, const Resmoothing_terms& T, double weight,
                                 int iterations, double tolerance)
{
  const std::size_t n = F.size();
  std::vector<double> p(n), c(n);
  for(std::size_t t = 0; t < n; ++t)
  {
    c[t] = T.weight_sum(t);
    p[t] = weight * 0.25 * c[t];
  }
  double E = T.energy(F, &p);
  const double negligible = T.negligible_energy();
  int steps = 0;
  for(int k = 0; k < iterations && E > negligible; ++k)
  {
    // minus the half-gradient
    std::vector<Eigen::Matrix3d> b(n);
    parallel_for_each_index(n, [&](std::size_t t) {
      Eigen::Matrix3d g = F[t] * T.bAA[t] - T.bNa[t] +
                          2. * p[t] * F[t] * (F[t].transpose() * F[t] - Eigen::Matrix3d::Identity());
      for(int i = 0; i < 4; ++i)
      {
        const int s = T.m.neighbors[t][i];
        if(s >= 0) g += T.w[t][i] * (F[t] - F[s] * T.matching_into(t, i));
      }
      b[t] = -g;
    });
    // preconditioner: boundary cells invert their exact 9x9 block, the others the block of
    // the nearest rotation P (sym/skew parts of P^T r scaled apart)
    std::vector<Eigen::Matrix3d> P(n);
    std::vector<int> slot(n, -1);
    std::vector<Eigen::Matrix<double, 9, 9> > exact;
    for(std::size_t t = 0; t < n; ++t)
    {
      P[t] = polar_rotation(F[t]);
      if(T.bC[t] == 0) continue;
      Eigen::Matrix<double, 9, 9> D;
      for(int e = 0; e < 9; ++e)
      {
        Eigen::Matrix3d d = Eigen::Matrix3d::Zero();
        d(e / 3, e % 3) = 1;
        const Eigen::Matrix3d y = c[t] * d + d * T.bAA[t] + 2. * p[t] * F[t] * (d.transpose() * F[t] + F[t].transpose() * d);
        for(int f = 0; f < 9; ++f) D(f, e) = y(f / 3, f % 3);
      }
      slot[t] = int(exact.size());
      exact.push_back(D.ldlt().solve(Eigen::Matrix<double, 9, 9>::Identity()));
    }
    auto apply = [&](const std::vector<Eigen::Matrix3d>& d, std::vector<Eigen::Matrix3d>& y) {
      parallel_for_each_index(n, [&](std::size_t t) {
        const Eigen::Matrix3d S = F[t].transpose() * d[t];
        Eigen::Matrix3d r = d[t] * T.bAA[t] + (2. * p[t]) * (F[t] * (S + S.transpose()));
        for(int i = 0; i < 4; ++i)
        {
          const int s = T.m.neighbors[t][i];
          if(s < 0) continue;
          const Octahedral_group::Matrix& R = Octahedral_group::matrix(Octahedral_group::inverse(T.m.matchings[t][i]));
          r += T.w[t][i] * (d[t] - times_signed_permutation(d[s], R));
        }
        y[t] = r;
      });
    };
    auto precondition = [&](const std::vector<Eigen::Matrix3d>& r, std::vector<Eigen::Matrix3d>& z) {
      parallel_for_each_index(n, [&](std::size_t t) {
        if(slot[t] >= 0)
        {
          const Eigen::Matrix<double, 9, 9>& Di = exact[std::size_t(slot[t])];
          Eigen::Matrix<double, 9, 1> v;
          for(int f = 0; f < 9; ++f) v[f] = r[t](f / 3, f % 3);
          const Eigen::Matrix<double, 9, 1> u = Di * v;
          for(int f = 0; f < 9; ++f) z[t](f / 3, f % 3) = u[f];
          return;
        }
        const Eigen::Matrix3d Y = P[t].transpose() * r[t];
        const Eigen::Matrix3d S = 0.5 * (Y + Y.transpose()), K = 0.5 * (Y - Y.transpose());
        z[t] = P[t] * (S / (c[t] + 4. * p[t]) + K / c[t]);
      });
    };
    std::vector<Eigen::Matrix3d> d(n, Eigen::Matrix3d::Zero());
    block_conjugate_gradients(d, b, apply, precondition, block_dot<Eigen::Matrix3d>, tolerance, 500);
    // backtracking on the energy: Gauss-Newton may overshoot where the penalty is curved
    bool accepted = false;
    double E_next = E;
    std::vector<Eigen::Matrix3d> trial(n);
    for(double step = 1; step > 1. / 64; step *= 0.5)
    {
      for(std::size_t t = 0; t < n; ++t) trial[t] = F[t] + step * d[t];
      E_next = T.energy(trial, &p);
      if(E_next < E) { accepted = true; break; }
    }
    if(!accepted) break;
    F.swap(trial);
    ++steps;
    const double decrease = E - E_next;
    E = E_next;
    if(decrease <= 1e-3 * E) break;
  }
  return steps;
}

inline Eigen::Matrix3d rotation_z(double a) { return Eigen::AngleAxisd(a, Eigen::Vector3d::UnitZ()).toRotationMatrix(); }
inline Eigen::Matrix3d rotation_y(double a) { return Eigen::AngleAxisd(a, Eigen::Vector3d::UnitY()).toRotationMatrix(); }

// Gauss-Newton on ZYZ Euler angles, F_t = Rz(alpha) Ry(beta) Rz(gamma) B_t, so that every
// frame is a rotation exactly.  The reference B_t puts each frame at beta = pi/2 when the
// solve starts (and again if beta comes within 6 degrees of the gimbal lock at 0 or pi).
// The linearised system is solved in angular velocities omega = U(alpha, beta) dtheta,
// U = [e_z, Rz(alpha) e_y, Rz(alpha) Ry(beta) e_z] -- the same Gauss-Newton step, better
// conditioned -- and the angles move by U^-1 omega.  Returns the steps taken.
inline int resmooth_euler_angles(std::vector<Eigen::Matrix3d>& F, const Resmoothing_terms& T, int iterations,
                                 double tolerance)
{
  const std::size_t n = F.size();
  std::vector<Eigen::Vector3d> angle(n, Eigen::Vector3d(0, 0.5 * CGAL_PI, 0));
  std::vector<Eigen::Matrix3d> B(n);
  const Eigen::Matrix3d Y90 = rotation_y(0.5 * CGAL_PI);
  for(std::size_t t = 0; t < n; ++t)
  {
    F[t] = polar_rotation(F[t]);
    B[t] = Y90.transpose() * F[t];
  }
  auto frame = [&](const Eigen::Vector3d& a, std::size_t t) {
    return Eigen::Matrix3d(rotation_z(a[0]) * rotation_y(a[1]) * rotation_z(a[2]) * B[t]);
  };
  double E = T.energy(F, nullptr);
  const double negligible = T.negligible_energy();
  int steps = 0;
  for(int k = 0; k < iterations && E > negligible; ++k)
  {
    // per facet Q = F_s R_st F_t^T (the Hessian block is -w (tr(Q) I - Q)): stored, so that
    // the CG steps read it in cell order and only omega_s at random (the neighbours' frames
    // at random cost most of the time); tr(F bAA F^T) = tr(bAA) for a rotation
    std::vector<Eigen::Vector3d> b(n);
    std::vector<Eigen::Matrix3d> Dinv(n), FAF(n);
    std::vector<std::array<Eigen::Matrix3d, 4> > Q(n);
    parallel_for_each_index(n, [&](std::size_t t) {
      Eigen::Vector3d g = -axial(T.bNa[t] * F[t].transpose());
      FAF[t] = F[t] * T.bAA[t] * F[t].transpose();
      Eigen::Matrix3d D = FAF[t].trace() * Eigen::Matrix3d::Identity() - FAF[t];
      for(int i = 0; i < 4; ++i)
      {
        const int s = T.m.neighbors[t][i];
        Q[t][i].setZero();
        if(s < 0) continue;
        Q[t][i] = F[s] * T.matching_into(t, i) * F[t].transpose();
        g -= T.w[t][i] * axial(Q[t][i]);
        D += 2. * T.w[t][i] * Eigen::Matrix3d::Identity();
      }
      b[t] = -g;
      Dinv[t] = D.inverse();
    });
    auto apply = [&](const std::vector<Eigen::Vector3d>& x, std::vector<Eigen::Vector3d>& y) {
      parallel_for_each_index(n, [&](std::size_t t) {
        Eigen::Vector3d r = FAF[t].trace() * x[t] - FAF[t] * x[t];
        for(int i = 0; i < 4; ++i)
        {
          const int s = T.m.neighbors[t][i];
          if(s < 0) continue;
          const Eigen::Matrix3d& q = Q[t][i];
          r += T.w[t][i] * (2. * x[t] - q.trace() * x[s] + q * x[s]);
        }
        y[t] = r;
      });
    };
    auto precondition = [&](const std::vector<Eigen::Vector3d>& r, std::vector<Eigen::Vector3d>& z) {
      parallel_for_each_index(n, [&](std::size_t t) { z[t] = Dinv[t] * r[t]; });
    };
    std::vector<Eigen::Vector3d> omega(n, Eigen::Vector3d::Zero());
    block_conjugate_gradients(omega, b, apply, precondition, block_dot<Eigen::Vector3d>, tolerance, 500);
    std::vector<Eigen::Vector3d> dtheta(n);
    for(std::size_t t = 0; t < n; ++t)
    {
      const Eigen::Vector3d& a = angle[t];
      Eigen::Matrix3d U;
      U.col(0) = Eigen::Vector3d::UnitZ();
      U.col(1) = rotation_z(a[0]) * Eigen::Vector3d::UnitY();
      U.col(2) = rotation_z(a[0]) * rotation_y(a[1]) * Eigen::Vector3d::UnitZ();
      dtheta[t] = U.inverse() * omega[t];
    }
    bool accepted = false;
    double E_next = E;
    std::vector<Eigen::Matrix3d> trial(n);
    double step = 1;
    for(; step > 1. / 64; step *= 0.5)
    {
      parallel_for_each_index(n, [&](std::size_t t) { trial[t] = frame(angle[t] + step * dtheta[t], t); });
      E_next = T.energy(trial, nullptr);
      if(E_next < E) { accepted = true; break; }
    }
    if(!accepted) break;
    F.swap(trial);
    ++steps;
    for(std::size_t t = 0; t < n; ++t)
    {
      angle[t] += step * dtheta[t];
      if(std::abs(std::sin(angle[t][1])) < 0.1) // near the gimbal lock: a new reference
      {
        angle[t] = Eigen::Vector3d(0, 0.5 * CGAL_PI, 0);
        B[t] = Y90.transpose() * F[t];
      }
    }
    const double decrease = E - E_next;
    E = E_next;
    if(decrease <= 1e-3 * E) break;
  }
  return steps;
}

// sum over interior facets of ||F_t - F_s R_st||_F^2, unweighted: the report's diagnostic
// (the re-smoothing minimises Resmoothing_terms::energy())
inline double matching_energy(const Tetrahedral_mesh& m)
{
  double e = 0;
  for(std::size_t s = 0; s < m.cells.size(); ++s)
    for(int i = 0; i < 4; ++i)
    {
      const int t = m.neighbors[s][i];
      if(t > int(s)) e += (m.frames[t] - m.frames[s] * Octahedral_group::to_matrix3d(m.matchings[s][i])).squaredNorm();
    }
  return e;
}
} // namespace internal

CGAL_HM_INLINE double max_matched_angle(const Tetrahedral_mesh& m)
{
  double mx = 0;
  for(std::size_t c = 0; c < m.cells.size(); ++c)
    for(int i = 0; i < 4; ++i)
    {
      const int n = m.neighbors[c][i];
      if(n <= int(c)) continue;
      const Eigen::Matrix3d E = (m.frames[c] * Octahedral_group::to_matrix3d(m.matchings[c][i])).transpose() * m.frames[n];
      mx = (std::max)(mx, std::acos((std::max)(-1., (std::min)(1., 0.5 * (E.trace() - 1)))) * 180. / CGAL_PI);
    }
  return mx;
}

CGAL_HM_INLINE void resmooth_frames(Tetrahedral_mesh& m, const Correction_options& o, Resmoothing_info* info)
{
  using namespace internal;
  const std::size_t n = m.cells.size();
  CGAL_precondition(m.frames.size() == n && m.matchings.size() == n && m.normal_axes.size() == n);
  if(!(o.orthonormality_weight > 0) || !(o.gauss_newton_tolerance > 0) || o.gauss_newton_iterations < 0 ||
     o.euler_iterations < 0 || o.resmoothing_iterations < 0)
    throw Error(INVALID_ARGUMENT, "resmooth_frames: the orthonormality weight and the Gauss-Newton tolerance must be "
                                  "positive, the iteration counts not negative");
  const Resmoothing_terms T(m, o.boundary_weight);
  Resmoothing_info local;
  Resmoothing_info& r = info ? *info : local;
  r = Resmoothing_info();
  r.energy_before = T.energy(m.frames, nullptr);
  // (1) linear least squares: the rows r_d of every F_t solve one SPD system
  //     A_tt = sum w I + bAA, A_ts = -w R_st^T; right-hand side (bNa row d)^T.
  // One sparse SPD matrix for the three row systems (3 unknowns per cell), solved by
  // conjugate gradients with a diagonal preconditioner, warm-started at the current frames
  // (the matchings changed only near the corrected edges).  An incomplete Cholesky
  // preconditioner saves no CG time and costs its factorisation
  {
    std::vector<Eigen::Triplet<double> > trip;
    trip.reserve(n * 9 * 5);
    for(std::size_t t = 0; t < n; ++t)
    {
      Eigen::Matrix3d D = T.bAA[t];
      for(int i = 0; i < 4; ++i)
      {
        const int s = m.neighbors[t][i];
        if(s < 0) continue;
        D += T.w[t][i] * Eigen::Matrix3d::Identity();
        const Octahedral_group::Matrix& Rts = Octahedral_group::matrix(m.matchings[t][i]);
        for(int a = 0; a < 3; ++a)
          for(int b = 0; b < 3; ++b)
            if(Rts[a][b] != 0) trip.emplace_back(int(3 * t + a), 3 * s + b, -T.w[t][i] * Rts[a][b]);
      }
      for(int a = 0; a < 3; ++a)
        for(int b = 0; b < 3; ++b)
          if(D(a, b) != 0) trip.emplace_back(int(3 * t + a), int(3 * t + b), D(a, b));
    }
    Eigen::SparseMatrix<double> A(int(3 * n), int(3 * n));
    A.setFromTriplets(trip.begin(), trip.end());
    // where the current frames already solve the system to the tolerance (the usual case
    // after a correction), no iteration runs
    std::array<Eigen::VectorXd, 3> b, x0;
    bool solved = true;
    for(int d = 0; d < 3; ++d)
    {
      b[d].resize(3 * n);
      x0[d].resize(3 * n);
      for(std::size_t t = 0; t < n; ++t)
      {
        b[d].segment<3>(3 * t) = T.bNa[t].row(d).transpose();
        x0[d].segment<3>(3 * t) = m.frames[t].row(d).transpose();
      }
      const double bn = b[d].norm();
      if((b[d] - A * x0[d]).norm() > o.resmoothing_tolerance * (bn > 0 ? bn : 1.)) solved = false;
    }
    if(!solved)
    {
      Eigen::ConjugateGradient<Eigen::SparseMatrix<double>, Eigen::Lower | Eigen::Upper,
                               Eigen::DiagonalPreconditioner<double> > cg;
      cg.setTolerance(o.resmoothing_tolerance);
      cg.setMaxIterations(2000);
      cg.compute(A);
      for(int d = 0; d < 3; ++d)
      {
        const Eigen::VectorXd x = cg.solveWithGuess(b[d], x0[d]);
        for(std::size_t t = 0; t < n; ++t) m.frames[t].row(d) = x.segment<3>(3 * t).transpose();
      }
    }
  }
  // the nearest rotations: the same energy from a better start (the least-squares frames
  // shrink where the matchings disagree)
  for(std::size_t t = 0; t < n; ++t) m.frames[t] = polar_rotation(m.frames[t]);
  if(o.resmoothing_method == RESMOOTHING_GAUSS_NEWTON)
  {
    // (2) Gauss-Newton with the orthonormality penalty, (3) ZYZ Euler angles
    r.gauss_newton_steps = resmooth_gauss_newton(m.frames, T, o.orthonormality_weight, o.gauss_newton_iterations,
                                                 o.gauss_newton_tolerance);
    for(std::size_t t = 0; t < n; ++t)
      r.orthonormality_error = (std::max)(r.orthonormality_error,
                                          (m.frames[t].transpose() * m.frames[t] - Eigen::Matrix3d::Identity()).norm());
    r.euler_steps = resmooth_euler_angles(m.frames, T, o.euler_iterations, o.gauss_newton_tolerance);
  }
  else
  {
    // (2) Gauss-Seidel on SO(3): each frame maximises tr(F^T M), M the weighted sum of the
    //     matched neighbour frames F_s R_st plus the boundary terms; a single boundary facet
    //     is kept exact (F a = n, the best rotation about n)
    for(int sweep = 0; sweep < o.resmoothing_iterations; ++sweep)
      for(std::size_t t = 0; t < n; ++t)
      {
        Eigen::Matrix3d M = T.bNa[t];
        for(int i = 0; i < 4; ++i)
        {
          const int s = m.neighbors[t][i];
          if(s >= 0) M += T.w[t][i] * m.frames[s] * T.matching_into(t, i);
        }
        if(T.single_axis[t] >= 0)
        {
          // F a = n: start from any such frame F0 and turn it about n
          const Eigen::Vector3d nn = T.single_normal[t], a = T.single_a[t];
          const Eigen::Matrix3d F0 = Eigen::Quaterniond::FromTwoVectors(a, nn).toRotationMatrix();
          const Eigen::Matrix3d K = M * F0.transpose();
          Eigen::Matrix3d S;
          S << 0, -nn.z(), nn.y(), nn.z(), 0, -nn.x(), -nn.y(), nn.x(), 0;
          const double cc = K.trace() - nn.dot(K * nn), ss = (S.cwiseProduct(K)).sum();
          const double phi = std::atan2(ss, cc);
          m.frames[t] = Eigen::AngleAxisd(phi, nn).toRotationMatrix() * F0;
        }
        else
          m.frames[t] = polar_rotation(M);
      }
  }
  r.energy_after = T.energy(m.frames, nullptr);
}

} // namespace Hexahedral_meshing
} // namespace CGAL

#endif // CGAL_HEXAHEDRAL_MESHING_INTERNAL_FRAME_RESMOOTHING_IMPL_H

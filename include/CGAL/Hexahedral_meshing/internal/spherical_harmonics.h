// Copyright (c) 2026 The Hexahedral_meshing developers.
// This file is part of the Hexahedral_meshing package for CGAL.
// SPDX-License-Identifier: GPL-3.0-or-later OR LicenseRef-Commercial
//
// Frames as band-4 spherical harmonics (after Ray et al. 2016).
//
// A frame F (columns a_1, a_2, a_3) is the octahedral function f(s) = sum_i (a_i . s)^4;
// its band-4 part has coefficients q(F) = c sum_i Y(a_i) (Funk-Hecke), Y the nine real
// orthonormal harmonics of degree 4 in the order m = -4..4.  With c = 1/|sum_i Y(e_i)|,
// q(I) = (0,0,0,0, sqrt(7/12), 0,0,0, sqrt(5/12)) and |q(F)| = 1 for every rotation.
// The frames with a_3 = n form the circle q = u + cos(4 phi) v1 + sin(4 phi) v2.

#ifndef CGAL_HEXAHEDRAL_MESHING_INTERNAL_SPHERICAL_HARMONICS_H
#define CGAL_HEXAHEDRAL_MESHING_INTERNAL_SPHERICAL_HARMONICS_H

#include <Eigen/Core>
#include <Eigen/Geometry>

#include <cmath>

namespace CGAL {
namespace Hexahedral_meshing {
namespace internal {

typedef Eigen::Matrix<double, 9, 1> SH9;
typedef Eigen::Matrix<double, 9, 3> SH9x3;

// The nine band-4 harmonics at a unit vector (homogeneous degree-4 form).
inline SH9 sh4(const Eigen::Vector3d& a)
{
  const double x = a[0], y = a[1], z = a[2];
  const double x2 = x * x, y2 = y * y, z2 = z * z, r2 = x2 + y2 + z2;
  const double pi = 3.14159265358979323846;
  const double k4 = 0.75 * std::sqrt(35. / pi), k3 = 0.75 * std::sqrt(35. / (2 * pi));
  const double k2 = 0.75 * std::sqrt(5. / pi), k1 = 0.75 * std::sqrt(5. / (2 * pi));
  const double k0 = 3. / 16. * std::sqrt(1. / pi);
  SH9 y9;
  y9[0] = k4 * x * y * (x2 - y2);
  y9[1] = k3 * (3 * x2 - y2) * y * z;
  y9[2] = k2 * x * y * (7 * z2 - r2);
  y9[3] = k1 * y * z * (7 * z2 - 3 * r2);
  y9[4] = k0 * (35 * z2 * z2 - 30 * z2 * r2 + 3 * r2 * r2);
  y9[5] = k1 * x * z * (7 * z2 - 3 * r2);
  y9[6] = 0.5 * k2 * (x2 - y2) * (7 * z2 - r2);
  y9[7] = k3 * (x2 - 3 * y2) * x * z;
  y9[8] = 0.25 * k4 * (x2 * (x2 - 3 * y2) - y2 * (3 * x2 - y2));
  return y9;
}

// The normalisation c of q(F) = c sum_i Y(a_i).
inline double sh_frame_scale()
{
  static const double c = 1. / (sh4(Eigen::Vector3d::UnitX()) + sh4(Eigen::Vector3d::UnitY()) +
                                sh4(Eigen::Vector3d::UnitZ())).norm();
  return c;
}

// q(F) for a rotation F (columns are the axes)
inline SH9 sh_of_frame(const Eigen::Matrix3d& F)
{
  return sh_frame_scale() * (sh4(F.col(0)) + sh4(F.col(1)) + sh4(F.col(2)));
}

// The generators: d/dtheta q(exp(theta [e_k]x) F) = L_k q(F).  Computed once by least
// squares from finite rotations (they are constant 9x9 matrices).
struct SH_generators
{
  Eigen::Matrix<double, 9, 9> L[3];
  SH_generators()
  {
    // columns q(R_j) for a set of fixed rotations span R^9; the derivative by central
    // differences of the exact q is accurate to ~1e-10, enough for Gauss-Newton steps
    const int n = 24;
    Eigen::Matrix<double, 9, Eigen::Dynamic> Q(9, n), D[3];
    for(int k = 0; k < 3; ++k) D[k].resize(9, n);
    const double h = 1e-4;
    for(int j = 0; j < n; ++j)
    {
      Eigen::Vector3d axis(std::sin(1.3 * j + 0.2), std::cos(0.7 * j + 0.5), std::sin(2.1 * j + 1.1));
      Eigen::Matrix3d R = Eigen::AngleAxisd(0.37 * j + 0.1, axis.normalized()).toRotationMatrix();
      Q.col(j) = sh_of_frame(R);
      for(int k = 0; k < 3; ++k)
      {
        Eigen::Matrix3d P = Eigen::AngleAxisd(h, Eigen::Vector3d::Unit(k)).toRotationMatrix() * R;
        Eigen::Matrix3d M = Eigen::AngleAxisd(-h, Eigen::Vector3d::Unit(k)).toRotationMatrix() * R;
        D[k].col(j) = (sh_of_frame(P) - sh_of_frame(M)) / (2 * h);
      }
    }
    const Eigen::Matrix<double, 9, 9> QQt = Q * Q.transpose();
    for(int k = 0; k < 3; ++k)
    {
      L[k] = (D[k] * Q.transpose()) * QQt.inverse();
      L[k] = 0.5 * (L[k] - L[k].transpose()).eval(); // the generators are skew-symmetric
    }
  }
  static const SH_generators& get()
  {
    static const SH_generators g;
    return g;
  }
};

inline Eigen::Matrix3d exp_so3(const Eigen::Vector3d& w)
{
  const double t = w.norm();
  if(t < 1e-300) return Eigen::Matrix3d::Identity();
  return Eigen::AngleAxisd(t, w / t).toRotationMatrix();
}

// The rotation R maximising <q(R), p>, by Gauss-Newton on left rotations from `R`.
// At a frame, J^T J = (20/3) I, so the step is (3/20) J^T (p/|p| - q(R)).
inline Eigen::Matrix3d sh_project(const SH9& p, Eigen::Matrix3d R, int max_iterations = 30)
{
  const double np = p.norm();
  if(!(np > 1e-12)) return R;
  const SH9 target = p / np;
  const SH_generators& G = SH_generators::get();
  for(int it = 0; it < max_iterations; ++it)
  {
    const SH9 q = sh_of_frame(R);
    const SH9 r = target - q;
    Eigen::Vector3d step;
    for(int k = 0; k < 3; ++k) step[k] = (G.L[k] * q).dot(r);
    step *= 3. / 20.;
    R = exp_so3(step) * R;
    if(step.squaredNorm() < 1e-20) break;
  }
  // re-orthonormalise against drift
  Eigen::JacobiSVD<Eigen::Matrix3d> svd(R, Eigen::ComputeFullU | Eigen::ComputeFullV);
  R = svd.matrixU() * svd.matrixV().transpose();
  return R;
}

// The frames with one axis along the unit normal n: q(phi) = u + cos(4 phi) v1 + sin(4 phi) v2,
// frame(phi) = [t1 cos(phi) + t2 sin(phi), n x that, n].
struct SH_normal_circle
{
  Eigen::Vector3d n, t1, t2;
  SH9 u, v1, v2;

  explicit SH_normal_circle(const Eigen::Vector3d& normal)
  {
    n = normal.normalized();
    // a tangent basis, right-handed with n
    Eigen::Vector3d h = std::abs(n[0]) < 0.6 ? Eigen::Vector3d::UnitX() : Eigen::Vector3d::UnitY();
    t1 = (h - h.dot(n) * n).normalized();
    t2 = n.cross(t1);
    const SH9 q0 = sh_of_frame(frame(0.)), q45 = sh_of_frame(frame(0.25 * 3.14159265358979323846)),
              q22 = sh_of_frame(frame(0.125 * 3.14159265358979323846));
    u = 0.5 * (q0 + q45);
    v1 = 0.5 * (q0 - q45);
    v2 = q22 - u;
  }
  Eigen::Matrix3d frame(double phi) const
  {
    Eigen::Matrix3d F;
    F.col(0) = std::cos(phi) * t1 + std::sin(phi) * t2;
    F.col(1) = n.cross(F.col(0));
    F.col(2) = n;
    return F;
  }
  // the frame of the circle closest to p (maximises <q(phi), p>)
  Eigen::Matrix3d closest(const SH9& p) const
  {
    return frame(0.25 * std::atan2(v2.dot(p), v1.dot(p)));
  }
  // P = I - (v1 v1^T + v2 v2^T)/|v1|^2: the residual of p against the circle is P(p - u)
  Eigen::Matrix<double, 9, 9> projector() const
  {
    return Eigen::Matrix<double, 9, 9>::Identity() - (v1 * v1.transpose() + v2 * v2.transpose()) / v1.squaredNorm();
  }
};

} // namespace internal
} // namespace Hexahedral_meshing
} // namespace CGAL

#endif // CGAL_HEXAHEDRAL_MESHING_INTERNAL_SPHERICAL_HARMONICS_H

// Copyright (c) 2026 The Hexahedral_meshing developers.
// This file is part of the Hexahedral_meshing package for CGAL.
// SPDX-License-Identifier: GPL-3.0-or-later OR LicenseRef-Commercial
//
// One sparse SPD factorisation, CHOLMOD's supernodal LL^T when the package is built with
// CGAL_HEXAHEDRAL_MESHING_USE_CHOLMOD (SuiteSparse found), Eigen's SimplicialLDLT (AMD
// ordering) otherwise.  The symbolic analysis is kept: `factorize()` of a matrix with the
// same pattern reuses it.  Solves take several right-hand sides at once, which CHOLMOD
// turns into BLAS-3 work.
#ifndef CGAL_HEXAHEDRAL_MESHING_INTERNAL_SPARSE_CHOLESKY_H
#define CGAL_HEXAHEDRAL_MESHING_INTERNAL_SPARSE_CHOLESKY_H

#include <Eigen/Sparse>
#include <Eigen/SparseCholesky>
#ifdef CGAL_HEXAHEDRAL_MESHING_USE_CHOLMOD
#include <Eigen/CholmodSupport>
#endif

namespace CGAL {
namespace Hexahedral_meshing {
namespace internal {

class Sparse_cholesky
{
public:
  typedef Eigen::SparseMatrix<double> Matrix;
#ifdef CGAL_HEXAHEDRAL_MESHING_USE_CHOLMOD
  typedef Eigen::CholmodSupernodalLLT<Matrix, Eigen::Lower> Solver;
  static constexpr const char* name = "CHOLMOD supernodal";
#else
  typedef Eigen::SimplicialLDLT<Matrix, Eigen::Lower> Solver;
  static constexpr const char* name = "Eigen SimplicialLDLT";
#endif

  /// symbolic analysis (once per pattern)
  void analyze(const Matrix& A)
  {
    solver_.analyzePattern(A);
    analyzed_ = true;
  }
  /// numeric factorisation; false if the matrix is not positive definite
  bool factorize(const Matrix& A)
  {
    if(!analyzed_) analyze(A);
    solver_.factorize(A);
    return solver_.info() == Eigen::Success;
  }
  template <typename Rhs>
  Eigen::MatrixXd solve(const Rhs& b) const
  {
    return solver_.solve(b);
  }

private:
  Solver solver_;
  bool analyzed_ = false;
};

} // namespace internal
} // namespace Hexahedral_meshing
} // namespace CGAL

#endif // CGAL_HEXAHEDRAL_MESHING_INTERNAL_SPARSE_CHOLESKY_H

// Copyright (c) 2026 The Hexahedral_meshing developers.
// This file is part of the Hexahedral_meshing package for CGAL.
// SPDX-License-Identifier: GPL-3.0-or-later OR LicenseRef-Commercial
//
// Matrix-free preconditioned conjugate gradients with one small fixed-size block per cell
// (the frame field's spherical harmonics, the re-smoothing's Gauss-Newton steps).

#ifndef CGAL_HEXAHEDRAL_MESHING_INTERNAL_BLOCK_CONJUGATE_GRADIENTS_H
#define CGAL_HEXAHEDRAL_MESHING_INTERNAL_BLOCK_CONJUGATE_GRADIENTS_H

#include <CGAL/Hexahedral_meshing/internal/parallel.h>

#include <cmath>
#include <cstddef>
#include <vector>

namespace CGAL {
namespace Hexahedral_meshing {
namespace internal {

/// solves A x = b from the current x: `apply(u, y)` sets y = A u, `precondition(r, z)` sets
/// z = M^-1 r, `dot(u, v)` is the inner product (a `deterministic_sum`, so that the result
/// does not depend on the thread count).  Stops when ||r|| <= tolerance ||b|| (||r|| <=
/// tolerance if b = 0), after `max_iterations`, or where A is not positive along the search
/// direction (rounding only).  Returns the iterations; `relative_residual`, if given,
/// receives the last ||r|| / ||b||.
template <typename Block, typename Apply, typename Precondition, typename Dot>
int block_conjugate_gradients(std::vector<Block>& x, const std::vector<Block>& b, const Apply& apply,
                              const Precondition& precondition, const Dot& dot, double tolerance,
                              int max_iterations, double* relative_residual = nullptr)
{
  const std::size_t n = b.size();
  std::vector<Block> r(n), z(n), p(n), Ap(n);
  apply(x, Ap);
  parallel_for_each_index(n, [&](std::size_t c) { r[c] = b[c] - Ap[c]; });
  precondition(r, z);
  p = z;
  double rz = dot(r, z);
  const double bnorm = std::sqrt(dot(b, b));
  int it = 0;
  double rel = std::sqrt(dot(r, r)) / (bnorm > 0 ? bnorm : 1);
  for(; it < max_iterations && rel > tolerance; ++it)
  {
    apply(p, Ap);
    const double pAp = dot(p, Ap);
    if(!(pAp > 0)) break;
    const double alpha = rz / pAp;
    parallel_for_each_index(n, [&](std::size_t c) {
      x[c] += alpha * p[c];
      r[c] -= alpha * Ap[c];
    });
    rel = std::sqrt(dot(r, r)) / (bnorm > 0 ? bnorm : 1);
    precondition(r, z);
    const double rz_new = dot(r, z);
    const double beta = rz_new / rz;
    rz = rz_new;
    parallel_for_each_index(n, [&](std::size_t c) { p[c] = z[c] + beta * p[c]; });
  }
  if(relative_residual) *relative_residual = rel;
  return it;
}

} // namespace internal
} // namespace Hexahedral_meshing
} // namespace CGAL

#endif // CGAL_HEXAHEDRAL_MESHING_INTERNAL_BLOCK_CONJUGATE_GRADIENTS_H

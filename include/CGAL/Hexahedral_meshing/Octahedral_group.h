// Copyright (c) 2026 The Hexahedral_meshing developers.
// This file is part of the Hexahedral_meshing package for CGAL.
// SPDX-License-Identifier: GPL-3.0-or-later OR LicenseRef-Commercial
//
// The chiral octahedral group (the manual's "Conventions"): the 24 rotations mapping the unit cube onto
// itself, i.e. the signed 3x3 permutation matrices of determinant +1.

#ifndef CGAL_HEXAHEDRAL_MESHING_OCTAHEDRAL_GROUP_H
#define CGAL_HEXAHEDRAL_MESHING_OCTAHEDRAL_GROUP_H

#include <Eigen/Core>

#include <array>
#include <cstdint>
#include <limits>

namespace CGAL {
namespace Hexahedral_meshing {

/// \ingroup PkgHexahedralMeshingRef
/// The 24 rotations of the cube, as indices 0..23 (0 = identity) with precomputed product,
/// inverse and conjugacy-class tables.  All members are static; the tables are built once.
class Octahedral_group
{
public:
  /// an element of the group
  typedef std::uint8_t Element;
  /// an integer 3x3 matrix, row-major
  typedef std::array<std::array<int, 3>, 3> Matrix;

  static constexpr int order = 24;
  static constexpr Element identity = 0;

  /// The five conjugacy classes and what they mean for an edge type (the manual's "Conventions").
  enum Class
  {
    IDENTITY = 0,          ///< trace 3: regular edge
    AXIS_QUARTER_TURN,     ///< ±90° about a coordinate axis (trace 1): admissible singular edge
    AXIS_HALF_TURN,        ///< 180° about a coordinate axis (trace -1, one diagonal entry +1)
    BODY_DIAGONAL_TURN,    ///< ±120° about a body diagonal (trace 0): compound
    FACE_DIAGONAL_HALF_TURN///< 180° about a face diagonal (trace -1, no diagonal +1): compound
  };

  /// the matrix of `g` (integer entries in {-1,0,1})
  static const Matrix& matrix(Element g) { return tables().mat[g]; }
  /// the matrix of `g` as a double matrix
  static Eigen::Matrix3d to_matrix3d(Element g)
  {
    Eigen::Matrix3d m;
    const Matrix& a = matrix(g);
    for(int i = 0; i < 3; ++i)
      for(int j = 0; j < 3; ++j)
        m(i, j) = a[i][j];
    return m;
  }
  /// the product `a*b` (matrix product: apply b first)
  static Element product(Element a, Element b) { return tables().mul[a][b]; }
  /// the inverse (= transpose) of `g`
  static Element inverse(Element g) { return tables().inv[g]; }
  /// the conjugacy class of `g`
  static Class class_of(Element g) { return tables().cls[g]; }
  /// the trace of `g`
  static int trace(Element g)
  {
    const Matrix& a = matrix(g);
    return a[0][0] + a[1][1] + a[2][2];
  }
  /// for a rotation about a coordinate axis (classes `AXIS_*`), the axis k with g e_k = e_k;
  /// -1 otherwise
  static int axis(Element g) { return tables().axis[g]; }
  /// for a quarter turn about axis k: +1 if it is +90° (right-handed about +e_k), -1 if -90°;
  /// 0 for other elements
  static int quarter_turn_sign(Element g) { return tables().qsign[g]; }
  /// the rotation by `quarter_turns`·90° about coordinate axis `k` (right-handed)
  static Element rotation_about_axis(int k, int quarter_turns)
  {
    int q = ((quarter_turns % 4) + 4) % 4;
    return tables().about_axis[k][q];
  }
  /// the element with matrix `m`, or -1 if `m` is not in the group
  static int find(const Matrix& m)
  {
    for(int g = 0; g < order; ++g)
      if(matrix(Element(g)) == m)
        return g;
    return -1;
  }
  /// `R_st = argmin_R ||F_t - F_s R||_F` over the group (the manual's "Conventions").  Ties go to the
  /// smallest index, so the result is deterministic.
  static Element closest(const Eigen::Matrix3d& F_s, const Eigen::Matrix3d& F_t)
  {
    // ||F_t - F_s R||^2 = const - 2 tr(R^T F_s^T F_t): maximise sum_ij R_ij M_ij.
    const Eigen::Matrix3d M = F_s.transpose() * F_t;
    Element best = 0;
    double best_score = -std::numeric_limits<double>::infinity();
    for(int g = 0; g < order; ++g)
    {
      const Matrix& a = matrix(Element(g));
      double score = 0;
      for(int i = 0; i < 3; ++i)
        for(int j = 0; j < 3; ++j)
          if(a[i][j] != 0)
            score += a[i][j] * M(i, j);
      if(score > best_score)
      {
        best_score = score;
        best = Element(g);
      }
    }
    return best;
  }

private:
  struct Tables
  {
    Matrix mat[order];
    Element mul[order][order];
    Element inv[order];
    Class cls[order];
    int axis[order];
    int qsign[order];
    Element about_axis[3][4];

    Tables()
    {
      // Enumerate permutations (lexicographic) and sign patterns; keep det = +1.
      // The identity comes first: permutation (0,1,2), signs (+,+,+).
      static const int perms[6][3] = {{0,1,2},{0,2,1},{1,0,2},{1,2,0},{2,0,1},{2,1,0}};
      static const int perm_sign[6] = {1, -1, -1, 1, 1, -1};
      int n = 0;
      for(int p = 0; p < 6; ++p)
        for(int s = 0; s < 8; ++s)
        {
          int sg[3] = {(s & 1) ? -1 : 1, (s & 2) ? -1 : 1, (s & 4) ? -1 : 1};
          if(perm_sign[p] * sg[0] * sg[1] * sg[2] != 1)
            continue;
          Matrix m{};
          for(int i = 0; i < 3; ++i)
            m[i][perms[p][i]] = sg[i];
          mat[n++] = m;
        }
      for(int a = 0; a < order; ++a)
        for(int b = 0; b < order; ++b)
        {
          Matrix c{};
          for(int i = 0; i < 3; ++i)
            for(int j = 0; j < 3; ++j)
              for(int k = 0; k < 3; ++k)
                c[i][j] += mat[a][i][k] * mat[b][k][j];
          mul[a][b] = Element(index_of(c));
        }
      for(int a = 0; a < order; ++a)
      {
        Matrix t{};
        for(int i = 0; i < 3; ++i)
          for(int j = 0; j < 3; ++j)
            t[i][j] = mat[a][j][i];
        inv[a] = Element(index_of(t));
      }
      for(int a = 0; a < order; ++a)
      {
        const Matrix& m = mat[a];
        int tr = m[0][0] + m[1][1] + m[2][2];
        int fixed_axis = -1;
        for(int k = 0; k < 3; ++k)
          if(m[k][k] == 1) fixed_axis = (tr == 3 ? -1 : k);
        axis[a] = -1;
        qsign[a] = 0;
        if(tr == 3)
          cls[a] = IDENTITY;
        else if(tr == 1)
        {
          cls[a] = AXIS_QUARTER_TURN;
          axis[a] = fixed_axis;
          // +90° about e_k maps e_{k+1} to e_{k+2}
          int i = (fixed_axis + 1) % 3, j = (fixed_axis + 2) % 3;
          qsign[a] = (m[j][i] == 1) ? 1 : -1;
        }
        else if(tr == 0)
          cls[a] = BODY_DIAGONAL_TURN;
        else if(fixed_axis >= 0)
        {
          cls[a] = AXIS_HALF_TURN;
          axis[a] = fixed_axis;
        }
        else
          cls[a] = FACE_DIAGONAL_HALF_TURN;
      }
      for(int k = 0; k < 3; ++k)
      {
        // +90° about e_k: e_i -> e_j, e_j -> -e_i with (k,i,j) cyclic
        int i = (k + 1) % 3, j = (k + 2) % 3;
        Matrix r{};
        r[k][k] = 1;
        r[j][i] = 1;
        r[i][j] = -1;
        Element q = Element(index_of(r));
        about_axis[k][0] = 0;
        about_axis[k][1] = q;
        about_axis[k][2] = mul[q][q];
        about_axis[k][3] = mul[mul[q][q]][q];
      }
    }

    int index_of(const Matrix& m) const
    {
      for(int g = 0; g < order; ++g)
        if(mat[g] == m)
          return g;
      return -1; // unreachable for products of group elements
    }
  };

  static const Tables& tables()
  {
    static const Tables t; // built once, thread-safe (C++11 static initialisation)
    return t;
  }
};

} // namespace Hexahedral_meshing
} // namespace CGAL

#endif // CGAL_HEXAHEDRAL_MESHING_OCTAHEDRAL_GROUP_H

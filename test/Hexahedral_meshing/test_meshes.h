// Test meshes shared by the package tests: the Kuhn cube and random rotations.
#ifndef HEXAHEDRAL_MESHING_TEST_MESHES_H
#define HEXAHEDRAL_MESHING_TEST_MESHES_H

#include <CGAL/Hexahedral_meshing/Tetrahedral_mesh.h>
#include <CGAL/Hexahedral_meshing/singularity_graph.h>

#include <Eigen/Geometry>

#include <random>

namespace hm_test {

inline Eigen::Matrix3d random_rotation(std::mt19937& rng)
{
  std::normal_distribution<double> n(0, 1);
  Eigen::Quaterniond q(n(rng), n(rng), n(rng), n(rng));
  q.normalize();
  return q.toRotationMatrix();
}

// The cube [0,n]^3 split into 6 tets per unit cube (Kuhn subdivision: conforming, every
// cell positively oriented), points rotated by Q; not prepared.
inline CGAL::Hexahedral_meshing::Tetrahedral_mesh kuhn_cube_raw(int n,
                                                              const Eigen::Matrix3d& Q = Eigen::Matrix3d::Identity())
{
  CGAL::Hexahedral_meshing::Tetrahedral_mesh m;
  auto id = [n](int i, int j, int k) { return (i * (n + 1) + j) * (n + 1) + k; };
  for(int i = 0; i <= n; ++i)
    for(int j = 0; j <= n; ++j)
      for(int k = 0; k <= n; ++k)
      {
        const Eigen::Vector3d p = Q * Eigen::Vector3d(i, j, k);
        m.points.emplace_back(p[0], p[1], p[2]);
      }
  static const int perms[6][3] = {{0, 1, 2}, {0, 2, 1}, {1, 0, 2}, {1, 2, 0}, {2, 0, 1}, {2, 1, 0}};
  for(int i = 0; i < n; ++i)
    for(int j = 0; j < n; ++j)
      for(int k = 0; k < n; ++k)
        for(const auto& p : perms)
        {
          int c[3] = {i, j, k};
          std::array<int, 4> t;
          t[0] = id(c[0], c[1], c[2]);
          for(int s = 0; s < 3; ++s)
          {
            c[p[s]] += 1;
            t[s + 1] = id(c[0], c[1], c[2]);
          }
          m.cells.push_back(t);
        }
  return m;
}

// the same, prepared, with the frame field Q (aligned to the cube) and its matchings
inline CGAL::Hexahedral_meshing::Tetrahedral_mesh kuhn_cube(int n, const Eigen::Matrix3d& Q = Eigen::Matrix3d::Identity())
{
  CGAL::Hexahedral_meshing::Tetrahedral_mesh m = kuhn_cube_raw(n, Q);
  CGAL::Hexahedral_meshing::prepare_tetrahedral_mesh(m);
  m.frames.assign(m.cells.size(), Q);
  CGAL::Hexahedral_meshing::compute_matchings(m);
  return m;
}

} // namespace hm_test

#endif // HEXAHEDRAL_MESHING_TEST_MESHES_H

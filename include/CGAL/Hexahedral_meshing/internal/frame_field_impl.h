// Copyright (c) 2026 The Hexahedral_meshing developers.
// This file is part of the Hexahedral_meshing package for CGAL.
// SPDX-License-Identifier: GPL-3.0-or-later OR LicenseRef-Commercial
//
// Implementation of <CGAL/Hexahedral_meshing/frame_field.h>.

#ifndef CGAL_HEXAHEDRAL_MESHING_INTERNAL_FRAME_FIELD_IMPL_H
#define CGAL_HEXAHEDRAL_MESHING_INTERNAL_FRAME_FIELD_IMPL_H

#include <CGAL/Hexahedral_meshing/frame_field.h>
#include <CGAL/Hexahedral_meshing/internal/spherical_harmonics.h>
#include <CGAL/Hexahedral_meshing/internal/parallel.h>
#include <CGAL/Hexahedral_meshing/internal/block_conjugate_gradients.h>
#include <CGAL/Hexahedral_meshing/internal/io_utils.h>

#include <CGAL/Real_timer.h>

#include <Eigen/SVD>

#include <algorithm>
#include <cmath>
#include <map>
#include <sstream>

namespace CGAL {
namespace Hexahedral_meshing {
namespace internal {

inline Eigen::Vector3d to_eigen(const Point_3& p) { return Eigen::Vector3d(p.x(), p.y(), p.z()); }

// Geometry shared by the field computation and its evaluation: dual-graph weights
// area/distance of the interior facets, outward unit normals and areas of the facets.
struct Frame_geometry
{
  std::vector<std::array<double, 4> > weight; // 0 on boundary facets
  std::vector<std::array<Eigen::Vector3d, 4> > normal;
  std::vector<std::array<double, 4> > area;
  std::vector<double> scale; // a length per cell, ~ the weights of a regular tet
  std::vector<double> volume;

  explicit Frame_geometry(const Tetrahedral_mesh& m)
  {
    const std::size_t n = m.cells.size();
    weight.resize(n);
    normal.resize(n);
    area.resize(n);
    scale.resize(n);
    volume.resize(n);
    std::vector<Eigen::Vector3d> centroid(n);
    for(std::size_t c = 0; c < n; ++c)
    {
      Eigen::Vector3d s = Eigen::Vector3d::Zero();
      for(int v : m.cells[c]) s += to_eigen(m.points[v]);
      centroid[c] = s / 4.;
    }
    parallel_for_each_index(n, [&](std::size_t c) {
      for(int i = 0; i < 4; ++i)
      {
        const std::array<int, 3> f = m.facet(int(c), i);
        const Eigen::Vector3d a = to_eigen(m.points[f[0]]), b = to_eigen(m.points[f[1]]), d = to_eigen(m.points[f[2]]);
        const Eigen::Vector3d cr = (b - a).cross(d - a);
        const double l = cr.norm();
        area[c][i] = 0.5 * l;
        normal[c][i] = l > 0 ? Eigen::Vector3d(cr / l) : Eigen::Vector3d::Zero();
        const int nb = m.neighbors[c][i];
        weight[c][i] = 0;
        if(nb >= 0)
        {
          const double dist = (centroid[c] - centroid[nb]).norm();
          weight[c][i] = area[c][i] / (std::max)(dist, 1e-12 * std::sqrt(area[c][i]) + 1e-300);
        }
      }
      const auto& t = m.cells[c];
      const double vol = std::abs((to_eigen(m.points[t[1]]) - to_eigen(m.points[t[0]]))
                                    .dot((to_eigen(m.points[t[2]]) - to_eigen(m.points[t[0]]))
                                           .cross(to_eigen(m.points[t[3]]) - to_eigen(m.points[t[0]])))) / 6.;
      volume[c] = vol;
      scale[c] = 2.16 * std::cbrt(vol);
    });
  }
};

inline double frame_energy(const Tetrahedral_mesh& m, const Frame_geometry& g, const std::vector<SH9>& q,
                           double* total_weight = nullptr)
{
  const double e = deterministic_sum(m.cells.size(), [&](std::size_t c) {
    double s = 0;
    for(int i = 0; i < 4; ++i)
    {
      const int n = m.neighbors[c][i];
      if(n > int(c)) s += g.weight[c][i] * (q[c] - q[n]).squaredNorm();
    }
    return s;
  });
  if(total_weight)
    *total_weight = deterministic_sum(m.cells.size(), [&](std::size_t c) {
      double s = 0;
      for(int i = 0; i < 4; ++i)
        if(m.neighbors[c][i] > int(c)) s += g.weight[c][i];
      return s;
    });
  return e;
}

// The frame of a sharp feature edge: one axis along its tangent, the others as close as
// possible to the normals of the two surface patches (the 4-fold circular mean of their
// angles about the tangent).
inline Eigen::Matrix3d feature_edge_frame(const Eigen::Vector3d& tangent, const std::vector<Eigen::Vector3d>& normals)
{
  const Eigen::Vector3d t = tangent.normalized();
  Eigen::Vector3d h = std::abs(t[0]) < 0.6 ? Eigen::Vector3d::UnitX() : Eigen::Vector3d::UnitY();
  const Eigen::Vector3d b1 = (h - h.dot(t) * t).normalized(), b2 = t.cross(b1);
  double sc = 0, ss = 0;
  for(const Eigen::Vector3d& n : normals)
  {
    const double th = std::atan2(n.dot(b2), n.dot(b1));
    sc += std::cos(4 * th);
    ss += std::sin(4 * th);
  }
  const double phi = 0.25 * std::atan2(ss, sc);
  Eigen::Matrix3d F;
  F.col(0) = t;
  F.col(1) = std::cos(phi) * b1 + std::sin(phi) * b2;
  F.col(2) = t.cross(F.col(1));
  return F;
}

inline double misalignment_deg(const Eigen::Matrix3d& F, const Eigen::Vector3d& n)
{
  const double c = (std::max)({std::abs(F.col(0).dot(n)), std::abs(F.col(1).dot(n)), std::abs(F.col(2).dot(n))});
  return std::acos((std::min)(1., c)) * 180. / CGAL_PI;
}

} // namespace internal

CGAL_HM_INLINE void evaluate_frame_field(const Tetrahedral_mesh& m, Frame_field_info& info)
{
  using namespace internal;
  CGAL_precondition(m.frames.size() == m.cells.size());
  Frame_geometry g(m);
  std::vector<SH9> q(m.cells.size());
  parallel_for_each_index(m.cells.size(), [&](std::size_t c) { q[c] = sh_of_frame(m.frames[c]); });
  double w = 0;
  const double e = frame_energy(m, g, q, &w);
  info.energy = w > 0 ? e / w : 0;
  double sum = 0, mx = 0;
  std::size_t nb = 0;
  for(std::size_t c = 0; c < m.cells.size(); ++c)
    for(int i = 0; i < 4; ++i)
      if(m.neighbors[c][i] < 0)
      {
        const double a = misalignment_deg(m.frames[c], g.normal[c][i]);
        sum += a;
        mx = (std::max)(mx, a);
        ++nb;
      }
  info.misalignment_mean_deg = nb ? sum / double(nb) : 0;
  info.misalignment_max_deg = mx;
}

CGAL_HM_INLINE void compute_frame_field(Tetrahedral_mesh& m, const Frame_field_options& o, Frame_field_info* info_ptr)
{
  using namespace internal;
  Frame_field_info local;
  Frame_field_info& info = info_ptr ? *info_ptr : local;
  CGAL::Real_timer timer;
  timer.start();
  const std::size_t n = m.cells.size();
  if(n == 0) throw Error(INVALID_ARGUMENT, "compute_frame_field: empty mesh");
  if(m.neighbors.size() != n) throw Error(INVALID_ARGUMENT, "compute_frame_field: the adjacency is not built");
  if(!(o.boundary_weight > 0)) throw Error(INVALID_ARGUMENT, "compute_frame_field: boundary weight must be positive");
  if(o.smoothing_iterations < 0) throw Error(INVALID_ARGUMENT, "compute_frame_field: negative number of iterations");
  if(o.diffusion_steps < 0) throw Error(INVALID_ARGUMENT, "compute_frame_field: negative number of diffusion steps");
  const Frame_geometry g(m);

  // --- constraints per cell
  enum Kind : char { FREE = 0, NORMAL = 1, FEATURE = 2 };
  std::vector<char> kind(n, FREE);
  std::vector<int> slot(n, -1);
  std::vector<SH_normal_circle> circles;
  std::vector<Eigen::Matrix3d> hard_frame;
  std::vector<SH9> hard_q;
  std::vector<double> lambda(n, 0.);
  // the normals of the two patches at every feature edge
  std::map<std::array<int, 2>, std::vector<Eigen::Vector3d> > feature_normals;
  if(o.align_to_features)
    for(std::size_t c = 0; c < n; ++c)
      for(int i = 0; i < 4; ++i)
        if(m.neighbors[c][i] < 0)
        {
          const std::array<int, 3> f = m.facet(int(c), i);
          for(int k = 0; k < 3; ++k)
          {
            const int a = f[k], b = f[(k + 1) % 3];
            if(m.is_feature_edge(a, b)) feature_normals[{{std::min(a, b), std::max(a, b)}}].push_back(g.normal[c][i]);
          }
        }
  static const int cell_edges[6][2] = {{0, 1}, {0, 2}, {0, 3}, {1, 2}, {1, 3}, {2, 3}};
  auto add_hard = [&](std::size_t c, const Eigen::Matrix3d& F, double items) {
    kind[c] = FEATURE;
    slot[c] = int(hard_frame.size());
    hard_frame.push_back(F);
    hard_q.push_back(sh_of_frame(F));
    lambda[c] = o.boundary_weight * g.scale[c] * items;
  };
  for(std::size_t c = 0; c < n; ++c)
  {
    const auto& t = m.cells[c];
    // the cell's own boundary facets (normals and areas)
    std::vector<Eigen::Vector3d> own;
    std::vector<double> own_area;
    for(int i = 0; i < 4; ++i)
      if(m.neighbors[c][i] < 0 && g.area[c][i] > 0 && g.normal[c][i].squaredNorm() > 0.5)
      {
        own.push_back(g.normal[c][i]);
        own_area.push_back(g.area[c][i]);
      }
    // a sharp edge of the cell: one axis along it; the rotation about it fitted to the
    // cell's own boundary facets if it has some (they are then exactly aligned when they
    // contain the edge), to the normals of the two patches otherwise
    std::vector<Eigen::Matrix3d> edge_frames;
    if(o.align_to_features)
      for(const auto& e : cell_edges)
      {
        const int a = t[e[0]], b = t[e[1]];
        auto it = feature_normals.find({{std::min(a, b), std::max(a, b)}});
        if(it == feature_normals.end()) continue;
        edge_frames.push_back(feature_edge_frame(to_eigen(m.points[b]) - to_eigen(m.points[a]),
                                                 own.empty() ? it->second : own));
      }
    if(!edge_frames.empty())
    {
      Eigen::Matrix3d F = edge_frames.front();
      if(edge_frames.size() > 1)
      {
        SH9 s = SH9::Zero();
        for(const auto& ef : edge_frames) s += sh_of_frame(ef);
        F = sh_project(s, F);
      }
      add_hard(c, F, double(edge_frames.size()));
      continue;
    }
    if(own.empty()) continue;
    // several boundary facets: an axis along their normals if these agree up to sign (a
    // thin plate has opposite normals on its two sides), else the frame that fits the
    // two most different normals
    std::size_t ref = 0;
    for(std::size_t k = 1; k < own.size(); ++k) if(own_area[k] > own_area[ref]) ref = k;
    Eigen::Vector3d avg = Eigen::Vector3d::Zero();
    for(std::size_t k = 0; k < own.size(); ++k) avg += own_area[k] * (own[k].dot(own[ref]) < 0 ? -own[k] : own[k]);
    avg.normalize();
    double spread = 1;
    std::size_t far = ref;
    for(std::size_t k = 0; k < own.size(); ++k)
    {
      const double d = std::abs(own[k].dot(avg));
      if(d < spread) { spread = d; far = k; }
    }
    const Eigen::Vector3d axis = own[ref].cross(own[far]);
    if(spread > std::cos(25. * CGAL_PI / 180.) || axis.norm() < 1e-9)
    {
      kind[c] = NORMAL;
      slot[c] = int(circles.size());
      circles.emplace_back(avg);
      lambda[c] = o.boundary_weight * g.scale[c] * double(own.size());
    }
    else
      add_hard(c, feature_edge_frame(axis, own), double(own.size()));
  }
  info.feature_cells = hard_frame.size();
  info.boundary_cells = circles.size();
  info.free_cells = n - hard_frame.size() - circles.size();

  // --- breadth-first order from the constrained cells: warm start and projection order
  std::vector<int> order, parent(n, -2);
  order.reserve(n);
  for(std::size_t c = 0; c < n; ++c)
    if(kind[c] != FREE) { parent[c] = -1; order.push_back(int(c)); }
  if(order.empty()) { parent[0] = -1; order.push_back(0); } // cannot happen for a closed boundary
  for(std::size_t k = 0; k < order.size(); ++k)
  {
    const int c = order[k];
    for(int nb : m.neighbors[c])
      if(nb >= 0 && parent[nb] == -2) { parent[nb] = c; order.push_back(nb); }
  }
  for(std::size_t c = 0; c < n; ++c)
    if(parent[c] == -2) throw Error(INVALID_ARGUMENT, "compute_frame_field: the mesh is not connected");

  // --- linear least squares in spherical-harmonic space: (L (x) I_9 + B) q = b, by PCG.
  // The same solver runs the diffusion steps below, (mass M + tau (L + B)) q = M q0 + tau b.
  std::vector<double> diag(n);
  const std::vector<double>& vol = g.volume;
  for(std::size_t c = 0; c < n; ++c) diag[c] = g.weight[c][0] + g.weight[c][1] + g.weight[c][2] + g.weight[c][3];
  double mass = 0, tau = 1;
  auto apply_B = [&](std::size_t c, const SH9& x) -> SH9 {
    if(kind[c] == FEATURE) return lambda[c] * x;
    if(kind[c] == NORMAL)
    {
      const SH_normal_circle& k = circles[slot[c]];
      const double s = 1. / k.v1.squaredNorm();
      return lambda[c] * (x - s * (k.v1 * k.v1.dot(x) + k.v2 * k.v2.dot(x)));
    }
    return SH9::Zero();
  };
  auto apply_A = [&](const std::vector<SH9>& x, std::vector<SH9>& y) {
    parallel_for_each_index(n, [&](std::size_t c) {
      SH9 r = (mass * vol[c] + tau * diag[c]) * x[c] + tau * apply_B(c, x[c]);
      for(int i = 0; i < 4; ++i)
      {
        const int nb = m.neighbors[c][i];
        if(nb >= 0) r -= tau * g.weight[c][i] * x[nb];
      }
      y[c] = r;
    });
  };
  auto precondition = [&](const std::vector<SH9>& r, std::vector<SH9>& z) {
    parallel_for_each_index(n, [&](std::size_t c) {
      const double d = (std::max)(mass * vol[c] + tau * diag[c], 1e-300);
      if(kind[c] == FREE) z[c] = r[c] / d;
      else if(kind[c] == FEATURE) z[c] = r[c] / (d + tau * lambda[c]);
      else
      {
        const SH_normal_circle& k = circles[slot[c]];
        const double s = 1. / k.v1.squaredNorm();
        const SH9 perp = s * (k.v1 * k.v1.dot(r[c]) + k.v2 * k.v2.dot(r[c])); // (I - P) r
        z[c] = (r[c] - perp) / (d + tau * lambda[c]) + perp / d;
      }
    });
  };
  auto dot = [&](const std::vector<SH9>& a, const std::vector<SH9>& b) {
    return deterministic_sum(n, [&](std::size_t c) { return a[c].dot(b[c]); });
  };
  std::vector<SH9> b_constraints(n), b(n), x(n);
  for(std::size_t c = 0; c < n; ++c)
  {
    if(kind[c] == FEATURE) b_constraints[c] = lambda[c] * hard_q[slot[c]];
    else if(kind[c] == NORMAL) b_constraints[c] = apply_B(c, circles[slot[c]].u);
    else b_constraints[c] = SH9::Zero();
  }
  // preconditioned CG from the current x; returns the iterations
  double tolerance = o.cg_tolerance;
  auto solve = [&](double& rel) {
    return block_conjugate_gradients(x, b, apply_A, precondition, dot, tolerance, o.cg_max_iterations, &rel);
  };
  b = b_constraints;
  // warm start: every cell takes the target of the constrained cell it was reached from
  for(int c : order)
  {
    if(kind[c] == FEATURE) x[c] = hard_q[slot[c]];
    else if(kind[c] == NORMAL) x[c] = sh_of_frame(circles[slot[c]].frame(0.));
    else x[c] = x[parent[c]];
  }
  info.cg_iterations = solve(info.cg_relative_residual);
  info.seconds_linear = timer.time();

  // --- projection to frames that satisfy their constraint exactly
  m.frames.assign(n, Eigen::Matrix3d::Identity());
  std::vector<SH9> q(n);
  for(int c : order)
  {
    if(kind[c] == FEATURE) m.frames[c] = hard_frame[slot[c]];
    else if(kind[c] == NORMAL) m.frames[c] = circles[slot[c]].closest(x[c]);
    else m.frames[c] = sh_project(x[c], m.frames[parent[c]]);
    q[c] = sh_of_frame(m.frames[c]);
  }
  double wsum = 0;
  info.energy_linear = frame_energy(m, g, q, &wsum) / (wsum > 0 ? wsum : 1);
  info.energy_diffusion = info.energy_linear;

  // --- diffusion and projection (MBO): the linear solution shrinks toward 0 where the
  // boundary frames disagree, and projecting it puts singularities where it is small.
  // Diffusing the projected frames for a time tau and projecting again, tau shrinking
  // from a tenth of the diagonal squared to a few cells, lets the frames' own structure
  // (unit-norm frames) rather than the linear solution's decay decide.
  if(o.diffusion_steps > 0)
  {
    double mean_scale = 0;
    for(std::size_t c = 0; c < n; ++c) mean_scale += g.scale[c];
    mean_scale /= double(n);
    const double diagonal = m.bbox_diagonal();
    const double l0 = 0.1 * diagonal, l1 = 2 * mean_scale;
    mass = 1;
    // each step is followed by a projection: a loose solve is enough
    tolerance = (std::max)(o.cg_tolerance, 1e-3);
    for(int k = 0; k < o.diffusion_steps; ++k)
    {
      const double t = o.diffusion_steps > 1 ? double(k) / (o.diffusion_steps - 1) : 1.;
      const double l = l0 * std::pow(l1 / l0, t);
      tau = l * l;
      parallel_for_each_index(n, [&](std::size_t c) {
        b[c] = vol[c] * q[c] + tau * b_constraints[c];
        x[c] = q[c];
      });
      double rel;
      info.cg_iterations += solve(rel);
      for(int c : order)
      {
        if(kind[c] == FEATURE) continue;
        if(kind[c] == NORMAL) m.frames[c] = circles[slot[c]].closest(x[c]);
        else m.frames[c] = sh_project(x[c], m.frames[c], 8); // warm: the current frame is close
        q[c] = sh_of_frame(m.frames[c]);
      }
    }
    info.energy_diffusion = frame_energy(m, g, q) / (wsum > 0 ? wsum : 1);
  }

  // --- nonlinear refinement: Gauss-Seidel sweeps, constraints exact
  double energy = info.energy_diffusion;
  for(int sweep = 0; sweep < o.smoothing_iterations; ++sweep)
  {
    for(int c : order)
    {
      if(kind[c] == FEATURE) continue;
      SH9 avg = SH9::Zero();
      for(int i = 0; i < 4; ++i)
      {
        const int nb = m.neighbors[c][i];
        if(nb >= 0) avg += g.weight[c][i] * q[nb];
      }
      if(kind[c] == NORMAL) m.frames[c] = circles[slot[c]].closest(avg);
      else m.frames[c] = sh_project(avg, m.frames[c], 4);
      q[c] = sh_of_frame(m.frames[c]);
    }
    const double e = frame_energy(m, g, q) / (wsum > 0 ? wsum : 1);
    const bool converged = energy - e < 1e-4 * energy;
    energy = e;
    info.smoothing_sweeps = sweep + 1;
    if(converged) break;
  }
  info.seconds_smoothing = timer.time() - info.seconds_linear;
  evaluate_frame_field(m, info);
  info.seconds = timer.time();
}

CGAL_HM_INLINE void set_frame_field(Tetrahedral_mesh& m, const std::vector<Eigen::Matrix3d>& frames)
{
  if(frames.size() != m.cells.size())
    throw Error(INVALID_ARGUMENT, "frame field has " + std::to_string(frames.size()) + " frames for " +
                std::to_string(m.cells.size()) + " cells");
  std::vector<Eigen::Matrix3d> f(frames.size());
  for(std::size_t c = 0; c < frames.size(); ++c)
  {
    const Eigen::Matrix3d& F = frames[c];
    if(!F.allFinite()) throw Error(INVALID_ARGUMENT, "frame " + std::to_string(c) + " is not finite");
    if((F.transpose() * F - Eigen::Matrix3d::Identity()).norm() > 1e-3 || F.determinant() <= 0)
      throw Error(INVALID_ARGUMENT, "frame " + std::to_string(c) + " is not a rotation (orthonormal, det +1)");
    Eigen::JacobiSVD<Eigen::Matrix3d> svd(F, Eigen::ComputeFullU | Eigen::ComputeFullV);
    f[c] = svd.matrixU() * svd.matrixV().transpose();
  }
  m.frames.swap(f);
}

namespace IO {

CGAL_HM_INLINE void read_frame_field(const std::string& filename, Tetrahedral_mesh& m)
{
  using namespace Hexahedral_meshing::internal;
  const std::string text = read_whole_file(filename);
  Text_cursor cur(text);
  std::string_view line, tok[9];
  std::vector<Eigen::Matrix3d> frames;
  frames.reserve(m.cells.size());
  while(cur.next_line(line))
  {
    if(frames.size() >= m.cells.size())
      throw Error(PARSE_ERROR, filename + ": more frames than the " + std::to_string(m.cells.size()) + " cells");
    if(split_tokens(line, tok) != 9)
      throw Error(PARSE_ERROR, filename + ": line " + std::to_string(cur.line_number()) + ": a frame needs 9 numbers");
    Eigen::Matrix3d F;
    for(int k = 0; k < 9; ++k)
      if(!parse_double(tok[k], F(k / 3, k % 3)))
        throw Error(PARSE_ERROR, filename + ": line " + std::to_string(cur.line_number()) + ": invalid number");
    frames.push_back(F);
  }
  try
  {
    set_frame_field(m, frames);
  }
  catch(const Error& e)
  {
    throw Error(e.code(), filename + ": " + e.what());
  }
}

CGAL_HM_INLINE void write_frame_field(const std::string& filename, const Tetrahedral_mesh& m)
{
  std::string out;
  out += "# frame field: one frame per cell, row by row (columns are U, V, W)\n";
  for(const Eigen::Matrix3d& F : m.frames)
  {
    for(int k = 0; k < 9; ++k)
    {
      if(k) out += ' ';
      char buf[32];
      auto r = std::to_chars(buf, buf + sizeof(buf), F(k / 3, k % 3));
      out.append(buf, r.ptr);
    }
    out += '\n';
  }
  Hexahedral_meshing::internal::write_file_atomically(filename, out);
}

} // namespace IO
} // namespace Hexahedral_meshing
} // namespace CGAL

#endif // CGAL_HEXAHEDRAL_MESHING_INTERNAL_FRAME_FIELD_IMPL_H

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

#include <CGAL/Real_timer.h>

#include <Eigen/SVD>

#include <algorithm>
#include <functional>
#include <limits>
#include <queue>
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

namespace internal {

// What each cell's frame is held to: nothing, a boundary normal (a circle of frames), or a
// whole frame (a sharp edge, or boundary facets whose normals disagree); the weight lambda
enum Frame_constraint_kind : char { FREE_FRAME = 0, NORMAL_FRAME = 1, FEATURE_FRAME = 2 };
struct Frame_constraints
{
  std::vector<char> kind;
  std::vector<int> slot; // index into circles or hard_frame
  std::vector<SH_normal_circle> circles;
  std::vector<Eigen::Matrix3d> hard_frame;
  std::vector<SH9> hard_q;
  std::vector<double> lambda;
  // cells in breadth-first order from the constrained ones, each with the cell it was
  // reached from (-1 for the constrained ones): warm start and projection order
  std::vector<int> order, parent;
};

// the normals of the two patches at every feature edge
typedef std::map<std::array<int, 2>, std::vector<Eigen::Vector3d> > Feature_normals;
inline Feature_normals feature_edge_normals(const Tetrahedral_mesh& m, const Frame_geometry& g)
{
  Feature_normals feature_normals;
  for(std::size_t c = 0; c < m.cells.size(); ++c)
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
  return feature_normals;
}

// Which feature chains the field crosses with two hexes (see
// `Frame_field_options::two_hex_flat_chains`): the chains are unions of feature edges
// through the vertices with exactly two of them (corners included, so that a hard part and
// a soft part of one chain do not meet: that junction would be a crease end)
inline std::size_t mark_two_hex_chains(Tetrahedral_mesh& m, const Feature_normals& normals)
{
  const std::size_t n = m.feature_edges.size();
  m.two_hex_feature_edges.clear();
  std::size_t number = 0;
  const std::vector<int> chain = feature_edge_chains(m, true, &number);
  // the angle between the two sides' normals, integrated along each chain
  std::vector<double> angle(number, 0), length(number, 0);
  for(std::size_t e = 0; e < n; ++e)
  {
    const auto it = normals.find(m.feature_edges[e]);
    if(it == normals.end() || it->second.size() != 2) continue;
    const double l = (to_eigen(m.points[m.feature_edges[e][0]]) - to_eigen(m.points[m.feature_edges[e][1]])).norm();
    angle[chain[e]] += l * std::acos((std::max)(-1., (std::min)(1., it->second[0].dot(it->second[1]))));
    length[chain[e]] += l;
  }
  std::vector<char> flat(number, 0);
  for(std::size_t c = 0; c < number; ++c) flat[c] = length[c] > 0 && angle[c] / length[c] < 0.25 * CGAL_PI;
  for(std::size_t e = 0; e < n; ++e)
    if(flat[chain[e]]) m.two_hex_feature_edges.push_back(m.feature_edges[e]); // sorted, as feature_edges
  return std::size_t(std::count(flat.begin(), flat.end(), char(1)));
}

inline Frame_constraints frame_constraints(const Tetrahedral_mesh& m, const Frame_geometry& g, const Frame_field_options& o,
                                           const Feature_normals& normals)
{
  const std::size_t n = m.cells.size();
  Frame_constraints k;
  k.kind.assign(n, FREE_FRAME);
  k.slot.assign(n, -1);
  k.lambda.assign(n, 0.);
  Feature_normals feature_normals = normals;
  const Boundary_normal_targets targets = boundary_normal_targets(m);
  // a two-hex edge's frame: an axis along the bisector of its sides' normals
  for(std::size_t e = 0; e < m.two_hex_feature_edges.size(); ++e)
    if(targets.bisector[e].squaredNorm() > 0) feature_normals[m.two_hex_feature_edges[e]] = {targets.bisector[e]};
  static const int cell_edges[6][2] = {{0, 1}, {0, 2}, {0, 3}, {1, 2}, {1, 3}, {2, 3}};
  auto add_hard = [&](std::size_t c, const Eigen::Matrix3d& F, double items) {
    k.kind[c] = FEATURE_FRAME;
    k.slot[c] = int(k.hard_frame.size());
    k.hard_frame.push_back(F);
    k.hard_q.push_back(sh_of_frame(F));
    k.lambda[c] = o.boundary_weight * g.scale[c] * items;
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
        own.push_back(targets(int(c), i, g.normal[c][i]));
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
        const bool two_hex = m.is_two_hex_feature_edge(a, b);
        edge_frames.push_back(feature_edge_frame(to_eigen(m.points[b]) - to_eigen(m.points[a]),
                                                 own.empty() || two_hex ? it->second : own));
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
    for(std::size_t j = 1; j < own.size(); ++j) if(own_area[j] > own_area[ref]) ref = j;
    Eigen::Vector3d avg = Eigen::Vector3d::Zero();
    for(std::size_t j = 0; j < own.size(); ++j) avg += own_area[j] * (own[j].dot(own[ref]) < 0 ? -own[j] : own[j]);
    avg.normalize();
    double spread = 1;
    std::size_t far = ref;
    for(std::size_t j = 0; j < own.size(); ++j)
    {
      const double d = std::abs(own[j].dot(avg));
      if(d < spread) { spread = d; far = j; }
    }
    const Eigen::Vector3d axis = own[ref].cross(own[far]);
    if(spread > std::cos(25. * CGAL_PI / 180.) || axis.norm() < 1e-9)
    {
      k.kind[c] = NORMAL_FRAME;
      k.slot[c] = int(k.circles.size());
      k.circles.emplace_back(avg);
      k.lambda[c] = o.boundary_weight * g.scale[c] * double(own.size());
    }
    else
      add_hard(c, feature_edge_frame(axis, own), double(own.size()));
  }
  // breadth-first order from the constrained cells
  k.parent.assign(n, -2);
  k.order.reserve(n);
  for(std::size_t c = 0; c < n; ++c)
    if(k.kind[c] != FREE_FRAME) { k.parent[c] = -1; k.order.push_back(int(c)); }
  if(k.order.empty()) { k.parent[0] = -1; k.order.push_back(0); } // cannot happen for a closed boundary
  for(std::size_t j = 0; j < k.order.size(); ++j)
  {
    const int c = k.order[j];
    for(int nb : m.neighbors[c])
      if(nb >= 0 && k.parent[nb] == -2) { k.parent[nb] = c; k.order.push_back(nb); }
  }
  for(std::size_t c = 0; c < n; ++c)
    if(k.parent[c] == -2) throw Error(INVALID_ARGUMENT, "compute_frame_field: the mesh is not connected");
  return k;
}

// The linear system in spherical-harmonic space, (mass M + tau (L + B)) q = mass M q0 +
// tau b: with mass 0 and tau 1 the least squares (L (x) I_9 + B) q = b, else a diffusion
// step of time tau.  Solved by block-preconditioned conjugate gradients from `x`.
class Frame_field_system
{
public:
  Frame_field_system(const Tetrahedral_mesh& m, const Frame_geometry& g, const Frame_constraints& k)
    : m_(m), g_(g), k_(k), n_(m.cells.size()), diag_(n_)
  {
    for(std::size_t c = 0; c < n_; ++c) diag_[c] = g.weight[c][0] + g.weight[c][1] + g.weight[c][2] + g.weight[c][3];
    b_constraints.resize(n_);
    for(std::size_t c = 0; c < n_; ++c)
    {
      if(k.kind[c] == FEATURE_FRAME) b_constraints[c] = k.lambda[c] * k.hard_q[k.slot[c]];
      else if(k.kind[c] == NORMAL_FRAME) b_constraints[c] = apply_B(c, k.circles[k.slot[c]].u);
      else b_constraints[c] = SH9::Zero();
    }
  }

  double mass = 0, tau = 1;
  std::vector<SH9> b_constraints; // the constraints' right-hand side

  // CG on x with right-hand side b to `tolerance`; returns the iterations
  int solve(std::vector<SH9>& x, const std::vector<SH9>& b, double tolerance, int max_iterations, double& rel) const
  {
    auto apply_A = [&](const std::vector<SH9>& v, std::vector<SH9>& y) {
      parallel_for_each_index(n_, [&](std::size_t c) {
        SH9 r = (mass * g_.volume[c] + tau * diag_[c]) * v[c] + tau * apply_B(c, v[c]);
        for(int i = 0; i < 4; ++i)
        {
          const int nb = m_.neighbors[c][i];
          if(nb >= 0) r -= tau * g_.weight[c][i] * v[nb];
        }
        y[c] = r;
      });
    };
    auto precondition = [&](const std::vector<SH9>& r, std::vector<SH9>& z) {
      parallel_for_each_index(n_, [&](std::size_t c) {
        const double d = (std::max)(mass * g_.volume[c] + tau * diag_[c], 1e-300);
        if(k_.kind[c] == FREE_FRAME) z[c] = r[c] / d;
        else if(k_.kind[c] == FEATURE_FRAME) z[c] = r[c] / (d + tau * k_.lambda[c]);
        else
        {
          const SH_normal_circle& ci = k_.circles[k_.slot[c]];
          const double s = 1. / ci.v1.squaredNorm();
          const SH9 perp = s * (ci.v1 * ci.v1.dot(r[c]) + ci.v2 * ci.v2.dot(r[c])); // (I - P) r
          z[c] = (r[c] - perp) / (d + tau * k_.lambda[c]) + perp / d;
        }
      });
    };
    auto dot = [&](const std::vector<SH9>& a, const std::vector<SH9>& b2) {
      return deterministic_sum(n_, [&](std::size_t c) { return a[c].dot(b2[c]); });
    };
    return block_conjugate_gradients(x, b, apply_A, precondition, dot, tolerance, max_iterations, &rel);
  }

private:
  SH9 apply_B(std::size_t c, const SH9& x) const
  {
    if(k_.kind[c] == FEATURE_FRAME) return k_.lambda[c] * x;
    if(k_.kind[c] == NORMAL_FRAME)
    {
      const SH_normal_circle& ci = k_.circles[k_.slot[c]];
      const double s = 1. / ci.v1.squaredNorm();
      return k_.lambda[c] * (x - s * (ci.v1 * ci.v1.dot(x) + ci.v2 * ci.v2.dot(x)));
    }
    return SH9::Zero();
  }

  const Tetrahedral_mesh& m_;
  const Frame_geometry& g_;
  const Frame_constraints& k_;
  std::size_t n_;
  std::vector<double> diag_;
};

// every cell's frame from its spherical-harmonic vector x, its constraint exact, in the
// constraints' order (a free cell's projection starts from `start(c)`), and q its vector
template <typename Start>
void project_frames(Tetrahedral_mesh& m, const Frame_constraints& k, const std::vector<SH9>& x, bool keep_hard,
                    int projection_steps, const Start& start, std::vector<SH9>& q)
{
  for(int c : k.order)
  {
    if(k.kind[c] == FEATURE_FRAME)
    {
      if(keep_hard) continue;
      m.frames[c] = k.hard_frame[k.slot[c]];
    }
    else if(k.kind[c] == NORMAL_FRAME) m.frames[c] = k.circles[k.slot[c]].closest(x[c]);
    else m.frames[c] = projection_steps > 0 ? sh_project(x[c], start(c), projection_steps) : sh_project(x[c], start(c));
    q[c] = sh_of_frame(m.frames[c]);
  }
}

// the largest distance from the boundary to a vertex, along the edges of the cells (a path of
// edges, so somewhat above the Euclidean distance): the solid's inscribed radius
inline double inscribed_radius(const Tetrahedral_mesh& m)
{
  const std::size_t nv = m.points.size();
  std::vector<std::vector<std::pair<int, double> > > adjacent(nv);
  for(const auto& t : m.cells)
    for(int i = 0; i < 4; ++i)
      for(int j = i + 1; j < 4; ++j)
      {
        const double length = std::sqrt(CGAL::squared_distance(m.points[t[i]], m.points[t[j]]));
        adjacent[t[i]].push_back({t[j], length});
        adjacent[t[j]].push_back({t[i], length});
      }
  std::vector<double> distance(nv, std::numeric_limits<double>::infinity());
  typedef std::pair<double, int> Entry;
  std::priority_queue<Entry, std::vector<Entry>, std::greater<Entry> > queue;
  for(std::size_t c = 0; c < m.cells.size(); ++c)
    for(int i = 0; i < 4; ++i)
      if(m.neighbors[c][i] < 0)
        for(int v : m.facet(int(c), i))
          if(distance[v] > 0) { distance[v] = 0; queue.push({0., v}); }
  double radius = 0;
  while(!queue.empty())
  {
    const Entry top = queue.top();
    queue.pop();
    if(top.first > distance[top.second]) continue;
    radius = (std::max)(radius, top.first);
    for(const auto& e : adjacent[top.second])
      if(top.first + e.second < distance[e.first])
      {
        distance[e.first] = top.first + e.second;
        queue.push({distance[e.first], e.first});
      }
  }
  return radius;
}

// diffusion and projection (MBO): the linear solution shrinks toward 0 where the boundary
// frames disagree, and projecting it puts singularities where it is small.  Diffusing the
// projected frames for a time tau and projecting again, tau shrinking from a first length
// to a few cells, lets the frames' own structure (unit-norm frames) rather than the linear
// solution's decay decide.  The first length: a tenth of the diagonal made the sphere
// mappable, but across a tube thinner than that it mixes frames from beyond the tube's
// walls and leaves where the tube's lines go to the tet mesh; a third of the inscribed
// radius keeps the sphere's tenth and diffuses a tube over its own width
inline void diffuse_frames(Tetrahedral_mesh& m, const Frame_geometry& g, const Frame_constraints& k,
                           Frame_field_system& S, const Frame_field_options& o, std::vector<SH9>& x,
                           std::vector<SH9>& q, Frame_field_info& info)
{
  const std::size_t n = m.cells.size();
  double mean_scale = 0;
  for(std::size_t c = 0; c < n; ++c) mean_scale += g.scale[c];
  mean_scale /= double(n);
  const double diagonal = m.bbox_diagonal();
  double l0 = 0.1 * diagonal;
  if(o.diffusion_start > 0 && o.diffusion_steps > 0)
  {
    const double radius = inscribed_radius(m);
    l0 = (std::min)(l0, o.diffusion_start * radius);
    info.inscribed_radius = radius / diagonal;
  }
  info.first_diffusion_length = l0 / diagonal;
  const double l1 = 2 * mean_scale;
  S.mass = 1;
  // each step is followed by a projection: a loose solve is enough
  const double tolerance = (std::max)(o.cg_tolerance, 1e-3);
  std::vector<SH9> b(n);
  for(int step = 0; step < o.diffusion_steps; ++step)
  {
    const double t = o.diffusion_steps > 1 ? double(step) / (o.diffusion_steps - 1) : 1.;
    const double l = l0 * std::pow(l1 / l0, t);
    S.tau = l * l;
    parallel_for_each_index(n, [&](std::size_t c) {
      b[c] = g.volume[c] * q[c] + S.tau * S.b_constraints[c];
      x[c] = q[c];
    });
    double rel;
    info.cg_iterations += S.solve(x, b, tolerance, o.cg_max_iterations, rel);
    // warm: the current frame is close
    project_frames(m, k, x, true, 8, [&](int c) { return m.frames[c]; }, q);
  }
}

// nonlinear refinement: Gauss-Seidel sweeps, constraints exact, until the energy drops by
// less than 1e-4 of itself
inline void smooth_frames(Tetrahedral_mesh& m, const Frame_geometry& g, const Frame_constraints& k,
                          const Frame_field_options& o, double wsum, std::vector<SH9>& q, Frame_field_info& info)
{
  double energy = info.energy_diffusion;
  for(int sweep = 0; sweep < o.smoothing_iterations; ++sweep)
  {
    for(int c : k.order)
    {
      if(k.kind[c] == FEATURE_FRAME) continue;
      SH9 avg = SH9::Zero();
      for(int i = 0; i < 4; ++i)
      {
        const int nb = m.neighbors[c][i];
        if(nb >= 0) avg += g.weight[c][i] * q[nb];
      }
      if(k.kind[c] == NORMAL_FRAME) m.frames[c] = k.circles[k.slot[c]].closest(avg);
      else m.frames[c] = sh_project(avg, m.frames[c], 4);
      q[c] = sh_of_frame(m.frames[c]);
    }
    const double e = frame_energy(m, g, q) / (wsum > 0 ? wsum : 1);
    const bool converged = energy - e < 1e-4 * energy;
    energy = e;
    info.smoothing_sweeps = sweep + 1;
    if(converged) break;
  }
}

} // namespace internal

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
  if(!(o.diffusion_start >= 0) || !std::isfinite(o.diffusion_start))
    throw Error(INVALID_ARGUMENT, "compute_frame_field: diffusion_start must be a finite number >= 0");
  const Frame_geometry g(m);
  m.two_hex_feature_edges.clear();
  Feature_normals normals; // the normals of the two sides of every feature edge
  if(o.align_to_features) normals = feature_edge_normals(m, g);
  if(o.align_to_features && o.two_hex_flat_chains) info.two_hex_chains = mark_two_hex_chains(m, normals);
  info.two_hex_feature_edges = m.two_hex_feature_edges.size();
  const Frame_constraints k = frame_constraints(m, g, o, normals);
  info.feature_cells = k.hard_frame.size();
  info.boundary_cells = k.circles.size();
  info.free_cells = n - k.hard_frame.size() - k.circles.size();

  // linear least squares, warm-started: every cell takes the target of the constrained
  // cell it was reached from
  Frame_field_system S(m, g, k);
  std::vector<SH9> x(n);
  for(int c : k.order)
  {
    if(k.kind[c] == FEATURE_FRAME) x[c] = k.hard_q[k.slot[c]];
    else if(k.kind[c] == NORMAL_FRAME) x[c] = sh_of_frame(k.circles[k.slot[c]].frame(0.));
    else x[c] = x[k.parent[c]];
  }
  info.cg_iterations = S.solve(x, S.b_constraints, o.cg_tolerance, o.cg_max_iterations, info.cg_relative_residual);
  info.seconds_linear = timer.time();

  // projection to frames that satisfy their constraint exactly
  m.frames.assign(n, Eigen::Matrix3d::Identity());
  std::vector<SH9> q(n);
  project_frames(m, k, x, false, 0, [&](int c) { return m.frames[k.parent[c]]; }, q);
  double wsum = 0;
  info.energy_linear = frame_energy(m, g, q, &wsum) / (wsum > 0 ? wsum : 1);
  info.energy_diffusion = info.energy_linear;
  if(o.diffusion_steps > 0)
  {
    diffuse_frames(m, g, k, S, o, x, q, info);
    info.energy_diffusion = frame_energy(m, g, q) / (wsum > 0 ? wsum : 1);
  }
  smooth_frames(m, g, k, o, wsum, q, info);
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

} // namespace Hexahedral_meshing
} // namespace CGAL

#endif // CGAL_HEXAHEDRAL_MESHING_INTERNAL_FRAME_FIELD_IMPL_H

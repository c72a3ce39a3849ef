// Copyright (c) 2026 The Hexahedral_meshing developers.
// This file is part of the Hexahedral_meshing package for CGAL.
// SPDX-License-Identifier: GPL-3.0-or-later OR LicenseRef-Commercial
//
// Implementation of <CGAL/Hexahedral_meshing/singularity_graph.h>.

#ifndef CGAL_HEXAHEDRAL_MESHING_INTERNAL_SINGULARITY_GRAPH_IMPL_H
#define CGAL_HEXAHEDRAL_MESHING_INTERNAL_SINGULARITY_GRAPH_IMPL_H

#include <CGAL/Hexahedral_meshing/singularity_graph.h>
#include <CGAL/Hexahedral_meshing/IO/hex_io.h>
#include <CGAL/Hexahedral_meshing/internal/parallel.h>

#include <Eigen/Geometry>

#include <algorithm>
#include <cstddef>
#include <cmath>
#include <limits>
#include <map>
#include <unordered_map>

namespace CGAL {
namespace Hexahedral_meshing {
namespace internal {

typedef Octahedral_group G;

inline Eigen::Vector3d eigen_point(const Point_3& p) { return Eigen::Vector3d(p.x(), p.y(), p.z()); }

// For the edge of local vertices (ia, ib) of a positively oriented cell, the other two
// local vertices (x, y) with (ia, ib, x, y) an even permutation, i.e.
// orientation(a, b, x, y) > 0: seen along a -> b, y follows x counter-clockwise.
inline void edge_side_vertices(int ia, int ib, int& x, int& y)
{
  int o[2], k = 0;
  for(int i = 0; i < 4; ++i)
    if(i != ia && i != ib) o[k++] = i;
  const int p[4] = {ia, ib, o[0], o[1]};
  int inversions = 0;
  for(int i = 0; i < 4; ++i)
    for(int j = i + 1; j < 4; ++j) inversions += p[i] > p[j];
  if(inversions % 2 == 0) { x = o[0]; y = o[1]; }
  else { x = o[1]; y = o[0]; }
}

// The cells around edge a -> b in counter-clockwise order (right-handed about b - a).
// `ccw_facet[i]` is the local facet of cells[i] crossed to reach the next cell.  For a
// boundary edge the ring is the fan from the boundary facet `first_facet` of cells[0]
// to the boundary facet `last_facet` of cells.back(); an interior ring starts at `c`.
struct Edge_ring
{
  std::vector<int> cells, ccw_facet;
  bool boundary = false;
  int first_facet = -1, last_facet = -1;
};

inline bool edge_ring(const Tetrahedral_mesh& m, int a, int b, int c, Edge_ring& r)
{
  r.cells.clear();
  r.ccw_facet.clear();
  r.boundary = false;
  const std::size_t guard = m.cells.size() + 1;
  auto sides = [&](int cell, int& x, int& y) {
    const int ia = m.local_index(cell, a), ib = m.local_index(cell, b);
    if(ia < 0 || ib < 0) return false;
    edge_side_vertices(ia, ib, x, y);
    return true;
  };
  int x, y;
  // walk clockwise until the boundary or back to c
  int start = c;
  for(std::size_t s = 0; s < guard; ++s)
  {
    if(!sides(start, x, y)) return false;
    const int prev = m.neighbors[start][y];
    if(prev < 0) { r.boundary = true; r.first_facet = y; break; }
    if(prev == c) { start = c; break; }
    start = prev;
  }
  int cur = start;
  for(std::size_t s = 0; s < guard; ++s)
  {
    if(!sides(cur, x, y)) return false;
    r.cells.push_back(cur);
    const int next = m.neighbors[cur][x];
    if(next < 0)
    {
      if(!r.boundary) return false; // inconsistent
      r.last_facet = x;
      return true;
    }
    r.ccw_facet.push_back(x);
    if(next == start && !r.boundary) return true;
    cur = next;
  }
  return false;
}

inline Eigen::Vector3d facet_unit_normal(const Tetrahedral_mesh& m, int c, int i)
{
  const std::array<int, 3> f = m.facet(c, i);
  const Eigen::Vector3d p = eigen_point(m.points[f[0]]);
  return (eigen_point(m.points[f[1]]) - p).cross(eigen_point(m.points[f[2]]) - p).normalized();
}

// The transition across a boundary edge along the surface, from facet (cs, fs) to facet
// (ct, ft): the element G with F_t ~ H F_s G, H the hinge rotation about the edge that
// takes the normal of the first facet to the normal of the second, among the four that
// map the normal axis of t onto that of s (DESIGN.md §4, "closing transition").
inline G::Element surface_transition(const Tetrahedral_mesh& m, int cs, int fs, int ct, int ft,
                                     const Eigen::Vector3d& edge_direction)
{
  const Eigen::Vector3d ns = facet_unit_normal(m, cs, fs), nt = facet_unit_normal(m, ct, ft);
  const Eigen::Vector3d d = edge_direction.normalized();
  const double theta = std::atan2(ns.cross(nt).dot(d), ns.dot(nt));
  const Eigen::Matrix3d H = Eigen::AngleAxisd(theta, d).toRotationMatrix();
  const std::pair<int, int> as = m.normal_axis(cs, fs), at = m.normal_axis(ct, ft);
  // maximise tr((H F_s G)^T F_t) = sum_ij G_ij (F_s^T H^T F_t)_ij
  const Eigen::Matrix3d K = m.frames[cs].transpose() * H.transpose() * m.frames[ct];
  const int sign = as.second * at.second;
  G::Element best = 0;
  double best_score = -1e300;
  for(int g = 0; g < G::order; ++g)
  {
    const G::Matrix& R = G::matrix(G::Element(g));
    // G e_{k_t} = sign e_{k_s}
    bool ok = true;
    for(int i = 0; i < 3; ++i)
      if(R[i][at.first] != (i == as.first ? sign : 0)) ok = false;
    if(!ok) continue;
    double score = 0;
    for(int i = 0; i < 3; ++i)
      for(int j = 0; j < 3; ++j)
        if(R[i][j]) score += R[i][j] * K(i, j);
    if(score > best_score) { best_score = score; best = G::Element(g); }
  }
  return best;
}

// The type of edge a -> b from its ring (interior: holonomy from cells[0]; surface: the
// fan closed outside, eq. 6, from cells[0]).
inline G::Element ring_type(const Tetrahedral_mesh& m, int a, int b, const Edge_ring& r)
{
  G::Element M = G::identity;
  for(std::size_t i = 0; i < r.ccw_facet.size(); ++i) M = G::product(M, m.matchings[r.cells[i]][r.ccw_facet[i]]);
  if(!r.boundary) return M;
  const Eigen::Vector3d d = eigen_point(m.points[b]) - eigen_point(m.points[a]);
  // outside: into the ghost of the last facet (its boundary matching K_b), across the edge
  // to the ghost of the first facet, back into the first cell (K_a^-1)
  M = G::product(M, m.matchings[r.cells.back()][r.last_facet]);
  M = G::product(M, surface_transition(m, r.cells.back(), r.last_facet, r.cells.front(), r.first_facet, d));
  return G::product(M, G::inverse(m.matchings[r.cells.front()][r.first_facet]));
}

inline std::uint64_t edge_key(int a, int b)
{
  if(a > b) std::swap(a, b);
  return (std::uint64_t(std::uint32_t(a)) << 32) | std::uint32_t(b);
}

// angle (radians) of the rotation of the world rotation W about unit direction d
inline double rotation_about(const Eigen::Matrix3d& W, const Eigen::Vector3d& d)
{
  Eigen::AngleAxisd aa(W);
  return aa.angle() * aa.axis().dot(d);
}

inline double cell_dihedral_at_edge(const Tetrahedral_mesh& m, int c, int a, int b)
{
  const int ia = m.local_index(c, a), ib = m.local_index(c, b);
  int x, y;
  edge_side_vertices(ia, ib, x, y);
  // the two facets containing the edge are opposite x and y; angle between their planes
  const Eigen::Vector3d nx = facet_unit_normal(m, c, x), ny = facet_unit_normal(m, c, y);
  return CGAL_PI - std::acos((std::max)(-1., (std::min)(1., nx.dot(ny))));
}

// The type and classification of edge a -> b (a < b), from any cell c containing it.
// Returns true if the edge is singular (and fills e).
CGAL_HM_INLINE bool classify_edge(const Tetrahedral_mesh& m, int a, int b, int c, Singular_edge& e, bool* boundary)
{
  Edge_ring r;
  if(!edge_ring(m, a, b, c, r)) return false;
  if(boundary) *boundary = r.boundary;
  const G::Element M = ring_type(m, a, b, r);
  if(M == G::identity) return false;
  e = Singular_edge();
  e.vertices = {{a, b}};
  e.cell = r.cells.front();
  e.type = M;
  e.type_class = G::class_of(M);
  e.surface = r.boundary;
  if(r.boundary) e.boundary_facets = {{{{r.cells.front(), r.first_facet}}, {{r.cells.back(), r.last_facet}}}};
  const Eigen::Vector3d d = (eigen_point(m.points[b]) - eigen_point(m.points[a])).normalized();
  if(!r.boundary)
  {
    e.admissible = (e.type_class == G::AXIS_QUARTER_TURN || e.type_class == G::AXIS_HALF_TURN);
    e.compound = !e.admissible;
    if(e.type_class == G::AXIS_QUARTER_TURN)
    {
      // the frames turn by -(sign of M) 90 degrees about F e_k along a counter-clockwise
      // loop; +90 degrees about the edge is an index +1/4: 3 hexes around
      const double along = m.frames[e.cell].col(G::axis(M)).dot(d);
      e.valence = 4 + G::quarter_turn_sign(M) * (along >= 0 ? 1 : -1);
    }
    else if(e.type_class == G::AXIS_HALF_TURN)
    {
      // +-180 degrees: the type cannot tell 2 from 6; the accumulated turning can
      double alpha = 0;
      for(std::size_t i = 0; i < r.cells.size(); ++i)
      {
        const int s = r.cells[i], t = r.cells[(i + 1) % r.cells.size()];
        const Eigen::Matrix3d W = m.frames[t] * (m.frames[s] * G::to_matrix3d(m.matchings[s][r.ccw_facet[i]])).transpose();
        alpha += rotation_about(W, d);
      }
      e.valence = alpha >= 0 ? 2 : 6;
    }
  }
  else
  {
    // the normal axis the ghost of the first facet constrains
    const int normal_axis = m.parameter_normal_axis(r.cells.front(), r.first_facet).first;
    e.admissible = e.type_class == G::AXIS_QUARTER_TURN && G::axis(M) != normal_axis;
    e.fold = e.type_class == G::AXIS_HALF_TURN;
    e.compound = !e.admissible && !e.fold;
    if(e.admissible)
    {
      double beta = 0;
      for(int cc : r.cells) beta += cell_dihedral_at_edge(m, cc, a, b);
      e.valence = int(std::lround(beta / (0.5 * CGAL_PI)));
    }
  }
  if(e.type_class == G::AXIS_QUARTER_TURN || e.type_class == G::AXIS_HALF_TURN)
  {
    const Eigen::Vector3d axis = m.frames[e.cell].col(G::axis(M));
    e.axis_angle_deg = std::acos((std::min)(1., std::abs(axis.dot(d)))) * 180. / CGAL_PI;
  }
  return true;
}

} // namespace internal

CGAL_HM_INLINE Matching_info compute_matchings(Tetrahedral_mesh& m)
{
  using namespace internal;
  CGAL_precondition(m.frames.size() == m.cells.size() && m.neighbors.size() == m.cells.size());
  const std::size_t n = m.cells.size();
  m.matchings.assign(n, {{0, 0, 0, 0}});
  m.normal_axes.assign(n, {{-1, -1, -1, -1}});
  std::vector<std::array<double, 4> > angle(n, {{0, 0, 0, 0}});
  parallel_for_each_index(n, [&](std::size_t c) {
    for(int i = 0; i < 4; ++i)
    {
      const int nb = m.neighbors[c][i];
      if(nb < 0)
      {
        const Eigen::Vector3d normal = facet_unit_normal(m, int(c), i);
        int best = 0;
        double bd = -1;
        for(int k = 0; k < 3; ++k)
        {
          const double d = std::abs(m.frames[c].col(k).dot(normal));
          if(d > bd) { bd = d; best = k; }
        }
        m.normal_axes[c][i] = std::int8_t(2 * best + (m.frames[c].col(best).dot(normal) < 0 ? 1 : 0));
      }
      else if(nb > int(c))
      {
        const G::Element R = G::closest(m.frames[c], m.frames[nb]);
        // written on this side only here; the mirror side below (no data race)
        m.matchings[c][i] = R;
        const Eigen::Matrix3d E = (m.frames[c] * G::to_matrix3d(R)).transpose() * m.frames[nb];
        angle[c][i] = std::acos((std::max)(-1., (std::min)(1., 0.5 * (E.trace() - 1)))) * 180. / CGAL_PI;
      }
    }
  });
  Matching_info info;
  double sum = 0;
  std::size_t count = 0;
  for(std::size_t c = 0; c < n; ++c)
    for(int i = 0; i < 4; ++i)
    {
      const int nb = m.neighbors[c][i];
      if(nb > int(c))
      {
        m.matchings[nb][m.mirror_index(int(c), i)] = G::inverse(m.matchings[c][i]);
        info.max_matched_angle_deg = (std::max)(info.max_matched_angle_deg, angle[c][i]);
        sum += angle[c][i];
        ++count;
      }
    }
  info.mean_matched_angle_deg = count ? sum / double(count) : 0;
  return info;
}

CGAL_HM_INLINE Octahedral_group::Element edge_type(const Tetrahedral_mesh& m, int a, int b, int c)
{
  using namespace internal;
  Edge_ring r;
  if(!edge_ring(m, a, b, c, r)) throw Error(INVALID_ARGUMENT, "edge_type: cell does not contain the edge");
  G::Element M = ring_type(m, a, b, r);
  // conjugate to c: M_c = A^-1 M A, A the transport from cells[0] to c along the ring
  G::Element A = G::identity;
  for(std::size_t i = 0; i < r.cells.size() && r.cells[i] != c; ++i) A = G::product(A, m.matchings[r.cells[i]][r.ccw_facet[i]]);
  return G::product(G::product(G::inverse(A), M), A);
}

CGAL_HM_INLINE Singularity_counts Singularity_graph::counts() const
{
  Singularity_counts c;
  c.singular_edges = long(edges.size());
  for(const Singular_edge& e : edges)
  {
    if(e.admissible) ++c.admissible;
    if(e.compound) ++c.compound;
  }
  for(const Zigzag& z : zigzags) (z.surface ? c.zigzag_surface : c.zigzag_inner) += 1;
  return c;
}

CGAL_HM_INLINE Singularity_graph compute_singularity_graph(const Tetrahedral_mesh& m)
{
  using namespace internal;
  CGAL_precondition(m.matchings.size() == m.cells.size() && m.normal_axes.size() == m.cells.size());
  Singularity_graph g;
  // unique edges (a < b) with the smallest incident cell, in (a, b) order: bucketed by a,
  // then each short bucket sorted (one global sort of the 6n incidences was a third of the
  // graph's time, and the correction builds the graph after every fix step)
  std::vector<std::array<int, 3> > all;
  {
    static const int ce[6][2] = {{0, 1}, {0, 2}, {0, 3}, {1, 2}, {1, 3}, {2, 3}};
    const std::size_t nv = m.points.size();
    std::vector<std::size_t> start(nv + 1, 0);
    for(const auto& t : m.cells)
      for(const auto& e : ce) ++start[std::size_t((std::min)(t[e[0]], t[e[1]])) + 1];
    for(std::size_t v = 0; v < nv; ++v) start[v + 1] += start[v];
    std::vector<std::array<int, 2> > bucket(start[nv]); // (b, cell) per a
    std::vector<std::size_t> fill(start.begin(), start.end() - 1);
    for(std::size_t c = 0; c < m.cells.size(); ++c)
      for(const auto& e : ce)
      {
        const int a = m.cells[c][e[0]], b = m.cells[c][e[1]];
        bucket[fill[std::size_t((std::min)(a, b))]++] = {{(std::max)(a, b), int(c)}};
      }
    all.reserve(start[nv] / 4);
    for(std::size_t v = 0; v < nv; ++v)
    {
      std::sort(bucket.begin() + std::ptrdiff_t(start[v]), bucket.begin() + std::ptrdiff_t(start[v + 1]));
      for(std::size_t k = start[v]; k < start[v + 1]; ++k)
        if(k == start[v] || bucket[k][0] != bucket[k - 1][0]) all.push_back({{int(v), bucket[k][0], bucket[k][1]}});
    }
  }
  // the type of every edge, in parallel; singular ones kept in edge order
  std::vector<Singular_edge> found(all.size());
  std::vector<char> singular(all.size(), 0), is_boundary(all.size(), 0);
  parallel_for_each_index(all.size(), [&](std::size_t k) {
    bool boundary = false;
    singular[k] = classify_edge(m, all[k][0], all[k][1], all[k][2], found[k], &boundary);
    is_boundary[k] = boundary;
  });
  for(std::size_t k = 0; k < all.size(); ++k)
  {
    (is_boundary[k] ? g.boundary_edge_count : g.interior_edge_count) += 1;
    if(singular[k]) g.edges.push_back(found[k]);
  }
  std::unordered_map<std::uint64_t, int> edge_index;
  edge_index.reserve(2 * g.edges.size() + 1);
  for(std::size_t i = 0; i < g.edges.size(); ++i)
    edge_index[edge_key(g.edges[i].vertices[0], g.edges[i].vertices[1])] = int(i);

  // boundary vertices (DESIGN.md §4, "surface vertex").  The loop of surface transitions
  // around a vertex gives its defect modulo four quarter turns; the integer itself is
  // 4 w - sum p: w the geometric winding (A_d + sum kappa) / 2 pi of the reference
  // tangents of the facets (an integer: discrete Gauss-Bonnet), p the period jumps of the
  // tangential cross across the boundary edges, as integers.  Both are antisymmetric per
  // edge, so the defects add up to 4 chi exactly.
  {
    const std::size_t n = m.cells.size();
    struct Boundary_facet
    {
      int cell, facet;
      std::array<int, 3> v;
      Eigen::Vector3d normal, tangent;
      double theta; // angle of the cross axis (k+1)%3, from `tangent`, about `normal`
    };
    std::vector<Boundary_facet> bf;
    std::vector<int> bf_index(4 * n, -1);
    for(std::size_t c = 0; c < n; ++c)
      for(int i = 0; i < 4; ++i)
        if(m.neighbors[c][i] < 0)
        {
          Boundary_facet f;
          f.cell = int(c);
          f.facet = i;
          f.v = m.facet(int(c), i);
          f.normal = facet_unit_normal(m, int(c), i);
          f.tangent = (eigen_point(m.points[f.v[1]]) - eigen_point(m.points[f.v[0]])).normalized();
          const int k = m.normal_axis(int(c), i).first;
          Eigen::Vector3d u = m.frames[c].col((k + 1) % 3);
          u = (u - u.dot(f.normal) * f.normal).normalized();
          f.theta = std::atan2(f.tangent.cross(u).dot(f.normal), f.tangent.dot(u));
          bf_index[4 * c + i] = int(bf.size());
          bf.push_back(f);
        }
    // per boundary edge, from its lower facet to the other: kappa and the period jump p
    struct Jump { int from, to; double kappa; int p; };
    std::unordered_map<std::uint64_t, Jump> jumps;
    jumps.reserve(2 * bf.size());
    {
      std::unordered_map<std::uint64_t, int> first;
      first.reserve(2 * bf.size());
      for(std::size_t f = 0; f < bf.size(); ++f)
        for(int k = 0; k < 3; ++k)
        {
          const int a = bf[f].v[k], b = bf[f].v[(k + 1) % 3];
          auto it = first.find(edge_key(a, b));
          if(it == first.end()) { first[edge_key(a, b)] = int(f); continue; }
          const Boundary_facet &F = bf[it->second], &H = bf[f];
          const Eigen::Vector3d d = (eigen_point(m.points[b]) - eigen_point(m.points[a])).normalized();
          const double hinge = std::atan2(F.normal.cross(H.normal).dot(d), F.normal.dot(H.normal));
          const Eigen::Matrix3d Rh = Eigen::AngleAxisd(hinge, d).toRotationMatrix();
          const Eigen::Vector3d tf = Rh * F.tangent;
          const double kappa = std::atan2(tf.cross(H.tangent).dot(H.normal), tf.dot(H.tangent));
          const G::Element T = surface_transition(m, F.cell, F.facet, H.cell, H.facet, d);
          const std::pair<int, int> af = m.normal_axis(F.cell, F.facet), ah = m.normal_axis(H.cell, H.facet);
          // T e_{t_h} = s e_j: which axis of F corresponds to the cross axis of H
          const int th = (ah.first + 1) % 3, tf_axis = (af.first + 1) % 3;
          int j = -1, sg = 0;
          for(int i = 0; i < 3; ++i)
            if(G::matrix(T)[i][th] != 0) { j = i; sg = G::matrix(T)[i][th]; }
          int c0;
          if(j == tf_axis) c0 = sg > 0 ? 0 : 2;
          else c0 = sg * af.second; // e_{k+2} is a quarter turn from e_{k+1} about sigma e_k
          const double x = (H.theta - F.theta + kappa) / (0.5 * CGAL_PI);
          const int p = c0 + 4 * int(std::lround((x - c0) / 4.));
          jumps[edge_key(a, b)] = Jump{it->second, int(f), kappa, p};
        }
    }
    // the facets around each boundary vertex, counter-clockwise about the outward normal
    std::vector<std::vector<std::pair<int, int> > > around(m.points.size()); // (previous vertex, facet)
    for(std::size_t f = 0; f < bf.size(); ++f)
      for(int k = 0; k < 3; ++k) around[bf[f].v[k]].push_back({bf[f].v[(k + 1) % 3], int(f)});
    for(std::size_t v = 0; v < m.points.size(); ++v)
    {
      auto& w = around[v];
      if(w.empty()) continue;
      ++g.boundary_vertex_count;
      std::sort(w.begin(), w.end());
      double angle_sum = 0, kappa_sum = 0;
      long p_sum = 0;
      G::Element P = G::identity;
      std::size_t cur = 0, steps = 0;
      do
      {
        const Boundary_facet& F = bf[w[cur].second];
        int kv = 0;
        while(F.v[kv] != int(v)) ++kv;
        const int x = F.v[(kv + 1) % 3], y = F.v[(kv + 2) % 3];
        const Eigen::Vector3d ex = (eigen_point(m.points[x]) - eigen_point(m.points[v])).normalized();
        const Eigen::Vector3d ey = (eigen_point(m.points[y]) - eigen_point(m.points[v])).normalized();
        angle_sum += std::acos((std::max)(-1., (std::min)(1., ex.dot(ey))));
        // the next facet, across edge (v, y)
        auto it = std::lower_bound(w.begin(), w.end(), std::make_pair(y, std::numeric_limits<int>::min()));
        CGAL_assertion(it != w.end() && it->first == y);
        const int next = it->second;
        const Jump& J = jumps.at(edge_key(int(v), y));
        const bool forward = (J.from == w[cur].second);
        kappa_sum += forward ? J.kappa : -J.kappa;
        p_sum += forward ? J.p : -J.p;
        const Boundary_facet& N = bf[next];
        P = G::product(P, surface_transition(m, F.cell, F.facet, N.cell, N.facet, ey));
        cur = std::size_t(it - w.begin());
        ++steps;
      } while(cur != 0 && steps <= w.size());
      const double winding = (2 * CGAL_PI - angle_sum + kappa_sum) / (2 * CGAL_PI);
      const long wi = std::lround(winding);
      CGAL_assertion(std::abs(winding - double(wi)) < 1e-6);
      const int q = int(4 * wi - p_sum);
      // the combinatorial loop agrees modulo 4 (+1 at a cube corner is a clockwise quarter
      // turn about the outward normal)
      const std::pair<int, int> ax = m.normal_axis(bf[w[0].second].cell, bf[w[0].second].facet);
      int qp = 0;
      if(G::class_of(P) == G::AXIS_QUARTER_TURN) qp = -G::quarter_turn_sign(P) * ax.second;
      else if(P != G::identity) qp = 2;
      if(((q - qp) % 4 + 4) % 4 != 0) ++g.defect_mismatches;
      if(q == 0) continue;
      Singular_vertex sv;
      sv.vertex = int(v);
      sv.quarter_turns = q;
      g.boundary_vertices.push_back(sv);
      g.total_quarter_turns += q;
    }
  }

  // zigzags: two singular edges of one facet, equal types along the path p -> x -> q
  for(std::size_t c = 0; c < m.cells.size(); ++c)
    for(int i = 0; i < 4; ++i)
    {
      const int nb = m.neighbors[c][i];
      if(nb >= 0 && nb < int(c)) continue; // each facet once
      const std::array<int, 3> f = m.facet(int(c), i);
      int idx[3];
      int count = 0;
      for(int k = 0; k < 3; ++k)
      {
        auto it = edge_index.find(edge_key(f[k], f[(k + 1) % 3]));
        idx[k] = it == edge_index.end() ? -1 : it->second;
        count += idx[k] >= 0;
      }
      if(count < 2) continue;
      for(int k = 0; k < 3; ++k)
      {
        // edges k = (f[k], f[k+1]) and k+1 = (f[k+1], f[k+2]) share x = f[k+1]
        const int e1 = idx[k], e2 = idx[(k + 1) % 3];
        if(e1 < 0 || e2 < 0) continue;
        const int p = f[k], x = f[(k + 1) % 3], q = f[(k + 2) % 3];
        // an interior edge with a surface edge only where the surface edge is not a
        // feature: a feature's quarter turn is wanted, a quarter turn about a tangent of a
        // smooth part of the surface is not (it pins the line's transverse coordinate to
        // the surface's integer, squashing the cells between them in the map)
        const bool mixed = g.edges[e1].surface != g.edges[e2].surface;
        if(mixed)
        {
          const Singular_edge& s = g.edges[e1].surface ? g.edges[e1] : g.edges[e2];
          if(m.is_feature_edge(s.vertices[0], s.vertices[1])) continue;
        }
        if(edge_type(m, p, x, int(c)) != edge_type(m, x, q, int(c))) continue;
        Zigzag z;
        z.cell = int(c);
        z.facet = i;
        z.path = {{p, x, q}};
        z.edges = {{e1, e2}};
        z.surface = g.edges[e1].surface || g.edges[e2].surface;
        z.mixed = mixed;
        g.zigzags.push_back(z);
        g.edges[e1].zigzag = g.edges[e2].zigzag = true;
      }
    }

  // polylines between nodes
  std::vector<std::vector<int> > incident(m.points.size());
  for(std::size_t i = 0; i < g.edges.size(); ++i)
    for(int v : g.edges[i].vertices) incident[v].push_back(int(i));
  std::vector<char> singular_vertex(m.points.size(), 0), node(m.points.size(), 0);
  for(const Singular_vertex& sv : g.boundary_vertices) singular_vertex[sv.vertex] = 1;
  auto same_kind = [&g](int e1, int e2) {
    const Singular_edge &a = g.edges[e1], &b = g.edges[e2];
    return a.surface == b.surface && a.type_class == b.type_class && a.admissible == b.admissible;
  };
  for(std::size_t v = 0; v < incident.size(); ++v)
  {
    const auto& in = incident[v];
    if(in.empty()) continue;
    if(in.size() != 2 || singular_vertex[v] || !same_kind(in[0], in[1])) node[v] = 1;
    if(node[v]) g.nodes.push_back(int(v));
  }
  std::vector<char> used(g.edges.size(), 0);
  auto trace = [&](int v0, int e0) {
    Singular_polyline pl;
    pl.surface = g.edges[e0].surface;
    pl.vertices.push_back(v0);
    int v = v0, e = e0;
    while(true)
    {
      used[e] = 1;
      pl.edges.push_back(e);
      const int w = g.edges[e].vertices[0] == v ? g.edges[e].vertices[1] : g.edges[e].vertices[0];
      pl.vertices.push_back(w);
      if(node[w] || w == v0) break;
      const auto& in = incident[w];
      const int next = in[0] == e ? in[1] : in[0];
      if(used[next]) break;
      v = w;
      e = next;
    }
    pl.closed = pl.vertices.front() == pl.vertices.back();
    g.polylines.push_back(pl);
  };
  for(int v : g.nodes)
    for(int e : incident[v])
      if(!used[e]) trace(v, e);
  for(std::size_t e = 0; e < g.edges.size(); ++e) // loops without a node
    if(!used[e]) trace(g.edges[e].vertices[0], int(e));
  return g;
}

namespace IO {

CGAL_HM_INLINE void write_singularity_graph(const std::string& filename, const Tetrahedral_mesh& m,
                                            const std::vector<std::pair<const Singularity_graph*, int> >& graphs)
{
  std::vector<int> id(m.points.size(), -1);
  std::vector<Point_3> pts;
  auto vid = [&](int v) {
    if(v < 0 || std::size_t(v) >= m.points.size())
      throw Error(INVALID_ARGUMENT, filename + ": the graph references a vertex the mesh does not have");
    if(id[v] < 0) { id[v] = int(pts.size()); pts.push_back(m.points[v]); }
    return id[v];
  };
  std::vector<std::array<int, 2> > segments;
  std::vector<int> vertex_cells;
  std::vector<double> cls, surface, admissible, compound, fold, valence, zigzag, defect, stage;
  std::vector<double> vcls, vsurface, vadm, vcomp, vfold, vval, vzz, vdef, vstage;
  for(const auto& gs : graphs)
  {
    for(const Singular_edge& e : gs.first->edges)
    {
      segments.push_back({{vid(e.vertices[0]), vid(e.vertices[1])}});
      cls.push_back(double(e.type_class));
      surface.push_back(e.surface);
      admissible.push_back(e.admissible);
      compound.push_back(e.compound);
      fold.push_back(e.fold);
      valence.push_back(e.valence);
      zigzag.push_back(e.zigzag);
      defect.push_back(0);
      stage.push_back(gs.second);
    }
    for(const Singular_vertex& v : gs.first->boundary_vertices)
    {
      vertex_cells.push_back(vid(v.vertex));
      vcls.push_back(-1);
      vsurface.push_back(1);
      vadm.push_back(v.admissible());
      vcomp.push_back(0);
      vfold.push_back(0);
      vval.push_back(0);
      vzz.push_back(0);
      vdef.push_back(v.quarter_turns);
      vstage.push_back(gs.second);
    }
  }
  auto cat = [](std::vector<double> a, const std::vector<double>& b) {
    a.insert(a.end(), b.begin(), b.end());
    return a;
  };
  Data_arrays data = {{"class", cat(cls, vcls)},         {"surface", cat(surface, vsurface)},
                      {"admissible", cat(admissible, vadm)}, {"compound", cat(compound, vcomp)},
                      {"fold", cat(fold, vfold)},          {"valence", cat(valence, vval)},
                      {"zigzag", cat(zigzag, vzz)},        {"defect_quarter_turns", cat(defect, vdef)},
                      {"stage", cat(stage, vstage)}};
  write_polylines_vtk(filename, pts, segments, data, vertex_cells);
}

} // namespace IO
} // namespace Hexahedral_meshing
} // namespace CGAL

#endif // CGAL_HEXAHEDRAL_MESHING_INTERNAL_SINGULARITY_GRAPH_IMPL_H

// Copyright (c) 2026 The Hexahedral_meshing developers.
// This file is part of the Hexahedral_meshing package for CGAL.
// SPDX-License-Identifier: GPL-3.0-or-later OR LicenseRef-Commercial
//
// Implementation of <CGAL/Hexahedral_meshing/singularity_graph.h>.

#ifndef CGAL_HEXAHEDRAL_MESHING_INTERNAL_SINGULARITY_GRAPH_IMPL_H
#define CGAL_HEXAHEDRAL_MESHING_INTERNAL_SINGULARITY_GRAPH_IMPL_H

#include <CGAL/Hexahedral_meshing/singularity_graph.h>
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

// The four transitions across a boundary edge along `edge_direction`, from facet (cs, fs)
// to facet (ct, ft), that map the normal axis of t onto that of s (G e_{k_t} = sign e_{k_s}),
// best aligned first: G with F_t ~ H F_s G, H the hinge rotation about the edge that takes
// the normal of the first facet to the normal of the second (the manual's "Conventions", "closing
// transition"; closing_transition() chooses among them).
inline std::array<G::Element, 4> surface_transition_candidates(const Tetrahedral_mesh& m, int cs, int fs, int ct, int ft,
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
  std::array<std::pair<double, int>, 4> c;
  int n = 0;
  for(int g = 0; g < G::order; ++g)
  {
    const G::Matrix& R = G::matrix(G::Element(g));
    bool ok = true;
    for(int i = 0; i < 3; ++i)
      if(R[i][at.first] != (i == as.first ? sign : 0)) ok = false;
    if(!ok) continue;
    double score = 0;
    for(int i = 0; i < 3; ++i)
      for(int j = 0; j < 3; ++j)
        if(R[i][j]) score += R[i][j] * K(i, j);
    CGAL_assertion(n < 4);
    c[n++] = {-score, g};
  }
  CGAL_assertion(n == 4);
  std::sort(c.begin(), c.end());
  return {{G::Element(c[0].second), G::Element(c[1].second), G::Element(c[2].second), G::Element(c[3].second)}};
}

inline G::Element surface_transition(const Tetrahedral_mesh& m, int cs, int fs, int ct, int ft,
                                     const Eigen::Vector3d& edge_direction)
{
  return surface_transition_candidates(m, cs, fs, ct, ft, edge_direction)[0];
}

// how far a surface edge type is from admissible: 0 flat, 1 sharp (a quarter turn about
// an axis other than `normal_axis`), 2 fold, 3 compound
inline int surface_type_rank(G::Element M, int normal_axis)
{
  if(M == G::identity) return 0;
  const G::Class k = G::class_of(M);
  if(k == G::AXIS_QUARTER_TURN && G::axis(M) != normal_axis) return 1;
  return k == G::AXIS_HALF_TURN ? 2 : 3;
}

// The closing transition of boundary ring r of edge a -> b, from its last facet to its
// first, and the edge's type.  The map never reads this transition: it constrains the
// normal coordinate of each boundary facet only, so the rotation about the normal axis
// that closes the loop is a gauge.  Of the four candidates, the one that makes the type
// closest to admissible is taken (flat when the fan keeps the normal axis), the frames'
// alignment among equals; reading it from the frames alone (the rotation about the normal axis that best aligns the two tangent frames) makes pairs of
// opposite surface defects where neighbouring boundary frames differ by about 45 degrees
// about the normal, which no matching change can remove and re-smoothing moves around.
inline G::Element closing_transition(const Tetrahedral_mesh& m, int a, int b, const Edge_ring& r, G::Element* type = nullptr)
{
  G::Element P = G::identity;
  for(std::size_t i = 0; i < r.ccw_facet.size(); ++i) P = G::product(P, m.matchings[r.cells[i]][r.ccw_facet[i]]);
  P = G::product(P, m.matchings[r.cells.back()][r.last_facet]);
  const G::Element Kf = G::inverse(m.matchings[r.cells.front()][r.first_facet]);
  const Eigen::Vector3d d = eigen_point(m.points[b]) - eigen_point(m.points[a]);
  const std::array<G::Element, 4> c =
    surface_transition_candidates(m, r.cells.back(), r.last_facet, r.cells.front(), r.first_facet, d);
  const int normal_axis = m.parameter_normal_axis(r.cells.front(), r.first_facet).first;
  int best = 0, best_rank = 4;
  G::Element best_type = G::identity;
  for(int k = 0; k < 4; ++k)
  {
    const G::Element M = G::product(G::product(P, c[k]), Kf);
    const int rank = surface_type_rank(M, normal_axis);
    if(rank < best_rank) { best_rank = rank; best = k; best_type = M; }
  }
  if(type) *type = best_type;
  return c[best];
}

// The transition from boundary facet (cs, fs) to boundary facet (ct, ft) across their
// edge a-b: that of the edge's ring (closing_transition()), in the direction asked
inline G::Element boundary_edge_transition(const Tetrahedral_mesh& m, int a, int b, int cs, int fs, int ct, int ft)
{
  Edge_ring r;
  if(edge_ring(m, a, b, cs, r) && r.boundary)
  {
    if(r.cells.back() == cs && r.last_facet == fs && r.cells.front() == ct && r.first_facet == ft)
      return closing_transition(m, a, b, r);
    if(r.cells.front() == cs && r.first_facet == fs && r.cells.back() == ct && r.last_facet == ft)
      return G::inverse(closing_transition(m, a, b, r));
  }
  return surface_transition(m, cs, fs, ct, ft, eigen_point(m.points[b]) - eigen_point(m.points[a]));
}

// The type of edge a -> b from its ring (interior: holonomy from cells[0]; surface: the
// fan closed outside, eq. 6, from cells[0]).
inline G::Element ring_type(const Tetrahedral_mesh& m, int a, int b, const Edge_ring& r)
{
  if(r.boundary)
  {
    // outside: into the ghost of the last facet (its boundary matching K_b), across the
    // edge to the ghost of the first facet, back into the first cell (K_a^-1)
    G::Element M;
    closing_transition(m, a, b, r, &M);
    return M;
  }
  G::Element M = G::identity;
  for(std::size_t i = 0; i < r.ccw_facet.size(); ++i) M = G::product(M, m.matchings[r.cells[i]][r.ccw_facet[i]]);
  return M;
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

// Where an interior singular line may end (see the declaration).
CGAL_HM_INLINE std::vector<char> proper_line_ends(const Tetrahedral_mesh& m, const Singularity_graph& g)
{
  std::vector<char> on_feature(m.number_of_vertices(), 0), proper(m.number_of_vertices(), 0);
  for(const auto& f : m.feature_edges) on_feature[f[0]] = on_feature[f[1]] = 1;
  for(const Singular_vertex& v : g.boundary_vertices) proper[v.vertex] = v.admissible() && !on_feature[v.vertex];
  return proper;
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
  const Boundary_normal_targets targets = boundary_normal_targets(m);
  parallel_for_each_index(n, [&](std::size_t c) {
    for(int i = 0; i < 4; ++i)
    {
      const int nb = m.neighbors[c][i];
      if(nb < 0)
      {
        const Eigen::Vector3d normal = targets(int(c), i, facet_unit_normal(m, int(c), i));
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

namespace internal {
CGAL_HM_INLINE bool is_zigzag(const Tetrahedral_mesh& m, int p, int x, int q, int c, bool surface_px, bool surface_xq)
{
  // an interior edge with a surface edge only where the surface edge is not a feature: a
  // feature's quarter turn is wanted, a quarter turn about a tangent of a smooth part of
  // the surface is not (it pins the line's transverse coordinate to the surface's integer,
  // squashing the cells between them in the map)
  if(surface_px != surface_xq && (surface_px ? m.is_feature_edge(p, x) : m.is_feature_edge(x, q))) return false;
  const G::Element X = edge_type(m, p, x, c);
  return X != G::identity && X == edge_type(m, x, q, c);
}
} // namespace internal

CGAL_HM_INLINE Singularity_counts Singularity_graph::counts() const
{
  Singularity_counts c;
  c.singular_edges = long(edges.size());
  for(const Singular_edge& e : edges)
  {
    if(e.admissible) ++c.admissible;
    if(e.compound) ++c.compound;
    if(e.fold) ++c.fold;
  }
  for(const Zigzag& z : zigzags) (z.surface ? c.zigzag_surface : c.zigzag_inner) += 1;
  return c;
}

namespace internal {

// unique edges (a < b) with the smallest incident cell, in (a, b) order: bucketed by a,
// then each short bucket sorted (one global sort of the 6n incidences was a third of the
// graph's time, and the correction builds the graph after every fix step)
inline void list_unique_edges(const Tetrahedral_mesh& m, std::vector<std::array<int, 3> >& all)
{
  all.clear();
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

// classifies the edges `which` of `all` (all of them if null), in parallel; `found`
// keeps the singular ones
inline void classify_listed_edges(const Tetrahedral_mesh& m, Graph_edge_cache& e, const std::vector<std::size_t>* which)
{
  const std::size_t n = which ? which->size() : e.all.size();
  std::vector<Singular_edge> out(n);
  parallel_for_each_index(n, [&](std::size_t i) {
    const std::size_t k = which ? (*which)[i] : i;
    bool boundary = false;
    e.singular[k] = classify_edge(m, e.all[k][0], e.all[k][1], e.all[k][2], out[i], &boundary);
    e.is_boundary[k] = boundary;
  });
  for(std::size_t i = 0; i < n; ++i)
  {
    const std::size_t k = which ? (*which)[i] : i;
    const std::uint64_t key = edge_key(e.all[k][0], e.all[k][1]);
    if(e.singular[k]) e.found[key] = out[i];
    else if(which) e.found.erase(key);
  }
}

// Boundary vertices (the manual's "Conventions", boundary vertices).  The loop of surface transitions
// around a vertex gives its defect modulo four quarter turns; the integer itself is
// 4 w - sum p: w the geometric winding (A_d + sum kappa) / 2 pi of the reference tangents
// of the facets (an integer: discrete Gauss-Bonnet), p the period jumps of the tangential
// cross across the boundary edges, as integers.  Both are antisymmetric per edge, so the
// defects add up to 4 chi exactly.

// the angle of facet f's cross axis (reads the cell's frame and the facet's normal axis)
inline void set_boundary_theta(const Tetrahedral_mesh& m, Graph_boundary_facet& f)
{
  const int k = m.normal_axis(f.cell, f.facet).first;
  Eigen::Vector3d u = m.frames[f.cell].col((k + 1) % 3);
  u = (u - u.dot(f.normal) * f.normal).normalized();
  f.theta = std::atan2(f.tangent.cross(u).dot(f.normal), f.tangent.dot(u));
}

// the jump across boundary edge a-b from facet `from` to facet `to` (reads the matchings
// of the fan of a-b and the two facets' data)
inline Graph_boundary_jump boundary_jump(const Tetrahedral_mesh& m, const std::vector<Graph_boundary_facet>& bf,
                                         int from, int to, int a, int b)
{
  const Graph_boundary_facet &F = bf[from], &H = bf[to];
  const Eigen::Vector3d d = (eigen_point(m.points[b]) - eigen_point(m.points[a])).normalized();
  const double hinge = std::atan2(F.normal.cross(H.normal).dot(d), F.normal.dot(H.normal));
  const Eigen::Matrix3d Rh = Eigen::AngleAxisd(hinge, d).toRotationMatrix();
  const Eigen::Vector3d tf = Rh * F.tangent;
  const double kappa = std::atan2(tf.cross(H.tangent).dot(H.normal), tf.dot(H.tangent));
  const G::Element T = boundary_edge_transition(m, a, b, F.cell, F.facet, H.cell, H.facet);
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
  return Graph_boundary_jump{from, to, kappa, p, T};
}

// the defect of boundary vertex v, and whether it disagrees with its loop of transitions
inline void boundary_vertex_defect(const Tetrahedral_mesh& m, Graph_edge_cache& c, int v)
{
  const auto& w = c.around[v];
  const std::vector<Graph_boundary_facet>& bf = c.bf;
  double angle_sum = 0, kappa_sum = 0;
  long p_sum = 0;
  G::Element P = G::identity;
  std::size_t cur = 0, steps = 0;
  do
  {
    const Graph_boundary_facet& F = bf[w[cur].second];
    int kv = 0;
    while(F.v[kv] != v) ++kv;
    const int x = F.v[(kv + 1) % 3], y = F.v[(kv + 2) % 3];
    const Eigen::Vector3d ex = (eigen_point(m.points[x]) - eigen_point(m.points[v])).normalized();
    const Eigen::Vector3d ey = (eigen_point(m.points[y]) - eigen_point(m.points[v])).normalized();
    angle_sum += std::acos((std::max)(-1., (std::min)(1., ex.dot(ey))));
    // the next facet, across edge (v, y)
    auto it = std::lower_bound(w.begin(), w.end(), std::make_pair(y, std::numeric_limits<int>::min()));
    CGAL_assertion(it != w.end() && it->first == y);
    const int next = it->second;
    const Graph_boundary_jump& J = c.jumps.at(edge_key(v, y));
    const bool forward = (J.from == w[cur].second);
    kappa_sum += forward ? J.kappa : -J.kappa;
    p_sum += forward ? J.p : -J.p;
    P = G::product(P, forward ? J.T : G::inverse(J.T));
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
  c.mismatch[v] = ((q - qp) % 4 + 4) % 4 != 0;
  c.quarter_turns[v] = q;
}

// every boundary facet, jump and vertex defect
inline void build_boundary_data(const Tetrahedral_mesh& m, Graph_edge_cache& c)
{
  const std::size_t n = m.cells.size();
  c.bf.clear();
  c.bf_index.assign(4 * n, -1);
  for(std::size_t t = 0; t < n; ++t)
    for(int i = 0; i < 4; ++i)
      if(m.neighbors[t][i] < 0)
      {
        Graph_boundary_facet f;
        f.cell = int(t);
        f.facet = i;
        f.v = m.facet(int(t), i);
        f.normal = facet_unit_normal(m, int(t), i);
        f.tangent = (eigen_point(m.points[f.v[1]]) - eigen_point(m.points[f.v[0]])).normalized();
        set_boundary_theta(m, f);
        c.bf_index[4 * t + i] = int(c.bf.size());
        c.bf.push_back(f);
      }
  // the facets around each boundary vertex, counter-clockwise about the outward normal;
  // cleared, not reallocated (a refinement rebuilds them on a mesh of nearly the same size)
  c.around.resize(m.points.size());
  for(auto& w : c.around) w.clear();
  for(std::size_t f = 0; f < c.bf.size(); ++f)
    for(int k = 0; k < 3; ++k) c.around[c.bf[f].v[k]].push_back({c.bf[f].v[(k + 1) % 3], int(f)});
  for(auto& w : c.around) std::sort(w.begin(), w.end());
  // the jump across each boundary edge from its first facet (the lower index) to the
  // other, the edge oriented as in the other; the facet across a -> b has b -> a
  c.jumps.clear();
  c.jumps.reserve(2 * c.bf.size());
  for(std::size_t f = 0; f < c.bf.size(); ++f)
    for(int k = 0; k < 3; ++k)
    {
      const int a = c.bf[f].v[k], b = c.bf[f].v[(k + 1) % 3];
      const auto& w = c.around[b];
      auto it = std::lower_bound(w.begin(), w.end(), std::make_pair(a, std::numeric_limits<int>::min()));
      CGAL_assertion(it != w.end() && it->first == a);
      if(it->second < int(f)) c.jumps[edge_key(a, b)] = boundary_jump(m, c.bf, it->second, int(f), a, b);
    }
  c.quarter_turns.assign(m.points.size(), 0);
  c.mismatch.assign(m.points.size(), 0);
  for(std::size_t v = 0; v < m.points.size(); ++v)
    if(!c.around[v].empty()) boundary_vertex_defect(m, c, int(v));
}

// After the cells `changed` changed (their matchings, normal axes or frames, or, with a
// refinement, their vertices and neighbours; `old_cells` is the snapshot's cell list, new
// cells are past its end): their boundary facets are dropped and made again (appended;
// dropped ones stay as dead entries, cell -1), the facet lists of their vertices and the
// jumps across their edges rebuilt, and the defects of these vertices computed again.  A
// jump reads its two facets and the fan of its edge, a defect its vertex's facets and jumps.
inline void update_boundary_data(const Tetrahedral_mesh& m, Graph_edge_cache& c, const std::vector<int>& changed,
                                 const std::vector<Tetrahedral_mesh::Cell>& old_cells)
{
  const std::size_t n = m.cells.size();
  std::vector<int> vertices;
  std::vector<std::uint64_t> edges;
  auto note_facet = [&](const Graph_boundary_facet& f) {
    vertices.insert(vertices.end(), f.v.begin(), f.v.end());
    for(int k = 0; k < 3; ++k) edges.push_back(edge_key(f.v[k], f.v[(k + 1) % 3]));
  };
  for(int t : changed)
  {
    if(std::size_t(t) < old_cells.size())
      for(int i = 0; i < 4; ++i)
      {
        const int f = c.bf_index[4 * std::size_t(t) + i];
        if(f < 0) continue;
        note_facet(c.bf[f]);
        c.bf[f].cell = -1;
      }
  }
  c.bf_index.resize(4 * n, -1);
  std::vector<int> added;
  for(int t : changed)
    for(int i = 0; i < 4; ++i)
    {
      c.bf_index[4 * std::size_t(t) + i] = -1;
      if(m.neighbors[t][i] >= 0) continue;
      Graph_boundary_facet f;
      f.cell = t;
      f.facet = i;
      f.v = m.facet(t, i);
      f.normal = facet_unit_normal(m, t, i);
      f.tangent = (eigen_point(m.points[f.v[1]]) - eigen_point(m.points[f.v[0]])).normalized();
      set_boundary_theta(m, f);
      c.bf_index[4 * std::size_t(t) + i] = int(c.bf.size());
      added.push_back(int(c.bf.size()));
      c.bf.push_back(f);
      note_facet(f);
    }
  // a jump also reads the matchings of its edge's fan (the closing transition): the
  // boundary edges of every changed cell, and their vertices' defects
  for(int t : changed)
    for(int i = 0; i < 4; ++i)
    {
      vertices.push_back(m.cells[t][i]);
      for(int j = i + 1; j < 4; ++j) edges.push_back(edge_key(m.cells[t][i], m.cells[t][j]));
    }
  std::sort(vertices.begin(), vertices.end());
  vertices.erase(std::unique(vertices.begin(), vertices.end()), vertices.end());
  c.around.resize(m.points.size());
  for(int v : vertices)
  {
    auto& w = c.around[v];
    w.erase(std::remove_if(w.begin(), w.end(), [&](const std::pair<int, int>& e) { return c.bf[e.second].cell < 0; }),
            w.end());
  }
  for(int f : added)
    for(int k = 0; k < 3; ++k) c.around[c.bf[f].v[k]].push_back({c.bf[f].v[(k + 1) % 3], f});
  for(int v : vertices) std::sort(c.around[v].begin(), c.around[v].end());
  // the jumps across the edges of the dropped and the new facets
  std::sort(edges.begin(), edges.end());
  edges.erase(std::unique(edges.begin(), edges.end()), edges.end());
  for(std::uint64_t key : edges)
  {
    c.jumps.erase(key);
    const int a = int(key >> 32), b = int(key & 0xffffffffu);
    // the facet with a -> b and the one with b -> a
    auto find = [&](int x, int y) {
      const auto& w = c.around[x];
      auto it = std::lower_bound(w.begin(), w.end(), std::make_pair(y, std::numeric_limits<int>::min()));
      return it != w.end() && it->first == y ? it->second : -1;
    };
    const int fab = find(a, b), fba = find(b, a);
    if(fab < 0 || fba < 0) continue; // no longer a boundary edge
    // from the lower facet to the other, the edge oriented as in the other
    if(fab < fba) c.jumps[key] = boundary_jump(m, c.bf, fab, fba, b, a);
    else c.jumps[key] = boundary_jump(m, c.bf, fba, fab, a, b);
  }
  c.quarter_turns.resize(m.points.size(), 0);
  c.mismatch.resize(m.points.size(), 0);
  for(int v : vertices)
  {
    c.quarter_turns[v] = 0;
    c.mismatch[v] = 0;
    if(!c.around[v].empty()) boundary_vertex_defect(m, c, v);
  }
}

// The graph from the classified edges and the boundary data: singular edges in edge
// order, boundary vertices, zigzags and polylines
inline Singularity_graph assemble_singularity_graph(const Tetrahedral_mesh& m, const Graph_edge_cache& ec)
{
  Singularity_graph g;
  for(std::size_t k = 0; k < ec.all.size(); ++k)
  {
    (ec.is_boundary[k] ? g.boundary_edge_count : g.interior_edge_count) += 1;
    if(ec.singular[k]) g.edges.push_back(ec.found.at(edge_key(ec.all[k][0], ec.all[k][1])));
  }
  std::unordered_map<std::uint64_t, int> edge_index;
  edge_index.reserve(2 * g.edges.size() + 1);
  for(std::size_t i = 0; i < g.edges.size(); ++i)
    edge_index[edge_key(g.edges[i].vertices[0], g.edges[i].vertices[1])] = int(i);

  for(std::size_t v = 0; v < ec.around.size(); ++v)
  {
    if(ec.around[v].empty()) continue;
    ++g.boundary_vertex_count;
    g.defect_mismatches += ec.mismatch[v];
    const int q = ec.quarter_turns[v];
    if(q == 0) continue;
    Singular_vertex sv;
    sv.vertex = int(v);
    sv.quarter_turns = q;
    g.boundary_vertices.push_back(sv);
    g.total_quarter_turns += q;
  }

  // zigzags: two singular edges of one facet, equal types along the path p -> x -> q.
  // Only facets whose three vertices are on singular edges can have two of them
  std::vector<char> on_singular(m.points.size(), 0);
  for(const Singular_edge& e : g.edges) on_singular[e.vertices[0]] = on_singular[e.vertices[1]] = 1;
  for(std::size_t c = 0; c < m.cells.size(); ++c)
  {
    const auto& t = m.cells[c];
    if(on_singular[t[0]] + on_singular[t[1]] + on_singular[t[2]] + on_singular[t[3]] < 3) continue;
    for(int i = 0; i < 4; ++i)
    {
      const int nb = m.neighbors[c][i];
      if(nb >= 0 && nb < int(c)) continue; // each facet once
      const std::array<int, 3> f = m.facet(int(c), i);
      if(!on_singular[f[0]] || !on_singular[f[1]] || !on_singular[f[2]]) continue;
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
        const bool mixed = g.edges[e1].surface != g.edges[e2].surface;
        if(!is_zigzag(m, p, x, q, int(c), g.edges[e1].surface, g.edges[e2].surface)) continue;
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
  }

  // convex crease ends: a vertex with one singular surface edge, of valence 1
  {
    std::vector<int> surface_edges(m.points.size(), 0), convex(m.points.size(), 0);
    for(const Singular_edge& e : g.edges)
      if(e.surface)
        for(int v : e.vertices)
        {
          ++surface_edges[v];
          convex[v] += e.admissible && e.valence == 1;
        }
    for(std::size_t v = 0; v < surface_edges.size(); ++v)
      if(surface_edges[v] == 1 && convex[v] == 1) g.crease_ends.push_back(int(v));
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
  for(std::size_t k = 0; k < g.edges.size(); ++k) // loops without a node
    if(!used[k]) trace(g.edges[k].vertices[0], int(k));
  return g;
}

CGAL_HM_INLINE Singularity_graph update_singularity_graph(const Tetrahedral_mesh& m, Graph_edge_cache& c)
{
  CGAL_precondition(m.matchings.size() == m.cells.size() && m.normal_axes.size() == m.cells.size() &&
                    m.frames.size() == m.cells.size());
  static const int ce[6][2] = {{0, 1}, {0, 2}, {0, 3}, {1, 2}, {1, 3}, {2, 3}};
  const std::size_t n = m.cells.size();
  // the snapshot is usable if no point moved (a refinement only appends points and cells)
  const bool usable = c.valid && c.points.size() <= m.points.size() &&
                      std::equal(c.points.begin(), c.points.end(), m.points.begin());
  const std::size_t old_n = usable ? c.cells.size() : 0;
  std::vector<int> changed; // cells whose data differ from the snapshot
  bool topology = !usable || old_n != n || c.points.size() != m.points.size();
  for(std::size_t t = 0; t < n; ++t)
  {
    if(t < old_n && c.cells[t] == m.cells[t] && c.neighbors[t] == m.neighbors[t])
    {
      if(c.matchings[t] == m.matchings[t] && c.normal_axes[t] == m.normal_axes[t] && c.frames[t] == m.frames[t]) continue;
    }
    else
      topology = true;
    changed.push_back(int(t));
  }
  if(!usable)
  {
    list_unique_edges(m, c.all);
    c.found.clear();
    c.singular.assign(c.all.size(), 0);
    c.is_boundary.assign(c.all.size(), 0);
    classify_listed_edges(m, c, nullptr);
    build_boundary_data(m, c);
  }
  else if(topology)
  {
    // a refinement (split edges): the edges of the changed cells, before and after, are
    // listed again with their smallest cell (from one scan of the cells for their
    // vertices) and classified again; every other edge keeps its entry
    std::vector<std::uint64_t> dirty;
    for(int t : changed)
      for(const auto& e : ce)
      {
        dirty.push_back(edge_key(m.cells[t][e[0]], m.cells[t][e[1]]));
        if(std::size_t(t) < old_n) dirty.push_back(edge_key(c.cells[t][e[0]], c.cells[t][e[1]]));
      }
    std::sort(dirty.begin(), dirty.end());
    dirty.erase(std::unique(dirty.begin(), dirty.end()), dirty.end());
    std::vector<char> flag(m.points.size(), 0);
    for(std::uint64_t key : dirty) flag[std::size_t(key >> 32)] = 1;
    std::unordered_map<int, std::vector<int> > cells_at; // increasing cell order
    for(std::size_t t = 0; t < n; ++t)
      for(int v : m.cells[t])
        if(flag[v]) cells_at[v].push_back(int(t));
    std::vector<std::array<int, 3> > fresh; // the dirty edges that exist, (a, b, smallest cell)
    for(std::uint64_t key : dirty)
    {
      const int a = int(key >> 32), b = int(key & 0xffffffffu);
      int best = -1;
      for(int t : cells_at[a])
        if(m.local_index(t, b) >= 0) { best = t; break; }
      if(best >= 0) fresh.push_back({{a, b, best}});
      else c.found.erase(key);
    }
    // merge the kept entries and the fresh ones, both in (a, b) order
    // into the buffers of the previous merge (fresh memory is slow to touch)
    std::vector<std::array<int, 3> >& all = c.all_scratch;
    std::vector<char>& singular = c.singular_scratch;
    std::vector<char>& boundary = c.boundary_scratch;
    all.clear();
    singular.clear();
    boundary.clear();
    all.reserve(c.all.size() + fresh.size());
    singular.reserve(all.capacity());
    boundary.reserve(all.capacity());
    std::vector<std::size_t> which;
    std::size_t j = 0;
    auto less = [](const std::array<int, 3>& x, const std::array<int, 3>& y) {
      return x[0] < y[0] || (x[0] == y[0] && x[1] < y[1]);
    };
    for(std::size_t k = 0; k <= c.all.size(); ++k)
    {
      // the fresh edges before this kept one
      while(j < fresh.size() && (k == c.all.size() || !less(c.all[k], fresh[j])))
      {
        which.push_back(all.size());
        all.push_back(fresh[j++]);
        singular.push_back(0);
        boundary.push_back(0);
      }
      if(k == c.all.size()) break;
      if(std::binary_search(dirty.begin(), dirty.end(), edge_key(c.all[k][0], c.all[k][1]))) continue;
      all.push_back(c.all[k]);
      singular.push_back(c.singular[k]);
      boundary.push_back(c.is_boundary[k]);
    }
    c.all.swap(all);
    c.singular.swap(singular);
    c.is_boundary.swap(boundary);
    classify_listed_edges(m, c, &which);
    // (most cells changed, after a re-smoothing: built again, which also drops the dead facets)
    if(4 * changed.size() > n) build_boundary_data(m, c);
    else update_boundary_data(m, c, changed, c.cells);
  }
  else
  {
    // an edge's type reads the cells of its ring only, so the edges to classify again are
    // the edges of the changed cells
    std::vector<std::size_t> which;
    for(int t : changed)
      for(const auto& e : ce)
      {
        const int a = (std::min)(m.cells[t][e[0]], m.cells[t][e[1]]), b = (std::max)(m.cells[t][e[0]], m.cells[t][e[1]]);
        auto it = std::lower_bound(c.all.begin(), c.all.end(), std::array<int, 3>{{a, b, -1}});
        CGAL_assertion(it != c.all.end() && (*it)[0] == a && (*it)[1] == b);
        which.push_back(std::size_t(it - c.all.begin()));
      }
    std::sort(which.begin(), which.end());
    which.erase(std::unique(which.begin(), which.end()), which.end());
    classify_listed_edges(m, c, &which);
    // (most cells changed, after a re-smoothing: built again, which also drops the dead facets)
    if(4 * changed.size() > n) build_boundary_data(m, c);
    else update_boundary_data(m, c, changed, c.cells);
  }
  if(!usable)
  {
    // room for the refinements to come: fresh memory is what a copy costs most here
    c.matchings.reserve(n + n / 8);
    c.frames.reserve(n + n / 8);
    c.normal_axes.reserve(n + n / 8);
    c.cells.reserve(n + n / 8);
    c.neighbors.reserve(n + n / 8);
    c.points.reserve(m.points.size() + m.points.size() / 8);
    c.bf_index.reserve(4 * (n + n / 8));
    c.all.reserve(c.all.size() + c.all.size() / 8);
    c.singular.reserve(c.all.capacity());
    c.is_boundary.reserve(c.all.capacity());
  }
  if(topology)
  {
    c.cells = m.cells;
    c.neighbors = m.neighbors;
    c.points = m.points;
  }
  if(topology)
  {
    c.matchings = m.matchings;
    c.normal_axes = m.normal_axes;
    c.frames = m.frames;
  }
  else
    for(int t : changed) // the others are equal already
    {
      c.matchings[t] = m.matchings[t];
      c.normal_axes[t] = m.normal_axes[t];
      c.frames[t] = m.frames[t];
    }
  c.valid = true;
  return assemble_singularity_graph(m, c);
}

} // namespace internal

CGAL_HM_INLINE Singularity_graph compute_singularity_graph(const Tetrahedral_mesh& m)
{
  CGAL_precondition(m.matchings.size() == m.cells.size() && m.normal_axes.size() == m.cells.size());
  internal::Graph_edge_cache e;
  internal::list_unique_edges(m, e.all);
  e.singular.assign(e.all.size(), 0);
  e.is_boundary.assign(e.all.size(), 0);
  internal::classify_listed_edges(m, e, nullptr);
  internal::build_boundary_data(m, e);
  return internal::assemble_singularity_graph(m, e);
}

CGAL_HM_INLINE std::vector<int> feature_edge_curves(const Tetrahedral_mesh& m, std::size_t* number_of_curves)
{
  return internal::feature_edge_chains(m, false, number_of_curves);
}

CGAL_HM_INLINE Curve_hex_counts curve_hex_counts(const Tetrahedral_mesh& m, const Singularity_graph& g)
{
  std::map<std::array<int, 2>, int> hexes; // singular surface edges: their count, -1 if none fits
  for(const Singular_edge& e : g.edges)
    if(e.surface)
      hexes[e.vertices] = e.admissible && (e.valence == 1 || e.valence == 3) ? e.valence : -1;
  std::size_t number = 0;
  const std::vector<int> curve = feature_edge_curves(m, &number);
  std::vector<int> count(number, 0); // 0 none yet, -2 mixed
  std::size_t two_hex_singular = 0;
  for(std::size_t e = 0; e < curve.size(); ++e)
  {
    const auto it = hexes.find(m.feature_edges[e]);
    const int k = it == hexes.end() ? 2 : it->second;
    if(it != hexes.end() && m.is_two_hex_feature_edge(m.feature_edges[e][0], m.feature_edges[e][1]))
      ++two_hex_singular;
    int& c = count[curve[e]];
    if(c == 0) c = k;
    else if(c != k) c = -2;
  }
  Curve_hex_counts r;
  r.curves = number;
  r.two_hex_singular = two_hex_singular;
  for(int c : count)
  {
    if(c == 1) ++r.one;
    else if(c == 2) ++r.two;
    else if(c == 3) ++r.three;
    else ++r.mixed;
  }
  return r;
}

} // namespace Hexahedral_meshing
} // namespace CGAL

#endif // CGAL_HEXAHEDRAL_MESHING_INTERNAL_SINGULARITY_GRAPH_IMPL_H

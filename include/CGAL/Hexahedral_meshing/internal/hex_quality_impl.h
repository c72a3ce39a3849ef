// Copyright (c) 2026 The Hexahedral_meshing developers.
// This file is part of the Hexahedral_meshing package for CGAL.
// SPDX-License-Identifier: GPL-3.0-or-later OR LicenseRef-Commercial
//
// Implementation of <CGAL/Hexahedral_meshing/hex_quality.h>.

#ifndef CGAL_HEXAHEDRAL_MESHING_INTERNAL_HEX_QUALITY_IMPL_H
#define CGAL_HEXAHEDRAL_MESHING_INTERNAL_HEX_QUALITY_IMPL_H

#include <CGAL/Hexahedral_meshing/hex_quality.h>
#include <CGAL/Hexahedral_meshing/internal/fan_cycle.h>

#include <CGAL/AABB_tree.h>
#include <CGAL/AABB_traits.h>
#include <CGAL/AABB_triangle_primitive.h>
#include <CGAL/Exact_rational.h>
#include <CGAL/Interval_nt.h>

#include <algorithm>
#include <cmath>
#include <sstream>
#include <tuple>

namespace CGAL {
namespace Hexahedral_meshing {
namespace internal {

// Verdict's own bounds (verdict.h): below VERDICT_DBL_MIN a length counts as zero, and
// results are clamped to +-VERDICT_DBL_MAX.
constexpr double verdict_dbl_min = 1.0e-30;
constexpr double verdict_dbl_max = 1.0e+30;

struct Vec { double x, y, z; };
inline Vec sub(const Point_3& a, const Point_3& b) { return {a.x() - b.x(), a.y() - b.y(), a.z() - b.z()}; }
inline double dot(const Vec& a, const Vec& b) { return a.x * b.x + a.y * b.y + a.z * b.z; }
inline Vec cross(const Vec& a, const Vec& b)
{
  return {a.y * b.z - a.z * b.y, a.z * b.x - a.x * b.z, a.x * b.y - a.y * b.x};
}
inline double norm(const Vec& a) { return std::sqrt(dot(a, a)); }

// the three principal axes at the hex centre, summed in Verdict's order
inline void principal_axes(const std::array<Point_3, 8>& p, Vec e[3])
{
  static const int plus[3][4] = {{1, 2, 5, 6}, {2, 3, 6, 7}, {4, 5, 6, 7}};
  static const int minus[3][4] = {{0, 3, 4, 7}, {0, 1, 4, 5}, {0, 1, 2, 3}};
  for(int k = 0; k < 3; ++k)
  {
    double v[3];
    for(int d = 0; d < 3; ++d)
    {
      double s = p[plus[k][0]][d];
      for(int i = 1; i < 4; ++i) s += p[plus[k][i]][d];
      for(int i = 0; i < 4; ++i) s -= p[minus[k][i]][d];
      v[d] = s;
    }
    e[k] = {v[0], v[1], v[2]};
  }
}

// the two faces of the hex that contain local edge e
inline const std::array<int, 2>& faces_of_edge(int e)
{
  static const std::array<std::array<int, 2>, 12> table = [] {
    std::array<std::array<int, 2>, 12> t{};
    for(int e = 0; e < 12; ++e)
    {
      int n = 0;
      const auto& ev = Hex_mesh::edge_local_vertices(e);
      for(int f = 0; f < 6; ++f)
      {
        const auto& fv = Hex_mesh::face_local_vertices(f);
        for(int k = 0; k < 4; ++k)
        {
          int a = fv[k], b = fv[(k + 1) % 4];
          if((a == ev[0] && b == ev[1]) || (a == ev[1] && b == ev[0])) t[e][n++] = f;
        }
      }
    }
    return t;
  }();
  return table[e];
}

// A quad as its cycle rotated to start at its smallest vertex.
inline std::array<int, 4> canonical_quad(const std::array<int, 4>& q)
{
  int s = int(std::min_element(q.begin(), q.end()) - q.begin());
  return {{q[s], q[(s + 1) % 4], q[(s + 2) % 4], q[(s + 3) % 4]}};
}

struct Quad_record
{
  std::array<int, 4> key; // sorted vertices
  std::array<int, 4> cycle; // canonical cycle
  int hex, face;
};

inline std::vector<Quad_record> sorted_quads(const Hex_mesh& m)
{
  std::vector<Quad_record> q;
  q.reserve(6 * m.hexes.size());
  for(std::size_t h = 0; h < m.hexes.size(); ++h)
    for(int f = 0; f < 6; ++f)
    {
      const auto& fv = Hex_mesh::face_local_vertices(f);
      std::array<int, 4> c = {{m.hexes[h][fv[0]], m.hexes[h][fv[1]], m.hexes[h][fv[2]], m.hexes[h][fv[3]]}};
      Quad_record r;
      r.cycle = canonical_quad(c);
      r.key = c;
      std::sort(r.key.begin(), r.key.end());
      r.hex = int(h);
      r.face = f;
      q.push_back(r);
    }
  std::sort(q.begin(), q.end(), [](const Quad_record& a, const Quad_record& b) {
    return std::tie(a.key, a.hex, a.face) < std::tie(b.key, b.hex, b.face);
  });
  return q;
}

} // namespace internal

CGAL_HM_INLINE double scaled_jacobian(const std::array<Point_3, 8>& p)
{
  using namespace internal;
  double result = verdict_dbl_max;
  auto corner = [&result](const Vec& a, const Vec& b, const Vec& c) {
    const double la = dot(a, a), lb = dot(b, b), lc = dot(c, c);
    if(la <= verdict_dbl_min || lb <= verdict_dbl_min || lc <= verdict_dbl_min) return false;
    const double j = dot(a, cross(b, c)) / std::sqrt(la * lb * lc);
    result = (std::min)(result, j);
    return true;
  };
  Vec e[3];
  principal_axes(p, e);
  if(!corner(e[0], e[1], e[2])) return verdict_dbl_max;
  for(int i = 0; i < 8; ++i)
  {
    const auto& n = Hex_mesh::corner_neighbors(i);
    if(!corner(sub(p[n[0]], p[i]), sub(p[n[1]], p[i]), sub(p[n[2]], p[i]))) return verdict_dbl_max;
  }
  return (std::max)((std::min)(result, verdict_dbl_max), -verdict_dbl_max);
}

CGAL_HM_INLINE bool is_positively_oriented(const std::array<Point_3, 8>& p)
{
  for(int i = 0; i < 8; ++i)
  {
    const auto& n = Hex_mesh::corner_neighbors(i);
    if(CGAL::orientation(p[i], p[n[0]], p[n[1]], p[n[2]]) != CGAL::POSITIVE) return false;
  }
  // centre Jacobian: determinant of sums of coordinates; interval filter, then exact
  static const int plus[3][4] = {{1, 2, 5, 6}, {2, 3, 6, 7}, {4, 5, 6, 7}};
  static const int minus[3][4] = {{0, 3, 4, 7}, {0, 1, 4, 5}, {0, 1, 2, 3}};
  auto det_sign = [&](auto zero) {
    typedef decltype(zero) NT;
    NT e[3][3];
    for(int k = 0; k < 3; ++k)
      for(int d = 0; d < 3; ++d)
      {
        NT s = zero;
        for(int i = 0; i < 4; ++i) s += NT(p[plus[k][i]][d]) - NT(p[minus[k][i]][d]);
        e[k][d] = s;
      }
    return e[0][0] * (e[1][1] * e[2][2] - e[1][2] * e[2][1]) - e[0][1] * (e[1][0] * e[2][2] - e[1][2] * e[2][0]) +
           e[0][2] * (e[1][0] * e[2][1] - e[1][1] * e[2][0]);
  };
  {
    CGAL::Interval_nt<> d = det_sign(CGAL::Interval_nt<>(0));
    if(d.inf() > 0) return true;
    if(d.sup() < 0) return false;
  }
  CGAL::Exact_rational d = det_sign(CGAL::Exact_rational(0));
  return CGAL::sign(d) == CGAL::POSITIVE;
}

CGAL_HM_INLINE std::string Hex_mesh_check::summary() const
{
  if(problems.empty()) return "valid";
  std::ostringstream s;
  s << problems.front();
  if(problems.size() > 1) s << " (and " << (problems.size() - 1) << " more problems)";
  return s.str();
}

CGAL_HM_INLINE Hex_mesh_check check_hex_mesh(const Hex_mesh& m)
{
  Hex_mesh_check r;
  auto problem = [&r](const std::string& s) {
    r.valid = false;
    if(r.problems.size() < 20) r.problems.push_back(s);
  };
  const int nv = int(m.points.size());
  if(m.hexes.empty()) { problem("the mesh has no hexahedra"); return r; }
  for(std::size_t h = 0; h < m.hexes.size(); ++h)
  {
    std::array<int, 8> s = m.hexes[h];
    for(int v : s)
      if(v < 0 || v >= nv)
      {
        problem("hexahedron " + std::to_string(h) + " references vertex " + std::to_string(v) + ", out of range");
        return r;
      }
    std::sort(s.begin(), s.end());
    if(std::adjacent_find(s.begin(), s.end()) != s.end() && r.repeated_vertex_hexes++ == 0)
      problem("hexahedron " + std::to_string(h) + " has a repeated vertex");
  }
  if(r.repeated_vertex_hexes) return r;
  for(std::size_t h = 0; h < m.hexes.size(); ++h)
    if(!is_positively_oriented(m.corners(h)) && r.inverted_hexes++ == 0)
      problem("hexahedron " + std::to_string(h) + " is inverted or degenerate");

  // quads: one or two hexes, opposite orientations
  std::vector<internal::Quad_record> q = internal::sorted_quads(m);
  std::vector<std::array<int, 4> > boundary;
  for(std::size_t i = 0; i < q.size();)
  {
    std::size_t j = i;
    while(j < q.size() && q[j].key == q[i].key) ++j;
    if(j - i == 1)
    {
      const auto& fv = Hex_mesh::face_local_vertices(q[i].face);
      const auto& hx = m.hexes[q[i].hex];
      boundary.push_back({{hx[fv[0]], hx[fv[1]], hx[fv[2]], hx[fv[3]]}});
    }
    else if(j - i == 2)
    {
      ++r.interior_quads;
      const auto& a = q[i].cycle;
      const auto& b = q[i + 1].cycle;
      bool opposite = (a[0] == b[0] && a[1] == b[3] && a[2] == b[2] && a[3] == b[1]);
      if(!opposite && r.misoriented_quads++ == 0)
        problem("hexahedra " + std::to_string(q[i].hex) + " and " + std::to_string(q[i + 1].hex) +
                " share a quad without opposite orientations");
    }
    else if(r.non_manifold_quads++ == 0)
      problem("a quad is shared by " + std::to_string(j - i) + " hexahedra");
    i = j;
  }
  r.boundary_quads = boundary.size();
  // boundary: closed 2-manifold
  struct E { int a, b, q, k; };
  std::vector<E> es;
  for(std::size_t f = 0; f < boundary.size(); ++f)
    for(int k = 0; k < 4; ++k)
    {
      int a = boundary[f][k], b = boundary[f][(k + 1) % 4];
      es.push_back({std::min(a, b), std::max(a, b), int(f), k});
    }
  std::sort(es.begin(), es.end(), [](const E& x, const E& y) { return std::tie(x.a, x.b, x.q, x.k) < std::tie(y.a, y.b, y.q, y.k); });
  std::size_t nedges = 0;
  for(std::size_t i = 0; i < es.size();)
  {
    std::size_t j = i;
    while(j < es.size() && es[j].a == es[i].a && es[j].b == es[i].b) ++j;
    ++nedges;
    if(j - i != 2 && r.non_manifold_boundary_edges++ == 0)
      problem("boundary edge (" + std::to_string(es[i].a) + ", " + std::to_string(es[i].b) + ") is in " +
              std::to_string(j - i) + " boundary quads (the boundary is not a closed 2-manifold)");
    i = j;
  }
  std::vector<std::vector<std::pair<int, int> > > fan(m.points.size());
  for(const auto& b : boundary)
    for(int k = 0; k < 4; ++k) fan[b[k]].push_back({b[(k + 1) % 4], b[(k + 3) % 4]});
  std::size_t nbv = 0;
  for(std::size_t v = 0; v < fan.size(); ++v)
  {
    auto& f = fan[v];
    if(f.empty()) continue;
    ++nbv;
    if(r.non_manifold_boundary_edges) continue;
    if(!internal::is_single_fan_cycle(f) && r.non_manifold_vertices++ == 0)
      problem("boundary vertex " + std::to_string(v) + " is non-manifold");
  }
  r.euler_characteristic = long(nbv) - long(nedges) + long(boundary.size());
  return r;
}

CGAL_HM_INLINE Triangle_soup hex_boundary_surface(const Hex_mesh& m)
{
  Triangle_soup s;
  s.name = "hex boundary";
  std::vector<internal::Quad_record> q = internal::sorted_quads(m);
  std::vector<int> id(m.points.size(), -1);
  auto vid = [&](int v) {
    if(id[v] < 0) { id[v] = int(s.points.size()); s.points.push_back(m.points[v]); }
    return id[v];
  };
  for(std::size_t i = 0; i < q.size();)
  {
    std::size_t j = i;
    while(j < q.size() && q[j].key == q[i].key) ++j;
    if(j - i == 1)
    {
      const auto& fv = Hex_mesh::face_local_vertices(q[i].face);
      const auto& hx = m.hexes[q[i].hex];
      int a = vid(hx[fv[0]]), b = vid(hx[fv[1]]), c = vid(hx[fv[2]]), d = vid(hx[fv[3]]);
      s.triangles.push_back({{a, b, c}});
      s.triangles.push_back({{a, c, d}});
    }
    i = j;
  }
  return s;
}

CGAL_HM_INLINE double hausdorff_distance(const Triangle_soup& a, const Triangle_soup& b, double spacing)
{
  typedef Kernel::Triangle_3 Triangle_3;
  typedef std::vector<Triangle_3>::const_iterator Iterator;
  typedef CGAL::AABB_triangle_primitive<Kernel, Iterator> Primitive;
  typedef CGAL::AABB_tree<CGAL::AABB_traits<Kernel, Primitive> > Tree;
  auto one_sided = [spacing](const Triangle_soup& from, const Triangle_soup& to) {
    std::vector<Triangle_3> tris;
    tris.reserve(to.triangles.size());
    for(const auto& t : to.triangles) tris.emplace_back(to.points[t[0]], to.points[t[1]], to.points[t[2]]);
    if(tris.empty()) return std::numeric_limits<double>::infinity();
    Tree tree(tris.begin(), tris.end());
    tree.accelerate_distance_queries();
    double d2 = 0;
    std::vector<char> used(from.points.size(), 0);
    for(const auto& t : from.triangles) for(int v : t) used[v] = 1;
    for(std::size_t v = 0; v < from.points.size(); ++v)
      if(used[v]) d2 = (std::max)(d2, CGAL::to_double(tree.squared_distance(from.points[v])));
    for(const auto& t : from.triangles)
    {
      // rows parallel to the longest edge a-b, from it to the opposite vertex c, samples
      // `spacing` apart along each row and between rows: about area / spacing^2 samples
      // however thin the triangle (a k x k grid would put k^2 samples on a sliver)
      const Point_3* v[3] = {&from.points[t[0]], &from.points[t[1]], &from.points[t[2]]};
      int e = 0;
      for(int i = 1; i < 3; ++i)
        if(CGAL::squared_distance(*v[i], *v[(i + 1) % 3]) > CGAL::squared_distance(*v[e], *v[(e + 1) % 3])) e = i;
      const Point_3 &a = *v[e], &b = *v[(e + 1) % 3], &c = *v[(e + 2) % 3];
      const double base = std::sqrt(CGAL::squared_distance(a, b));
      if(!(base > 0)) continue;
      const double height = std::sqrt(CGAL::cross_product(b - a, c - a).squared_length()) / base;
      const int rows = (std::min)((std::max)(int(std::ceil(height / spacing)), 1), 4096);
      Point_3 hint = tree.closest_point(a);
      for(int r = 0; r <= rows; ++r)
      {
        const double s = double(r) / rows;
        const Point_3 x0 = a + s * (c - a), x1 = b + s * (c - b);
        const int n = (std::min)((std::max)(int(std::ceil(base * (1 - s) / spacing)), 1), 4096);
        for(int i = 0; i <= n; ++i)
        {
          if(r == rows && i > 0) break; // the row at c is a single point
          const Point_3 x = x0 + (double(i) / n) * (x1 - x0);
          // consecutive samples are close: the previous closest point is a good hint
          hint = tree.closest_point(x, hint);
          d2 = (std::max)(d2, CGAL::squared_distance(x, hint));
        }
      }
    }
    return std::sqrt(d2);
  };
  return (std::max)(one_sided(a, b), one_sided(b, a));
}

CGAL_HM_INLINE Hex_quality evaluate_hex_quality(const Hex_mesh& m, const Triangle_soup* reference)
{
  using namespace internal;
  Hex_quality q;
  q.hexes = m.hexes.size();
  q.vertices = m.points.size();
  if(m.hexes.empty()) return q;
  q.scaled_jacobians.resize(m.hexes.size());
  q.sj_min = std::numeric_limits<double>::infinity();
  q.dihedral_min_deg = 180;
  q.dihedral_max_deg = 0;
  double sj_sum = 0, er_sum = 0;
  std::size_t below = 0;
  for(std::size_t h = 0; h < m.hexes.size(); ++h)
  {
    const std::array<Point_3, 8> p = m.corners(h);
    const double sj = scaled_jacobian(p);
    q.scaled_jacobians[h] = sj;
    q.sj_min = (std::min)(q.sj_min, sj);
    sj_sum += sj;
    if(sj < 0.3) ++below;
    double lmin = std::numeric_limits<double>::infinity(), lmax = 0;
    for(int e = 0; e < 12; ++e)
    {
      const auto& ev = Hex_mesh::edge_local_vertices(e);
      double l = norm(sub(p[ev[1]], p[ev[0]]));
      lmin = (std::min)(lmin, l);
      lmax = (std::max)(lmax, l);
    }
    const double er = lmin > 0 ? lmax / lmin : verdict_dbl_max;
    er_sum += er;
    q.edge_ratio_max = (std::max)(q.edge_ratio_max, er);
    // face normals: the vector area (p2 - p0) x (p3 - p1), i.e. the average of the
    // normals of both triangulations of the quad
    Vec n[6];
    for(int f = 0; f < 6; ++f)
    {
      const auto& fv = Hex_mesh::face_local_vertices(f);
      n[f] = cross(sub(p[fv[2]], p[fv[0]]), sub(p[fv[3]], p[fv[1]]));
    }
    for(int e = 0; e < 12; ++e)
    {
      const auto& fe = faces_of_edge(e);
      const double l = norm(n[fe[0]]) * norm(n[fe[1]]);
      if(!(l > 0)) continue;
      const double c = (std::max)(-1., (std::min)(1., dot(n[fe[0]], n[fe[1]]) / l));
      const double angle = 180. - std::acos(c) * 180. / CGAL_PI;
      q.dihedral_min_deg = (std::min)(q.dihedral_min_deg, angle);
      q.dihedral_max_deg = (std::max)(q.dihedral_max_deg, angle);
    }
  }
  q.sj_mean = sj_sum / double(m.hexes.size());
  q.edge_ratio_mean = er_sum / double(m.hexes.size());
  q.sj_below_0_3 = double(below) / double(m.hexes.size());

  // edges: valence of vertices and hexes around edges
  std::vector<std::array<int, 2> > edges;
  edges.reserve(12 * m.hexes.size());
  for(const auto& hx : m.hexes)
    for(int e = 0; e < 12; ++e)
    {
      const auto& ev = Hex_mesh::edge_local_vertices(e);
      edges.push_back({{std::min(hx[ev[0]], hx[ev[1]]), std::max(hx[ev[0]], hx[ev[1]])}});
    }
  std::sort(edges.begin(), edges.end());
  std::vector<char> on_boundary(m.points.size(), 0);
  std::vector<std::array<int, 2> > boundary_edges;
  {
    std::vector<Quad_record> qs = sorted_quads(m);
    for(std::size_t i = 0; i < qs.size();)
    {
      std::size_t j = i;
      while(j < qs.size() && qs[j].key == qs[i].key) ++j;
      if(j - i == 1)
        for(int k = 0; k < 4; ++k)
        {
          int a = qs[i].cycle[k], b = qs[i].cycle[(k + 1) % 4];
          on_boundary[a] = 1;
          boundary_edges.push_back({{std::min(a, b), std::max(a, b)}});
        }
      i = j;
    }
    std::sort(boundary_edges.begin(), boundary_edges.end());
  }
  std::vector<int> valence(m.points.size(), 0);
  for(std::size_t i = 0; i < edges.size();)
  {
    std::size_t j = i;
    while(j < edges.size() && edges[j] == edges[i]) ++j;
    ++valence[edges[i][0]];
    ++valence[edges[i][1]];
    const bool interior = !std::binary_search(boundary_edges.begin(), boundary_edges.end(), edges[i]);
    if(interior && j - i != 4) ++q.singular_interior_edges;
    i = j;
  }
  std::size_t regular = 0;
  for(std::size_t v = 0; v < m.points.size(); ++v)
    if(!on_boundary[v] && valence[v] > 0)
    {
      ++q.interior_vertices;
      if(valence[v] == 6) ++regular;
    }
  q.regular_vertex_fraction = q.interior_vertices ? double(regular) / double(q.interior_vertices) : 1.;

  if(reference && !reference->triangles.empty())
  {
    CGAL::Bbox_3 b = reference->points[0].bbox();
    for(const Point_3& p : reference->points) b += p.bbox();
    const double diag = std::sqrt(CGAL::square(b.xmax() - b.xmin()) + CGAL::square(b.ymax() - b.ymin()) +
                                  CGAL::square(b.zmax() - b.zmin()));
    q.hausdorff_rel = hausdorff_distance(hex_boundary_surface(m), *reference, diag / 500.) / diag;
  }
  return q;
}

} // namespace Hexahedral_meshing
} // namespace CGAL

#endif // CGAL_HEXAHEDRAL_MESHING_INTERNAL_HEX_QUALITY_IMPL_H

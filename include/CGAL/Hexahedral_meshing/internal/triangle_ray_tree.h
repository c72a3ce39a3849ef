// Copyright (c) 2026 The Hexahedral_meshing developers.
// This file is part of the Hexahedral_meshing package for CGAL.
// SPDX-License-Identifier: GPL-3.0-or-later OR LicenseRef-Commercial
//
// The first triangle along a ray, for the thickness rays of the sizing field (up to six per
// surface triangle).  A bounding-volume hierarchy in doubles, visited nearer box first,
// narrows the triangles down to the few that may be hit first; the caller decides among
// them with the kernel, so the answer is an AABB_tree's, faster (an AABB_tree ray spends
// most of its time in filtered ray-box and ray-triangle tests).
#ifndef CGAL_HEXAHEDRAL_MESHING_INTERNAL_TRIANGLE_RAY_TREE_H
#define CGAL_HEXAHEDRAL_MESHING_INTERNAL_TRIANGLE_RAY_TREE_H

#include <CGAL/Hexahedral_meshing/internal/kernel.h>

#include <algorithm>
#include <cmath>
#include <array>
#include <limits>
#include <utility>
#include <vector>

namespace CGAL {
namespace Hexahedral_meshing {
namespace internal {

class Triangle_ray_tree
{
  typedef std::array<double, 9> Corners; // a, b, c

  struct Node
  {
    double lo[3], hi[3];
    int left = -1, right = -1; // children, or -1 in a leaf
    int first = 0, count = 0;  // a leaf's triangles in `order_`
  };

public:
  explicit Triangle_ray_tree(const std::vector<Kernel::Triangle_3>& triangles)
  {
    for(const auto& t : triangles)
      corners_.push_back({t[0].x(), t[0].y(), t[0].z(), t[1].x(), t[1].y(), t[1].z(), t[2].x(), t[2].y(), t[2].z()});
    order_.resize(corners_.size());
    for(std::size_t i = 0; i < order_.size(); ++i) order_[i] = int(i);
    if(!corners_.empty()) build(0, int(corners_.size()), 0);
  }

  /// the triangles that the ray from `o` along the unit direction `u` may meet first among
  /// those for which `skip(index)` is false, as (ray parameter, index): every
  /// triangle that the test in doubles, widened by 1e-9 of its edges, finds no farther than
  /// 1e-6 (relative) beyond the nearest clear hit.  The first exact intersection is among
  /// them, for the caller to find with exact predicates; empty if the ray meets nothing
  template <typename Skip>
  void first_hit_candidates(const Point_3& o, const Vector_3& u, const Skip& skip,
                            std::vector<std::pair<double, int> >& candidates) const
  {
    candidates.clear();
    const double p[3] = {o.x(), o.y(), o.z()}, v[3] = {u.x(), u.y(), u.z()};
    double inv[3];
    for(int d = 0; d < 3; ++d) inv[d] = 1. / v[d]; // +-infinity along an axis-parallel ray
    double clear = std::numeric_limits<double>::infinity(); // the nearest clear hit
    // (never infinite, so that missed boxes and triangles, at infinity, fail `<= bound()`)
    const auto bound = [&clear]() { return std::isfinite(clear) ? clear + 1e-6 * clear : std::numeric_limits<double>::max(); };
    if(nodes_.empty()) return;
    std::pair<int, double> stack[2 * max_depth + 2];
    int top = 0;
    stack[top++] = {0, box_entry(nodes_[0], p, inv)};
    while(top > 0)
    {
      const std::pair<int, double> e = stack[--top];
      if(!(e.second <= bound())) continue; // (a missed box: infinity)
      const Node& n = nodes_[std::size_t(e.first)];
      if(n.left < 0)
      {
        for(int i = n.first; i < n.first + n.count; ++i)
        {
          const int t = order_[std::size_t(i)];
          bool inside = false;
          const double h = ray_triangle(corners_[std::size_t(t)], p, v, inside);
          if(!(h <= bound()) || skip(t)) continue;
          candidates.emplace_back(h, t);
          if(inside && h < clear) clear = h;
        }
        continue;
      }
      const std::pair<int, double> l(n.left, box_entry(nodes_[std::size_t(n.left)], p, inv)),
        r(n.right, box_entry(nodes_[std::size_t(n.right)], p, inv));
      stack[top++] = l.second <= r.second ? r : l;
      stack[top++] = l.second <= r.second ? l : r;
    }
    const double b = bound();
    candidates.erase(std::remove_if(candidates.begin(), candidates.end(),
                                    [b](const std::pair<double, int>& c) { return !(c.first <= b); }),
                     candidates.end());
  }

private:
  // median splits along the longest axis of the box; leaves of at most 4 triangles.  The
  // depth is about log2(n / 4), far below `max_depth` for any surface that fits in memory
  static constexpr int max_depth = 60;

  int build(int first, int last, int depth)
  {
    const int id = int(nodes_.size());
    nodes_.emplace_back();
    Node n;
    for(int d = 0; d < 3; ++d)
    {
      n.lo[d] = std::numeric_limits<double>::infinity();
      n.hi[d] = -n.lo[d];
    }
    for(int i = first; i < last; ++i)
      for(int v = 0; v < 3; ++v)
        for(int d = 0; d < 3; ++d)
        {
          const double x = corners_[std::size_t(order_[std::size_t(i)])][std::size_t(3 * v + d)];
          n.lo[d] = (std::min)(n.lo[d], x);
          n.hi[d] = (std::max)(n.hi[d], x);
        }
    if(last - first <= 4 || depth >= max_depth)
    {
      n.first = first;
      n.count = last - first;
      nodes_[std::size_t(id)] = n;
      return id;
    }
    int axis = 0;
    for(int d = 1; d < 3; ++d)
      if(n.hi[d] - n.lo[d] > n.hi[axis] - n.lo[axis]) axis = d;
    const auto centre = [&](int t) {
      const Corners& c = corners_[std::size_t(t)];
      return c[std::size_t(axis)] + c[std::size_t(3 + axis)] + c[std::size_t(6 + axis)];
    };
    const int mid = (first + last) / 2;
    std::nth_element(order_.begin() + first, order_.begin() + mid, order_.begin() + last,
                     [&](int a, int b) { return centre(a) < centre(b) || (centre(a) == centre(b) && a < b); });
    n.left = build(first, mid, depth + 1);
    n.right = build(mid, last, depth + 1);
    nodes_[std::size_t(id)] = n;
    return id;
  }

  // where the ray p + t v (t >= 0; inv = 1 / v) enters the box (infinity if it misses it)
  static double box_entry(const Node& n, const double p[3], const double inv[3])
  {
    double t0 = 0, t1 = std::numeric_limits<double>::infinity();
    for(int d = 0; d < 3; ++d)
    {
      double a = (n.lo[d] - p[d]) * inv[d], b = (n.hi[d] - p[d]) * inv[d];
      if(a > b) std::swap(a, b);
      // NaN (0 * infinity: the ray in a slab's plane) keeps the bounds, the box is kept
      if(a > t0) t0 = a;
      if(b < t1) t1 = b;
    }
    return t0 <= t1 ? t0 : std::numeric_limits<double>::infinity();
  }

  // the ray parameter where p + t v (t >= 0) crosses the triangle widened by 1e-9 (in
  // barycentric coordinates), or infinity; `inside`: it crosses the triangle shrunk by as
  // much, so that rounding cannot make it miss (Moeller and Trumbore's test)
  static double ray_triangle(const Corners& c, const double p[3], const double v[3], bool& inside)
  {
    double e1[3], e2[3], s[3];
    for(int d = 0; d < 3; ++d)
    {
      e1[d] = c[std::size_t(3 + d)] - c[std::size_t(d)];
      e2[d] = c[std::size_t(6 + d)] - c[std::size_t(d)];
      s[d] = p[d] - c[std::size_t(d)];
    }
    const double h[3] = {v[1] * e2[2] - v[2] * e2[1], v[2] * e2[0] - v[0] * e2[2], v[0] * e2[1] - v[1] * e2[0]};
    const double det = dot(e1, h);
    const double none = std::numeric_limits<double>::infinity(), eps = 1e-9;
    inside = false;
    if(det == 0 || !std::isfinite(det)) return none;
    const double f = 1. / det, a = f * dot(s, h);
    if(a < -eps || a > 1 + eps) return none;
    const double q[3] = {s[1] * e1[2] - s[2] * e1[1], s[2] * e1[0] - s[0] * e1[2], s[0] * e1[1] - s[1] * e1[0]};
    const double b = f * dot(v, q);
    if(b < -eps || a + b > 1 + eps) return none;
    const double t = f * dot(e2, q);
    if(!(t >= -eps * std::sqrt(dot(e1, e1) + dot(e2, e2)))) return none;
    inside = a > eps && b > eps && a + b < 1 - eps && t > 0;
    return (std::max)(t, 0.);
  }

  static double dot(const double* u, const double* v) { return u[0] * v[0] + u[1] * v[1] + u[2] * v[2]; }

  std::vector<Corners> corners_;
  std::vector<int> order_;
  std::vector<Node> nodes_;
};

} // namespace internal
} // namespace Hexahedral_meshing
} // namespace CGAL

#endif // CGAL_HEXAHEDRAL_MESHING_INTERNAL_TRIANGLE_RAY_TREE_H

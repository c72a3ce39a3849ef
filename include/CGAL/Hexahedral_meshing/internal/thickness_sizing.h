// Copyright (c) 2026 The Hexahedral_meshing developers.
// This file is part of the Hexahedral_meshing package for CGAL.
// SPDX-License-Identifier: GPL-3.0-or-later OR LicenseRef-Commercial
//
// A sizing field from the shape: per surface triangle, the local thickness of the solid and
// the width of the gap in front of it, by rays along the normal, so that thin parts and
// narrow gaps get tets small enough to keep the surface's topology (Mesh_3's sizing), and,
// on request, thin parts hexes small enough to have two across (the map's cell sizes).
#ifndef CGAL_HEXAHEDRAL_MESHING_INTERNAL_THICKNESS_SIZING_H
#define CGAL_HEXAHEDRAL_MESHING_INTERNAL_THICKNESS_SIZING_H

#include <CGAL/Hexahedral_meshing/Triangle_soup.h>
#include <CGAL/Hexahedral_meshing/internal/kernel.h>
#include <CGAL/Hexahedral_meshing/internal/triangle_ray_tree.h>

#include <CGAL/AABB_tree.h>
#include <CGAL/AABB_traits.h>
#include <CGAL/AABB_triangle_primitive.h>
#include <CGAL/intersections.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <memory>
#include <vector>

namespace CGAL {
namespace Hexahedral_meshing {
namespace internal {

// How fine the tets at a thin part are: `fraction` of its width, growing by `grading` per
// unit distance away from it
struct Thickness_rule
{
  double fraction, grading;
};

// size(p) = min(largest, s(t) + g(t) * d(p, t)) with t the surface triangle nearest to p.
// s(t) = clamp(fraction * width, smallest, largest), the width the thickness of the solid
// under t or the gap in front of it (without `gaps`, the thickness alone), whichever gives
// the smaller size, and g(t) that rule's grading.  A round part (a tube, a finger: some ray
// tilted 30 degrees from the inner normal leaves it sooner than the normal one) has the
// frame field's singular lines inside, which need several tets between them and the wall:
// `round`; a flat one (a plate, whose tilted rays are all longer) and a gap only need to
// keep the surface's topology: `flat`
class Thickness_sizing
{
  typedef Kernel::Triangle_3 Triangle_3;
  typedef std::vector<Kernel::Triangle_3>::const_iterator Iterator;
  typedef CGAL::AABB_triangle_primitive<Kernel, Iterator> Primitive;
  typedef CGAL::AABB_traits<Kernel, Primitive> Traits;
  typedef CGAL::AABB_tree<Traits> Tree;

public:
  // `gaps`: the width of the gap in front of a triangle counts too (for tets, which must
  // keep two parts apart; hexes only need the thickness)
  // (the rules' values are the callers': `Tetrahedralization_options` holds the tets' ones)
  Thickness_sizing(const Triangle_soup& s, double largest, double smallest, Thickness_rule round,
                   Thickness_rule flat, bool gaps = true)
    : largest_(largest), triangles_(new std::vector<Triangle_3>())
  {
    for(const auto& t : s.triangles)
    {
      triangles_->emplace_back(s.points[t[0]], s.points[t[1]], s.points[t[2]]);
      normals_.push_back(CGAL::normal(s.points[t[0]], s.points[t[1]], s.points[t[2]]));
    }
    rays_.reset(new Triangle_ray_tree(*triangles_));
    tree_.reset(new Tree(triangles_->cbegin(), triangles_->cend()));
    tree_->accelerate_distance_queries();
    size_.assign(triangles_->size(), largest);
    grading_.assign(triangles_->size(), flat.grading);
    depth_.assign(triangles_->size(), 0.);
    for(std::size_t f = 0; f < triangles_->size(); ++f)
    {
      const double thickness = distance_along_normal(f, -1.);
      // the tilted rays only where the round rule would refine
      const Thickness_rule& rule = round.fraction * thickness < largest && is_round(f, thickness) ? round : flat;
      double size = rule.fraction * thickness, grading = rule.grading;
      const double gap = gaps ? flat.fraction * distance_along_normal(f, 1.) : std::numeric_limits<double>::infinity();
      if(gap < size) { size = gap; grading = flat.grading; }
      size_[f] = (std::max)(smallest, (std::min)(largest, size));
      grading_[f] = grading;
      // the refined sizes reach (largest - size) / grading inside, but not beyond the
      // middle of the part (the other wall's triangles are nearer there)
      depth_[f] = (std::min)((largest - size_[f]) / grading, 0.5 * thickness);
    }
    mark_refined_neighbourhood();
  }

  /// the tets the refinement adds to a uniform mesh at the largest size: under a triangle
  /// of size s below the largest, the layer D deep where the size is s + g x at depth x,
  /// with 8.5 / 0.6 / size^3 tets per volume (a regular tet of edge s has volume s^3 / 8.5,
  /// and Mesh_3's tets are about 0.6 of that): area * 5.1 * the integral of dx / (s + g x)^3
  /// over [0, D] (D at least 2 s, the layer Mesh_3 refines at a surface)
  double additional_tets() const
  {
    double n = 0;
    for(std::size_t f = 0; f < size_.size(); ++f)
      if(size_[f] < largest_)
      {
        const double area = std::sqrt((*triangles_)[f].squared_area());
        const double s = size_[f], g = grading_[f], D = (std::max)(2. * s, depth_[f]), e = s + g * D;
        n += 0.6 * 8.5 * area * (1. / (s * s) - 1. / (e * e)) / (2. * g);
      }
    return n;
  }

  /// the size of triangle f (its thickness and gap, clamped)
  double triangle_size(std::size_t f) const { return size_[f]; }
  /// the growth of the size away from triangle f, per unit distance
  double triangle_grading(std::size_t f) const { return grading_[f]; }
  double largest_size() const { return largest_; }

  /// the smallest size of a triangle (the finest part of the field)
  double smallest_size() const
  {
    return size_.empty() ? largest_ : *std::min_element(size_.begin(), size_.end());
  }

  template <typename Index>
  double operator()(const Point_3& p, int, const Index&) const
  {
    return (*this)(p);
  }
  double operator()(const Point_3& p) const
  {
    // far from every refined triangle the size is the largest whichever triangle is
    // nearest: no query (the same value as with it)
    if(!near_refined(p)) return largest_;
    // (an AABB_tree query: which of equally near triangles it returns -- a point on an edge
    // -- decides the size there, and the tet meshes of the models that mesh depend on it)
    const auto cp = tree_->closest_point_and_primitive(p);
    const std::size_t f = std::size_t(std::distance(triangles_->cbegin(), cp.second));
    const double d = std::sqrt(CGAL::squared_distance(p, cp.first));
    return (std::min)(largest_, size_[f] + grading_[f] * d);
  }

private:
  // A grid of cells marking the points within (largest - smallest size) / grading of a
  // refined triangle t (size below the largest) of its own (largest - size(t)) / grading(t):
  // elsewhere size + grading * distance is at least the largest for every refined
  // triangle, and any other gives the largest.  Cells are at least 1/64 of the refined
  // triangles' extent, so the grid stays small
  void mark_refined_neighbourhood()
  {
    double reach = 0;
    CGAL::Bbox_3 box;
    for(std::size_t f = 0; f < size_.size(); ++f)
      if(size_[f] < largest_)
      {
        reach = (std::max)(reach, reach_of(f));
        box += (*triangles_)[f].bbox();
      }
    if(!(reach > 0)) return; // nothing refined: the largest size everywhere
    for(int d = 0; d < 3; ++d)
    {
      low_[d] = box.min(d) - reach;
      const double extent = box.max(d) + reach - low_[d];
      cell_ = (std::max)(cell_, extent / 64.);
    }
    for(int d = 0; d < 3; ++d)
      dims_[d] = 1 + long((box.max(d) + reach - low_[d]) / cell_);
    marked_.assign(std::size_t(dims_[0] * dims_[1] * dims_[2]), 0);
    for(std::size_t f = 0; f < size_.size(); ++f)
    {
      if(!(size_[f] < largest_)) continue;
      const CGAL::Bbox_3 b = (*triangles_)[f].bbox();
      const double r = reach_of(f);
      std::array<long, 3> lo, hi;
      for(int d = 0; d < 3; ++d)
      {
        lo[d] = (std::max)(0L, long(std::floor((b.min(d) - r - low_[d]) / cell_)));
        hi[d] = (std::min)(dims_[d] - 1, long(std::floor((b.max(d) + r - low_[d]) / cell_)));
      }
      for(long i = lo[0]; i <= hi[0]; ++i)
        for(long j = lo[1]; j <= hi[1]; ++j)
          for(long k = lo[2]; k <= hi[2]; ++k) marked_[std::size_t((i * dims_[1] + j) * dims_[2] + k)] = 1;
    }
  }

  double reach_of(std::size_t f) const { return (largest_ - size_[f]) / grading_[f]; }

  bool near_refined(const Point_3& p) const
  {
    if(marked_.empty()) return false;
    const double x[3] = {p.x(), p.y(), p.z()};
    long c[3];
    for(int d = 0; d < 3; ++d)
    {
      const double t = std::floor((x[d] - low_[d]) / cell_);
      if(!(t >= 0) || t >= double(dims_[d])) return false;
      c[d] = long(t);
    }
    return marked_[std::size_t((c[0] * dims_[1] + c[1]) * dims_[2] + c[2])] != 0;
  }

  // the unit normal of triangle f (zero if degenerate)
  Vector_3 unit_normal(std::size_t f) const
  {
    const double l = std::sqrt(normals_[f].squared_length());
    return l > 0 ? normals_[f] / l : Vector_3(0, 0, 0);
  }

  // is the part under triangle f round: does one of four rays tilted 30 degrees from the
  // inner normal (towards the triangle's longest edge, its opposite and the two
  // perpendicular ways) leave the solid sooner than the normal ray?  A plate's tilted rays
  // are all 1 / cos 30 times longer; across a tube one is cos 30 times shorter
  bool is_round(std::size_t f, double thickness) const
  {
    const Vector_3 n = -unit_normal(f);
    if(n == CGAL::NULL_VECTOR || !std::isfinite(thickness)) return false;
    const Triangle_3& t = (*triangles_)[f];
    int longest = 0;
    for(int i = 1; i < 3; ++i)
      if(CGAL::squared_distance(t[i], t[(i + 1) % 3]) > CGAL::squared_distance(t[longest], t[(longest + 1) % 3]))
        longest = i;
    Vector_3 u = t[(longest + 1) % 3] - t[longest];
    u = u / std::sqrt(u.squared_length());
    const Vector_3 v = CGAL::cross_product(n, u);
    const double c = std::cos(CGAL_PI / 6), s = 0.5;
    for(const Vector_3& d : {c * n + s * u, c * n - s * u, c * n + s * v, c * n - s * v})
      if(distance_along(f, d) < thickness) return true;
    return false;
  }

  // the distance from triangle f's centroid to the surface along its normal (side +1) or
  // against it (-1)
  double distance_along_normal(std::size_t f, double side) const
  {
    const Vector_3 n = unit_normal(f);
    if(n == CGAL::NULL_VECTOR) return std::numeric_limits<double>::infinity();
    return distance_along(f, side * n);
  }

  // the distance from triangle f's centroid to the surface along the unit direction n,
  // counting only the triangles the ray meets nearly head on (a thin wall or a gap has its
  // two sides facing each other; a neighbour across a crease does not)
  double distance_along(std::size_t f, const Vector_3& n) const
  {
    const Triangle_3& t = (*triangles_)[f];
    const Point_3 c = CGAL::centroid(t[0], t[1], t[2]);
    std::vector<std::pair<double, int> > candidates;
    rays_->first_hit_candidates(c, n, [&](int g) {
      const Vector_3& m = normals_[std::size_t(g)];
      const double lm = std::sqrt(m.squared_length());
      return std::size_t(g) == f || !(lm > 0) || std::abs(m * n) < 0.5 * lm;
    }, candidates);
    // the nearest exact intersection point among them (as AABB_tree::first_intersection)
    const Kernel::Ray_3 ray(c, n);
    double best = std::numeric_limits<double>::infinity();
    for(const auto& k : candidates)
    {
      const auto hit = CGAL::intersection(ray, (*triangles_)[std::size_t(k.second)]);
      const Point_3* q = hit ? boost::get<Point_3>(&*hit) : nullptr;
      if(q) best = (std::min)(best, CGAL::squared_distance(c, *q));
    }
    return std::sqrt(best);
  }

  double largest_;
  std::shared_ptr<std::vector<Triangle_3> > triangles_;
  std::shared_ptr<Triangle_ray_tree> rays_;
  std::shared_ptr<Tree> tree_; // for the queries
  std::vector<Vector_3> normals_; // CGAL::normal() of each triangle (not unit)
  std::vector<double> size_, grading_, depth_;
  // the grid of `mark_refined_neighbourhood()` (empty: nothing refined)
  double low_[3] = {0, 0, 0}, cell_ = 0;
  long dims_[3] = {0, 0, 0};
  std::vector<char> marked_;
};

} // namespace internal
} // namespace Hexahedral_meshing
} // namespace CGAL

#endif // CGAL_HEXAHEDRAL_MESHING_INTERNAL_THICKNESS_SIZING_H

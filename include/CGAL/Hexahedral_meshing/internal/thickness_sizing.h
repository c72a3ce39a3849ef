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

#include <CGAL/AABB_tree.h>
#include <CGAL/AABB_traits.h>
#include <CGAL/AABB_triangle_primitive.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <memory>
#include <vector>

namespace CGAL {
namespace Hexahedral_meshing {
namespace internal {

// size(p) = min(largest, s(t) + grading * d(p, t)) with t the surface triangle nearest to p
// and s(t) = clamp(fraction * min(thickness, gap) at t, smallest, largest) (the thickness
// alone without `gaps`): the size is small at a thin part or a narrow gap and grows with
// the distance from it
class Thickness_sizing
{
  typedef Kernel::Triangle_3 Triangle_3;
  typedef Kernel::Ray_3 Ray_3;
  typedef std::vector<Kernel::Triangle_3>::const_iterator Iterator;
  typedef CGAL::AABB_triangle_primitive<Kernel, Iterator> Primitive;
  typedef CGAL::AABB_traits<Kernel, Primitive> Traits;
  typedef CGAL::AABB_tree<Traits> Tree;

public:
  // `gaps`: the width of the gap in front of a triangle counts too (for tets, which must
  // keep two parts apart; hexes only need the thickness)
  Thickness_sizing(const Triangle_soup& s, double largest, double smallest, double fraction = 0.4,
                   double grading = 0.5, bool gaps = true)
    : largest_(largest), grading_(grading), triangles_(new std::vector<Triangle_3>())
  {
    for(const auto& t : s.triangles)
      triangles_->emplace_back(s.points[t[0]], s.points[t[1]], s.points[t[2]]);
    tree_.reset(new Tree(triangles_->cbegin(), triangles_->cend()));
    tree_->accelerate_distance_queries();
    size_.assign(triangles_->size(), largest);
    for(std::size_t f = 0; f < triangles_->size(); ++f)
    {
      const double thickness = distance_along_normal(f, -1.);
      const double w = gaps ? (std::min)(thickness, distance_along_normal(f, 1.)) : thickness;
      size_[f] = (std::max)(smallest, (std::min)(largest, fraction * w));
    }
    mark_refined_neighbourhood();
  }

  /// the tets the refinement adds to a uniform mesh at the largest size: near a triangle
  /// whose size s is below the largest, a layer about 2 s deep meshed at size s (a regular
  /// tet of edge s has volume s^3 / 8.5, and Mesh_3's tets are about 0.6 of that)
  double additional_tets() const
  {
    double n = 0;
    for(std::size_t f = 0; f < size_.size(); ++f)
      if(size_[f] < largest_)
      {
        const double area = std::sqrt((*triangles_)[f].squared_area());
        n += 0.6 * 8.5 * area * 2. * size_[f] / (size_[f] * size_[f] * size_[f]);
      }
    return n;
  }

  /// the size of triangle f (its thickness and gap, clamped)
  double triangle_size(std::size_t f) const { return size_[f]; }
  double grading() const { return grading_; }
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
    const auto cp = tree_->closest_point_and_primitive(p);
    const std::size_t f = std::size_t(std::distance(triangles_->cbegin(), cp.second));
    const double d = std::sqrt(CGAL::squared_distance(p, cp.first));
    return (std::min)(largest_, size_[f] + grading_ * d);
  }

private:
  // A grid of cells marking the points within (largest - smallest size) / grading of a
  // refined triangle (size below the largest): elsewhere size + grading * distance is at
  // least the largest for every refined triangle, and any other gives the largest.  Cells
  // are at least 1/64 of the refined triangles' extent, so the grid stays small
  void mark_refined_neighbourhood()
  {
    double smallest = largest_;
    CGAL::Bbox_3 box;
    for(std::size_t f = 0; f < size_.size(); ++f)
      if(size_[f] < largest_)
      {
        smallest = (std::min)(smallest, size_[f]);
        box += (*triangles_)[f].bbox();
      }
    if(!(smallest < largest_)) return; // nothing refined: the largest size everywhere
    const double reach = (largest_ - smallest) / grading_;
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
      std::array<long, 3> lo, hi;
      for(int d = 0; d < 3; ++d)
      {
        lo[d] = (std::max)(0L, long(std::floor((b.min(d) - reach - low_[d]) / cell_)));
        hi[d] = (std::min)(dims_[d] - 1, long(std::floor((b.max(d) + reach - low_[d]) / cell_)));
      }
      for(long i = lo[0]; i <= hi[0]; ++i)
        for(long j = lo[1]; j <= hi[1]; ++j)
          for(long k = lo[2]; k <= hi[2]; ++k) marked_[std::size_t((i * dims_[1] + j) * dims_[2] + k)] = 1;
    }
  }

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

  // the distance from triangle f's centroid to the surface along its normal (side +1) or
  // against it (-1), counting only the triangles the ray meets nearly head on (a thin wall
  // or a gap has its two sides facing each other; a neighbour across a crease does not)
  double distance_along_normal(std::size_t f, double side) const
  {
    const Triangle_3& t = (*triangles_)[f];
    Vector_3 n = CGAL::normal(t[0], t[1], t[2]);
    const double l = std::sqrt(n.squared_length());
    if(!(l > 0)) return std::numeric_limits<double>::infinity();
    n = side * n / l;
    const Point_3 c = CGAL::centroid(t[0], t[1], t[2]);
    const Ray_3 ray(c, n);
    const auto skip = [&](Iterator it) {
      if(std::size_t(std::distance(triangles_->cbegin(), it)) == f) return true;
      Vector_3 m = CGAL::normal((*it)[0], (*it)[1], (*it)[2]);
      const double lm = std::sqrt(m.squared_length());
      return !(lm > 0) || std::abs(m * n) < 0.5 * lm;
    };
    const auto hit = tree_->first_intersection(ray, skip);
    if(!hit) return std::numeric_limits<double>::infinity();
    const Point_3* q = boost::get<Point_3>(&hit->first);
    return q ? std::sqrt(CGAL::squared_distance(c, *q)) : std::numeric_limits<double>::infinity();
  }

  double largest_, grading_;
  std::shared_ptr<std::vector<Triangle_3> > triangles_;
  std::shared_ptr<Tree> tree_;
  std::vector<double> size_;
  // the grid of `mark_refined_neighbourhood()` (empty: nothing refined)
  double low_[3] = {0, 0, 0}, cell_ = 0;
  long dims_[3] = {0, 0, 0};
  std::vector<char> marked_;
};

} // namespace internal
} // namespace Hexahedral_meshing
} // namespace CGAL

#endif // CGAL_HEXAHEDRAL_MESHING_INTERNAL_THICKNESS_SIZING_H

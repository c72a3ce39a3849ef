// Copyright (c) 2026 The Hexahedral_meshing developers.
// This file is part of the Hexahedral_meshing package for CGAL.
// SPDX-License-Identifier: GPL-3.0-or-later OR LicenseRef-Commercial
//
// Closed surfaces generated in code: cube, box with a square hole (genus 1), cylinder,
// torus, a roof with a flat ridge, a bent tube: the `shape:NAME` inputs of hexmesh, and fixtures of the tests and the benchmark.
// Not part of the library: they are meshed like any input surface.

#ifndef HEXAHEDRAL_MESHING_EXAMPLES_ANALYTIC_SHAPES_H
#define HEXAHEDRAL_MESHING_EXAMPLES_ANALYTIC_SHAPES_H

#include <CGAL/Hexahedral_meshing/Triangle_soup.h>
#include <CGAL/Hexahedral_meshing/Error_code.h>

#include <array>
#include <cmath>
#include <map>
#include <string>
#include <vector>

namespace CGAL {
namespace Hexahedral_meshing {
namespace internal {

// The boundary of a set of unit voxels (x, y, z), scaled by `h`, outward oriented; two
// triangles per boundary quad.  The set must not have voxels touching only along an edge
// or at a vertex (the surface would not be a manifold).
inline Triangle_soup voxel_surface(const std::vector<std::array<int, 3> >& voxels, double h, const std::string& name)
{
  std::map<std::array<int, 3>, int> filled, vid;
  for(const auto& v : voxels) filled[v] = 1;
  Triangle_soup s;
  s.name = name;
  auto vertex = [&](int x, int y, int z) {
    std::array<int, 3> k = {{x, y, z}};
    auto it = vid.find(k);
    if(it != vid.end()) return it->second;
    int i = int(s.points.size());
    vid[k] = i;
    s.points.emplace_back(h * x, h * y, h * z);
    return i;
  };
  for(const auto& v : voxels)
    for(int axis = 0; axis < 3; ++axis)
      for(int side = 0; side < 2; ++side)
      {
        std::array<int, 3> n = v;
        n[axis] += side ? 1 : -1;
        if(filled.count(n)) continue;
        // the quad of the face, counter-clockwise seen from outside
        const int a = axis, b = (axis + 1) % 3, c = (axis + 2) % 3;
        std::array<int, 3> q[4];
        for(int k = 0; k < 4; ++k)
        {
          q[k] = v;
          q[k][a] += side;
        }
        q[1][b] += 1;
        q[2][b] += 1; q[2][c] += 1;
        q[3][c] += 1;
        int id[4];
        for(int k = 0; k < 4; ++k) id[k] = vertex(q[k][0], q[k][1], q[k][2]);
        // (b, c) is right-handed with a; the +a face is counter-clockwise as listed
        if(side == 1)
        {
          s.triangles.push_back({{id[0], id[1], id[2]}});
          s.triangles.push_back({{id[0], id[2], id[3]}});
        }
        else
        {
          s.triangles.push_back({{id[0], id[2], id[1]}});
          s.triangles.push_back({{id[0], id[3], id[2]}});
        }
      }
  return s;
}

} // namespace internal

// the surface of the cube [0, side]^3, each face split into n x n squares
inline Triangle_soup make_cube_surface(double side = 1., int n = 1)
{
  std::vector<std::array<int, 3> > vox;
  for(int x = 0; x < n; ++x)
    for(int y = 0; y < n; ++y)
      for(int z = 0; z < n; ++z) vox.push_back({{x, y, z}});
  return internal::voxel_surface(vox, side / n, "cube");
}

// the surface of the box [0, 3a] x [0, 3a] x [0, a] with the square hole
// [a, 2a] x [a, 2a] through it along z: a genus-1 solid with 16 corners and 24 sharp edges
inline Triangle_soup make_box_with_hole_surface(double a = 1.)
{
  std::vector<std::array<int, 3> > vox;
  for(int x = 0; x < 3; ++x)
    for(int y = 0; y < 3; ++y)
      if(x != 1 || y != 1) vox.push_back({{x, y, 0}});
  return internal::voxel_surface(vox, a, "box-with-hole");
}

// the surface of the cylinder of radius r and height h along z, based at z = 0: n
// segments around, the caps as fans
inline Triangle_soup make_cylinder_surface(double r = 0.5, double h = 1., int n = 48)
{
  Triangle_soup s;
  s.name = "cylinder";
  for(int k = 0; k < 2; ++k)
    for(int i = 0; i < n; ++i)
    {
      const double t = 2 * CGAL_PI * i / n;
      s.points.emplace_back(r * std::cos(t), r * std::sin(t), k * h);
    }
  const int bottom = int(s.points.size());
  s.points.emplace_back(0., 0., 0.);
  const int top = int(s.points.size());
  s.points.emplace_back(0., 0., h);
  for(int i = 0; i < n; ++i)
  {
    const int j = (i + 1) % n;
    s.triangles.push_back({{i, j, n + j}});
    s.triangles.push_back({{i, n + j, n + i}});
    s.triangles.push_back({{bottom, j, i}});
    s.triangles.push_back({{top, n + i, n + j}});
  }
  return s;
}

// the surface of the torus with radii R (centre line, in the xy plane) and r (tube),
// nu x nv vertices
inline Triangle_soup make_torus_surface(double R = 1., double r = 0.4, int nu = 64, int nv = 32)
{
  Triangle_soup s;
  s.name = "torus";
  for(int i = 0; i < nu; ++i)
    for(int j = 0; j < nv; ++j)
    {
      const double u = 2 * CGAL_PI * i / nu, v = 2 * CGAL_PI * j / nv;
      s.points.emplace_back((R + r * std::cos(v)) * std::cos(u), (R + r * std::cos(v)) * std::sin(u), r * std::sin(v));
    }
  auto id = [nu, nv](int i, int j) { return ((i + nu) % nu) * nv + (j + nv) % nv; };
  for(int i = 0; i < nu; ++i)
    for(int j = 0; j < nv; ++j)
    {
      s.triangles.push_back({{id(i, j), id(i + 1, j), id(i + 1, j + 1)}});
      s.triangles.push_back({{id(i, j), id(i + 1, j + 1), id(i, j + 1)}});
    }
  return s;
}

// the surface of a bent tube: a tube of radius r along a path that rises by `straight`
// along z, turns a quarter circle of radius R in the xz plane and runs `straight` along x,
// closed by two half spheres; nu vertices around, ns rings along the path, nc rings per cap.
// Its bend and its round caps make the frame field put short singular arches under the
// caps at some tet sizes: a fixture for their removal
inline Triangle_soup make_bent_tube_surface(double r = 0.12, double R = 0.3, double straight = 0.3, int nu = 40,
                                            int ns = 60, int nc = 10)
{
  Triangle_soup s;
  s.name = "bent-tube";
  const double arc = 0.5 * CGAL_PI * R, length = 2 * straight + arc;
  // the point and the unit tangent of the path at arc length t (y is normal to the bend)
  auto path = [&](double t, std::array<double, 3>& p, std::array<double, 3>& d) {
    if(t <= straight) { p = {{0., 0., t}}; d = {{0., 0., 1.}}; return; }
    t -= straight;
    if(t <= arc)
    {
      const double a = t / R;
      p = {{R - R * std::cos(a), 0., straight + R * std::sin(a)}};
      d = {{std::sin(a), 0., std::cos(a)}};
      return;
    }
    p = {{R + t - arc, 0., straight + R}};
    d = {{1., 0., 0.}};
  };
  // the rings: centre, tangent, radius
  struct Ring { std::array<double, 3> c, d; double radius; };
  std::vector<Ring> rings;
  std::array<double, 3> p, d;
  // a cap's ring at angle a from the path's end, `side` -1 before its start, +1 after its end
  auto cap_ring = [&](double a, double side) {
    const double h = side * r * std::sin(a);
    rings.push_back({{{p[0] + d[0] * h, p[1] + d[1] * h, p[2] + d[2] * h}}, d, r * std::cos(a)});
  };
  path(0., p, d);
  for(int i = nc - 1; i > 0; --i) cap_ring(0.5 * CGAL_PI * i / nc, -1.);
  for(int i = 0; i <= ns; ++i)
  {
    path(length * i / ns, p, d);
    rings.push_back({p, d, r});
  }
  for(int i = 1; i < nc; ++i) cap_ring(0.5 * CGAL_PI * i / nc, 1.);
  path(0., p, d);
  s.points.emplace_back(p[0] - d[0] * r, p[1] - d[1] * r, p[2] - d[2] * r);
  for(const Ring& g : rings)
  {
    // n = d x y and y span the plane of the ring
    const std::array<double, 3> n = {{-g.d[2], 0., g.d[0]}};
    for(int j = 0; j < nu; ++j)
    {
      const double t = 2 * CGAL_PI * j / nu, cs = g.radius * std::cos(t), sn = g.radius * std::sin(t);
      s.points.emplace_back(g.c[0] + cs * n[0], g.c[1] + sn, g.c[2] + cs * n[2]);
    }
  }
  path(length, p, d);
  s.points.emplace_back(p[0] + d[0] * r, p[1] + d[1] * r, p[2] + d[2] * r);
  const int last = int(s.points.size()) - 1, nr = int(rings.size());
  auto id = [nu](int ring, int j) { return 1 + ring * nu + (j + nu) % nu; };
  for(int j = 0; j < nu; ++j)
  {
    s.triangles.push_back({{0, id(0, j + 1), id(0, j)}});
    s.triangles.push_back({{last, id(nr - 1, j), id(nr - 1, j + 1)}});
    for(int i = 0; i + 1 < nr; ++i)
    {
      s.triangles.push_back({{id(i, j), id(i, j + 1), id(i + 1, j + 1)}});
      s.triangles.push_back({{id(i, j), id(i + 1, j + 1), id(i + 1, j)}});
    }
  }
  return s;
}

// the surface of {0 <= x <= 1, -1 <= y <= 1, 0 <= z <= 1 - s(x) |y|}, s = tan of a half angle
// varying linearly in x: a roof whose ridge (y = 0) is a crease of twice that angle between the
// normals of its sides (by default from 52 degrees at x = 0 to 32 at x = 1, 42 on average: a
// flat crease whose angle crosses 45 degrees).  Each face is oriented by its known outward side
inline Triangle_soup make_ridge_surface(double half_angle0_deg = 26., double half_angle1_deg = 16., int nx = 20, int ny = 20)
{
  const double s0 = std::tan(half_angle0_deg * CGAL_PI / 180.), s1 = std::tan(half_angle1_deg * CGAL_PI / 180.);
  Triangle_soup s;
  s.name = "ridge";
  auto height = [&](double x, double y) { return 1. - (s0 + (s1 - s0) * x) * std::abs(y); };
  std::map<std::array<long, 3>, int> index;
  auto vertex = [&](double x, double y, double z) {
    const std::array<long, 3> k = {{std::lround(x * 1e6), std::lround(y * 1e6), std::lround(z * 1e6)}};
    auto it = index.find(k);
    if(it != index.end()) return it->second;
    s.points.emplace_back(x, y, z);
    return index[k] = int(s.points.size()) - 1;
  };
  auto triangle = [&](int a, int b, int c, const std::array<double, 3>& out) {
    const Vector_3 n = CGAL::cross_product(s.points[b] - s.points[a], s.points[c] - s.points[a]);
    if(n.x() * out[0] + n.y() * out[1] + n.z() * out[2] > 0) s.triangles.push_back({{a, b, c}});
    else s.triangles.push_back({{a, c, b}});
  };
  auto quad = [&](int a, int b, int c, int d, const std::array<double, 3>& out) {
    triangle(a, b, c, out);
    triangle(a, c, d, out);
  };
  auto X = [&](int i) { return double(i) / nx; };
  auto Y = [&](int j) { return -1. + 2. * j / ny; };
  for(int i = 0; i < nx; ++i)
    for(int j = 0; j < ny; ++j)
    {
      const double x0 = X(i), x1 = X(i + 1), y0 = Y(j), y1 = Y(j + 1);
      quad(vertex(x0, y0, height(x0, y0)), vertex(x1, y0, height(x1, y0)), vertex(x1, y1, height(x1, y1)),
           vertex(x0, y1, height(x0, y1)), {{0., 0., 1.}});
      quad(vertex(x0, y0, 0), vertex(x1, y0, 0), vertex(x1, y1, 0), vertex(x0, y1, 0), {{0., 0., -1.}});
    }
  for(int i = 0; i < nx; ++i)
    for(double y : {-1., 1.})
    {
      const double x0 = X(i), x1 = X(i + 1);
      quad(vertex(x0, y, 0), vertex(x1, y, 0), vertex(x1, y, height(x1, y)), vertex(x0, y, height(x0, y)),
           {{0., y, 0.}});
    }
  for(int j = 0; j < ny; ++j)
    for(double x : {0., 1.})
    {
      const double y0 = Y(j), y1 = Y(j + 1);
      quad(vertex(x, y0, 0), vertex(x, y1, 0), vertex(x, y1, height(x, y1)), vertex(x, y0, height(x, y0)),
           {{x > 0.5 ? 1. : -1., 0., 0.}});
    }
  return s;
}

// the analytic shape called `name` ("cube", "box-with-hole", "cylinder", "torus", "ridge",
// "bent-tube"), at its
// default size; throws `Error(UNKNOWN_FORMAT)` for another name
inline Triangle_soup make_analytic_shape(const std::string& name)
{
  if(name == "cube") return make_cube_surface();
  if(name == "box-with-hole") return make_box_with_hole_surface();
  if(name == "cylinder") return make_cylinder_surface();
  if(name == "torus") return make_torus_surface();
  if(name == "ridge") return make_ridge_surface();
  if(name == "bent-tube") return make_bent_tube_surface();
  throw Error(UNKNOWN_FORMAT, "unknown analytic shape '" + name + "' (cube, box-with-hole, cylinder, torus, ridge, bent-tube)");
}

} // namespace Hexahedral_meshing
} // namespace CGAL

#endif // HEXAHEDRAL_MESHING_EXAMPLES_ANALYTIC_SHAPES_H

// Copyright (c) 2026 The Hexahedral_meshing developers.
// This file is part of the Hexahedral_meshing package for CGAL.
// SPDX-License-Identifier: GPL-3.0-or-later OR LicenseRef-Commercial
//
// Implementation of <CGAL/Hexahedral_meshing/surface_repair.h>.

#ifndef CGAL_HEXAHEDRAL_MESHING_INTERNAL_SURFACE_REPAIR_IMPL_H
#define CGAL_HEXAHEDRAL_MESHING_INTERNAL_SURFACE_REPAIR_IMPL_H

#include <CGAL/Hexahedral_meshing/surface_repair.h>
#include <CGAL/Hexahedral_meshing/internal/fan_cycle.h>
#include <CGAL/Hexahedral_meshing/internal/surface_refinement.h>

#include <CGAL/Surface_mesh.h>
#include <CGAL/Polygon_mesh_processing/self_intersections.h>
#include <CGAL/Polygon_mesh_processing/orientation.h>
#include <CGAL/Polygon_mesh_processing/repair_self_intersections.h>
#include <CGAL/alpha_wrap_3.h>
#include <CGAL/Polygon_mesh_processing/remesh.h>
#include <CGAL/Polygon_mesh_processing/smooth_shape.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <tuple>

namespace CGAL {
namespace Hexahedral_meshing {
namespace internal {

typedef CGAL::Surface_mesh<Point_3> Surface_mesh;

// Builds a Surface_mesh with the same vertex and face numbering as a manifold, consistently
// oriented soup.  Returns false if a face cannot be added.
inline bool soup_to_surface_mesh(const Triangle_soup& soup, Surface_mesh& sm)
{
  sm.clear();
  sm.reserve(soup.points.size(), 3 * soup.triangles.size() / 2, soup.triangles.size());
  for(const Point_3& p : soup.points) sm.add_vertex(p);
  for(const auto& t : soup.triangles)
    if(sm.add_face(Surface_mesh::Vertex_index(t[0]), Surface_mesh::Vertex_index(t[1]),
                   Surface_mesh::Vertex_index(t[2])) == Surface_mesh::null_face())
      return false;
  return true;
}

inline Triangle_soup surface_mesh_to_soup(Surface_mesh& sm, const std::string& name)
{
  if(sm.has_garbage()) sm.collect_garbage();
  Triangle_soup s;
  s.name = name;
  for(auto v : sm.vertices()) s.points.push_back(sm.point(v));
  for(auto f : sm.faces())
  {
    std::array<int, 3> t;
    int k = 0;
    for(auto v : CGAL::vertices_around_face(sm.halfedge(f), sm))
      if(k < 3) t[k++] = int(v.idx());
    if(k == 3) s.triangles.push_back(t);
  }
  return s;
}

inline bool surface_fails(Surface_check& r, Error_code c, const std::string& what)
{
  r.code = c;
  r.problem = what;
  return false;
}

// unused vertices removed, keeping the order of the others; false on an index out of range
inline bool remove_unused_vertices(Triangle_soup& soup, Surface_check& r)
{
  std::vector<int> idx(soup.points.size(), -1);
  for(const auto& t : soup.triangles)
    for(int v : t)
      if(v < 0 || std::size_t(v) >= soup.points.size())
        return surface_fails(r, INVALID_TOPOLOGY, "a triangle references vertex " + std::to_string(v) + ", out of range");
  for(const auto& t : soup.triangles) for(int v : t) idx[v] = 0;
  std::vector<Point_3> pts;
  for(std::size_t v = 0; v < idx.size(); ++v)
    if(idx[v] == 0) { idx[v] = int(pts.size()); pts.push_back(soup.points[v]); }
  if(pts.size() != soup.points.size())
  {
    soup.warnings.push_back(std::to_string(soup.points.size() - pts.size()) + " unused vertices removed");
    soup.points.swap(pts);
    for(auto& t : soup.triangles) for(int& v : t) v = idx[v];
  }
  return true;
}

// no degenerate triangle (repeated vertex, zero area: exact predicate), no duplicate
inline bool check_triangles(const Triangle_soup& soup, Surface_check& r)
{
  const std::size_t nf = soup.triangles.size();
  for(std::size_t f = 0; f < nf; ++f)
  {
    const auto& t = soup.triangles[f];
    if(t[0] == t[1] || t[1] == t[2] || t[0] == t[2])
      return surface_fails(r, INVALID_GEOMETRY, "triangle " + std::to_string(f) + " has a repeated vertex (degenerate)");
    if(CGAL::collinear(soup.points[t[0]], soup.points[t[1]], soup.points[t[2]]))
      return surface_fails(r, INVALID_GEOMETRY, "triangle " + std::to_string(f) + " is degenerate (zero area)");
  }
  {
    std::vector<std::pair<std::array<int, 3>, int> > s(nf);
    for(std::size_t f = 0; f < nf; ++f)
    {
      s[f].first = soup.triangles[f];
      std::sort(s[f].first.begin(), s[f].first.end());
      s[f].second = int(f);
    }
    std::sort(s.begin(), s.end());
    for(std::size_t i = 1; i < nf; ++i)
      if(s[i].first == s[i - 1].first)
        return surface_fails(r, INVALID_TOPOLOGY, "triangles " + std::to_string(s[i - 1].second) + " and " +
                    std::to_string(s[i].second) + " are duplicates (non-manifold)");
  }
  return true;
}

// every edge in exactly two triangles; `across[f][k]` the triangle across edge k of f
inline bool surface_edge_adjacency(const Triangle_soup& soup, Surface_check& r, std::vector<std::array<int, 3> >& across)
{
  const std::size_t nf = soup.triangles.size();
  // edges: exactly two triangles each
  struct E { int a, b, f, k; };
  std::vector<E> es;
  es.reserve(3 * nf);
  for(std::size_t f = 0; f < nf; ++f)
    for(int k = 0; k < 3; ++k)
    {
      int a = soup.triangles[f][k], b = soup.triangles[f][(k + 1) % 3];
      es.push_back({std::min(a, b), std::max(a, b), int(f), k});
    }
  std::sort(es.begin(), es.end(), [](const E& x, const E& y) { return std::tie(x.a, x.b, x.f) < std::tie(y.a, y.b, y.f); });
  across.assign(nf, {{-1, -1, -1}});
  std::size_t open_edges = 0, nm_edges = 0, edges = 0;
  std::array<int, 2> first_open = {{-1, -1}}, first_nm = {{-1, -1}};
  std::size_t first_nm_count = 0;
  for(std::size_t i = 0; i < es.size();)
  {
    std::size_t j = i;
    while(j < es.size() && es[j].a == es[i].a && es[j].b == es[i].b) ++j;
    ++edges;
    if(j - i == 1) { if(open_edges++ == 0) first_open = {{es[i].a, es[i].b}}; }
    else if(j - i > 2) { if(nm_edges++ == 0) { first_nm = {{es[i].a, es[i].b}}; first_nm_count = j - i; } }
    else
    {
      across[es[i].f][es[i].k] = es[i + 1].f;
      across[es[i + 1].f][es[i + 1].k] = es[i].f;
    }
    i = j;
  }
  r.edges = edges;
  if(nm_edges)
    return surface_fails(r, INVALID_TOPOLOGY, "non-manifold surface: edge (" + std::to_string(first_nm[0]) + ", " +
                std::to_string(first_nm[1]) + ") is shared by " + std::to_string(first_nm_count) +
                " triangles (" + std::to_string(nm_edges) + " such edges)");
  if(open_edges)
    return surface_fails(r, INVALID_TOPOLOGY, "open surface: edge (" + std::to_string(first_open[0]) + ", " +
                std::to_string(first_open[1]) + ") has only one triangle (" + std::to_string(open_edges) +
                " boundary edges); the surface must be closed");
  return true;
}

// consistent orientation by propagation (one flip decision per component); counts the
// components
inline bool orient_consistently(Triangle_soup& soup, Surface_check& r, const std::vector<std::array<int, 3> >& across)
{
  const std::size_t nf = soup.triangles.size();
  std::vector<int> state(nf, -1); // -1 unvisited, 0 kept, 1 flipped
  std::vector<int> stack;
  std::size_t flipped = 0;
  auto directed = [&soup, &state](int f, int k) {
    // edge k of f in its current (possibly flipped) orientation
    int a = soup.triangles[f][k], b = soup.triangles[f][(k + 1) % 3];
    return state[f] == 1 ? std::make_pair(b, a) : std::make_pair(a, b);
  };
  for(std::size_t s = 0; s < nf; ++s)
  {
    if(state[s] >= 0) continue;
    ++r.components;
    state[s] = 0;
    stack.assign(1, int(s));
    while(!stack.empty())
    {
      int f = stack.back(); stack.pop_back();
      for(int k = 0; k < 3; ++k)
      {
        int g = across[f][k];
        auto e = directed(f, k);
        int kg = -1;
        for(int q = 0; q < 3; ++q)
        {
          int a = soup.triangles[g][q], b = soup.triangles[g][(q + 1) % 3];
          if(std::min(a, b) == std::min(e.first, e.second) && std::max(a, b) == std::max(e.first, e.second)) kg = q;
        }
        if(state[g] < 0)
        {
          int a = soup.triangles[g][kg];
          state[g] = (a == e.first) ? 1 : 0; // same direction: g must be flipped
          if(state[g] == 1) ++flipped;
          stack.push_back(g);
        }
        else if(directed(g, kg) == e)
          return surface_fails(r, INVALID_TOPOLOGY, "non-orientable surface (a Moebius-like strip around triangle " +
                      std::to_string(g) + ")");
      }
    }
  }
  if(flipped)
  {
    for(std::size_t f = 0; f < nf; ++f)
      if(state[f] == 1) std::swap(soup.triangles[f][1], soup.triangles[f][2]);
    // the edge-slot numbering changed for flipped triangles: recompute `across` lazily below
    soup.warnings.push_back(std::to_string(flipped) + " triangles were reoriented to make the orientation consistent");
  }
  return true;
}

// every vertex link a single fan
inline bool check_vertex_links(const Triangle_soup& soup, Surface_check& r)
{
  const std::size_t nv = soup.points.size();
  std::vector<std::vector<std::pair<int, int> > > fan(nv);
  for(const auto& t : soup.triangles)
    for(int k = 0; k < 3; ++k)
      fan[t[k]].push_back({t[(k + 1) % 3], t[(k + 2) % 3]});
  for(std::size_t v = 0; v < nv; ++v)
  {
    if(!fan[v].empty() && !is_single_fan_cycle(fan[v]))
      return surface_fails(r, INVALID_TOPOLOGY, "non-manifold vertex " + std::to_string(v) +
                  " (several surface sheets meet there)");
  }
  return true;
}

// not every vertex in one plane (exact coplanarity)
inline bool check_not_flat(const Triangle_soup& soup, Surface_check& r)
{
  const auto& P = soup.points;
  std::size_t i1 = 1, i2 = 0;
  while(i1 < P.size() && P[i1] == P[0]) ++i1;
  for(std::size_t i = i1 + 1; i < P.size(); ++i)
    if(!CGAL::collinear(P[0], P[i1], P[i])) { i2 = i; break; }
  bool flat = true;
  if(i1 < P.size() && i2 > 0)
    for(std::size_t i = 0; i < P.size() && flat; ++i)
      if(!CGAL::coplanar(P[0], P[i1], P[i2], P[i])) flat = false;
  if(flat) return surface_fails(r, INVALID_GEOMETRY, "zero volume: all vertices of the surface lie in one plane");
  return true;
}

// a valid oriented 2-manifold for Surface_mesh, and, if asked, no self-intersection; then
// every component oriented to bound a volume (outward)
inline bool check_self_intersections(Triangle_soup& soup, Surface_check& r, bool test_self_intersections)
{
  const std::size_t nf = soup.triangles.size();
  internal::Surface_mesh sm;
  if(!internal::soup_to_surface_mesh(soup, sm))
    return surface_fails(r, INVALID_TOPOLOGY, "the surface is not a valid oriented 2-manifold");
  if(test_self_intersections)
  {
    std::vector<std::pair<internal::Surface_mesh::Face_index, internal::Surface_mesh::Face_index> > pairs;
    CGAL::Polygon_mesh_processing::self_intersections(CGAL::faces(sm), sm, std::back_inserter(pairs));
    r.self_intersection_tested = true;
    r.self_intersecting_pairs = pairs.size();
    if(!pairs.empty())
      return surface_fails(r, SELF_INTERSECTING, "the surface intersects itself (" + std::to_string(pairs.size()) +
                  " pairs of intersecting triangles); use the repair option (hexmesh --repair)");
    // orient every component to bound a volume (outward); only meaningful without self-intersections
    CGAL::Polygon_mesh_processing::orient_to_bound_a_volume(sm);
    std::size_t reversed = 0;
    for(std::size_t f = 0; f < nf; ++f)
    {
      auto h = sm.halfedge(internal::Surface_mesh::Face_index(static_cast<internal::Surface_mesh::size_type>(f)));
      int a = int(sm.source(h).idx()), b = int(sm.target(h).idx());
      auto& t = soup.triangles[f];
      // same cyclic order if (a,b) is one of the triangle's directed edges
      bool same = (t[0] == a && t[1] == b) || (t[1] == a && t[2] == b) || (t[2] == a && t[0] == b);
      if(!same) { std::swap(t[1], t[2]); ++reversed; }
    }
    if(reversed)
      soup.warnings.push_back(std::to_string(reversed) + " triangles were reversed to orient the surface outward");
  }
  return true;
}

// the Alpha_wrap_3 envelope as a surface fit to tet-mesh: the wrap's triangles are long and
// thin and its surface is creased wherever the alpha balls carved it, which the feature
// detection would read as hundreds of creases.  Isotropic remeshing at the envelope edge
// length, a few implicit steps of mean-curvature flow (the time step in squared edge
// lengths, so that it smooths alike at any scale), and a last remeshing
inline Triangle_soup smoothed_envelope(const Surface_mesh& wrap, const Surface_repair_options& o, double diag,
                                       const std::string& name)
{
  namespace PMP = CGAL::Polygon_mesh_processing;
  Surface_mesh sm = wrap;
  const double edge = o.envelope_edge_length * diag;
  PMP::isotropic_remeshing(CGAL::faces(sm), edge, sm, CGAL::parameters::number_of_iterations(3));
  sm.collect_garbage();
  PMP::smooth_shape(sm, o.smoothing_time * edge * edge, CGAL::parameters::number_of_iterations(o.smoothing_iterations));
  PMP::isotropic_remeshing(CGAL::faces(sm), edge, sm, CGAL::parameters::number_of_iterations(1));
  sm.collect_garbage();
  return surface_mesh_to_soup(sm, name);
}

} // namespace internal

CGAL_HM_INLINE Surface_check check_surface(Triangle_soup& soup, bool test_self_intersections)
{
  using namespace internal;
  Surface_check r;
  if(!remove_unused_vertices(soup, r)) return r;
  r.vertices = soup.points.size();
  r.triangles = soup.triangles.size();
  if(r.triangles < 4)
  {
    surface_fails(r, INVALID_TOPOLOGY, "the surface has " + std::to_string(r.triangles) +
                  " triangles; a closed surface needs at least 4");
    return r;
  }
  std::vector<std::array<int, 3> > across;
  if(!check_triangles(soup, r) || !surface_edge_adjacency(soup, r, across) || !orient_consistently(soup, r, across) ||
     !check_vertex_links(soup, r))
    return r;
  r.euler_characteristic = long(r.vertices) - long(r.edges) + long(r.triangles);
  if(check_not_flat(soup, r)) check_self_intersections(soup, r, test_self_intersections);
  return r;
}

CGAL_HM_INLINE Triangle_soup repair_surface(const Triangle_soup& input, const Surface_repair_options& o,
                                            std::vector<std::string>* log)
{
  auto note = [log](const std::string& s) { if(log) log->push_back(s); };
  Triangle_soup soup = input;
  soup.warnings.clear();
  Surface_check c = check_surface(soup);
  if(c.ok() && !o.force_wrap)
  {
    note("the surface needed no repair");
    return soup;
  }
  note("repair: " + (c.ok() ? std::string("wrapping as asked") : c.problem));
  if(!o.force_wrap && c.code == SELF_INTERSECTING)
  {
    internal::Surface_mesh sm;
    internal::soup_to_surface_mesh(soup, sm);
    bool done = CGAL::Polygon_mesh_processing::experimental::remove_self_intersections(
      sm, CGAL::parameters::preserve_genus(true));
    Triangle_soup fixed = internal::surface_mesh_to_soup(sm, soup.name);
    Surface_check c2 = check_surface(fixed);
    if(done && c2.ok())
    {
      note("repair: self-intersections removed locally (Polygon_mesh_processing::remove_self_intersections), " +
           std::to_string(fixed.triangles.size()) + " triangles");
      return fixed;
    }
    note("repair: local removal of self-intersections did not succeed (" +
         (c2.ok() ? std::string("incomplete") : c2.problem) + "); wrapping");
  }
  const double diag = input.bbox_diagonal();
  const double alpha = o.wrap_alpha * diag, offset = o.wrap_offset * diag;
  std::vector<Point_3> pts(input.points.begin(), input.points.end());
  std::vector<std::array<std::size_t, 3> > faces;
  for(const auto& t : input.triangles)
  {
    if(t[0] < 0 || t[1] < 0 || t[2] < 0) continue;
    faces.push_back({{std::size_t(t[0]), std::size_t(t[1]), std::size_t(t[2])}});
  }
  internal::Surface_mesh wrap;
  CGAL::alpha_wrap_3(pts, faces, alpha, offset, wrap);
  Triangle_soup wrapped = internal::surface_mesh_to_soup(wrap, input.name);
  Surface_check c3 = check_surface(wrapped);
  if(!c3.ok())
    throw Error(REPAIR_FAILED, input.name + ": repair failed: the alpha wrap still fails the checks (" + c3.problem + ")");
  note("repair: replaced by an Alpha_wrap_3 envelope (alpha = " + std::to_string(o.wrap_alpha) +
       " x diagonal, offset = " + std::to_string(o.wrap_offset) + " x diagonal), " +
       std::to_string(wrapped.triangles.size()) + " triangles");
  if(o.smoothing_iterations > 0 && o.envelope_edge_length > 0)
  {
    Triangle_soup smooth = internal::smoothed_envelope(wrap, o, diag, input.name);
    Surface_check c4 = check_surface(smooth);
    if(c4.ok() && c4.euler_characteristic == c3.euler_characteristic)
    {
      note("repair: the envelope remeshed (edge " + std::to_string(o.envelope_edge_length) + " x diagonal) and smoothed (" +
           std::to_string(o.smoothing_iterations) + " steps of curvature flow), " +
           std::to_string(smooth.triangles.size()) + " triangles");
      wrapped = std::move(smooth);
    }
    else
      note("repair: the smoothed envelope failed the checks (" +
           (c4.ok() ? std::string("its Euler characteristic changed") : c4.problem) + "); the envelope is kept as wrapped");
  }
  note("repair: distance from the envelope to the input: " + internal::surface_distance(wrapped, input, diag));
  return wrapped;
}

} // namespace Hexahedral_meshing
} // namespace CGAL

#endif // CGAL_HEXAHEDRAL_MESHING_INTERNAL_SURFACE_REPAIR_IMPL_H

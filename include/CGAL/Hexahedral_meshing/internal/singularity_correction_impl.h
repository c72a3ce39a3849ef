// Copyright (c) 2026 The Hexahedral_meshing developers.
// This file is part of the Hexahedral_meshing package for CGAL.
// SPDX-License-Identifier: GPL-3.0-or-later OR LicenseRef-Commercial
//
// Implementation of <CGAL/Hexahedral_meshing/singularity_correction.h>.

#ifndef CGAL_HEXAHEDRAL_MESHING_INTERNAL_SINGULARITY_CORRECTION_IMPL_H
#define CGAL_HEXAHEDRAL_MESHING_INTERNAL_SINGULARITY_CORRECTION_IMPL_H

#include <CGAL/Hexahedral_meshing/singularity_correction.h>
#include <CGAL/Hexahedral_meshing/local_refinement.h>
#include <CGAL/Hexahedral_meshing/internal/parallel.h>
#include <CGAL/Hexahedral_meshing/internal/frame_resmoothing_impl.h>

#include <CGAL/Real_timer.h>

#include <Eigen/Geometry>

#include <algorithm>
#include <functional>
#include <cmath>
#include <map>
#include <memory>
#include <numeric>
#include <set>
#include <sstream>

namespace CGAL {
namespace Hexahedral_meshing {
namespace internal {

typedef Octahedral_group G;

// the vertices of facet i of c as a cycle, counter-clockwise about c -> neighbour; true if
// a -> b is one of its directed edges
inline bool facet_has_directed_edge(const Tetrahedral_mesh& m, int c, int i, int a, int b)
{
  const std::array<int, 3> f = m.facet(c, i);
  for(int k = 0; k < 3; ++k)
    if(f[k] == a && f[(k + 1) % 3] == b) return true;
  return false;
}

inline int singular_edges_of_facet(const Tetrahedral_mesh& m, int c, int i)
{
  const std::array<int, 3> f = m.facet(c, i);
  int n = 0;
  for(int k = 0; k < 3; ++k) n += edge_type(m, f[k], f[(k + 1) % 3], c) != G::identity;
  return n;
}

// the local facet of c whose vertices are a, b, d, or -1
inline int facet_with_vertices(const Tetrahedral_mesh& m, int c, int a, int b, int d)
{
  for(int i = 0; i < 4; ++i)
  {
    const int v = m.cells[c][i];
    if(v != a && v != b && v != d && m.local_index(c, a) >= 0 && m.local_index(c, b) >= 0 &&
       m.local_index(c, d) >= 0)
      return i;
  }
  return -1;
}

// The fan from x-p to x-q through the link of x: a shortest path p v_1 ... q over the
// allowed link vertices (breadth first, smallest indices first: deterministic).
inline std::vector<int> link_path(const Tetrahedral_mesh& m, const Vertex_cell_index& index, int x, int p, int q,
                                  const std::function<bool(int)>& allowed)
{
  std::map<int, std::set<int> > adjacency;
  for(int c : index.cells_of(x))
  {
    int others[3], k = 0;
    for(int v : m.cells[c]) if(v != x) others[k++] = v;
    for(int a = 0; a < 3; ++a)
      for(int b = a + 1; b < 3; ++b)
        if(allowed(others[a]) && allowed(others[b]))
        {
          adjacency[others[a]].insert(others[b]);
          adjacency[others[b]].insert(others[a]);
        }
  }
  std::map<int, int> parent;
  std::vector<int> queue(1, p);
  parent[p] = p;
  for(std::size_t k = 0; k < queue.size() && !parent.count(q); ++k)
    for(int w : adjacency[queue[k]])
      if(!parent.count(w)) { parent[w] = queue[k]; queue.push_back(w); }
  std::vector<int> path;
  if(!parent.count(q)) return path;
  for(int v = q; v != p; v = parent[v]) path.push_back(v);
  path.push_back(p);
  std::reverse(path.begin(), path.end());
  return path;
}

// Moves the singularity of x-p across the fan x v_j v_j+1 of `path`, cancelling edge by
// edge, and checks the result: x-q no longer compound (regular with `clear_x`), x-p and
// the inner fan edges regular, the path admissible, and `accept()` if given.  On failure
// the matchings are restored.
struct Saved_matching { int cell, facet; G::Element old; };

// the application part of a fan sweep: the facets x path[j] path[j+1] in order, each
// multiplied by the inverse of the current type of x-path[j], so that x-path[j] becomes
// regular and its type moves on to x-path[j+1] (and to the path edge).  The old matchings
// are appended to `saved`; false if a facet of the fan is missing
inline bool apply_fan_sweep(Tetrahedral_mesh& m, const Vertex_cell_index& index, int x, const std::vector<int>& path,
                            std::vector<Saved_matching>& saved)
{
  for(std::size_t j = 0; j + 1 < path.size(); ++j)
  {
    const int a = path[j], b = path[j + 1];
    int s = -1, i = -1;
    for(int c : index.cells_of(x))
    {
      const int f = facet_with_vertices(m, c, x, a, b);
      if(f >= 0 && (s < 0 || c < s)) { s = c; i = f; }
    }
    if(s < 0) return false;
    // the edge x-a, read counter-clockwise about the facet of s
    const bool forward = facet_has_directed_edge(m, s, i, x, a);
    const G::Element T = forward ? edge_type(m, x, a, s) : edge_type(m, a, x, s);
    saved.push_back({s, i, m.matchings[s][i]});
    apply_facet_transformation(m, s, i, G::inverse(T));
  }
  return true;
}

inline void restore_matchings(Tetrahedral_mesh& m, const std::vector<Saved_matching>& saved)
{
  for(auto it = saved.rbegin(); it != saved.rend(); ++it) m.set_matching(it->cell, it->facet, it->old);
}

inline bool sweep_fan(Tetrahedral_mesh& m, const Vertex_cell_index& index, int x, const std::vector<int>& path,
                      bool clear_x = false, const std::function<bool()>& accept = std::function<bool()>())
{
  std::vector<Saved_matching> saved;
  const int p = path.front(), q = path.back();
  bool ok = path.size() >= 2 && apply_fan_sweep(m, index, x, path, saved);
  auto state = [&](int a, int b, bool& singular, bool& compound) {
    Singular_edge e;
    singular = classify_edge(m, std::min(a, b), std::max(a, b), index.cell_with_edge(m, a, b), e);
    compound = singular && !e.admissible;
  };
  bool singular, compound;
  if(ok) { state(x, q, singular, compound); ok = clear_x ? !singular : !compound; }
  if(ok) { state(x, p, singular, compound); ok = !singular; }
  for(std::size_t j = 1; ok && j + 1 < path.size(); ++j) { state(x, path[j], singular, compound); ok = !singular; }
  for(std::size_t j = 0; ok && j + 1 < path.size(); ++j) { state(path[j], path[j + 1], singular, compound); ok = !compound; }
  if(ok && accept) ok = accept();
  if(!ok) restore_matchings(m, saved);
  return ok;
}

// One compound split at node x: x-p admissible, x-q compound (paper §5.3).  The sweep is
// first tried on the unrefined one-ring; only if it works is the ring refined (its regular
// fan edges split at their midpoints) and the sweep redone through the new vertices, so
// that a failed attempt leaves the mesh as it was.
inline bool try_compound_split(Tetrahedral_mesh& m, Vertex_cell_index& index, int x, int p, int q,
                               const std::set<int>& singular_neighbours)
{
  auto regular_neighbour = [&](int v) { return v == p || v == q || !singular_neighbours.count(v); };
  std::vector<int> path = link_path(m, index, x, p, q, regular_neighbour);
  if(path.empty()) return false;
  // dry run on the unrefined ring
  {
    std::vector<std::pair<std::pair<int, int>, G::Element> > before;
    for(int c : index.cells_of(x))
      for(int i = 0; i < 4; ++i) before.push_back({{c, i}, m.matchings[c][i]});
    if(!sweep_fan(m, index, x, path)) return false;
    for(auto it = before.rbegin(); it != before.rend(); ++it) m.set_matching(it->first.first, it->first.second, it->second);
  }
  // refine the ring, then sweep through the new vertices
  std::set<int> link;
  for(int c : index.cells_of(x))
    for(int v : m.cells[c])
      if(v != x) link.insert(v);
  std::set<int> fresh;
  for(int y : link)
  {
    if(y == p || y == q || singular_neighbours.count(y)) continue;
    if(index.cell_with_edge(m, x, y) < 0) continue;
    const int mid = split_edge(m, x, y, &index);
    if(mid >= 0) fresh.insert(mid);
  }
  std::vector<int> refined = link_path(m, index, x, p, q, [&](int v) { return v == p || v == q || fresh.count(v) > 0; });
  if(!refined.empty() && sweep_fan(m, index, x, refined)) return true;
  // the refined ring did not work: the unrefined sweep did (its vertices are still there)
  path = link_path(m, index, x, p, q, regular_neighbour);
  return !path.empty() && sweep_fan(m, index, x, path);
}

} // namespace internal

CGAL_HM_INLINE void apply_facet_transformation(Tetrahedral_mesh& m, int c, int i, Octahedral_group::Element Q)
{
  m.set_matching(c, i, Octahedral_group::product(Q, m.matchings[c][i]));
}

namespace internal {

// What the fix steps of one correction share.  The singularity graph of the mesh as it is
// now, if `valid`: every fix step computes the graph before its first pass and ends with a
// pass that changed nothing, so the next step can start from that graph instead of
// computing it again.  A graph that must be computed is updated from the classified edges
// of the last one (`edges`): only the edges of the cells a step changed are classified
// again, a fraction of the cost of a whole graph
struct Fix_state
{
  Singularity_graph graph;
  bool valid = false;
  Graph_edge_cache edges;
  // boundary vertices whose ring a lift has refined: never again in this correction (the
  // fix steps can cycle, e.g. a relabelling that recreates the zigzags a removal removed,
  // and refining the same ring every round would grow the mesh geometrically)
  std::set<int> refined_rings;
};

// adds the vertices of the cells around x to `touched`: the region a fix step changed,
// where the rest of its pass must not trust the graph it started from
inline void mark_star(const Tetrahedral_mesh& m, const Vertex_cell_index& index, int x, std::set<int>& touched)
{
  for(int c : index.cells_of(x))
    for(int v : m.cells[c]) touched.insert(v);
}

inline Singularity_graph take_graph(const Tetrahedral_mesh& m, Fix_state* cache)
{
  if(cache && cache->valid)
  {
    cache->valid = false;
    return std::move(cache->graph);
  }
  return cache ? update_singularity_graph(m, cache->edges) : compute_singularity_graph(m);
}

inline void keep_graph(Fix_state* cache, Singularity_graph&& g)
{
  if(!cache) return;
  cache->graph = std::move(g);
  cache->valid = true;
}

inline std::size_t remove_zigzags_step(Tetrahedral_mesh& m, Fix_state* cache);
inline std::size_t lift_singular_lines_step(Tetrahedral_mesh& m, Fix_state* cache);
inline std::size_t relabel_boundary_facets_step(Tetrahedral_mesh& m, Fix_state* cache);
inline std::size_t split_compound_edges_step(Tetrahedral_mesh& m, long* cells_added, Fix_state* cache);

} // namespace internal

CGAL_HM_INLINE std::size_t remove_zigzags(Tetrahedral_mesh& m) { return internal::remove_zigzags_step(m, nullptr); }

namespace internal {

inline std::size_t remove_zigzags_step(Tetrahedral_mesh& m, Fix_state* cache)
{
  std::size_t total = 0;
  for(int pass = 0; pass < 10000; ++pass)
  {
    Singularity_graph g = take_graph(m, cache);
    if(g.zigzags.empty()) { keep_graph(cache, std::move(g)); break; }
    std::size_t applied = 0;
    for(const Zigzag& z : g.zigzags)
    {
      const int c = z.cell, i = z.facet, p = z.path[0], x = z.path[1], q = z.path[2];
      // earlier operations of this pass may have changed it
      const G::Element X = edge_type(m, p, x, c);
      if(X == G::identity || X != edge_type(m, x, q, c)) continue;
      const bool ccw = facet_has_directed_edge(m, c, i, p, x);
      const G::Element Q = ccw ? G::inverse(X) : X;
      const int before = singular_edges_of_facet(m, c, i);
      apply_facet_transformation(m, c, i, Q);
      const int after = singular_edges_of_facet(m, c, i);
      CGAL_assertion_msg(after < before, "a zigzag removal must lower the number of singular edges");
      if(after >= before)
      {
        apply_facet_transformation(m, c, i, G::inverse(Q));
        continue;
      }
      ++applied;
    }
    total += applied;
    if(applied == 0) { keep_graph(cache, std::move(g)); break; } // nothing changed: g is current
  }
  return total;
}

// true if a boundary facet contains the edge a-b
inline bool on_surface(const Tetrahedral_mesh& m, const Vertex_cell_index& index, int a, int b)
{
  for(int c : index.cells_of(a))
  {
    const int la = m.local_index(c, a), lb = m.local_index(c, b);
    if(lb < 0) continue;
    for(int i = 0; i < 4; ++i)
      if(i != la && i != lb && m.neighbors[c][i] < 0) return true;
  }
  return false;
}

// the ring of a boundary vertex has few interior vertices: splits the edges of the link
// (opposite x) that are neither on the surface nor singular; their midpoints are interior
// vertices of the ring that no singular edge touches
inline void refine_boundary_ring(Tetrahedral_mesh& m, Vertex_cell_index& index, int x)
{
  std::set<std::pair<int, int> > link_edges;
  for(int c : index.cells_of(x))
  {
    int o[3], k = 0;
    for(int v : m.cells[c]) if(v != x) o[k++] = v;
    for(int i = 0; i < 3; ++i)
      for(int j = i + 1; j < 3; ++j) link_edges.insert({std::min(o[i], o[j]), std::max(o[i], o[j])});
  }
  for(const auto& e : link_edges)
  {
    Singular_edge se;
    const int c = index.cell_with_edge(m, e.first, e.second);
    if(c < 0 || on_surface(m, index, e.first, e.second) || classify_edge(m, e.first, e.second, c, se)) continue;
    split_edge(m, e.first, e.second, &index);
  }
}

// The networks of singular lines, joined through their surface edges off the features:
// the network of every vertex (its smallest vertex; a vertex on no line is its own), and
// in `improper` the networks with an improper end.  A lift only pays if all the ends of a
// network are proper (smooth boundary vertices with an admissible angle defect, where the
// axis is normal); other ends (a feature vertex, a vertex without defect: the axis is
// tangent there) keep the network on a boundary plane: lifting would only join more of
// it to that plane, and dropping it onto the surface is what helps.
inline std::vector<int> line_networks(const Tetrahedral_mesh& m, const Singularity_graph& g, std::set<int>& improper)
{
  std::vector<int> line(m.number_of_vertices());
  std::iota(line.begin(), line.end(), 0);
  std::function<int(int)> find = [&](int v) { return line[v] == v ? v : line[v] = find(line[v]); };
  std::map<int, int> degree;
  for(const Singular_edge& e : g.edges)
  {
    if(e.surface && m.is_feature_edge(e.vertices[0], e.vertices[1])) continue;
    const int a = find(e.vertices[0]), b = find(e.vertices[1]);
    line[(std::max)(a, b)] = (std::min)(a, b);
    ++degree[e.vertices[0]];
    ++degree[e.vertices[1]];
  }
  for(std::size_t v = 0; v < line.size(); ++v) line[v] = find(int(v));
  const std::vector<char> proper = proper_line_ends(m, g);
  improper.clear();
  for(const auto& d : degree)
    if(d.second == 1 && !proper[d.first]) improper.insert(line[d.first]);
  return line;
}

} // namespace internal

CGAL_HM_INLINE std::size_t lift_singular_lines(Tetrahedral_mesh& m) { return internal::lift_singular_lines_step(m, nullptr); }

namespace internal {

inline std::size_t lift_singular_lines_step(Tetrahedral_mesh& m, Fix_state* cache)
{
  // each lift takes one boundary vertex off the singular edges and adds none: bounded.
  // Rings are refined only with a state (within correct_singularities(), which keeps the
  // refined rings across its rounds): the bare step called again and again would refine
  // the same ring every time
  std::size_t lifts = 0;
  for(int pass = 0; pass < 100000; ++pass)
  {
    const std::size_t cells_at_start = m.cells.size();
    Singularity_graph g = take_graph(m, cache);
    const std::vector<char> boundary = boundary_vertex_flags(m);
    std::vector<char> keep = feature_vertex_flags(m); // and the singular boundary vertices
    for(const Singular_vertex& v : g.boundary_vertices) keep[v.vertex] = 1;
    std::map<int, std::vector<int> > incident;
    for(std::size_t e = 0; e < g.edges.size(); ++e)
      for(int v : g.edges[e].vertices) incident[v].push_back(int(e));
    // a lift only pays if the whole line then stays off the surface (see line_networks())
    std::set<int> improper_lines;
    const std::vector<int> line = line_networks(m, g, improper_lines);
    auto find = [&line](int v) { return line[v]; };
    // the vertex -> cells index only once a vertex qualifies (it costs a pass over the
    // cells, and most passes, the last one always, find none)
    std::unique_ptr<Vertex_cell_index> index_ptr;
    std::set<int> touched; // the graph is stale around an earlier lift of this pass
    std::size_t done = 0;
    for(const auto& inc : incident)
    {
      const int x = inc.first;
      if(!boundary[x] || keep[x] || inc.second.size() != 2 || touched.count(x)) continue;
      if(improper_lines.count(find(x))) continue;
      const Singular_edge& a = g.edges[inc.second[0]];
      const Singular_edge& b = g.edges[inc.second[1]];
      if(a.surface && b.surface) continue; // a surface path: lifted from its interior ends
      if(!a.admissible || !b.admissible) continue;
      const int p = a.vertices[0] == x ? a.vertices[1] : a.vertices[0];
      const int q = b.vertices[0] == x ? b.vertices[1] : b.vertices[0];
      if(touched.count(p) || touched.count(q)) continue;
      if(!index_ptr) index_ptr.reset(new Vertex_cell_index(m));
      Vertex_cell_index& index = *index_ptr;
      // the new path runs through interior vertices that no singular edge touches (the
      // vertices split_edge() adds below are such vertices)
      auto allowed = [&](int v) {
        return v == p || v == q || std::size_t(v) >= boundary.size() || (!boundary[v] && !incident.count(v));
      };
      bool no_path = false;
      auto try_lift = [&]() {
        for(int dir = 0; dir < 2; ++dir)
        {
          const std::vector<int> path = dir == 0 ? link_path(m, index, x, p, q, allowed)
                                                 : link_path(m, index, x, q, p, allowed);
          if(path.size() < 2) { no_path = true; return false; }
          if(sweep_fan(m, index, x, path, true)) return true;
        }
        return false;
      };
      bool lifted = try_lift();
      // refine only where the ring had no path at all (a path whose sweep failed on the
      // types would fail through the new vertices too), and once per vertex
      if(!lifted && no_path && cache && cache->refined_rings.insert(x).second)
      {
        refine_boundary_ring(m, index, x);
        lifted = try_lift();
      }
      if(!lifted) continue;
      ++done;
      mark_star(m, index, x, touched);
    }
    lifts += done;
    if(done == 0)
    {
      if(m.cells.size() == cells_at_start) keep_graph(cache, std::move(g)); // unchanged (no ring refined)
      break;
    }
  }
  return lifts;
}

// Moves a node of the line network off the surface: two or more interior singular edges
// x-p_i end at the boundary vertex x.  Each is swept across the fan of x to a path
// p_i ... y ending at one interior vertex y of x's ring (the one most inward first), so
// that the lines meet at y and the edge y-x carries their product to the surface.  Kept if
// every x-p_i and every inner fan edge is then regular, the paths admissible, and y-x either
// regular (the lines only passed through x) or a quarter turn about itself (a line normal
// to the surface, with a proper end); otherwise the matchings are restored.
inline bool push_node_inward(Tetrahedral_mesh& m, const Vertex_cell_index& index, int x, const std::vector<int>& ends,
                             const std::function<bool(int)>& free_vertex)
{
  const Eigen::Vector3d px = eigen_point(m.points[x]);
  Eigen::Vector3d inward = Eigen::Vector3d::Zero();
  std::set<int> link;
  for(int c : index.cells_of(x))
    for(int v : m.cells[c])
    {
      inward += eigen_point(m.points[v]) - px;
      if(v != x) link.insert(v);
    }
  std::vector<std::pair<double, int> > candidates;
  for(int y : link)
    if(free_vertex(y)) candidates.push_back(std::make_pair(-(eigen_point(m.points[y]) - px).normalized().dot(inward), y));
  std::sort(candidates.begin(), candidates.end());
  auto singular = [&](int a, int b, Singular_edge& e) {
    return classify_edge(m, std::min(a, b), std::max(a, b), index.cell_with_edge(m, a, b), e);
  };
  const std::size_t tries = std::min<std::size_t>(candidates.size(), 4);
  for(std::size_t t = 0; t < tries; ++t)
  {
    const int y = candidates[t].second;
    std::vector<Saved_matching> saved;
    std::set<int> used;
    std::vector<std::vector<int> > paths;
    bool ok = true;
    for(std::size_t k = 0; ok && k < ends.size(); ++k)
    {
      const int p = ends[k];
      auto allowed = [&](int v) { return v == p || v == y || (free_vertex(v) && !used.count(v)); };
      const std::vector<int> path = link_path(m, index, x, p, y, allowed);
      ok = path.size() >= 2 && apply_fan_sweep(m, index, x, path, saved);
      for(std::size_t j = 1; ok && j + 1 < path.size(); ++j) used.insert(path[j]);
      paths.push_back(path);
    }
    Singular_edge e;
    for(std::size_t k = 0; ok && k < ends.size(); ++k) ok = !singular(x, ends[k], e);
    for(std::size_t k = 0; ok && k < paths.size(); ++k)
      for(std::size_t j = 0; ok && j + 1 < paths[k].size(); ++j)
      {
        if(j > 0) ok = !singular(x, paths[k][j], e);
        if(ok && singular(paths[k][j], paths[k][j + 1], e)) ok = e.admissible;
      }
    if(ok && singular(x, y, e))
      ok = e.admissible && e.type_class == G::AXIS_QUARTER_TURN && e.axis_angle_deg < 45;
    if(ok) return true;
    restore_matchings(m, saved);
  }
  return false;
}

inline std::size_t push_nodes_off_surface_step(Tetrahedral_mesh& m, Fix_state* cache)
{
  // each push takes one boundary vertex off the interior singular edges and puts none on
  // the surface: bounded.  Rings are refined (once per vertex) only with a state
  std::size_t pushes = 0;
  for(int pass = 0; pass < 100000; ++pass)
  {
    const std::size_t cells_at_start = m.cells.size();
    Singularity_graph g = take_graph(m, cache);
    const std::vector<char> boundary = boundary_vertex_flags(m);
    std::vector<char> singular(m.number_of_vertices(), 0);
    std::map<int, std::vector<int> > ends; // boundary vertex -> the other ends of its interior singular edges
    for(const Singular_edge& e : g.edges)
    {
      singular[e.vertices[0]] = singular[e.vertices[1]] = 1;
      if(e.surface) continue;
      for(int k = 0; k < 2; ++k)
        if(boundary[e.vertices[k]]) ends[e.vertices[k]].push_back(e.vertices[1 - k]);
    }
    auto free_vertex = [&](int v) {
      return std::size_t(v) >= boundary.size() || (!boundary[v] && !singular[v]);
    };
    std::unique_ptr<Vertex_cell_index> index_ptr;
    std::set<int> touched; // the graph is stale around an earlier push of this pass
    std::size_t done = 0;
    for(const auto& xe : ends)
    {
      const int x = xe.first;
      if(xe.second.size() < 2 || m.is_feature_corner(int(x)) || touched.count(x)) continue;
      bool near = false;
      for(int p : xe.second) near = near || touched.count(p);
      if(near) continue;
      if(!index_ptr) index_ptr.reset(new Vertex_cell_index(m));
      Vertex_cell_index& index = *index_ptr;
      bool pushed = push_node_inward(m, index, x, xe.second, free_vertex);
      if(!pushed && cache && cache->refined_rings.insert(x).second)
      {
        refine_boundary_ring(m, index, x);
        pushed = push_node_inward(m, index, x, xe.second, free_vertex);
      }
      if(!pushed) continue;
      ++done;
      mark_star(m, index, x, touched);
    }
    pushes += done;
    if(done == 0)
    {
      if(m.cells.size() == cells_at_start) keep_graph(cache, std::move(g));
      break;
    }
  }
  return pushes;
}

// the layer of every vertex: 0 on the boundary, else one more than its lowest neighbour
// (breadth first over the edges of the cells)
inline std::vector<int> boundary_layers(const Tetrahedral_mesh& m)
{
  const std::vector<char> boundary = boundary_vertex_flags(m);
  std::vector<std::vector<int> > adjacent(m.number_of_vertices());
  for(const auto& t : m.cells)
    for(int i = 0; i < 4; ++i)
      for(int j = 0; j < 4; ++j)
        if(i != j) adjacent[t[i]].push_back(t[j]);
  std::vector<int> layer(m.number_of_vertices(), -1), queue;
  for(std::size_t v = 0; v < boundary.size(); ++v)
    if(boundary[v]) { layer[v] = 0; queue.push_back(int(v)); }
  for(std::size_t k = 0; k < queue.size(); ++k)
    for(int w : adjacent[queue[k]])
      if(layer[w] < 0) { layer[w] = layer[queue[k]] + 1; queue.push_back(w); }
  return layer;
}

// the interior singular edges at vertex v
inline int interior_singular_edges_at(const Tetrahedral_mesh& m, const Vertex_cell_index& index, int v)
{
  std::set<int> others;
  for(int c : index.cells_of(v))
    for(int w : m.cells[c])
      if(w != v) others.insert(w);
  int n = 0;
  for(int w : others)
  {
    Singular_edge e;
    bool boundary = false;
    if(classify_edge(m, std::min(v, w), std::max(v, w), index.cell_with_edge(m, v, w), e, &boundary) && !boundary) ++n;
  }
  return n;
}

// The arches: interior singular lines that leave the surface and come back to it within
// `max_layer` layers, their two surface ends proper but of opposite quarter turns.  A line
// of valence 3 has three hexes around it all along, so both its ends are valence-3 surface
// vertices (+1/4); ends of opposite sign mean that its axis turns across its direction
// under the surface, and the map folds around it.  An arch is one line between its two
// ends, or two short lines (at most `max_stub_edges` edges) from one interior node.  Put
// on the surface, the pair of ends cancels.  Returns indices into `g.polylines`
inline std::set<std::size_t> surface_arches(const Singularity_graph& g, const std::vector<char>& boundary,
                                            const std::vector<char>& proper, const std::vector<int>& layer,
                                            int max_layer, std::size_t max_stub_edges = 3)
{
  std::map<int, int> turns;
  for(const Singular_vertex& v : g.boundary_vertices) turns[v.vertex] = v.quarter_turns;
  auto end_turns = [&](int v) { return boundary[v] && proper[v] ? turns[v] : 0; };
  auto shallow = [&](const Singular_polyline& pl) {
    for(int v : pl.vertices)
      if(layer[v] > max_layer) return false;
    return true;
  };
  std::set<std::size_t> arches;
  // per interior vertex, the short lines from it to a proper surface end, with that end's turns
  std::map<int, std::vector<std::pair<std::size_t, int> > > stubs;
  for(std::size_t i = 0; i < g.polylines.size(); ++i)
  {
    const Singular_polyline& pl = g.polylines[i];
    if(pl.surface || pl.closed || !shallow(pl)) continue;
    const int a = pl.vertices.front(), b = pl.vertices.back();
    const int ta = end_turns(a), tb = end_turns(b);
    if(ta != 0 && ta == -tb) arches.insert(i);
    if(pl.edges.size() > max_stub_edges) continue;
    if(ta != 0 && !boundary[b]) stubs[b].push_back({i, ta});
    if(tb != 0 && !boundary[a]) stubs[a].push_back({i, tb});
  }
  for(const auto& node : stubs)
    for(std::size_t i = 0; i < node.second.size(); ++i)
      for(std::size_t j = i + 1; j < node.second.size(); ++j)
        if(node.second[i].second == -node.second[j].second)
        {
          arches.insert(node.second[i].first);
          arches.insert(node.second[j].first);
        }
  return arches;
}

// drop_tangent_lines(), within a correction: the paper snaps near-surface singularities to
// the surface; here only those the map would tie to a boundary plane, and the arches (see
// surface_arches()).  Deeper parts of a tied line stay: a line that leaves the surface along
// the plane's sheet is meshable
inline std::size_t drop_tangent_lines_step(Tetrahedral_mesh& m, Fix_state* cache)
{
  // a drop only changes matchings: the surface, the features, the layers and the
  // vertex -> cells index stay what they are for the whole step
  const std::vector<char> boundary = boundary_vertex_flags(m);
  const std::vector<char> feature = feature_vertex_flags(m);
  const int max_layer = 2;
  const std::vector<int> layer = boundary_layers(m);
  std::unique_ptr<Vertex_cell_index> index_ptr;
  std::size_t drops = 0;
  for(int pass = 0; pass < 100000; ++pass)
  {
    Singularity_graph g = take_graph(m, cache);
    const std::vector<char> proper = proper_line_ends(m, g);
    std::vector<char> singular(m.number_of_vertices(), 0);
    for(const Singular_edge& e : g.edges) singular[e.vertices[0]] = singular[e.vertices[1]] = 1;
    // the lines with a tangent end, and through their vertices the pairs of neighbours
    // along them (a node where two such lines meet takes the pair of the two)
    std::set<int> improper;
    const std::vector<int> network = line_networks(m, g, improper);
    const std::set<std::size_t> arches = surface_arches(g, boundary, proper, layer, max_layer);
    std::map<int, std::vector<int> > along;
    for(std::size_t i = 0; i < g.polylines.size(); ++i)
    {
      const Singular_polyline& pl = g.polylines[i];
      if(pl.surface || pl.closed) continue;
      bool tangent = false;
      if(improper.count(network[pl.vertices.front()]))
        for(int v : {pl.vertices.front(), pl.vertices.back()}) tangent = tangent || (boundary[v] && !proper[v]);
      if(!tangent && !arches.count(i)) continue;
      const std::size_t n = pl.vertices.size();
      for(std::size_t k = 0; k < n; ++k)
      {
        const int x = pl.vertices[k];
        if(boundary[x]) continue;
        if(k > 0) along[x].push_back(pl.vertices[k - 1]);
        if(k + 1 < n) along[x].push_back(pl.vertices[k + 1]);
      }
    }
    // the other ends of every interior singular edge at a vertex: at a node the tangent
    // line may go on along any of them
    std::map<int, std::vector<int> > around;
    for(const Singular_edge& e : g.edges)
      if(!e.surface)
        for(int k = 0; k < 2; ++k) around[e.vertices[k]].push_back(e.vertices[1 - k]);
    std::set<int> touched;
    std::size_t done = 0;
    for(const auto& xa : along)
    {
      const int x = xa.first;
      if(touched.count(x)) continue;
      if(layer[x] > max_layer) continue;
      if(!index_ptr) index_ptr.reset(new Vertex_cell_index(m));
      const Vertex_cell_index& index = *index_ptr;
      bool dropped = false;
      for(std::size_t a = 0; a < xa.second.size() && !dropped; ++a)
        for(int q : around[x])
        {
          const int p = xa.second[a];
          if(q == p || touched.count(p) || touched.count(q)) continue;
          auto allowed = [&](int v) {
            return v == p || v == q || (layer[v] < layer[x] && !feature[v] && !singular[v]);
          };
          const std::vector<int> path = link_path(m, index, x, p, q, allowed);
          // a node on the surface (a boundary vertex with two interior singular edges) is
          // what push_nodes_off_surface_step() takes off again: not a drop
          auto no_surface_node = [&]() {
            for(int v : path)
              if(boundary[v] && interior_singular_edges_at(m, index, v) >= 2) return false;
            return true;
          };
          dropped = path.size() >= 2 && sweep_fan(m, index, x, path, true, no_surface_node);
          if(dropped) break;
        }
      if(!dropped) continue;
      ++done;
      mark_star(m, index, x, touched);
    }
    drops += done;
    if(done == 0)
    {
      keep_graph(cache, std::move(g));
      break;
    }
  }
  return drops;
}

} // namespace internal

CGAL_HM_INLINE std::size_t drop_tangent_lines(Tetrahedral_mesh& m) { return internal::drop_tangent_lines_step(m, nullptr); }

namespace internal {

inline std::string compound_edge_list(const Singularity_graph& g)
{
  std::ostringstream s;
  std::size_t n = 0, surface = 0;
  for(const Singular_edge& e : g.edges)
    if(e.compound)
    {
      if(n < 8) s << " (" << e.vertices[0] << ", " << e.vertices[1] << ")";
      ++n;
      surface += e.surface;
    }
  if(n > 8) s << " ...";
  return std::to_string(n) + " compound edges (" + std::to_string(surface) + " on the surface):" + s.str();
}

// the inadmissible surface edges (compound or fold) among the three edges of boundary facet (c, i)
inline int bad_surface_edges_of_facet(const Tetrahedral_mesh& m, int c, int i)
{
  const std::array<int, 3> f = m.facet(c, i);
  int n = 0;
  for(int k = 0; k < 3; ++k)
  {
    Singular_edge e;
    if(classify_edge(m, std::min(f[k], f[(k + 1) % 3]), std::max(f[k], f[(k + 1) % 3]), c, e))
      n += e.compound || e.fold;
  }
  return n;
}

// the zigzags in the facets around the edges of facet (c, i) (a facet and its pairs of
// edges may be counted twice: only compared before and after a change)
inline int zigzags_around_facet(const Tetrahedral_mesh& m, int c, int i)
{
  const std::array<int, 3> f = m.facet(c, i);
  int n = 0;
  for(int k = 0; k < 3; ++k)
  {
    const int a = f[k], b = f[(k + 1) % 3];
    // the cells around a-b, by their neighbours
    std::vector<int> ring{c};
    for(std::size_t r = 0; r < ring.size(); ++r)
      for(int j = 0; j < 4; ++j)
      {
        const int nb = m.neighbors[ring[r]][j];
        if(nb >= 0 && m.local_index(nb, a) >= 0 && m.local_index(nb, b) >= 0 &&
           std::find(ring.begin(), ring.end(), nb) == ring.end())
          ring.push_back(nb);
      }
    for(int t : ring)
      for(int j = 0; j < 4; ++j)
      {
        const std::array<int, 3> h = m.facet(t, j);
        if(std::find(h.begin(), h.end(), a) == h.end() || std::find(h.begin(), h.end(), b) == h.end()) continue;
        for(int l = 0; l < 3; ++l)
        {
          const int p = h[l], x = h[(l + 1) % 3], q = h[(l + 2) % 3];
          // whether each edge is on the surface (a regular edge is no part of a zigzag)
          Singular_edge e1, e2;
          bool s1 = false, s2 = false;
          if(!classify_edge(m, (std::min)(p, x), (std::max)(p, x), t, e1, &s1) ||
             !classify_edge(m, (std::min)(x, q), (std::max)(x, q), t, e2, &s2))
            continue;
          n += is_zigzag(m, p, x, q, t, s1, s2);
        }
      }
  }
  return n;
}

} // namespace internal

CGAL_HM_INLINE std::size_t relabel_boundary_facets(Tetrahedral_mesh& m)
{
  return internal::relabel_boundary_facets_step(m, nullptr);
}

namespace internal {

inline std::size_t relabel_boundary_facets_step(Tetrahedral_mesh& m, Fix_state* cache)
{
  std::size_t changes = 0;
  for(int pass = 0; pass < 1000; ++pass)
  {
    Singularity_graph g = take_graph(m, cache);
    std::size_t done = 0;
    for(const Singular_edge& e : g.edges)
    {
      if(!e.surface || !(e.compound || e.fold)) continue;
      const auto& facets = e.boundary_facets;
      bool improved = false;
      for(int f = 0; f < 2 && !improved; ++f)
      {
        const int c = facets[f][0], i = facets[f][1];
        const int current = bad_surface_edges_of_facet(m, c, i);
        if(current == 0) continue;
        // the ghost transition that lowers the count most; ties: the parameter normal
        // axis closest to the facet normal, then the smallest element
        const Eigen::Vector3d normal = facet_normal_vector(m, c, i).normalized();
        int best = current;
        double best_angle = 1e300;
        G::Element best_q = 0;
        const G::Element old = m.matchings[c][i];
        for(int q = 1; q < G::order; ++q)
        {
          m.set_matching(c, i, G::product(G::Element(q), old));
          const int n = bad_surface_edges_of_facet(m, c, i);
          const std::pair<int, int> ax = m.parameter_normal_axis(c, i);
          const double angle = std::acos((std::max)(-1., (std::min)(1., ax.second * m.frames[c].col(ax.first).dot(normal))));
          if(n < best || (n == best && n < current && angle < best_angle))
          {
            best = n;
            best_angle = angle;
            best_q = G::Element(q);
          }
        }
        m.set_matching(c, i, old);
        // a change that makes a zigzag near the facet only swaps one defect for another
        // (zigzag removal would turn it back into a fold: the two steps would alternate)
        if(best < current)
        {
          const int zigzags = zigzags_around_facet(m, c, i);
          m.set_matching(c, i, G::product(best_q, old));
          if(zigzags_around_facet(m, c, i) > zigzags) best = current;
          m.set_matching(c, i, old);
        }
        if(best < current)
        {
          apply_facet_transformation(m, c, i, best_q);
          improved = true;
        }
      }
      if(improved) ++done;
    }
    changes += done;
    if(done == 0) { keep_graph(cache, std::move(g)); break; }
  }
  return changes;
}

} // namespace internal

CGAL_HM_INLINE std::size_t split_compound_edges(Tetrahedral_mesh& m, long* cells_added)
{
  return internal::split_compound_edges_step(m, cells_added, nullptr);
}

namespace internal {

inline std::size_t split_compound_edges_step(Tetrahedral_mesh& m, long* cells_added, Fix_state* cache)
{
  const std::size_t cells_before = m.cells.size();
  std::size_t splits = 0;
  for(int pass = 0; pass < 100000; ++pass)
  {
    Singularity_graph g = take_graph(m, cache);
    const std::size_t cells_at_pass = m.cells.size();
    std::vector<int> compound;
    for(std::size_t e = 0; e < g.edges.size(); ++e)
      if(g.edges[e].compound) compound.push_back(int(e));
    if(compound.empty()) { keep_graph(cache, std::move(g)); break; }
    std::map<int, std::vector<int> > incident;
    for(std::size_t e = 0; e < g.edges.size(); ++e)
      for(int v : g.edges[e].vertices) incident[v].push_back(int(e));
    Vertex_cell_index index(m);
    std::set<int> touched; // vertices near an earlier split of this pass: the graph is stale there
    std::size_t done = 0;
    for(int ce : compound)
    {
      const Singular_edge& e = g.edges[ce];
      bool split = false;
      for(int side = 0; side < 2 && !split; ++side)
      {
        const int x = e.vertices[side], q = e.vertices[1 - side];
        if(touched.count(x) || touched.count(q)) continue;
        std::set<int> singular_neighbours;
        for(int k : incident[x])
          singular_neighbours.insert(g.edges[k].vertices[0] == x ? g.edges[k].vertices[1] : g.edges[k].vertices[0]);
        for(int a : incident[x])
        {
          if(a == ce || !g.edges[a].admissible) continue;
          const int p = g.edges[a].vertices[0] == x ? g.edges[a].vertices[1] : g.edges[a].vertices[0];
          if(touched.count(p)) continue;
          std::set<int> others = singular_neighbours;
          others.erase(p);
          others.erase(q);
          if(try_compound_split(m, index, x, p, q, others))
          {
            split = true;
            // the region of this split is stale in `g` for the rest of the pass
            mark_star(m, index, x, touched);
            touched.insert(p);
            touched.insert(q);
            break;
          }
        }
      }
      if(split) ++done;
    }
    splits += done;
    if(done > 0)
    {
      // every split turns one compound edge admissible: the count must go down
      Singularity_graph after = cache ? update_singularity_graph(m, cache->edges) : compute_singularity_graph(m);
      std::size_t left = 0;
      for(const Singular_edge& e2 : after.edges) left += e2.compound;
      CGAL_assertion(left < compound.size());
      if(left >= compound.size()) done = 0;
      keep_graph(cache, std::move(after)); // the next pass starts from it
    }
    else if(m.cells.size() == cells_at_pass)
      keep_graph(cache, std::move(g)); // no split and no ring refined: nothing changed
    if(done == 0) break; // what is left cannot be split here
  }
  if(cells_added) *cells_added = long(m.cells.size() - cells_before);
  return splits;
}

} // namespace internal

CGAL_HM_INLINE Singularity_graph correct_singularities(Tetrahedral_mesh& m, const Correction_options& o,
                                                       Correction_info* info_ptr)
{
  Correction_info local;
  Correction_info& info = info_ptr ? *info_ptr : local;
  CGAL::Real_timer timer;
  timer.start();
  internal::Fix_state cache;
  // the graph before is also the first fix step's (one graph of the whole mesh fewer)
  cache.graph = internal::update_singularity_graph(m, cache.edges);
  cache.valid = true;
  info.before = cache.graph.counts();
  info.matched_angle_before = max_matched_angle(m);
  // Re-smoothing keeps the interior matchings, but a cell with several boundary facets may
  // turn a different axis toward its normal, which changes a surface edge's type: fix
  // and re-smooth again, a few passes at most.
  const int passes = o.resmooth ? 3 : 1;
  double seconds_fix = 0, seconds_resmoothing = 0;
  Singularity_graph last; // the graph as the last pass left it
  for(int pass = 0; pass < passes; ++pass)
  {
    // a zigzag removal can create a compound edge (q-p gets X^-1 Y), a split can leave a
    // zigzag; what the splits cannot reach on the surface, a new ghost transition of a
    // boundary facet may fix: alternate until nothing changes
    timer.reset();
    if(pass > 0) internal::keep_graph(&cache, std::move(last)); // the last re-smoothing's graph
    for(int round = 0; round < 50; ++round)
    {
      std::size_t changed = 0;
      if(o.remove_zigzags)
      {
        const std::size_t z = internal::remove_zigzags_step(m, &cache);
        info.zigzag_removals += long(z);
        changed += z;
      }
      if(o.lift_lines)
      {
        const std::size_t cells = m.number_of_cells();
        const std::size_t l = internal::lift_singular_lines_step(m, &cache);
        info.line_lifts += long(l);
        info.cells_added += long(m.number_of_cells() - cells); // rings refined for a lift
        changed += l;
      }
      if(o.drop_lines)
      {
        const std::size_t d = internal::drop_tangent_lines_step(m, &cache);
        info.line_drops += long(d);
        changed += d;
      }
      if(o.push_nodes)
      {
        const std::size_t cells = m.number_of_cells();
        const std::size_t k = internal::push_nodes_off_surface_step(m, &cache);
        info.node_pushes += long(k);
        info.cells_added += long(m.number_of_cells() - cells);
        changed += k;
      }
      if(o.split_compounds)
      {
        long added = 0;
        const std::size_t k = internal::split_compound_edges_step(m, &added, &cache);
        info.compound_splits += long(k);
        info.cells_added += added;
        const std::size_t l = internal::relabel_boundary_facets_step(m, &cache);
        info.surface_relabels += long(l);
        changed += k + l;
      }
      if(changed == 0) break;
    }
    {
      Singularity_graph g = internal::take_graph(m, &cache);
      const Singularity_counts c = g.counts();
      if(o.split_compounds && c.compound > 0)
        throw Error(CORRECTION_FAILED, "correction failed: " + internal::compound_edge_list(g) +
                    " are left (compound loops, nodes where no split applies, or surface edges no relabelling fixes)");
      internal::keep_graph(&cache, std::move(g));
    }
    seconds_fix += timer.time(); // the diagnostic below is not part of the fix
    if(pass == 0) info.matched_angle_after_correction = max_matched_angle(m);
    timer.reset();
    if(o.resmooth)
    {
      info.energy_before_resmoothing = internal::matching_energy(m);
      resmooth_frames(m, o, &info.resmoothing);
      info.energy_after_resmoothing = internal::matching_energy(m);
    }
    seconds_resmoothing += timer.time();
    // re-smoothing moves the frames (surface edge types may change); without it nothing
    // changed since the fix steps
    last = o.resmooth ? internal::update_singularity_graph(m, cache.edges) : internal::take_graph(m, &cache);
    const Singularity_counts c = last.counts();
    if(!(o.split_compounds && c.compound > 0) && !(o.remove_zigzags && c.zigzag_inner + c.zigzag_surface > 0)) break;
    ++info.passes;
  }
  info.matched_angle_after_resmoothing = max_matched_angle(m);
  info.seconds_fix = seconds_fix;
  info.seconds_resmoothing = seconds_resmoothing;
  Singularity_graph g = std::move(last);
  info.after = g.counts();
  if(o.split_compounds && info.after.compound > 0)
    throw Error(CORRECTION_FAILED, "correction failed: after re-smoothing " + internal::compound_edge_list(g) +
                " are left (the surface edges' types changed with the frames)");
  return g;
}

} // namespace Hexahedral_meshing
} // namespace CGAL

#endif // CGAL_HEXAHEDRAL_MESHING_INTERNAL_SINGULARITY_CORRECTION_IMPL_H

// Copyright (c) 2026 The Hexahedral_meshing developers.
// This file is part of the Hexahedral_meshing package for CGAL.
// SPDX-License-Identifier: GPL-3.0-or-later OR LicenseRef-Commercial
//
// Implementation of <CGAL/Hexahedral_meshing/integer_grid_map.h>.  The map's steps are in
// internal/map_cut.h (tree alignment, cut, vertex copies), internal/map_constraints.h
// (variables, constraints, elimination, pinned cells), internal/map_energy.h (energy,
// evaluation, sanitisation), internal/map_rounding.h (Schur complement, guards, greedy
// rounding) and internal/map_repairs.h (stiffening, integer search, untangling).
#ifndef CGAL_HEXAHEDRAL_MESHING_INTERNAL_INTEGER_GRID_MAP_IMPL_H
#define CGAL_HEXAHEDRAL_MESHING_INTERNAL_INTEGER_GRID_MAP_IMPL_H

#include <CGAL/Hexahedral_meshing/integer_grid_map.h>
#include <CGAL/Hexahedral_meshing/internal/map_cut.h>
#include <CGAL/Hexahedral_meshing/internal/map_constraints.h>
#include <CGAL/Hexahedral_meshing/internal/map_energy.h>
#include <CGAL/Hexahedral_meshing/internal/map_rounding.h>
#include <CGAL/Hexahedral_meshing/internal/map_repairs.h>
#include <CGAL/Hexahedral_meshing/internal/map_folds.h>
#include <CGAL/Hexahedral_meshing/local_refinement.h>
#include <CGAL/Hexahedral_meshing/Error_code.h>
#include <CGAL/Hexahedral_meshing/internal/kernel.h>
#include <CGAL/Hexahedral_meshing/internal/sparse_cholesky.h>
#include <CGAL/Real_timer.h>

#include <Eigen/Dense>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <memory>
#include <numeric>

namespace CGAL {
namespace Hexahedral_meshing {
namespace internal {


// the continuous minimiser of the energy (integers free), from one factorisation of the
// reduced system; `chol` keeps the factorisation for the rounding
inline Eigen::VectorXd solve_continuous_map(const Map_energy& E, Sparse_cholesky& chol, Map_info& info,
                                            CGAL::Real_timer& timer)
{
  const int nfree = E.X->free;
  std::vector<double> weights(E.cells(), 1.);
  const std::vector<double> nothing_fixed(nfree, std::numeric_limits<double>::quiet_NaN());
  std::vector<int> identity_map(nfree);
  std::iota(identity_map.begin(), identity_map.end(), 0);
  Eigen::SparseMatrix<double> K;
  Eigen::VectorXd rhs;
  E.assemble(weights, nothing_fixed, identity_map, nfree, K, rhs);
  info.seconds_assembly = timer.time();
  info.system_nonzeros = long(K.nonZeros());
  if(!chol.factorize(K))
    throw Error(MAP_FAILED, "integer-grid map: the reduced system is not positive definite (" +
                              std::to_string(nfree) + " unknowns)");
  return chol.solve(rhs);
}

// greedy rounding, plain and with separation guards; the better of the two maps is kept:
// fewer collapsed cells (`count_collapsed_cells()`: those no repair can undo), then fewer
// flipped cells, then fewer degenerate ones, the plain one on ties.  A rounding that puts a
// singular line on a boundary plane flips the cells around the line whatever follows, while
// the guarded one's flips may still be repaired (stiffening, untangling); where the geometry
// leaves no room for a unit of separation the guards distort more than they save.  `best`
// receives the rounded map, `z` its integers
inline void round_map(const Map_energy& E, const Integer_solutions& solutions, const Map_options& options,
                      const Eigen::VectorXd& y0, std::vector<double>& z, Map_candidate& best, Map_info& info)
{
  const Map_variables& X = *E.X;
  Separation_guards guards;
  if(options.separation_guards) guards = separation_guards(X, E.cells(), y0);
  info.separation_guards = long(guards.guards.size());
  z = greedy_rounding(solutions.schur_complement(), solutions.continuous_integers(), nullptr, nullptr);
  info.rounding_steps = long(X.integers.size());
  long guard_moves = 0;
  std::vector<double> z_guarded;
  if(!guards.guards.empty())
  {
    z_guarded = greedy_rounding(solutions.schur_complement(), solutions.continuous_integers(), &guards, &guard_moves);
    if(z_guarded == z) z_guarded.clear();
  }
  best.y = solutions.solution_for(z);
  assess_map(E, best);
  if(z_guarded.empty()) return;
  Map_candidate guarded;
  guarded.y = solutions.solution_for(z_guarded);
  assess_map(E, guarded);
  const long collapsed = count_collapsed_cells(X, best.par), guarded_collapsed = count_collapsed_cells(X, guarded.par);
  info.collapsed_cells_plain = collapsed;
  info.collapsed_cells_guarded = guarded_collapsed;
  if(guarded_collapsed < collapsed ||
     (guarded_collapsed == collapsed && (guarded.flipped < best.flipped ||
                                         (guarded.flipped == best.flipped && guarded.degenerate < best.degenerate))))
  {
    best = std::move(guarded);
    z = z_guarded;
    info.guarded_roundings = guard_moves;
  }
}

// the Jacobian of cell c's affine map from corner parameters `par`
inline Eigen::Matrix3d parameter_jacobian(const Map_energy& E, const Corner_parameters& par, int c)
{
  Eigen::Matrix<double, 3, 4> X;
  for(int l = 0; l < 4; ++l) X.col(l) = par[c][l];
  return X * E.grads[c];
}

// the signed parameter-space volume of corner parameters `par` and the frames' target
// volume (both in hexes)
inline void signed_volumes(const Map_energy& E, const Corner_parameters& par, double& volume, double& target)
{
  volume = target = 0;
  for(int c = 0; c < E.cells(); ++c)
  {
    volume += parameter_jacobian(E, par, c).determinant() * std::abs(E.vols[c]);
    target += E.targets[c].determinant() * std::abs(E.vols[c]);
  }
}

// the map from the final corner parameters: transitions' translations read off them, and
// the parameter-space volume
inline void finish_map(const Tetrahedral_mesh& m, const Map_energy& E, Corner_parameters& par, Integer_grid_map& map,
                       Map_info& info)
{
  const int nc = E.cells();
  map.parameters.swap(par);
  for(int c = 0; c < nc; ++c)
  {
    info.parameter_volume += std::abs(parameter_jacobian(E, map.parameters, c).determinant()) * std::abs(E.vols[c]);
    for(int i = 0; i < 4; ++i)
    {
      const int n = m.neighbors[c][i];
      if(n < 0) continue;
      const int l = Tetrahedral_mesh::facet_local_vertices(i)[0];
      const Eigen::Vector3d g =
        map.parameters[n][m.local_index(n, m.cells[c][l])] - transpose_apply(map.transitions[c][i], map.parameters[c][l]);
      for(int d = 0; d < 3; ++d) map.translations[c][i][d] = int(std::lround(g[d]));
    }
  }
}

inline void copy_candidate_counts(const Map_candidate& k, Map_info& info)
{
  info.energy = k.energy;
  info.flipped_cells = k.flipped;
  info.degenerate_cells = k.degenerate;
}

} // namespace internal

CGAL_HM_INLINE Integer_grid_map compute_integer_grid_map(const Tetrahedral_mesh& m, const Singularity_graph& graph,
                                                         const Map_options& options, Map_info* info_out)
{
  using namespace internal;
  CGAL::Real_timer total, timer;
  total.start();
  timer.start();
  Map_info info;
  info.solver = Sparse_cholesky::name;
  const int nc = int(m.number_of_cells());
  if(nc == 0) throw Error(MAP_FAILED, "integer-grid map: the mesh has no cells");
  if(m.frames.size() != std::size_t(nc) || m.matchings.size() != std::size_t(nc) ||
     m.normal_axes.size() != std::size_t(nc))
    throw Error(MAP_FAILED, "integer-grid map: the mesh has no frames or matchings (run the field stage first)");
  const double h = options.hex_edge_length > 0 ? options.hex_edge_length : 0.05 * m.bbox_diagonal();
  if(!(h > 0) || !std::isfinite(h)) throw Error(INVALID_ARGUMENT, "integer-grid map: the hex size must be positive");
  if(!options.cell_hex_sizes.empty())
  {
    if(options.cell_hex_sizes.size() != std::size_t(nc))
      throw Error(INVALID_ARGUMENT, "integer-grid map: cell_hex_sizes has " + std::to_string(options.cell_hex_sizes.size()) +
                                      " entries for " + std::to_string(nc) + " cells");
    for(double s : options.cell_hex_sizes)
      if(!(s > 0) || !std::isfinite(s)) throw Error(INVALID_ARGUMENT, "integer-grid map: every cell hex size must be positive");
  }

  Integer_grid_map map;
  map.alignment.assign(nc, OG::identity);
  map.transitions.assign(nc, {{OG::identity, OG::identity, OG::identity, OG::identity}});
  map.translations.assign(nc, {});
  map.cut.assign(nc, {{false, false, false, false}});
  map.boundary_axes.assign(nc, {{-1, -1, -1, -1}});

  // 1-3. tree alignment, cut, vertex copies
  Map_cut cut;
  align_frames_along_tree(m, map, cut);
  cut_to_ball(m, map, cut, info);
  compute_vertex_copies(m, cut);
  info.vertex_copies = cut.copies;
  info.seconds_cut = timer.time();
  timer.reset();

  // 4. variables, constraints and their elimination; the cells they make flat
  const Map_variables X = eliminate_map_constraints(m, graph, map, cut, options, info);
  std::vector<char> pinned;
  find_pinned_cells(m, graph, X, info, pinned);
  find_tied_lines(m, graph, map, X, info);
  // a line in a boundary plane with cells between it and the surface: those are flat, and
  // the other cells around the line must make its whole turn from that plane, which flipped
  // cells on every map measured, with the repairs or without.  Unless asked, the repairs
  // (stiffening, integer search, untangling: nearly all of a failing map's time) are
  // skipped and the rounded map is the result.  Pinned cells without such a line (a tet
  // with its four corners on one patch) are flat but need not flip anything: the repairs run
  bool repairs = info.pinning_lines == 0 || options.repair_when_pinned;
  info.seconds_elimination = timer.time();
  timer.reset();

  // 5. energy and continuous solve
  const Map_energy E(m, map, X, h, options.cell_hex_sizes);
  Sparse_cholesky chol;
  const Eigen::VectorXd y0 = solve_continuous_map(E, chol, info, timer);
  info.seconds_factor = timer.time();
  timer.reset();
  Map_candidate best;
  best.y.assign(y0.data(), y0.data() + X.free);
  info.energy_continuous = E.evaluate(best.y, best.par);
  count_map_orientation(best.par, info.flipped_cells_continuous, info.degenerate_cells_continuous, nullptr);
  signed_volumes(E, best.par, info.continuous_volume, info.target_volume);
  info.flipped_cells_untangled = info.flipped_cells_continuous;
  info.degenerate_cells_untangled = info.degenerate_cells_continuous;
  // a least-squares map of exactly zero signed volume: the constraints fold every map they
  // allow onto itself (star's crease labels, femur's envelope), and the repairs, which keep
  // every constraint, cannot unfold it: they would only spend the run's time
  info.collapsed = info.target_volume > 0 && std::abs(info.continuous_volume) < 1e-9 * info.target_volume;
  if(info.collapsed) repairs = false;
  Map_candidate u; // the continuous map once untangled (empty if it was not)
  if(options.untangle_continuous && repairs && info.flipped_cells_continuous > 0 && options.untangling_iterations > 0)
  {
    u.y = best.y;
    u.par = best.par;
    u.flipped = info.flipped_cells_continuous;
    u.degenerate = info.degenerate_cells_continuous;
    const Untangling_info ui = untangle_continuous_map(m, E, pinned, options.untangling_iterations, u);
    info.continuous_min_det = ui.min_det_before;
    info.untangled_min_det = ui.min_det_after;
    info.continuous_untangling_iterations = ui.lbfgs_iterations;
    info.flipped_cells_untangled = u.flipped;
    info.degenerate_cells_untangled = u.degenerate;
    if(u.flipped > 0) info.folds = map_folds(m, graph, u.par, 5);
  }
  else if(info.flipped_cells_continuous > 0)
    info.folds = map_folds(m, graph, best.par, 5);
  info.seconds_continuous_untangling = timer.time();
  timer.reset();

  // 6-7. rounding, sanitisation
  const int mi = int(X.integers.size());
  std::unique_ptr<Integer_solutions> solutions;
  std::vector<double> z(mi, 0);
  if(options.round && mi > 0)
  {
    solutions.reset(new Integer_solutions(chol, y0, X.integers));
    round_map(E, *solutions, options, y0, z, best, info);
  }
  else
    assess_map(E, best);
  info.seconds_rounding = timer.time();
  timer.reset();
  copy_candidate_counts(best, info);

  // 8. repairs of a map with flipped cells
  if(options.round && repairs && best.flipped > 0 && options.stiffening_rounds > 0)
    stiffen_map(m, E, options.stiffening_rounds, best, info);
  info.seconds_stiffening = timer.time();
  timer.reset();
  if(options.round && repairs && mi > 0 && best.flipped > 0)
    search_integer_steps(E, *solutions, options.integer_search_passes, z, best, info);
  info.seconds_integer_search = timer.time();
  timer.reset();
  if(options.round && repairs && best.flipped > 0 && options.untangling_iterations > 0)
    untangle_rounded_map(m, E, options.untangling_iterations, best, info);
  if(options.round && repairs && mi > 0 && best.flipped > 0 && options.untangling_iterations > 0 &&
     !u.y.empty() && u.flipped == 0)
    untangle_from_continuous(m, E, u, z, options.untangling_iterations, best, info);
  info.seconds_untangling = timer.time();
  copy_candidate_counts(best, info);

  // 9. the map: corner parameters, transitions and translations read off them
  finish_map(m, E, best.par, map, info);
  info.seconds = total.time();
  if(info_out) *info_out = info;
  return map;
}

namespace internal {
// mean-ratio-like shape of a tet: 6 sqrt(2) V / l_rms^3 (1 for the regular tet)
inline double tet_shape(const Point_3& a, const Point_3& b, const Point_3& c, const Point_3& d)
{
  const double v = CGAL::volume(a, b, c, d);
  const double l2 = (CGAL::squared_distance(a, b) + CGAL::squared_distance(a, c) + CGAL::squared_distance(a, d) +
                     CGAL::squared_distance(b, c) + CGAL::squared_distance(b, d) + CGAL::squared_distance(c, d)) / 6.;
  return 6. * std::sqrt(2.) * v / (l2 * std::sqrt(l2));
}
} // namespace internal

namespace internal {
// the singular edges of `graph` as sorted vertex pairs (lower index first)
inline std::vector<std::array<int, 2> > sorted_singular_edges(const Singularity_graph& graph)
{
  std::vector<std::array<int, 2> > singular;
  for(const Singular_edge& e : graph.edges)
    singular.push_back({{(std::min)(e.vertices[0], e.vertices[1]), (std::max)(e.vertices[0], e.vertices[1])}});
  std::sort(singular.begin(), singular.end());
  return singular;
}

// splits the edges `todo` (vertex pairs, lower index first; repeats allowed) at their
// midpoints and recomputes `graph` if any was split; returns the number of splits.  The
// pairs stay edges while the others are split: a split only adds edges to its midpoint
inline std::size_t split_edges(Tetrahedral_mesh& m, Singularity_graph& graph, std::vector<std::array<int, 2> >& todo)
{
  std::sort(todo.begin(), todo.end());
  todo.erase(std::unique(todo.begin(), todo.end()), todo.end());
  if(todo.empty()) return 0;
  Vertex_cell_index index(m);
  std::size_t splits = 0;
  for(const auto& e : todo)
    if(split_edge(m, e[0], e[1], &index) >= 0) ++splits;
  if(splits > 0) graph = compute_singularity_graph(m);
  return splits;
}
} // namespace internal

CGAL_HM_INLINE std::size_t separate_singular_lines(Tetrahedral_mesh& m, Singularity_graph& graph)
{
  std::vector<char> on_line(m.number_of_vertices(), 0);
  for(const Singular_edge& e : graph.edges)
    if(!e.surface) on_line[e.vertices[0]] = on_line[e.vertices[1]] = 1;
  const std::vector<std::array<int, 2> > singular = internal::sorted_singular_edges(graph);
  // the edges to split: joining two line vertices, not singular themselves (the midpoint is
  // on no line)
  std::vector<std::array<int, 2> > todo;
  for(const auto& t : m.cells)
    for(int i = 0; i < 4; ++i)
      for(int j = i + 1; j < 4; ++j)
        if(on_line[t[i]] && on_line[t[j]])
        {
          const std::array<int, 2> e{{(std::min)(t[i], t[j]), (std::max)(t[i], t[j])}};
          if(!std::binary_search(singular.begin(), singular.end(), e)) todo.push_back(e);
        }
  return internal::split_edges(m, graph, todo);
}

CGAL_HM_INLINE std::size_t split_boundary_spanning_edges(Tetrahedral_mesh& m, Singularity_graph& graph)
{
  const std::vector<char> on_boundary = internal::boundary_vertex_flags(m);
  const std::vector<std::array<int, 2> > singular = internal::sorted_singular_edges(graph);
  // the boundary edges: those of boundary facets
  std::vector<std::array<int, 2> > surface;
  for(std::size_t c = 0; c < m.cells.size(); ++c)
    for(int i = 0; i < 4; ++i)
      if(m.neighbors[c][i] < 0)
      {
        const std::array<int, 3> f = m.facet(int(c), i);
        for(int k = 0; k < 3; ++k)
          surface.push_back({{(std::min)(f[k], f[(k + 1) % 3]), (std::max)(f[k], f[(k + 1) % 3])}});
      }
  std::sort(surface.begin(), surface.end());
  std::vector<std::array<int, 2> > todo;
  for(const auto& t : m.cells)
  {
    if(!(on_boundary[t[0]] && on_boundary[t[1]] && on_boundary[t[2]] && on_boundary[t[3]])) continue;
    for(int i = 0; i < 4; ++i)
      for(int j = i + 1; j < 4; ++j)
      {
        const std::array<int, 2> e{{(std::min)(t[i], t[j]), (std::max)(t[i], t[j])}};
        if(!std::binary_search(surface.begin(), surface.end(), e) &&
           !std::binary_search(singular.begin(), singular.end(), e))
          todo.push_back(e);
      }
  }
  return internal::split_edges(m, graph, todo);
}

CGAL_HM_INLINE std::size_t straighten_singular_lines(Tetrahedral_mesh& m, const Singularity_graph& graph, int iterations)
{
  using namespace internal;
  const std::size_t nv = m.number_of_vertices();
  std::vector<std::array<int, 2> > chain(nv, {{-1, -1}});
  std::vector<int> degree(nv, 0);
  for(const Singular_edge& e : graph.edges)
  {
    if(e.surface) continue;
    for(int k = 0; k < 2; ++k)
    {
      const int v = e.vertices[k];
      if(degree[v] < 2) chain[v][degree[v]] = e.vertices[1 - k];
      ++degree[v];
    }
  }
  const std::vector<char> on_boundary = boundary_vertex_flags(m);
  std::vector<int> movable;
  for(std::size_t v = 0; v < nv; ++v)
    if(degree[v] == 2 && !on_boundary[v]) movable.push_back(int(v));
  if(movable.empty()) return 0;
  std::vector<int> slot(nv, -1);
  for(std::size_t k = 0; k < movable.size(); ++k) slot[movable[k]] = int(k);
  std::vector<std::vector<int> > ring(movable.size());
  for(std::size_t c = 0; c < m.number_of_cells(); ++c)
    for(int v : m.cells[c])
      if(slot[v] >= 0) ring[slot[v]].push_back(int(c));
  auto min_shape = [&](const std::vector<int>& cells) {
    double q = std::numeric_limits<double>::infinity();
    for(int c : cells)
    {
      const auto& t = m.cells[c];
      if(CGAL::orientation(m.points[t[0]], m.points[t[1]], m.points[t[2]], m.points[t[3]]) != CGAL::POSITIVE)
        return -1.;
      q = std::min(q, tet_shape(m.points[t[0]], m.points[t[1]], m.points[t[2]], m.points[t[3]]));
    }
    return q;
  };
  std::size_t moves = 0;
  for(int it = 0; it < iterations; ++it)
  {
    std::size_t moved = 0;
    for(std::size_t k = 0; k < movable.size(); ++k)
    {
      const int v = movable[k];
      const Point_3 old = m.points[v];
      const Point_3 target = CGAL::midpoint(m.points[chain[v][0]], m.points[chain[v][1]]);
      if(CGAL::squared_distance(old, target) < 1e-4 * CGAL::squared_distance(m.points[chain[v][0]], m.points[chain[v][1]]))
        continue;
      const double q0 = min_shape(ring[k]);
      // try the full step, then half of it
      for(double t : {1.0, 0.5, 0.25})
      {
        m.points[v] = old + t * (target - old);
        const double q1 = min_shape(ring[k]);
        if(q1 > 0 && q1 >= std::min(q0, 0.2)) { ++moved; break; }
        m.points[v] = old;
      }
    }
    moves += moved;
    if(moved == 0) break;
  }
  return moves;
}

CGAL_HM_INLINE Map_check check_integer_grid_map(const Tetrahedral_mesh& m, const Singularity_graph& graph,
                                                const Integer_grid_map& map)
{
  using namespace internal;
  Map_check r;
  const int nc = int(m.number_of_cells());
  CGAL_precondition(map.parameters.size() == std::size_t(nc));
  for(int c = 0; c < nc; ++c)
  {
    const CGAL::Orientation o = parameter_orientation(map.parameters[c]);
    if(o == CGAL::NEGATIVE) ++r.flipped_cells;
    if(o == CGAL::ZERO) ++r.degenerate_cells;
    for(int i = 0; i < 4; ++i)
    {
      const int n = m.neighbors[c][i];
      if(n < 0)
      {
        const int a = map.boundary_axes[c][i];
        const std::array<int, 3>& l = Tetrahedral_mesh::facet_local_vertices(i);
        const double x0 = map.parameters[c][l[0]][a];
        for(int k = 0; k < 3; ++k)
        {
          const double x = map.parameters[c][l[k]][a];
          if(x != x0 || !is_integral(x)) ++r.boundary_violations;
        }
        continue;
      }
      const auto& g = map.translations[c][i];
      for(int l : Tetrahedral_mesh::facet_local_vertices(i))
      {
        const Eigen::Vector3d xt = transpose_apply(map.transitions[c][i], map.parameters[c][l]);
        const Eigen::Vector3d& xn = map.parameters[n][m.local_index(n, m.cells[c][l])];
        for(int d = 0; d < 3; ++d)
          if(xn[d] != xt[d] + double(g[d])) { ++r.transition_violations; break; }
      }
    }
  }
  for(const Singular_edge& e : graph.edges)
  {
    if(e.surface) continue;
    if(e.type_class != OG::AXIS_QUARTER_TURN && e.type_class != OG::AXIS_HALF_TURN)
    {
      r.singular_violations += 2;
      continue;
    }
    const int k = aligned_axis(map.alignment[e.cell], OG::axis(e.type));
    for(int v : e.vertices)
    {
      const Eigen::Vector3d& x = map.parameters[e.cell][m.local_index(e.cell, v)];
      for(int d = 0; d < 3; ++d)
        if(d != k && !is_integral(x[d])) { ++r.singular_violations; break; }
    }
  }
  return r;
}


} // namespace Hexahedral_meshing
} // namespace CGAL

#endif // CGAL_HEXAHEDRAL_MESHING_INTERNAL_INTEGER_GRID_MAP_IMPL_H

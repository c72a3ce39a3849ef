// Copyright (c) 2026 The Hexahedral_meshing developers.
// This file is part of the Hexahedral_meshing package for CGAL.
// SPDX-License-Identifier: GPL-3.0-or-later OR LicenseRef-Commercial
//
// Stage 4 (paper §6): the corrected frame field becomes a seamless
// integer-grid map.  Frames are re-expressed along a dual spanning tree, the mesh is cut
// open into one ball, the transitions, boundary and singularity constraints are eliminated
// by substitution, the energy is minimised with one sparse Cholesky factorisation, and the
// integer variables are rounded greedily.
#ifndef CGAL_HEXAHEDRAL_MESHING_INTEGER_GRID_MAP_H
#define CGAL_HEXAHEDRAL_MESHING_INTEGER_GRID_MAP_H

#include <CGAL/Hexahedral_meshing/internal/config.h>
#include <CGAL/Hexahedral_meshing/parameters.h>
#include <CGAL/Hexahedral_meshing/Tetrahedral_mesh.h>
#include <CGAL/Hexahedral_meshing/singularity_graph.h>

#include <Eigen/Core>

#include <array>
#include <string>
#include <vector>

namespace CGAL {
namespace Hexahedral_meshing {

/// \ingroup PkgHexahedralMeshingRef
/// Options of `compute_integer_grid_map()`.
struct Map_options
{
  /// target hex edge length h in object space (absolute, unlike the relative `hex_size`
  /// of the pipeline and the command line); 0 means 0.05 times the bounding-box diagonal
  double hex_edge_length = 0;
  /// round the integer variables (false: the continuous minimiser, for diagnostics)
  bool round = true;
  /// constrain boundary facets to integer planes (false leaves the boundary free, e.g. to
  /// study the map of a field that is not boundary-aligned)
  bool boundary_constraints = true;
  /// stiffening rounds against flipped cells after the rounding, at most, in each of its two
  /// passes (local around the flipped cells, then global if cells are still flipped); a pass
  /// stops after two rounds in a row that do not lower the best count (it repairs a few
  /// flipped cells; with hundreds, each round flips more than it repairs)
  int stiffening_rounds = 5;
  /// also round with separation guards, and keep that rounding if it flips fewer cells
  /// (then: makes fewer degenerate): where a cell's extent along one coordinate depends on
  /// integer variables alone (a boundary plane and a singular line one tet layer inside,
  /// two lines), its largest corner difference is rounded to at least 1 with the
  /// continuous minimiser's sign instead of to 0, which would flatten the cell
  bool separation_guards = true;
  /// if cells are still flipped: try every integer variable one step up and down (the
  /// continuous ones re-solved with the one factorisation) and keep a step that lowers the
  /// number of flipped cells, for at most this many passes over the variables (0: none)
  int integer_search_passes = 2;
  /// if cells are still flipped: L-BFGS iterations (at most) of the untangling, which
  /// minimises a barrier energy (Garanzha et al. 2021) in the continuous variables with
  /// the integers kept; each result is kept if fewer cells are flipped (0: none).  It runs
  /// locally first, in regions of 2, 4, 8 and 16 facet rings around the flipped cells with
  /// a quarter of this each, then on the whole map with this budget, which above 10k cells
  /// shrinks to 3e7 / cells iterations (about 10 s on one core)
  int untangling_iterations = 3000;
  /// untangle the continuous map (integers still free) when it has flipped cells, with the
  /// same barrier energy and budget as `untangling_iterations`; every constraint is kept
  /// exactly (the untangler moves the reduced variables of the elimination)
  bool untangle_continuous = true;
  /// run the three repairs above even when singular lines pin cells flat
  /// (`Map_info::pinning_lines`), which leaves cells flipped whatever they do; by default
  /// they are skipped then (they are nearly all of a failing map's time): a diagnostic
  bool repair_when_pinned = false;
  /// sweeps of `straighten_singular_lines()` that `run_pipeline()` applies before the map
  /// (0: none); `compute_integer_grid_map()` itself does not move vertices
  int straighten_iterations = 20;
  /// keep each flat crease that the field crosses with two hexes
  /// (`Tetrahedral_mesh::two_hex_feature_edges`) on an integer iso-line of its boundary
  /// plane: the coordinate across it in that plane is one integer along each edge, so the
  /// hexes have a row of edges on the crease (its two sides share the plane, so nothing else
  /// puts hex vertices on it; without, its ends at corners of the solid are missed).  Edges
  /// more than 30 degrees from every frame axis are left free (counted in `Map_info`)
  bool two_hex_crease_lines = true;
  /// `run_pipeline()` applies `separate_singular_lines()` before the straightening
  bool separate_lines = true;
  /// `run_pipeline()` applies `split_boundary_spanning_edges()` before those
  bool split_boundary_spanning = true;
  /// the target hex edge length per cell (absolute, in the order of
  /// `Tetrahedral_mesh::cells`); empty: `hex_edge_length` everywhere.  The map's gradient targets
  /// are the frames over these lengths, so a thin part gets its own, smaller hexes
  std::vector<double> cell_hex_sizes;
  /// `run_pipeline()` fills `cell_hex_sizes` from the shape: at most half the local
  /// thickness of the solid (at least two hexes across a thin part, and no finer than a
  /// quarter of `hex_edge_length`), growing with the distance from the surface.  Off by
  /// default: the thickness rays near concave creases ask for small hexes where the part
  /// is not thin (see the manual's "Sizes from the shape")
  bool hex_sizes_from_shape = false;
};

/// \ingroup PkgHexahedralMeshingRef
/// A seamless integer-grid map on a tetrahedral mesh.  Parameters are expressed in the
/// *aligned* frames `F_c P_c` (`alignment[c]` = P_c, chosen so that the facets of a dual
/// spanning tree have identity matching).  Across facet i of cell c into its neighbour n:
/// `f_n = R^T f_c + g` with `R = transitions[c][i]` and `g = translations[c][i]`.
struct Integer_grid_map
{
  /// per cell: (u, v, w) at its four corners, in the order of `Tetrahedral_mesh::cells`
  std::vector<std::array<Eigen::Vector3d, 4> > parameters;
  /// per cell: the frame re-expression P_c of the tree alignment
  std::vector<Octahedral_group::Element> alignment;
  /// per cell and facet: the matching in aligned frames (identity on boundary facets)
  std::vector<std::array<Octahedral_group::Element, 4> > transitions;
  /// per cell and facet: the integer translation (zero on boundary facets)
  std::vector<std::array<std::array<int, 3>, 4> > translations;
  /// per cell and facet: part of the cut (the jump facets left by the ball growing)
  std::vector<std::array<bool, 4> > cut;
  /// per boundary facet: the parameter axis that is constant on it, in aligned coordinates
  /// of its cell (-1 on interior facets)
  std::vector<std::array<std::int8_t, 4> > boundary_axes;
};

namespace internal {
// the orientation of a cell in parameter space (exact predicate on its corner parameters)
inline CGAL::Orientation parameter_orientation(const std::array<Eigen::Vector3d, 4>& u)
{
  return CGAL::orientation(Point_3(u[0][0], u[0][1], u[0][2]), Point_3(u[1][0], u[1][1], u[1][2]),
                           Point_3(u[2][0], u[2][1], u[2][2]), Point_3(u[3][0], u[3][1], u[3][2]));
}
} // namespace internal

/// \ingroup PkgHexahedralMeshingRef
/// A place where the continuous map (integers free) folds, untangled or not: a cluster of
/// its flipped cells (sharing vertices), and the singular line or feature curve nearest to
/// it, so that a report can say where the field is not meshable.
struct Map_fold
{
  long cells = 0;
  /// the mean of the cluster's cell centroids
  std::array<double, 3> centre = {{0, 0, 0}};
  /// the singular edge nearest to the centre (index into `Singularity_graph::edges`, -1
  /// if the graph has none), the distance to its midpoint, and the ends of its polyline
  /// (vertex indices; an interior line's ends are on the surface or at nodes)
  int nearest_edge = -1;
  double edge_distance = 0;
  std::array<int, 2> line_ends = {{-1, -1}};
  /// the feature edge nearest to the centre (vertex pair, -1 -1 if the mesh has none) and
  /// the distance to its midpoint
  std::array<int, 2> nearest_feature_edge = {{-1, -1}};
  double feature_distance = 0;
};

/// \ingroup PkgHexahedralMeshingRef
/// Figures of `compute_integer_grid_map()`.
struct Map_info
{
  long cut_facets = 0, patches = 0, vertex_copies = 0;
  /// variables before elimination, constraint rows, rows found redundant and dropped,
  /// free variables left (the size of the reduced system), of which integer
  long variables = 0, constraints = 0, redundant_constraints = 0, free_variables = 0, integer_variables = 0;
  /// integer constraints that elimination could not keep integral (expected 0)
  long relaxed_integer_constraints = 0;
  long rounding_steps = 0, stiffening_rounds = 0;
  /// rounds of the local stiffening (a few facet rings around the flipped cells re-solved),
  /// which runs before the global rounds; those run only if cells are still flipped
  long local_stiffening_rounds = 0;
  /// separation guards (`Map_options::separation_guards`), and the roundings they moved
  /// off the nearest integer if the guarded rounding was kept (0 if the plain one was better)
  long separation_guards = 0, guarded_roundings = 0;
  /// degenerate cells that no continuous variable can give volume again (along one axis
  /// their corners depend on integers alone and take one value), after the plain and after
  /// the guarded rounding (0 and 0 if the guards changed nothing)
  long collapsed_cells_plain = 0, collapsed_cells_guarded = 0;
  /// integer steps kept by the search after stiffening (`Map_options::integer_search_passes`)
  long integer_search_moves = 0;
  /// L-BFGS iterations of the untangling and the flipped cells it repaired
  long untangling_iterations = 0, untangled_cells = 0;
  /// rounded maps that, started from the untangled continuous map (fold-free) with the
  /// integers set, flipped fewer cells than the map before them, and were kept (at most the
  /// rounding's own integers and one integer vector a step from them)
  long continuous_restarts = 0;
  /// cells with negative (flipped) or zero (degenerate) orientation in parameter space,
  /// exact predicate on the final parameters
  long flipped_cells = 0, degenerate_cells = 0;
  /// the same for the continuous minimiser (integers free, before rounding), and for that
  /// map once untangled (`Map_options::untangle_continuous`; the continuous counts if it
  /// did not run)
  long flipped_cells_continuous = 0, degenerate_cells_continuous = 0;
  long flipped_cells_untangled = 0, degenerate_cells_untangled = 0;
  /// the smallest determinant of J_t (F_t^T / h)^-1 (1 for a cell exactly as the frames
  /// ask) over the cells that can change volume, of the continuous map before and after
  /// its untangling, and the untangling's L-BFGS iterations (0 if it did not run)
  double continuous_min_det = 0, untangled_min_det = 0;
  long continuous_untangling_iterations = 0;
  /// the continuous map's signed volume is zero up to rounding (below 1e-9 of
  /// `target_volume`): its constraints admit only maps folded onto themselves, and the
  /// untangling and the repairs, which keep every constraint, are skipped
  bool collapsed = false;
  /// where the continuous map still folds (after its untangling if it ran): the largest
  /// clusters of its flipped cells, largest first, at most 5
  std::vector<Map_fold> folds;
  /// cells the constraints alone make flat (one coordinate with the same expression in the
  /// free variables on all four corners, e.g. a singular line whose transverse coordinate
  /// is a boundary patch's integer): a lower bound of `degenerate_cells` that only a
  /// different singularity graph can lower
  long pinned_cells = 0;
  /// the interior singular lines (`Singularity_graph::polylines`) through pinned cells with
  /// an end on the surface that is not proper, and those ends (vertex indices, sorted;
  /// proper: a smooth vertex with an admissible angle defect, where the axis is normal to
  /// the surface).  Such a line is straight in parameter space with its transverse
  /// coordinates fixed; ending on a crease vertex (two faces with different axes) or on a
  /// smooth vertex without angle defect (axis tangent to the surface), one of them is a
  /// boundary patch's integer, so the whole line lies in that boundary plane
  long pinning_lines = 0;
  std::vector<int> pinning_line_ends;
  /// the interior singular lines with a transverse coordinate whose expression after the
  /// elimination is exactly a boundary plane's (so the line lies in that plane whatever the
  /// solve), and per line the vertex where the tie was found
  long tied_lines = 0;
  std::vector<int> tied_line_vertices;
  /// edges of two-hex creases kept on an integer iso-line (`Map_options::two_hex_crease_lines`)
  /// and those left free (no frame axis within 30 degrees of them)
  long crease_line_edges = 0, crease_line_edges_free = 0;
  /// the energy sum_t vol_t |J_t - F_t^T / h|^2 / sum_t vol_t / h^-2 (0 = perfect), before
  /// and after rounding
  double energy_continuous = 0, energy = 0;
  /// the parameter-space volume sum_t |det J_t| vol_t (about the number of hexes)
  double parameter_volume = 0;
  /// the signed parameter-space volume sum_t det J_t vol_t of the continuous minimiser
  /// (integers free, before any untangling), and the volume the frames ask for,
  /// sum_t det(F_t^T / h_t) vol_t (the shape's volume in hexes).  A continuous volume far
  /// below the target is a collapse of the whole map by its constraints (transitions,
  /// boundary planes, singular lines: a singularity graph not meshable as a whole), not a
  /// local fold
  double continuous_volume = 0, target_volume = 0;
  /// nonzeros of the reduced system's lower triangle
  long system_nonzeros = 0;
  /// `seconds_factor` includes `seconds_assembly` (building the reduced system)
  double seconds_assembly = 0;
  double seconds_cut = 0, seconds_elimination = 0, seconds_factor = 0, seconds_rounding = 0,
         seconds_stiffening = 0, seconds_integer_search = 0, seconds_untangling = 0, seconds = 0;
  double seconds_continuous_untangling = 0;
  std::string solver;
};

/// \ingroup PkgHexahedralMeshingRef
/// computes the integer-grid map of `mesh` (frames, matchings and normal axes as the
/// correction leaves them) whose singularity graph is `graph`: every interior singular edge
/// must be admissible (a rotation about a frame axis), which `correct_singularities()`
/// ensures.  Throws `Error(MAP_FAILED)` if the system cannot be solved.  Deterministic.
CGAL_HM_INLINE Integer_grid_map compute_integer_grid_map(const Tetrahedral_mesh& mesh, const Singularity_graph& graph,
                                                         const Map_options& options = Map_options(),
                                                         Map_info* info = nullptr);

/// \ingroup PkgHexahedralMeshingRef
/// the same with named parameters: `hex_edge_length` (absolute; `hex_size` is always relative
/// to the diagonal in this package) and
/// `number_of_iterations` (CGAL's; the stiffening rounds)
template <typename NamedParameters>
Integer_grid_map compute_integer_grid_map(const Tetrahedral_mesh& mesh, const Singularity_graph& graph,
                                          const NamedParameters& np, Map_info* info = nullptr)
{
  using parameters::choose_parameter;
  using parameters::get_parameter;
  Map_options o;
  o.hex_edge_length = choose_parameter(get_parameter(np, internal_np::hex_edge_length), o.hex_edge_length);
  o.stiffening_rounds = choose_parameter(get_parameter(np, CGAL::internal_np::number_of_iterations),
                                         o.stiffening_rounds);
  return compute_integer_grid_map(mesh, graph, o, info);
}

/// \ingroup PkgHexahedralMeshingRef
/// splits, at its midpoint, every edge that is not singular but joins two vertices of
/// interior singular edges (two lines, two branches at a node, or a shortcut of one line).
/// Both ends have two transverse coordinates fixed to integers, so the map of such an edge
/// is a straight segment between two grid lines that the linear map cannot bend; across the
/// branches at a node it can fold the cells on it (the bundled sphere at its default size:
/// one flipped cell that no rounding, stiffening or untangling removed; none after 24
/// splits).  The midpoint is free.  Matchings and frames are kept (`split_edge()`), so the
/// singular edges stay the same; `graph` is recomputed for the new vertices.  A split that
/// would invert a cell is skipped.  Returns the number of splits.
CGAL_HM_INLINE std::size_t separate_singular_lines(Tetrahedral_mesh& mesh, Singularity_graph& graph);

/// \ingroup PkgHexahedralMeshingRef
/// splits, at its midpoint, every interior edge that is not singular of the cells whose four
/// corners are on the boundary.  Such a cell's coordinates are all fixed by boundary planes
/// where its corners' patches share an axis: the constraints can make it flat whatever the
/// solve (`Map_info::pinned_cells`).  The midpoint of such an edge is an interior vertex,
/// free in the map.  Matchings and frames are kept (`split_edge()`);
/// `graph` is recomputed if anything was split.  A split that would invert a cell is
/// skipped.  Returns the number of splits.
CGAL_HM_INLINE std::size_t split_boundary_spanning_edges(Tetrahedral_mesh& mesh, Singularity_graph& graph);

/// \ingroup PkgHexahedralMeshingRef
/// straightens the interior singular polylines before the map: a singular edge must map to
/// a grid line (its transverse coordinates are integers), so a staircase of edges across
/// the field's axis squeezes the cells beside it.  Every interior vertex of a polyline
/// (two interior singular edges, not on the boundary, not a node) moves toward the
/// midpoint of its two neighbours along the polyline, a move being kept only if every
/// cell around the vertex stays positively oriented (exact predicate) and its shape does
/// not fall below half of what it was.  Returns the number of moves kept.
CGAL_HM_INLINE std::size_t straighten_singular_lines(Tetrahedral_mesh& mesh, const Singularity_graph& graph,
                                                     int iterations = 20);

/// \ingroup PkgHexahedralMeshingRef
/// What `check_integer_grid_map()` found; every count is 0 for a valid map.
struct Map_check
{
  /// (facet, vertex) pairs where `f_n == R^T f_c + g` fails in double, or g is not integer
  long transition_violations = 0;
  /// boundary facet corners whose constrained coordinate is not one integer
  long boundary_violations = 0;
  /// interior singular edge endpoints whose transverse coordinates are not integers
  long singular_violations = 0;
  long flipped_cells = 0, degenerate_cells = 0;
  bool valid() const
  {
    return transition_violations == 0 && boundary_violations == 0 && singular_violations == 0 &&
           flipped_cells == 0 && degenerate_cells == 0;
  }
};

/// \ingroup PkgHexahedralMeshingRef
/// checks a map exactly (floating-point equality, exact orientation in parameter space)
CGAL_HM_INLINE Map_check check_integer_grid_map(const Tetrahedral_mesh& mesh, const Singularity_graph& graph,
                                                const Integer_grid_map& map);

} // namespace Hexahedral_meshing
} // namespace CGAL

#if !defined(CGAL_HEXAHEDRAL_MESHING_SEPARATE_COMPILATION) || \
    defined(CGAL_HEXAHEDRAL_MESHING_COMPILE_INTEGER_GRID_MAP)
#include <CGAL/Hexahedral_meshing/internal/integer_grid_map_impl.h>
#endif

#endif // CGAL_HEXAHEDRAL_MESHING_INTEGER_GRID_MAP_H

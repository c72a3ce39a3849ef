// Copyright (c) 2026 The Hexahedral_meshing developers.
// This file is part of the Hexahedral_meshing package for CGAL.
// SPDX-License-Identifier: GPL-3.0-or-later OR LicenseRef-Commercial
//
// Stage 3, the contribution of the paper (§5; the manual's "Singularity Correction"): the inadmissible parts
// of the singularity graph are corrected by changing matchings -- zigzag removal, compound
// split by local refinement -- and the frames are re-smoothed with the corrected matchings
// fixed.

#ifndef CGAL_HEXAHEDRAL_MESHING_SINGULARITY_CORRECTION_H
#define CGAL_HEXAHEDRAL_MESHING_SINGULARITY_CORRECTION_H

#include <CGAL/Hexahedral_meshing/internal/config.h>
#include <CGAL/Hexahedral_meshing/Tetrahedral_mesh.h>
#include <CGAL/Hexahedral_meshing/Report.h>
#include <CGAL/Hexahedral_meshing/singularity_graph.h>
#include <CGAL/Hexahedral_meshing/parameters.h>

#include <string>
#include <vector>

namespace CGAL {
namespace Hexahedral_meshing {

/// \ingroup PkgHexahedralMeshingRef
/// the atomic operation (the manual's "Singularity Correction"): replaces the matching `R` of facet i of cell c by
/// `Q R` (on the neighbour, `R^-1 Q^-1`).  The types of the facet's three edges -- oriented
/// counter-clockwise about c -> neighbour, i.e. in the order of `Tetrahedral_mesh::facet()`,
/// and expressed in c -- are multiplied on the left by Q; no other edge changes.  On a
/// boundary facet the matching is that into the facet's ghost cell, and the operation
/// changes the facet's surface edges the same way.
CGAL_HM_INLINE void apply_facet_transformation(Tetrahedral_mesh& mesh, int c, int i, Octahedral_group::Element Q);

/// \ingroup PkgHexahedralMeshingRef
/// how `resmooth_frames()` goes on after its linear least squares
enum Resmoothing_method
{
  /// the paper's (§5.4): Gauss-Newton on unconstrained frames with the orthonormality
  /// penalty, then Gauss-Newton on ZYZ Euler angles, so that every frame is a rotation
  RESMOOTHING_GAUSS_NEWTON,
  /// Gauss-Seidel sweeps on rotations: each frame the polar projection of its neighbours'
  /// matched frames, a single boundary axis kept exact
  RESMOOTHING_GAUSS_SEIDEL
};

/// \ingroup PkgHexahedralMeshingRef
/// Options of `correct_singularities()`.
struct Correction_options
{
  /// remove zigzags (`remove_zigzags()`, the paper's §5.2); off, the correction leaves them
  /// to the map, which folds there: for studying a field as it is
  bool remove_zigzags = true;
  /// split compound edges (`split_compound_edges()`, §5.3) and relabel boundary facets
  /// (`relabel_boundary_facets()`); off, compound edges stay and the correction does not
  /// fail on them (the map cannot follow them either)
  bool split_compounds = true;
  /// move interior singular lines off the smooth boundary vertices they run through
  /// (`lift_singular_lines()`)
  bool lift_lines = true;
  /// move nodes of the line network off the surface: where two or more interior singular
  /// edges end at a boundary vertex other than a corner (smooth, or on a feature curve), the
  /// lines are swept to one interior vertex of its ring and a single edge carries their product to the surface.  A node on the
  /// surface ties every line of its network to the boundary plane there, which flattens the
  /// cells between them in the map
  bool push_nodes = true;
  /// put on the surface the interior singular lines that run just under it from an end
  /// whose axis is tangent to it, and the arches whose two surface ends have opposite
  /// quarter turns (`drop_tangent_lines()`)
  bool drop_lines = true;
  /// re-smooth the frames with the corrected matchings fixed (the paper's §5.4)
  bool resmooth = true;
  /// Gauss-Seidel by default: the same hexes and nearly the same quality as the paper's
  /// Gauss-Newton, several times faster (the manual's "Singularity Correction" compares them)
  Resmoothing_method resmoothing_method = RESMOOTHING_GAUSS_SEIDEL;
  /// the weight w of the penalty w ||F^T F - I||^2 (per cell, times its mean facet weight)
  double orthonormality_weight = 100.;
  /// largest numbers of steps of the two Gauss-Newton phases, with the penalty and on Euler
  /// angles (each also stops when a step lowers the energy by less than 1e-3 of itself, when
  /// no step along its direction lowers it, or when the energy is below 1e-12 of its scale)
  int gauss_newton_iterations = 10, euler_iterations = 10;
  /// relative residual to which each Gauss-Newton step's system is solved (block-
  /// preconditioned conjugate gradients): inexact steps, which end at the energy of exact
  /// ones sooner
  double gauss_newton_tolerance = 1e-2;
  /// Gauss-Seidel sweeps of the re-smoothing on rotations (`RESMOOTHING_GAUSS_SEIDEL`)
  int resmoothing_iterations = 10;
  /// relative residual of the re-smoothing's linear solves (conjugate gradients; the
  /// least squares warm-started at the current frames, which often meet this tolerance
  /// already: then no iteration runs)
  double resmoothing_tolerance = 1e-3;
  /// weight of the boundary alignment in the re-smoothing
  double boundary_weight = 100.;
};

/// \ingroup PkgHexahedralMeshingRef
/// What `resmooth_frames()` did.
struct Resmoothing_info
{
  /// the energy sum_facets w ||F_t - F_s R_st||^2 + sum_boundary lambda ||F a - n||^2 before
  /// and after
  double energy_before = 0, energy_after = 0;
  /// steps of the Gauss-Newton phases (`RESMOOTHING_GAUSS_NEWTON`)
  int gauss_newton_steps = 0, euler_steps = 0;
  /// largest ||F^T F - I||_F after the penalty phase, before the Euler angles make every
  /// frame a rotation
  double orthonormality_error = 0;
};

/// \ingroup PkgHexahedralMeshingRef
/// What `correct_singularities()` did.
struct Correction_info
{
  Singularity_counts before, after;
  long zigzag_removals = 0, compound_splits = 0, cells_added = 0;
  /// boundary vertices taken off the singular lines by `lift_singular_lines()`
  long line_lifts = 0;
  /// nodes moved off the surface (`Correction_options::push_nodes`)
  long node_pushes = 0;
  /// interior vertices taken off lines put on the surface (`Correction_options::drop_lines`)
  long line_drops = 0;
  /// boundary facets given a new ghost transition to make their surface edges admissible
  long surface_relabels = 0;
  /// extra fix-and-re-smooth passes run because re-smoothing changed a surface edge's type
  int passes = 0;
  /// largest angle (degrees) between matched frames of neighbours: before the correction,
  /// after it (frames unchanged, matchings changed), after the re-smoothing
  double matched_angle_before = 0, matched_angle_after_correction = 0, matched_angle_after_resmoothing = 0;
  /// the unweighted sum over interior facets of ||F_t - F_s R_st||^2 (last pass), before
  /// and after the re-smoothing: a diagnostic; the energy it minimises (facet weights and
  /// boundary terms) is in `resmoothing`.  The largest matched angle may still grow, where
  /// two boundary facets on either side of a one-tet-thick part constrain one interior facet.
  double energy_before_resmoothing = 0, energy_after_resmoothing = 0;
  /// the last pass's re-smoothing
  Resmoothing_info resmoothing;
  double seconds_fix = 0, seconds_resmoothing = 0;
};

/// \ingroup PkgHexahedralMeshingRef
/// removes zigzags until none is left: for a zigzag p -> x -> q of type X in a facet, the
/// facet's matching is multiplied by X^-1 (read counter-clockwise), which makes p-x and
/// x-q regular and gives q-p the type X^-1 Y.  Every step lowers the number of singular
/// edges (asserted).  Returns the number of operations.
CGAL_HM_INLINE std::size_t remove_zigzags(Tetrahedral_mesh& mesh);

/// \ingroup PkgHexahedralMeshingRef
/// lifts singular lines off the surface.  A line through a boundary vertex x off the
/// features (two singular edges p-x and x-q, at least one interior, x not a singular
/// boundary vertex) has its axis tangent to the surface at x, so its transverse coordinate
/// would have to equal the boundary's integer there and along the whole line: every cell
/// between the line and that face would be flat in the map (`Map_info::pinned_cells`).
/// The line is moved across the fan of x to a path p v_1 ... q through interior vertices
/// that no singular edge touches (the fan sweep of the compound split, undone unless every
/// edge at x ends up regular).  Within `correct_singularities()`, a ring that has no such
/// path has its link edges off the surface split at their midpoints, once per vertex for
/// the whole correction, and the sweep is tried again; this function alone never refines.
/// Only lines whose ends are all proper (smooth boundary vertices with an admissible angle
/// defect) are lifted: a line that also ends at a feature vertex or at a vertex without
/// defect stays on a boundary plane anyway, and lifting only joins more of it to that
/// plane.  Surface singular edges off the features count as part of their line.  Returns
/// the number of lifts.
CGAL_HM_INLINE std::size_t lift_singular_lines(Tetrahedral_mesh& mesh);

/// \ingroup PkgHexahedralMeshingRef
/// Puts on the surface the interior singular lines that run within two layers under it
/// from an end whose axis is tangent to it (a feature vertex, or a smooth boundary vertex
/// without an admissible angle defect).  In the map such a line has its transverse
/// coordinate on that patch's boundary plane whatever the solve, so the cells between the
/// line and the patch are flat and those around it fold; on the surface the line is an
/// edge of the hex mesh's boundary instead.  Each vertex x of such a line with its two
/// neighbours p, q along it (at a node: a pair of its lines that then joins without x) is
/// moved across the fan of x to a path p v_1 ... q through vertices one layer nearer the
/// surface that are on no singular edge and no feature (the fan sweep of the compound
/// split, undone unless x ends up off the lines, the fan regular and the new path
/// admissible).
///
/// The same is done with the arches: lines within two layers under the surface whose two
/// surface ends are proper but of opposite quarter turns, as one line or as two lines of at
/// most three edges from one node.  A valence-3 line ends at two valence-3 surface vertices
/// (+1/4 each), a valence-5 line at two valence-5 ones, so such a line turns its axis across
/// its direction under the surface and the map folds around it; on the surface the two ends
/// cancel.  Repeated until nothing moves; returns the number of vertices moved off.
CGAL_HM_INLINE std::size_t drop_tangent_lines(Tetrahedral_mesh& mesh);

/// \ingroup PkgHexahedralMeshingRef
/// splits compound edges (§5.3): at an end node x of a compound polyline with an
/// admissible edge p-x, the one-ring of x is refined (its fan edges split at their
/// midpoints), a path p y'_1 ... y'_n q is taken through the new vertices to the next
/// vertex q of the compound edge, and the matchings of the fan triangles x y'_j y'_j+1 are
/// changed so that x-p becomes regular, the path carries the type of p-x and x-q becomes
/// admissible.  Repeats while splits apply (a compound loop without end node, or a node
/// where no admissible edge makes x-q admissible, is left for the caller).  Returns the
/// number of splits; `cells_added`, if given, receives the number of cells the refinement
/// added.
CGAL_HM_INLINE std::size_t split_compound_edges(Tetrahedral_mesh& mesh, long* cells_added = nullptr);

/// \ingroup PkgHexahedralMeshingRef
/// gives boundary facets a new ghost transition (the atomic operation on a boundary facet)
/// where that lowers the number of inadmissible surface edges (compound or fold) among the
/// facet's three edges, the parameter normal axis closest to the facet normal among equal
/// choices, and makes no zigzag in the facets around its edges (else zigzag removal and
/// relabelling would undo each other).  Every change lowers the count, so the loop ends.
/// Returns the changes.
CGAL_HM_INLINE std::size_t relabel_boundary_facets(Tetrahedral_mesh& mesh);

/// \ingroup PkgHexahedralMeshingRef
/// re-smooths `mesh.frames` with the matchings fixed (§5.4; the manual's "Singularity Correction").  The energy is
/// sum_facets w ||F_t - F_s R_st||^2 (w = area / centroid distance) plus the boundary alignment
/// lambda ||F a - n||^2 of each boundary facet's parameter normal axis a.  (1) Linear least
/// squares over unconstrained 3x3 frames: three right-hand sides of one sparse SPD system,
/// conjugate gradients with a diagonal preconditioner, warm-started, to the relative
/// residual `Correction_options::resmoothing_tolerance`; the result projected to rotations.
/// Then, by `Correction_options::resmoothing_method`, either (2) Gauss-Newton with the
/// penalty w ||F^T F - I||^2 and (3) Gauss-Newton on ZYZ Euler angles (each frame a rotation
/// exactly), or Gauss-Seidel sweeps on SO(3).  Throws `Error(INVALID_ARGUMENT)` on a
/// non-positive orthonormality weight or a negative iteration count.
CGAL_HM_INLINE void resmooth_frames(Tetrahedral_mesh& mesh, const Correction_options& options = Correction_options(),
                                    Resmoothing_info* info = nullptr);

/// \ingroup PkgHexahedralMeshingRef
/// the largest angle (degrees) between the matched frames `F_s R_st` and `F_t` of
/// neighbouring cells
CGAL_HM_INLINE double max_matched_angle(const Tetrahedral_mesh& mesh);

/// \ingroup PkgHexahedralMeshingRef
/// runs zigzag removal, line lifting, compound split, surface relabelling and re-smoothing
/// (as the options say) on a mesh with frames and matchings (`compute_matchings()`), and
/// returns the corrected graph.  Throws `Error(CORRECTION_FAILED)`, naming the edges and
/// how many are on the surface, if compound edges are left (a compound loop without end
/// node cannot be split).  Surface folds that no relabelling removes are left and counted
/// (`Singularity_counts::fold`).
CGAL_HM_INLINE Singularity_graph correct_singularities(Tetrahedral_mesh& mesh,
                                                       const Correction_options& options = Correction_options(),
                                                       Correction_info* info = nullptr);

/// \ingroup PkgHexahedralMeshingRef
/// the same with named parameters: `correction_options` (a `Correction_options`, default
/// the defaults) and `stage_info` (a `Correction_info*` that receives what it did)
template <typename NamedParameters>
Singularity_graph correct_singularities(Tetrahedral_mesh& mesh, const NamedParameters& np)
{
  using parameters::choose_parameter;
  using parameters::get_parameter;
  return correct_singularities(mesh, choose_parameter(get_parameter(np, internal_np::correction_options), Correction_options()),
                               choose_parameter(get_parameter(np, internal_np::stage_info), static_cast<Correction_info*>(nullptr)));
}

} // namespace Hexahedral_meshing
} // namespace CGAL

#if !defined(CGAL_HEXAHEDRAL_MESHING_SEPARATE_COMPILATION) || \
    defined(CGAL_HEXAHEDRAL_MESHING_COMPILE_SINGULARITY_CORRECTION)
#include <CGAL/Hexahedral_meshing/internal/singularity_correction_impl.h>
#endif

#endif // CGAL_HEXAHEDRAL_MESHING_SINGULARITY_CORRECTION_H

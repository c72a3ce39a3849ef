// Copyright (c) 2026 The Hexahedral_meshing developers.
// This file is part of the Hexahedral_meshing package for CGAL.
// SPDX-License-Identifier: GPL-3.0-or-later OR LicenseRef-Commercial
//
// Stage 1: a smooth boundary-aligned frame field, one frame per cell (the manual's "Frame Field").

#ifndef CGAL_HEXAHEDRAL_MESHING_FRAME_FIELD_H
#define CGAL_HEXAHEDRAL_MESHING_FRAME_FIELD_H

#include <CGAL/Hexahedral_meshing/internal/config.h>
#include <CGAL/Hexahedral_meshing/Tetrahedral_mesh.h>
#include <CGAL/Hexahedral_meshing/parameters.h>

#include <Eigen/Core>

#include <string>
#include <vector>

namespace CGAL {
namespace Hexahedral_meshing {

/// \ingroup PkgHexahedralMeshingRef
/// Options of `compute_frame_field()`.
struct Frame_field_options
{
  /// diffusion-and-projection steps after the linear solve (0: none).  Each step diffuses
  /// the projected field (an implicit heat step, its length shrinking from the first
  /// diffusion length to two cells) and projects it back to frames.  They move the singular
  /// lines to where the integer-grid map can follow them (the manual's "Frame Field" gives
  /// the flipped map cells with and without them).
  int diffusion_steps = 16;
  /// the first diffusion length, as a fraction of the solid's inscribed radius (the largest
  /// distance from the boundary to a vertex, along the tet edges), and never more than 1/10
  /// of the bounding-box diagonal; 0: 1/10 of the diagonal.  A round part thinner than that
  /// tenth (a tube) is diffused over its own width, not over its neighbours'
  double diffusion_start = 0.34;
  /// sweeps of the nonlinear refinement (smoothness over rotations, constraints exact)
  int smoothing_iterations = 8;
  /// weight of the boundary and feature alignment in the linear initialisation
  double boundary_weight = 100.;
  /// align one axis to the tangent of sharp feature edges in the cells that contain them
  bool align_to_features = true;
  /// cross with two hexes (no singular edge: one normal axis on both sides, an axis of the
  /// crease cells along the bisector of its sides' normals) the feature chains -- feature
  /// edges joined through every vertex with two of them -- whose sides' normals differ by
  /// less than 45 degrees on average (flatter than 135 degrees).  The closest frames would
  /// read one hex across the sharper edges of such a chain and two across the others, and
  /// switch between them.  Fills `Tetrahedral_mesh::two_hex_feature_edges`
  bool two_hex_flat_chains = true;
  /// relative residual and iteration cap of the conjugate-gradient solve
  double cg_tolerance = 1e-5;
  int cg_max_iterations = 3000;
};

/// \ingroup PkgHexahedralMeshingRef
/// What `compute_frame_field()` did, and the quality of the field.
struct Frame_field_info
{
  std::size_t feature_cells = 0, boundary_cells = 0, free_cells = 0;
  /// feature chains crossed by two hexes (`Frame_field_options::two_hex_flat_chains`) and
  /// their edges
  std::size_t two_hex_chains = 0, two_hex_feature_edges = 0;
  int cg_iterations = 0;
  double cg_relative_residual = 0;
  /// smoothness energy sum_f w_f |q_s - q_t|^2 / sum_f w_f (spherical-harmonic distance
  /// between neighbours, weights area/distance), after the linear solve and at the end
  double energy_linear = 0, energy = 0;
  /// the energy after the diffusion steps (equal to `energy_linear` without them)
  double energy_diffusion = 0;
  /// the first diffusion length and the inscribed radius it came from, relative to the
  /// bounding-box diagonal (`Frame_field_options::diffusion_start`)
  double first_diffusion_length = 0, inscribed_radius = 0;
  /// angle between each boundary facet normal and the closest axis of its cell (degrees)
  double misalignment_mean_deg = 0, misalignment_max_deg = 0;
  double seconds = 0, seconds_linear = 0, seconds_smoothing = 0;
  int smoothing_sweeps = 0;
};

/// \ingroup PkgHexahedralMeshingRef
/// computes `mesh.frames`, one rotation per cell (columns U, V, W).  Method (Ray et al.
/// 2016, per cell): every frame is a band-4 spherical harmonic; a sparse linear
/// least-squares problem (smoothness across interior facets, plus alignment: cells with a
/// boundary facet keep an axis along its normal, cells that contain a sharp feature edge
/// take the frame of the edge's tangent and its two normals) is solved by conjugate
/// gradients; each solution is projected to the nearest frame that satisfies its cell's
/// constraint exactly; `diffusion_steps` steps of diffusion and projection (Merriman,
/// Bence and Osher's scheme, as used for frame fields by Palmer et al. 2020) refine it;
/// then `smoothing_iterations` Gauss-Seidel sweeps minimise the smoothness over rotations
/// with the constraints kept exact.  Deterministic.
/// The adjacency must be built and the features known (as `tetrahedralize()` and
/// `IO::read_tetrahedral_mesh()` leave them).
CGAL_HM_INLINE void compute_frame_field(Tetrahedral_mesh& mesh,
                                        const Frame_field_options& options = Frame_field_options(),
                                        Frame_field_info* info = nullptr);

/// \ingroup PkgHexahedralMeshingRef
/// installs a user frame field: `frames[c]` is the frame of cell c (columns U, V, W).
/// Every matrix must be finite and close to a rotation (|F^T F - I| < 1e-3 and det > 0);
/// it is re-orthonormalised.  Throws `Error(INVALID_ARGUMENT)` otherwise.
CGAL_HM_INLINE void set_frame_field(Tetrahedral_mesh& mesh, const std::vector<Eigen::Matrix3d>& frames);

/// \ingroup PkgHexahedralMeshingRef
/// the smoothness energy and boundary misalignment of `mesh.frames` (fills the `energy`
/// and `misalignment_*` fields of `info`)
CGAL_HM_INLINE void evaluate_frame_field(const Tetrahedral_mesh& mesh, Frame_field_info& info);

/// \ingroup PkgHexahedralMeshingRef
/// the same as `compute_frame_field()`, with named parameters: `number_of_iterations`
/// (CGAL's; the nonlinear sweeps), `diffusion_steps`, `boundary_weight`, `align_to_features`, and
/// `cell_frames` (a `std::vector<Eigen::Matrix3d>`, one frame per cell: installed with
/// `set_frame_field()` instead of computing a field).
template <typename NamedParameters>
void compute_frame_field(Tetrahedral_mesh& mesh, const NamedParameters& np)
{
  using parameters::choose_parameter;
  using parameters::get_parameter;
  using parameters::get_parameter_reference;
  Frame_field_options o;
  o.smoothing_iterations = choose_parameter(get_parameter(np, CGAL::internal_np::number_of_iterations),
                                            o.smoothing_iterations);
  o.diffusion_steps = choose_parameter(get_parameter(np, internal_np::diffusion_steps), o.diffusion_steps);
  o.boundary_weight = choose_parameter(get_parameter(np, internal_np::boundary_weight), o.boundary_weight);
  o.align_to_features = choose_parameter(get_parameter(np, internal_np::align_to_features), o.align_to_features);
  if constexpr(!CGAL::parameters::is_default_parameter<NamedParameters, internal_np::cell_frames_t>::value)
    set_frame_field(mesh, get_parameter_reference(np, internal_np::cell_frames));
  else
    compute_frame_field(mesh, o);
}

} // namespace Hexahedral_meshing
} // namespace CGAL

#if !defined(CGAL_HEXAHEDRAL_MESHING_SEPARATE_COMPILATION) || \
    defined(CGAL_HEXAHEDRAL_MESHING_COMPILE_FRAME_FIELD)
#include <CGAL/Hexahedral_meshing/internal/frame_field_impl.h>
#endif

#endif // CGAL_HEXAHEDRAL_MESHING_FRAME_FIELD_H

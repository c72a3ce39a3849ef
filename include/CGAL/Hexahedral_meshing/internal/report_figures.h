// Copyright (c) 2026 The Hexahedral_meshing developers.
// This file is part of the Hexahedral_meshing package for CGAL.
// SPDX-License-Identifier: GPL-3.0-or-later OR LicenseRef-Commercial
//
// The one mapping from the stages' info structs to the report's `details`: for each struct
// the names its figures have in the report, in the order the report lists them.
#ifndef CGAL_HEXAHEDRAL_MESHING_INTERNAL_REPORT_FIGURES_H
#define CGAL_HEXAHEDRAL_MESHING_INTERNAL_REPORT_FIGURES_H

#include <CGAL/Hexahedral_meshing/Report.h>
#include <CGAL/Hexahedral_meshing/tetrahedralize.h>
#include <CGAL/Hexahedral_meshing/feature_curves.h>
#include <CGAL/Hexahedral_meshing/frame_field.h>
#include <CGAL/Hexahedral_meshing/singularity_correction.h>
#include <CGAL/Hexahedral_meshing/integer_grid_map.h>
#include <CGAL/Hexahedral_meshing/hex_extraction.h>
#include <CGAL/Hexahedral_meshing/post_processing.h>

#include <utility>
#include <vector>

namespace CGAL {
namespace Hexahedral_meshing {
namespace internal {

typedef std::vector<std::pair<const char*, double> > Report_figures;

inline void add_figures(Report& rep, const Report_figures& figures)
{
  for(const auto& f : figures) rep.details.emplace_back(f.first, f.second);
}

inline Report_figures figures_of(const Feature_curve_info& fc)
{
  return {{"feature_candidate_edges", double(fc.candidate_edges)},
          {"feature_tessellation_edges", double(fc.tessellation_edges)},
          {"feature_curves", double(fc.curves_kept)},
          {"feature_curves_dropped", double(fc.curves_dropped)},
          {"feature_curve_edges", double(fc.feature_edges)},
          {"feature_curve_seconds", fc.seconds}};
}

inline Report_figures figures_of(const Tetrahedralization_info& t)
{
  return {{"surface_triangles", double(t.surface.triangles)},
          {"surface_euler_characteristic", double(t.surface.euler_characteristic)},
          {"mesh_3_seconds", t.seconds_mesh_3},
          {"tet_size_smallest", t.smallest_tet_size},
          {"estimated_tets_graded", t.estimated_tets},
          {"mesh_3_optimisation_seconds", t.seconds_optimisation},
          {"tet_sizing_seconds", t.seconds_sizing},
          {"surface_refinement_steps", double(t.refinement_steps)},
          {"surface_refinement_turn_before_deg", t.refinement_turn_before_deg},
          {"surface_refinement_turn_after_deg", t.refinement_turn_after_deg},
          {"surface_refinement_seconds", t.seconds_refinement}};
}

inline Report_figures figures_of(const Frame_field_info& f)
{
  return {{"field_energy_linear", f.energy_linear},
          {"field_energy", f.energy},
          {"field_energy_diffusion", f.energy_diffusion},
          {"field_first_diffusion_length", f.first_diffusion_length},
          {"field_inscribed_radius", f.inscribed_radius},
          {"field_misalignment_mean_deg", f.misalignment_mean_deg},
          {"field_misalignment_max_deg", f.misalignment_max_deg},
          {"field_cg_iterations", double(f.cg_iterations)},
          {"field_linear_seconds", f.seconds_linear},
          {"field_smoothing_seconds", f.seconds_smoothing},
          {"field_smoothing_sweeps", double(f.smoothing_sweeps)},
          {"field_two_hex_chains", double(f.two_hex_chains)},
          {"field_two_hex_feature_edges", double(f.two_hex_feature_edges)}};
}

inline Report_figures figures_of(const Matching_info& m)
{
  return {{"matched_angle_max_deg", m.max_matched_angle_deg}, {"matched_angle_mean_deg", m.mean_matched_angle_deg}};
}

// the field's hex counts across the feature curves, after the field or after the correction
inline Report_figures figures_of(const Curve_hex_counts& c, bool after_correction)
{
  if(after_correction)
    return {{"feature_curves_one_hex_after_correction", double(c.one)},
            {"feature_curves_two_hexes_after_correction", double(c.two)},
            {"feature_curves_three_hexes_after_correction", double(c.three)},
            {"feature_curves_switching_after_correction", double(c.mixed)},
            {"two_hex_edges_singular_after_correction", double(c.two_hex_singular)}};
  return {{"feature_curves_one_hex", double(c.one)},
          {"feature_curves_two_hexes", double(c.two)},
          {"feature_curves_three_hexes", double(c.three)},
          {"feature_curves_switching", double(c.mixed)},
          {"two_hex_edges_singular", double(c.two_hex_singular)}};
}

inline Report_figures figures_of(const Correction_info& c)
{
  return {{"matched_angle_max_after_correction_deg", c.matched_angle_after_correction},
          {"matched_angle_max_after_resmoothing_deg", c.matched_angle_after_resmoothing},
          {"correction_line_lifts", double(c.line_lifts)},
          {"correction_node_pushes", double(c.node_pushes)},
          {"correction_line_drops", double(c.line_drops)},
          {"correction_fix_seconds", c.seconds_fix},
          {"correction_resmoothing_seconds", c.seconds_resmoothing},
          {"resmoothing_energy_before", c.energy_before_resmoothing},
          {"resmoothing_energy_after", c.energy_after_resmoothing},
          {"resmoothing_gauss_newton_steps", double(c.resmoothing.gauss_newton_steps)},
          {"resmoothing_euler_steps", double(c.resmoothing.euler_steps)},
          {"resmoothing_orthonormality_error", c.resmoothing.orthonormality_error},
          {"surface_folds_after_correction", double(c.after.fold)}};
}

inline Report_figures figures_of(const Map_info& mi)
{
  return {{"map_vertex_copies", double(mi.vertex_copies)},
          {"map_constraints", double(mi.constraints)},
          {"map_redundant_constraints", double(mi.redundant_constraints)},
          {"map_relaxed_integer_constraints", double(mi.relaxed_integer_constraints)},
          {"map_degenerate_cells", double(mi.degenerate_cells)},
          {"map_flipped_cells_continuous", double(mi.flipped_cells_continuous)},
          {"map_degenerate_cells_continuous", double(mi.degenerate_cells_continuous)},
          {"map_flipped_cells_untangled", double(mi.flipped_cells_untangled)},
          {"map_degenerate_cells_untangled", double(mi.degenerate_cells_untangled)},
          {"map_continuous_min_det", mi.continuous_min_det},
          {"map_untangled_min_det", mi.untangled_min_det},
          {"map_continuous_untangling_iterations", double(mi.continuous_untangling_iterations)},
          {"map_continuous_untangling_seconds", mi.seconds_continuous_untangling},
          {"map_fold_clusters_listed", double(mi.folds.size())},
          {"map_largest_fold_cells", mi.folds.empty() ? 0. : double(mi.folds.front().cells)},
          {"map_pinned_cells", double(mi.pinned_cells)},
          {"map_pinning_lines", double(mi.pinning_lines)},
          {"map_tied_lines", double(mi.tied_lines)},
          {"map_separation_guards", double(mi.separation_guards)},
          {"map_guarded_roundings", double(mi.guarded_roundings)},
          {"map_collapsed_cells_plain", double(mi.collapsed_cells_plain)},
          {"map_collapsed_cells_guarded", double(mi.collapsed_cells_guarded)},
          {"map_stiffening_rounds", double(mi.stiffening_rounds)},
          {"map_local_stiffening_rounds", double(mi.local_stiffening_rounds)},
          {"map_integer_search_moves", double(mi.integer_search_moves)},
          {"map_untangling_iterations", double(mi.untangling_iterations)},
          {"map_untangled_cells", double(mi.untangled_cells)},
          {"map_continuous_restarts", double(mi.continuous_restarts)},
          {"map_crease_line_edges", double(mi.crease_line_edges)},
          {"map_crease_line_edges_free", double(mi.crease_line_edges_free)},
          {"map_untangling_seconds", mi.seconds_untangling},
          {"map_energy_continuous", mi.energy_continuous},
          {"map_energy", mi.energy},
          {"map_parameter_volume", mi.parameter_volume},
          {"map_continuous_volume", mi.continuous_volume},
          {"map_collapsed", mi.collapsed ? 1. : 0.},
          {"map_target_volume", mi.target_volume},
          {"map_factor_seconds", mi.seconds_factor},
          {"map_assembly_seconds", mi.seconds_assembly},
          {"map_system_nonzeros", double(mi.system_nonzeros)},
          {"map_elimination_seconds", mi.seconds_elimination},
          {"map_rounding_seconds", mi.seconds_rounding},
          {"map_stiffening_seconds", mi.seconds_stiffening},
          {"map_integer_search_seconds", mi.seconds_integer_search}};
}

inline Report_figures figures_of(const Extraction_info& e)
{
  return {{"extraction_grid_points", double(e.grid_points)},
          {"extraction_failed_walks", double(e.failed_walks)},
          {"extraction_collapsed_hexes", double(e.collapsed_hexes)},
          {"extraction_spatial_merges", double(e.spatial_merges)},
          {"extraction_seconds", e.seconds}};
}

inline Report_figures figures_of(const Post_processing_info& p)
{
  return {{"snapped_to_surface", double(p.snapped_to_surface)},
          {"snapped_to_features", double(p.snapped_to_features)},
          {"snapped_to_corners", double(p.snapped_to_corners)},
          {"snaps_undone", double(p.snaps_undone)},
          {"smoothing_moves", double(p.smoothing_moves)},
          {"sj_min_before_post_processing", p.sj_min_before}};
}

} // namespace internal
} // namespace Hexahedral_meshing
} // namespace CGAL

#endif // CGAL_HEXAHEDRAL_MESHING_INTERNAL_REPORT_FIGURES_H

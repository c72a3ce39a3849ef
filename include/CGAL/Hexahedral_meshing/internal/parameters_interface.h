// Copyright (c) 2026 The Hexahedral_meshing developers.
// This file is part of the Hexahedral_meshing package for CGAL.
// SPDX-License-Identifier: GPL-3.0-or-later OR LicenseRef-Commercial
//
// The package's own named parameters: one line each, (tag type, name).
// Included several times by <CGAL/Hexahedral_meshing/parameters.h>; no include guard.
// CGAL's own parameters (verbose, random_seed, number_of_iterations, ...) are used as they are.

// tetrahedralize()
CGAL_HM_add_named_parameter(tet_size_t, tet_size)
CGAL_HM_add_named_parameter(feature_angle_t, feature_angle)
CGAL_HM_add_named_parameter(detect_features_t, detect_features)
CGAL_HM_add_named_parameter(repair_surface_t, repair_surface)
CGAL_HM_add_named_parameter(sliver_bound_t, sliver_bound)
// later stages
CGAL_HM_add_named_parameter(hex_size_t, hex_size)
CGAL_HM_add_named_parameter(hex_edge_length_t, hex_edge_length)
// compute_frame_field()
CGAL_HM_add_named_parameter(boundary_weight_t, boundary_weight)
CGAL_HM_add_named_parameter(diffusion_steps_t, diffusion_steps)
CGAL_HM_add_named_parameter(align_to_features_t, align_to_features)
CGAL_HM_add_named_parameter(cell_frames_t, cell_frames)
CGAL_HM_add_named_parameter(pipeline_options_t, pipeline_options)
CGAL_HM_add_named_parameter(tetrahedralization_options_t, tetrahedralization_options)
CGAL_HM_add_named_parameter(frame_field_options_t, frame_field_options)
CGAL_HM_add_named_parameter(correction_options_t, correction_options)
CGAL_HM_add_named_parameter(map_options_t, map_options)
CGAL_HM_add_named_parameter(post_processing_options_t, post_processing_options)
CGAL_HM_add_named_parameter(number_of_threads_t, number_of_threads)
CGAL_HM_add_named_parameter(memory_limit_t, memory_limit)
CGAL_HM_add_named_parameter(progress_callback_t, progress_callback)
CGAL_HM_add_named_parameter(stage_results_t, stage_results)
CGAL_HM_add_named_parameter(stage_info_t, stage_info)

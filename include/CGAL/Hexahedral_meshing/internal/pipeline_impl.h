// Copyright (c) 2026 The Hexahedral_meshing developers.
// This file is part of the Hexahedral_meshing package for CGAL.
// SPDX-License-Identifier: GPL-3.0-or-later OR LicenseRef-Commercial
//
// Implementation of <CGAL/Hexahedral_meshing/pipeline.h>.

#ifndef CGAL_HEXAHEDRAL_MESHING_INTERNAL_PIPELINE_IMPL_H
#define CGAL_HEXAHEDRAL_MESHING_INTERNAL_PIPELINE_IMPL_H

#include <CGAL/Hexahedral_meshing/pipeline.h>
#include <CGAL/Hexahedral_meshing/internal/report_figures.h>
#include <CGAL/Hexahedral_meshing/local_refinement.h>
#include <CGAL/Hexahedral_meshing/internal/thickness_sizing.h>

#include <CGAL/Real_timer.h>
#include <CGAL/assertions.h>
#include <CGAL/exceptions.h>

#include <cmath>
#include <new>
#include <sstream>

namespace CGAL {
namespace Hexahedral_meshing {
namespace internal {

// the map's figures in the report's details
inline void report_map(Report& rep, const Map_info& mi, double hex_size)
{
  rep.details.emplace_back("map_hex_size", hex_size);
  add_figures(rep, figures_of(mi));
}

// up to three vertex positions, "(x y z), ..."
inline std::string positions(const Tetrahedral_mesh& m, const std::vector<int>& vertices)
{
  std::ostringstream where;
  where.precision(3);
  const std::size_t shown = (std::min)(vertices.size(), std::size_t(3));
  for(std::size_t k = 0; k < shown; ++k)
  {
    const Point_3& p = m.points[vertices[k]];
    where << (k ? ", " : "") << "(" << p.x() << " " << p.y() << " " << p.z() << ")";
  }
  return where.str();
}

// where the continuous map folds: the largest clusters of its flipped cells (at most 3),
// each with the nearest singular line (valence, ends) and feature edge, distances relative
// to the diagonal
inline std::string fold_sites(const Map_info& mi, const Tetrahedral_mesh& m, const Singularity_graph& g)
{
  if(mi.folds.empty()) return std::string();
  const double diagonal = m.bbox_diagonal();
  std::ostringstream out;
  out.precision(3);
  out << "; it folds at";
  const std::size_t shown = (std::min)(mi.folds.size(), std::size_t(3));
  for(std::size_t k = 0; k < shown; ++k)
  {
    const Map_fold& f = mi.folds[k];
    out << (k ? ";" : "") << " " << f.cells << " cells around (" << f.centre[0] << " " << f.centre[1] << " "
        << f.centre[2] << ")";
    if(f.nearest_edge >= 0)
    {
      const Singular_edge& e = g.edges[std::size_t(f.nearest_edge)];
      out << ", " << f.edge_distance / diagonal << " from a " << (f.line_ends[0] >= 0 && f.line_ends[0] == f.line_ends[1] ? "closed " : "")
          << "valence-" << e.valence << " " << (e.surface ? "surface" : "interior") << " singular line";
      if(f.line_ends[0] >= 0 && f.line_ends[0] == f.line_ends[1]) out << " through " << positions(m, {f.line_ends[0]});
      else if(f.line_ends[0] >= 0)
        out << " from " << positions(m, {f.line_ends[0]}) << " to " << positions(m, {f.line_ends[1]});
    }
    if(f.nearest_feature_edge[0] >= 0 && f.feature_distance < 0.1 * diagonal)
      out << ", " << f.feature_distance / diagonal << " from the feature edge at " << positions(m, {f.nearest_feature_edge[0]});
  }
  out << " (distances relative to the diagonal)";
  return out.str();
}

// why the map has flipped cells, in words a user can act on: lines that pin cells flat
// (which no size or repair cures), a continuous map that already folds (the field is not
// meshable there), or a rounding the repairs could not mend
inline std::string map_failure_message(const Map_info& mi, const Tetrahedral_mesh& m, const Singularity_graph& g,
                                       bool repair_when_pinned)
{
  // a crease end is no hex mesh's: the map cannot be valid with one, say so first
  const std::string flipped =
    std::to_string(mi.flipped_cells) + " cells are flipped in parameter space after rounding" +
    (g.crease_ends.empty() ? std::string()
                           : "; the frame field has " + std::to_string(g.crease_ends.size()) +
                               " crease ends (a crease crossed by one hex that stops inside a smooth surface, which no "
                               "hex mesh has), at " + positions(m, g.crease_ends));
  const std::string tied =
    mi.tied_lines > 0 ? "; " + std::to_string(mi.tied_lines) + " interior singular lines lie in a boundary plane "
                        "whatever the solve, e.g. through " + positions(m, mi.tied_line_vertices)
                      : std::string();
  std::string collapse;
  if(mi.target_volume > 0 && mi.continuous_volume < 0.5 * mi.target_volume)
  {
    std::ostringstream out;
    out.precision(3);
    out << "; the continuous map collapses as a whole: its signed volume is " << mi.continuous_volume
        << " hexes where the shape holds about " << mi.target_volume << " ("
        << 100. * mi.continuous_volume / mi.target_volume
        << "%), so its constraints (transitions, boundary planes, singular lines) leave it no room: the "
           "singularity graph is not meshable as a whole, not only at a local fold";
    if(mi.collapsed) out << " (its volume is zero: no untangling or repair was tried)";
    collapse = out.str();
  }
  if(mi.pinning_lines > 0 && !repair_when_pinned)
    return flipped + collapse + "; " + std::to_string(mi.pinned_cells) + " cells are pinned flat by the constraints whatever "
           "the rounding, so no repair was tried: " + std::to_string(mi.pinning_lines) + " interior singular lines "
           "pass through them, which reach the surface at " + std::to_string(mi.pinning_line_ends.size()) +
           " vertices with their axis tangent to it (crease vertices or smooth vertices without angle defect), "
           "e.g. at " + positions(m, mi.pinning_line_ends) + ", and so lie in a boundary plane in parameter space" +
           tied + fold_sites(mi, m, g) + "; hexmesh writes the map to PREFIX.map.vtk";
  if(mi.flipped_cells_untangled > 0)
    return flipped + collapse + "; the continuous map (integers free) already folds (" +
           std::to_string(mi.flipped_cells_continuous) + " flipped cells, " +
           std::to_string(mi.flipped_cells_untangled) + " after untangling" +
           (mi.pinned_cells > 0 ? ", " + std::to_string(mi.pinned_cells) + " cells pinned flat by the constraints"
                                : std::string()) +
           "): the frame field's singular lines are not meshable there, whatever the rounding" + tied +
           fold_sites(mi, m, g) + "; hexmesh writes the map to PREFIX.map.vtk";
  return flipped + ", stiffening and untangling (" +
         (mi.pinned_cells > 0 ? std::to_string(mi.pinned_cells) + " cells are pinned flat by the constraints; "
                              : std::string()) +
         "try a smaller --hex-size or a finer --tet-size)";
}

// the feature curves' figures in the report
inline void report_feature_curves(Report& rep, const Feature_curve_info& fc)
{
  add_figures(rep, figures_of(fc));
  if(fc.curves_dropped > 0)
    rep.warnings.push_back(std::to_string(fc.curves_dropped) + " feature curves shorter than a hex edge with a free "
                           "end were not protected (" + std::to_string(fc.tessellation_edges) + " of the " +
                           std::to_string(fc.candidate_edges) + " edges sharper than the feature angle are facets "
                           "of a tessellated smooth surface)");
}

} // namespace internal

namespace internal {

// One run of the pipeline: each stage a function that fills the result and the report,
// records its time and summary (`finish_stage()`), or throws
struct Pipeline_run
{
  const std::string& input;
  const Pipeline_options& o;
  Pipeline_result& r;
  Report& rep;
  double memory_limit = 0;
  CGAL::Real_timer timer;

  // the input: a surface or a tet mesh (`input` is its name in messages)
  const Triangle_soup* surface_input = nullptr;
  const Tetrahedral_mesh* tets_input = nullptr;

  Pipeline_run(const std::string& in, const Pipeline_options& opt, Pipeline_result& res)
    : input(in), o(opt), r(res), rep(res.report)
  {}

  void finish_stage(Stage s, double seconds, const std::string& summary)
  {
    rep.stages.emplace_back(stage_name(s), seconds);
    // the process's peak so far: the increase over the previous stage is this stage's own
    rep.details.emplace_back(std::string("peak_memory_mb_after_") + stage_name(s),
                             peak_resident_memory_bytes() / (1 << 20));
    r.completed = int(s);
    if(o.progress) o.progress(stage_name(s), seconds, summary);
  }

  // the tet mesh: a surface meshed (checked against the memory limit first) or a tet mesh
  // given
  void tets()
  {
  timer.start();
  if(surface_input)
    tets_from_surface(*surface_input);
  else
    tets_from_mesh(*tets_input);
  finish_tets();
  }

  void tets_from_surface(const Triangle_soup& soup)
  {
    rep.warnings.insert(rep.warnings.end(), soup.warnings.begin(), soup.warnings.end());
    const double expected_tets = estimate_number_of_tets(soup, o.tetrahedralization.tet_size);
    rep.details.emplace_back("estimated_tets", expected_tets);
    internal::check_memory(input + ": about " + std::to_string(long(std::min(expected_tets, 1e18))) +
                             " tets at tet size " + internal::fixed(o.tetrahedralization.tet_size, 4),
                           estimate_pipeline_memory(expected_tets), memory_limit, "use a larger --tet-size");
    Tetrahedralization_info info;
    Tetrahedralization_options to = o.tetrahedralization;
    to.feature_scale = o.hex_size; // the features that matter at the scale of a hex
    // the sizes from the shape refine thin parts: their estimate is checked before meshing
    if(std::isfinite(memory_limit))
      to.maximum_tets = (std::max)(1., (memory_limit - pipeline_base_bytes) / pipeline_bytes_per_tet);
    r.tets = tetrahedralize(soup, to, &info);
    internal::report_feature_curves(rep, info.feature_curve_info);
    rep.warnings.insert(rep.warnings.end(), info.log.begin(), info.log.end());
    r.surface = info.meshed_surface;
    internal::add_figures(rep, internal::figures_of(info));
  }

  // a tet mesh given: raw arrays are prepared (adjacency, checks, features)
  void tets_from_mesh(const Tetrahedral_mesh& tets)
  {
    r.tets = tets;
    if(r.tets.neighbors.size() != r.tets.cells.size())
    {
      const Tetrahedral_mesh_preparation prep = prepare_tetrahedral_mesh(r.tets, o.tetrahedralization.feature_angle);
      rep.warnings.insert(rep.warnings.end(), prep.warnings.begin(), prep.warnings.end());
    }
    internal::check_memory(input + ": " + std::to_string(r.tets.number_of_cells()) + " tets",
                           estimate_pipeline_memory(double(r.tets.number_of_cells())), memory_limit, "use a coarser tet mesh");
    r.surface = boundary_surface(r.tets);
  }

  void finish_tets()
  {
  const double t_tets = timer.time();
  rep.details.emplace_back("estimated_memory_mb", estimate_pipeline_memory(double(r.tets.number_of_cells())) / (1 << 20));
  if(std::isfinite(memory_limit)) rep.details.emplace_back("memory_limit_mb", memory_limit / (1 << 20));
  rep.tets = long(r.tets.number_of_cells());
  rep.tet_vertices = long(r.tets.number_of_vertices());
  const std::pair<double, double> dihedral = dihedral_angle_range(r.tets);
  std::size_t patches = 0;
  for(const auto& f : r.tets.facet_patches) for(int p : f) patches = (std::max)(patches, std::size_t(p + 1));
  rep.details.emplace_back("tet_feature_edges", double(r.tets.feature_edges.size()));
  rep.details.emplace_back("tet_feature_corners", double(r.tets.feature_corners.size()));
  rep.details.emplace_back("tet_boundary_patches", double(patches));
  rep.details.emplace_back("tet_dihedral_min_deg", dihedral.first);
  rep.details.emplace_back("tet_dihedral_max_deg", dihedral.second);
  finish_stage(STAGE_TETS, t_tets,
               std::to_string(r.tets.number_of_cells()) + " tets, " + std::to_string(r.tets.number_of_vertices()) +
                 " vertices, " + std::to_string(r.tets.feature_edges.size()) + " feature edges, " +
                 std::to_string(r.tets.feature_corners.size()) + " corners, dihedral angles " +
                 internal::fixed(dihedral.first, 1) + "-" + internal::fixed(dihedral.second, 1) + " deg");
  }

  // the frame field: computed (boundary cells across a crease split first) or given
  void field()
  {
  timer.reset();
  Frame_field_info field;
  if(o.use_input_frames)
  {
    if(!tets_input)
      throw Error(INVALID_ARGUMENT, input + ": a frame field can only be given with a tetrahedral mesh input");
    if(r.tets.frames.size() != r.tets.cells.size())
      throw Error(INVALID_ARGUMENT, input + ": " + std::to_string(r.tets.frames.size()) + " frames given for " +
                                      std::to_string(r.tets.cells.size()) + " cells");
    evaluate_frame_field(r.tets, field);
  }
  else
  {
    // boundary cells across a crease are split, so that every frame can align with its
    // cell's boundary facet exactly
    const std::size_t splits = refine_boundary_cells(r.tets);
    rep.details.emplace_back("boundary_refinement_splits", double(splits));
    rep.tets = long(r.tets.number_of_cells());
    rep.tet_vertices = long(r.tets.number_of_vertices());
    compute_frame_field(r.tets, o.frame_field, &field);
  }
  const double t_field = timer.time();
  internal::add_figures(rep, internal::figures_of(field));
  finish_stage(STAGE_FIELD, t_field,
               "energy " + internal::fixed(field.energy, 5) + ", boundary misalignment mean " +
                 internal::fixed(field.misalignment_mean_deg, 2) + " deg, max " +
                 internal::fixed(field.misalignment_max_deg, 1) + " deg, " + std::to_string(field.cg_iterations) +
                 " CG iterations");
  }

  // matchings and the singularity graph
  void singularities()
  {
  timer.reset();
  const Matching_info matching = compute_matchings(r.tets);
  r.singularities_before = compute_singularity_graph(r.tets);
  const double t_sing = timer.time();
  const Singularity_counts sc = r.singularities_before.counts();
  rep.singularities_before = sc;
  internal::add_figures(rep, internal::figures_of(matching));
  rep.details.emplace_back("boundary_defect_quarter_turns", double(r.singularities_before.total_quarter_turns));
  rep.details.emplace_back("singular_boundary_vertices", double(r.singularities_before.boundary_vertices.size()));
  rep.details.emplace_back("singular_polylines", double(r.singularities_before.polylines.size()));
  rep.details.emplace_back("crease_ends", double(r.singularities_before.crease_ends.size()));
  internal::add_figures(rep, internal::figures_of(curve_hex_counts(r.tets, r.singularities_before), false));
  finish_stage(STAGE_SINGULARITIES, t_sing,
               std::to_string(sc.singular_edges) + " singular edges (" + std::to_string(sc.admissible) +
                 " admissible, " + std::to_string(sc.compound) + " compound), zigzags " +
                 std::to_string(sc.zigzag_inner) + " inner + " + std::to_string(sc.zigzag_surface) +
                 " surface, " + std::to_string(r.singularities_before.boundary_vertices.size()) +
                 " singular boundary vertices" +
                 (r.singularities_before.crease_ends.empty()
                    ? std::string()
                    : ", " + std::to_string(r.singularities_before.crease_ends.size()) + " crease ends") +
                 ", max matched angle " + internal::fixed(matching.max_matched_angle_deg, 1) + " deg");
  }

  // correction: zigzag removal, line lifts, nodes off the surface, compound split,
  // re-smoothing
  void correction()
  {
  timer.reset();
  Correction_info corr;
  try
  {
    r.singularities_after = correct_singularities(r.tets, o.correction, &corr);
  }
  catch(const Error&)
  {
    rep.correction = Correction_counts{corr.zigzag_removals, corr.compound_splits, corr.cells_added};
    throw;
  }
  const double t_corr = timer.time();
  rep.correction = Correction_counts{corr.zigzag_removals, corr.compound_splits, corr.cells_added};
  rep.singularities_after = corr.after;
  rep.tets = long(r.tets.number_of_cells());
  rep.tet_vertices = long(r.tets.number_of_vertices());
  internal::add_figures(rep, internal::figures_of(corr));
  rep.details.emplace_back("crease_ends_after_correction", double(r.singularities_after.crease_ends.size()));
  const Curve_hex_counts curves = curve_hex_counts(r.tets, r.singularities_after);
  internal::add_figures(rep, internal::figures_of(curves, true));
  // the flat creases the field crosses with two hexes must be so when the map starts
  if(curves.two_hex_singular > 0)
  {
    std::vector<int> where;
    for(const Singular_edge& e : r.singularities_after.edges)
      if(e.surface && r.tets.is_two_hex_feature_edge(e.vertices[0], e.vertices[1])) where.push_back(e.vertices[0]);
    throw Error(CORRECTION_FAILED, "correction failed: " + std::to_string(curves.two_hex_singular) +
                                     " edges of flat creases (to be crossed by two hexes) are singular, e.g. at " +
                                     internal::positions(r.tets, where));
  }
  finish_stage(STAGE_CORRECTION, t_corr,
               std::to_string(corr.zigzag_removals) + " zigzag removals, " + std::to_string(corr.compound_splits) +
                 " compound splits, " + std::to_string(corr.line_lifts) + " line lifts, " + std::to_string(corr.line_drops) + " line drops (+" +
                 std::to_string(corr.cells_added) + " cells); now " +
                 std::to_string(corr.after.singular_edges) + " singular edges, " + std::to_string(corr.after.compound) +
                 " compound, " + std::to_string(corr.after.zigzag_inner + corr.after.zigzag_surface) +
                 " zigzags, " + std::to_string(corr.after.fold) + " surface folds" +
                 (r.singularities_after.crease_ends.empty()
                    ? std::string()
                    : ", " + std::to_string(r.singularities_after.crease_ends.size()) + " crease ends at " +
                        internal::positions(r.tets, r.singularities_after.crease_ends) +
                        " (not meshable: the map will fail there)") +
                 "; max matched angle " + internal::fixed(corr.matched_angle_before, 1) + " -> " +
                 internal::fixed(corr.matched_angle_after_correction, 1) + " -> " +
                 internal::fixed(corr.matched_angle_after_resmoothing, 1) + " deg");
  }

  // per cell, at most half the local thickness (two hexes across a thin part), graded away
  // from the surface as the tet sizes are
  void set_hex_sizes_from_shape(Map_options& mo)
  {
    const internal::Thickness_sizing sizing(r.surface, mo.hex_edge_length, 0.25 * mo.hex_edge_length, {0.5, 0.5}, {0.5, 0.5},
                                            false);
    mo.cell_hex_sizes.resize(r.tets.number_of_cells());
    double smallest = mo.hex_edge_length;
    long smaller = 0;
    for(std::size_t c = 0; c < r.tets.cells.size(); ++c)
    {
      const auto& t = r.tets.cells[c];
      const Point_3 p = CGAL::centroid(r.tets.points[t[0]], r.tets.points[t[1]], r.tets.points[t[2]], r.tets.points[t[3]]);
      mo.cell_hex_sizes[c] = sizing(p);
      smallest = (std::min)(smallest, mo.cell_hex_sizes[c]);
      smaller += mo.cell_hex_sizes[c] < mo.hex_edge_length;
    }
    rep.details.emplace_back("map_hex_size_smallest", smallest / r.tets.bbox_diagonal());
    rep.details.emplace_back("map_cells_with_smaller_hexes", double(smaller));
  }

  // the integer-grid map, after the mesh preparations; throws if cells are flipped
  void map()
  {
  timer.reset();
  {
    Map_options mo = o.map;
    mo.hex_edge_length = o.hex_size * r.tets.bbox_diagonal();
    if(mo.split_boundary_spanning)
      rep.details.emplace_back("map_boundary_spanning_splits",
                               double(split_boundary_spanning_edges(r.tets, r.singularities_after)));
    if(mo.separate_lines)
      rep.details.emplace_back("map_separation_splits",
                               double(separate_singular_lines(r.tets, r.singularities_after)));
    if(mo.straighten_iterations > 0)
      rep.details.emplace_back("map_straightening_moves",
                               double(straighten_singular_lines(r.tets, r.singularities_after,
                                                                mo.straighten_iterations)));
    // the splits above add cells: the report describes the mesh the map is on
    rep.tets = long(r.tets.number_of_cells());
    rep.tet_vertices = long(r.tets.number_of_vertices());
    if(mo.hex_sizes_from_shape && mo.cell_hex_sizes.empty() && !r.surface.triangles.empty())
      set_hex_sizes_from_shape(mo);
    r.map = compute_integer_grid_map(r.tets, r.singularities_after, mo, &r.map_info);
    const Map_info& mi = r.map_info;
    rep.map = Map_counts{mi.integer_variables, mi.flipped_cells, mi.cut_facets, mi.patches,
                         mi.free_variables, mi.rounding_steps, mi.seconds};
    internal::report_map(rep, mi, mo.hex_edge_length);
    if(mi.flipped_cells > 0)
      throw Error(MAP_FAILED, "integer-grid map: " + internal::map_failure_message(mi, r.tets, r.singularities_after, mo.repair_when_pinned));
    finish_stage(STAGE_MAP, timer.time(),
                 std::to_string(mi.free_variables) + " unknowns (" + std::to_string(mi.integer_variables) +
                   " integer), " + std::to_string(mi.cut_facets) + " cut facets in " +
                   std::to_string(mi.patches) + " patches, " + std::to_string(mi.flipped_cells) +
                   " flipped cells, ~" + std::to_string(long(mi.parameter_volume + 0.5)) + " hexes' volume (" +
                   mi.solver + ")");
  }
  }

  // hex extraction, snapping and smoothing, validity and quality
  void hexes()
  {
  timer.reset();
  {
    Extraction_info ei;
    r.hexes = extract_hexahedra(r.tets, r.map, &ei);
    Post_processing_info pi;
    CGAL::Real_timer post_timer;
    post_timer.start();
    post_process(r.hexes, r.tets, r.surface, o.post_processing, &pi);
    rep.details.emplace_back("post_processing_seconds", post_timer.time());
    internal::add_figures(rep, internal::figures_of(ei));
    internal::add_figures(rep, internal::figures_of(pi));
    rep.hexes = long(r.hexes.number_of_hexes());
    rep.hex_vertices = long(r.hexes.number_of_vertices());
    if(r.hexes.hexes.empty())
      throw Error(EXTRACTION_FAILED, "hex extraction produced no hexahedron (is the hex size larger than the model?)");
    CGAL::Real_timer quality_timer;
    quality_timer.start();
    const Hex_quality q = evaluate_hex_quality(r.hexes, &r.surface);
    rep.details.emplace_back("quality_seconds", quality_timer.time());
    rep.quality = Quality_summary{q.sj_min, q.sj_mean, q.edge_ratio_mean, q.dihedral_min_deg, q.dihedral_max_deg,
                                  q.hausdorff_rel, q.regular_vertex_fraction};
    const Hex_mesh_check chk = check_hex_mesh(r.hexes);
    // a collapsed hex is dropped: it leaves a cavity even if what is left passes the checks
    rep.valid = chk.valid && ei.failed_walks == 0 && ei.collapsed_hexes == 0;
    if(!rep.valid)
    {
      std::string why;
      if(ei.failed_walks > 0) why += std::to_string(ei.failed_walks) + " hexes could not be built; ";
      if(ei.collapsed_hexes > 0)
        why += std::to_string(ei.collapsed_hexes) + " hexes collapsed in the extraction (two corners on one grid point) "
               "and were dropped, leaving a cavity; ";
      why += chk.valid ? std::string("the rest passes the checks") : chk.summary();
      throw Error(EXTRACTION_FAILED, "the hex mesh is not valid: " + why);
    }
    finish_stage(STAGE_HEXES, timer.time(),
                 std::to_string(r.hexes.number_of_hexes()) + " hexes, " + std::to_string(r.hexes.number_of_vertices()) +
                   " vertices, scaled Jacobian min " + internal::fixed(q.sj_min, 3) + " mean " +
                   internal::fixed(q.sj_mean, 3) + ", Hausdorff " + internal::fixed(q.hausdorff_rel * 1e3, 2) +
                   "e-3 of the diagonal, valid");
  }
  }
};

} // namespace internal

namespace internal {

// every stage the options ask for, on the surface or the tet mesh given (`input` is its
// name in messages); errors into the report
inline void run_stages(const std::string& input, const Pipeline_options& o, Pipeline_result& r,
                       const Triangle_soup* surface, const Tetrahedral_mesh* tets)
{
  Pipeline_run run(input, o, r);
  run.surface_input = surface;
  run.tets_input = tets;
  Report& rep = r.report;
  rep.input = input;
  rep.stop_after = stage_name(o.stop_after);
  try
  {
    if(!(o.hex_size > 0) || !(o.hex_size <= 1))
      throw Error(INVALID_ARGUMENT, "hex size must be in (0, 1] (relative to the bounding-box diagonal)");
    if(o.threads < 1)
      throw Error(INVALID_ARGUMENT, "the number of threads must be at least 1");
    if(!(o.memory_limit_mb >= 0))
      throw Error(INVALID_ARGUMENT, "the memory limit must be a non-negative number of MiB");
    // refuse what cannot fit before allocating it, rather than being killed half-way
    run.memory_limit = o.memory_limit_mb > 0 ? o.memory_limit_mb * (1 << 20) : available_memory_bytes();
    run.tets();
    if(o.stop_after == STAGE_TETS) return;
    run.field();
    if(o.stop_after == STAGE_FIELD) return;
    run.singularities();
    if(o.stop_after == STAGE_SINGULARITIES) return;
    run.correction();
    if(o.stop_after == STAGE_CORRECTION) return;
    run.map();
    if(o.stop_after == STAGE_MAP) return;
    run.hexes();
  }
  catch(const Error& e)
  {
    r.code = e.code();
    rep.errors.push_back(e.what());
  }
  catch(const std::bad_alloc&)
  {
    r.code = INPUT_TOO_LARGE;
    rep.errors.push_back(input + ": out of memory (the input is too large for this machine)");
  }
  catch(const CGAL::Failure_exception& e)
  {
    // a CGAL precondition or assertion: a bug, or an input the checks let through
    r.code = r.completed < 0 ? MESHING_FAILED : EXTRACTION_FAILED;
    rep.errors.push_back(std::string("internal error (CGAL check failed): ") + e.message() + " in " + e.expression());
  }
  catch(const std::exception& e)
  {
    r.code = MESHING_FAILED;
    rep.errors.push_back(std::string("internal error: ") + e.what());
  }
  // the peak of the whole run, also when a stage failed (then no stage recorded it)
  rep.details.emplace_back("peak_memory_mb", peak_resident_memory_bytes() / (1 << 20));
}

} // namespace internal

CGAL_HM_INLINE Pipeline_result run_pipeline(const Triangle_soup& surface, const Pipeline_options& o)
{
  Pipeline_result r;
  const std::string name = !o.input_name.empty() ? o.input_name : !surface.name.empty() ? surface.name : "surface";
  internal::run_stages(name, o, r, &surface, nullptr);
  return r;
}

CGAL_HM_INLINE Pipeline_result run_pipeline(const Tetrahedral_mesh& tets, const Pipeline_options& o)
{
  Pipeline_result r;
  internal::run_stages(o.input_name.empty() ? "tetrahedral mesh" : o.input_name, o, r, nullptr, &tets);
  return r;
}

} // namespace Hexahedral_meshing
} // namespace CGAL

#endif // CGAL_HEXAHEDRAL_MESHING_INTERNAL_PIPELINE_IMPL_H

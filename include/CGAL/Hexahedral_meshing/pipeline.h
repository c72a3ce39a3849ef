// Copyright (c) 2026 The Hexahedral_meshing developers.
// This file is part of the Hexahedral_meshing package for CGAL.
// SPDX-License-Identifier: GPL-3.0-or-later OR LicenseRef-Commercial
//
// The whole pipeline on fixed types, as the `hexmesh` tool runs it: read, tetrahedralize,
// frame field, singularities, correction, map, hexes.  A stage that fails says why in the
// report; nothing fakes a result.

#ifndef CGAL_HEXAHEDRAL_MESHING_PIPELINE_H
#define CGAL_HEXAHEDRAL_MESHING_PIPELINE_H

#include <CGAL/Hexahedral_meshing/internal/config.h>
#include <CGAL/Hexahedral_meshing/Hex_mesh.h>
#include <CGAL/Hexahedral_meshing/Report.h>
#include <CGAL/Hexahedral_meshing/Tetrahedral_mesh.h>
#include <CGAL/Hexahedral_meshing/Triangle_soup.h>
#include <CGAL/Hexahedral_meshing/tetrahedralize.h>
#include <CGAL/Hexahedral_meshing/frame_field.h>
#include <CGAL/Hexahedral_meshing/singularity_graph.h>
#include <CGAL/Hexahedral_meshing/singularity_correction.h>
#include <CGAL/Hexahedral_meshing/integer_grid_map.h>
#include <CGAL/Hexahedral_meshing/hex_extraction.h>
#include <CGAL/Hexahedral_meshing/post_processing.h>
#include <CGAL/Hexahedral_meshing/hex_quality.h>
#include <CGAL/Hexahedral_meshing/memory_estimate.h>

#include <functional>
#include <string>

namespace CGAL {
namespace Hexahedral_meshing {

/// \ingroup PkgHexahedralMeshingRef
/// The stages, in order.
enum Stage
{
  STAGE_TETS = 0,       ///< tetrahedral mesh (Mesh_3, or read from a file)
  STAGE_FIELD,          ///< frame field
  STAGE_SINGULARITIES,  ///< matchings and singularity graph
  STAGE_CORRECTION,     ///< zigzag removal, compound split, re-smoothing
  STAGE_MAP,            ///< integer-grid map
  STAGE_HEXES,          ///< hex extraction, post-processing, quality
  NUMBER_OF_STAGES
};

/// the name of a stage as the command line spells it (`--stop-after NAME`)
inline const char* stage_name(Stage s)
{
  switch(s)
  {
  case STAGE_TETS: return "tets";
  case STAGE_FIELD: return "field";
  case STAGE_SINGULARITIES: return "singularities";
  case STAGE_CORRECTION: return "correction";
  case STAGE_MAP: return "map";
  case STAGE_HEXES: return "hexes";
  default: return "?";
  }
}

/// \ingroup PkgHexahedralMeshingRef
/// Options of `run_pipeline()`.
struct Pipeline_options
{
  Tetrahedralization_options tetrahedralization;
  Frame_field_options frame_field;
  /// use the frames the tetrahedral mesh given to `run_pipeline()` carries
  /// (`Tetrahedral_mesh::frames`, one rotation per cell, e.g. from `IO::read_frame_field()`)
  /// instead of computing a field; an error for a surface input
  bool use_input_frames = false;
  Correction_options correction;
  /// target hex edge length, relative to the bounding-box diagonal
  double hex_size = 0.05;
  /// options of the integer-grid map (its `hex_edge_length` is set from `hex_size`)
  Map_options map;
  /// snapping and smoothing of the extracted hexes
  Post_processing_options post_processing;
  /// last stage to run
  Stage stop_after = STAGE_HEXES;
  /// memory the run may use, in MiB; 0 = what the machine has available
  /// (`available_memory_bytes()`).  Inputs whose estimated need (`estimate_pipeline_memory()`)
  /// exceeds it are refused before meshing with `INPUT_TOO_LARGE`.
  double memory_limit_mb = 0;
  /// worker threads for the parallel loops (1 = sequential; results do not depend on it)
  int threads = 1;
  /// the input's name in messages and in the report (`Report::input`); empty: the
  /// surface's `Triangle_soup::name`, else "surface" or "tetrahedral mesh"
  std::string input_name;
  /// called after every stage with its name, its wall-clock seconds and a one-line summary
  std::function<void(const std::string& stage, double seconds, const std::string& summary)> progress;
};

/// \ingroup PkgHexahedralMeshingRef
/// Everything a run produced.  `code` is `SUCCESS` when every requested stage ran; for
/// `stop_after == STAGE_HEXES` that means a valid hex mesh (`report.valid`).
struct Pipeline_result
{
  Error_code code = SUCCESS;
  Report report;
  /// the surface the tet mesh bounds (input or repaired; the tet boundary for tet input)
  Triangle_soup surface;
  Tetrahedral_mesh tets;
  /// the singularity graph of the frame field, before correction
  Singularity_graph singularities_before;
  /// and after it (the mesh holds the vertices of both: refinement appends vertices)
  Singularity_graph singularities_after;
  /// the integer-grid map and its figures (filled by the map stage)
  Integer_grid_map map;
  Map_info map_info;
  Hex_mesh hexes;
  /// the last stage that completed, -1 if none
  int completed = -1;
};

/// \ingroup PkgHexahedralMeshingRef
/// runs the pipeline on a closed triangle surface (see `Triangle_soup`): it is checked (and
/// repaired if `tetrahedralization.repair_surface` says so), tetrahedralized, and every
/// stage up to `stop_after` runs on the result.  Never throws for bad input or a failing
/// stage: `code` and `report.errors` tell (input problems have `is_input_error(code)`).
/// Reading files is the caller's: see `IO::read_surface()` and `IO::read_tetrahedral_mesh()`
/// (the command line `hexmesh` reads its input so).
CGAL_HM_INLINE Pipeline_result run_pipeline(const Triangle_soup& surface, const Pipeline_options& options);

/// \ingroup PkgHexahedralMeshingRef
/// the same on a tetrahedral mesh given as data: raw arrays (`points` and `cells` only) are
/// prepared with `prepare_tetrahedral_mesh()` first, which refuses degenerate cells and
/// reorients inverted ones with a warning
CGAL_HM_INLINE Pipeline_result run_pipeline(const Tetrahedral_mesh& tets, const Pipeline_options& options);

} // namespace Hexahedral_meshing
} // namespace CGAL

#if !defined(CGAL_HEXAHEDRAL_MESHING_SEPARATE_COMPILATION) || \
    defined(CGAL_HEXAHEDRAL_MESHING_COMPILE_PIPELINE)
#include <CGAL/Hexahedral_meshing/internal/pipeline_impl.h>
#endif

#endif // CGAL_HEXAHEDRAL_MESHING_PIPELINE_H

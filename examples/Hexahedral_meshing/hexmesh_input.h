// Copyright (c) 2026 The Hexahedral_meshing developers.
// This file is part of the Hexahedral_meshing package for CGAL.
// SPDX-License-Identifier: GPL-3.0-or-later OR LicenseRef-Commercial
//
// The input hexmesh names on its command line, read into data for `run_pipeline()`: a
// surface file (.off .obj .stl .ply), a tet mesh file (.mesh .vtk) or `shape:NAME` (an
// analytic shape).  The tests and the benchmark read their inputs the same way.

#ifndef HEXAHEDRAL_MESHING_EXAMPLES_HEXMESH_INPUT_H
#define HEXAHEDRAL_MESHING_EXAMPLES_HEXMESH_INPUT_H

#include "analytic_shapes.h"

#include <CGAL/hexahedral_meshing.h>
#include <CGAL/Hexahedral_meshing/pipeline.h>
#include <CGAL/Hexahedral_meshing/memory_estimate.h>
#include <CGAL/Hexahedral_meshing/IO/surface_io.h>
#include <CGAL/Hexahedral_meshing/IO/tet_io.h>
#include <CGAL/Hexahedral_meshing/IO/frame_field_io.h>

#include <string>
#include <vector>
#include <sys/stat.h>

namespace CGAL {
namespace Hexahedral_meshing {

// a surface or a tet mesh, and the name messages and the report give it
struct Hexmesh_input
{
  std::string name;
  bool is_tet_mesh = false;
  Triangle_soup surface;
  Tetrahedral_mesh tets;
  // what reading noted (tet meshes: cells reoriented, vertices merged, a frame field read)
  std::vector<std::string> warnings;
};

// reads `name`; a tet mesh file is refused before reading if its text and parsed mesh
// (about three times the file's size) would exceed `memory_limit_mb` (0: what the machine
// has).  Throws `Error` with a message naming the input.
inline Hexmesh_input read_hexmesh_input(const std::string& name, double feature_angle, double memory_limit_mb = 0)
{
  Hexmesh_input in;
  in.name = name;
  if(name.compare(0, 6, "shape:") == 0)
  {
    in.surface = make_analytic_shape(name.substr(6));
    in.surface.name = name;
  }
  else if(IO::is_surface_file(name))
    in.surface = IO::read_surface(name);
  else if(IO::is_volume_mesh_file(name))
  {
    struct stat st;
    if(::stat(name.c_str(), &st) == 0)
      internal::check_memory(name + ": reading " + std::to_string(long(st.st_size >> 20)) + " MiB of tet mesh would",
                             3. * double(st.st_size),
                             memory_limit_mb > 0 ? memory_limit_mb * (1 << 20) : available_memory_bytes(),
                             "use a coarser tet mesh");
    in.tets = IO::read_tetrahedral_mesh(name, feature_angle, &in.warnings);
    in.is_tet_mesh = true;
  }
  else
    throw Error(UNKNOWN_FORMAT, name + ": unknown extension (expected a surface .off .obj .stl .ply, or a tet mesh .mesh .vtk)");
  return in;
}

// installs the frame field of `frames_file` (`IO::read_frame_field()`) on the tet mesh of
// `in` and sets `options.use_input_frames`
inline void read_hexmesh_frames(Hexmesh_input& in, const std::string& frames_file, Pipeline_options& options)
{
  if(!in.is_tet_mesh)
    throw Error(INVALID_ARGUMENT, frames_file + ": a frame field needs a tet mesh input (.mesh .vtk), not " + in.name);
  IO::read_frame_field(frames_file, in.tets);
  in.warnings.push_back("frame field read from " + frames_file);
  options.use_input_frames = true;
}

// meshes what `read_hexmesh_input()` read with the one call, under the input's name: the
// result holds what every stage produced, the hexes only if they are valid; the reading's
// warnings come first in the report
inline Pipeline_result run_pipeline(const Hexmesh_input& in, Pipeline_options options)
{
  options.input_name = in.name;
  Pipeline_result r;
  Hex_mesh hexes;
  const auto np = parameters::pipeline_options(options).stage_results(&r);
  if(in.is_tet_mesh)
    hexahedral_mesh(in.tets, hexes, np);
  else
    hexahedral_mesh(in.surface, hexes, np);
  r.hexes = std::move(hexes);
  r.report.warnings.insert(r.report.warnings.begin(), in.warnings.begin(), in.warnings.end());
  return r;
}

} // namespace Hexahedral_meshing
} // namespace CGAL

#endif // HEXAHEDRAL_MESHING_EXAMPLES_HEXMESH_INPUT_H

// Copyright (c) 2026 The Hexahedral_meshing developers.
// This file is part of the Hexahedral_meshing package for CGAL.
// SPDX-License-Identifier: GPL-3.0-or-later OR LicenseRef-Commercial
//
// The one call: a closed triangle surface (a Surface_mesh or any FaceGraph, a polygon
// soup, a Triangle_soup) or a tetrahedral mesh in, an all-hexahedral mesh and the report
// out.  Every stage keeps its own function (see the stage headers); this runs them all.

#ifndef CGAL_HEXAHEDRAL_MESHING_H
#define CGAL_HEXAHEDRAL_MESHING_H

#include <CGAL/Hexahedral_meshing/pipeline.h>
#include <CGAL/Hexahedral_meshing/parameters.h>
#include <CGAL/Hexahedral_meshing/Error_code.h>

#include <CGAL/boost/graph/helpers.h>
#include <CGAL/boost/graph/iterator.h>
#include <CGAL/boost/graph/named_params_helper.h>

#include <boost/graph/graph_traits.hpp>

#include <array>
#include <map>
#include <string>
#include <vector>

namespace CGAL {
namespace Hexahedral_meshing {
namespace internal {

// the pipeline's options from named parameters: `pipeline_options` as the base, then the
// stage option structs, then the single values (which win over what the structs say)
template <typename NamedParameters>
Pipeline_options pipeline_options_from(const NamedParameters& np)
{
  using parameters::choose_parameter;
  using parameters::get_parameter;
  Pipeline_options o = choose_parameter(get_parameter(np, internal_np::pipeline_options), Pipeline_options());
  o.tetrahedralization = choose_parameter(get_parameter(np, internal_np::tetrahedralization_options), o.tetrahedralization);
  o.frame_field = choose_parameter(get_parameter(np, internal_np::frame_field_options), o.frame_field);
  o.correction = choose_parameter(get_parameter(np, internal_np::correction_options), o.correction);
  o.map = choose_parameter(get_parameter(np, internal_np::map_options), o.map);
  o.post_processing = choose_parameter(get_parameter(np, internal_np::post_processing_options), o.post_processing);
  o.hex_size = choose_parameter(get_parameter(np, internal_np::hex_size), o.hex_size);
  o.tetrahedralization.tet_size = choose_parameter(get_parameter(np, internal_np::tet_size), o.tetrahedralization.tet_size);
  o.tetrahedralization.feature_angle =
    choose_parameter(get_parameter(np, internal_np::feature_angle), o.tetrahedralization.feature_angle);
  o.tetrahedralization.repair_surface =
    choose_parameter(get_parameter(np, internal_np::repair_surface), o.tetrahedralization.repair_surface);
  o.threads = choose_parameter(get_parameter(np, internal_np::number_of_threads), o.threads);
  o.memory_limit_mb = choose_parameter(get_parameter(np, internal_np::memory_limit), o.memory_limit_mb);
  o.progress = choose_parameter(get_parameter(np, internal_np::progress_callback), o.progress);
  return o;
}

// the result of a run: the hexes only if they are valid (an invalid mesh is never handed
// out); the rest of what the run produced to `stage_results` if given
template <typename NamedParameters>
Report finish_one_call(Pipeline_result&& r, Hex_mesh& hex_mesh, const NamedParameters& np)
{
  using parameters::choose_parameter;
  using parameters::get_parameter;
  Pipeline_result* out =
    choose_parameter(get_parameter(np, internal_np::stage_results), static_cast<Pipeline_result*>(nullptr));
  if(r.code == SUCCESS && r.report.valid)
    hex_mesh = std::move(r.hexes);
  else
    hex_mesh = Hex_mesh();
  r.hexes = Hex_mesh();
  Report report = r.report;
  if(out) *out = std::move(r);
  return report;
}

template <typename FaceGraph, typename NamedParameters>
Triangle_soup triangle_soup_of(const FaceGraph& g, const NamedParameters& np)
{
  typedef boost::graph_traits<FaceGraph> GT;
  const auto vpm = parameters::choose_parameter(parameters::get_parameter(np, CGAL::internal_np::vertex_point),
                                                get_const_property_map(CGAL::vertex_point, g));
  Triangle_soup soup;
  soup.name = "surface";
  std::map<typename GT::vertex_descriptor, int> index;
  for(typename GT::vertex_descriptor v : vertices(g))
  {
    const auto& p = get(vpm, v);
    index.emplace(v, int(soup.points.size()));
    soup.points.emplace_back(p.x(), p.y(), p.z());
  }
  for(typename GT::face_descriptor f : faces(g))
  {
    std::vector<int> corners;
    for(typename GT::halfedge_descriptor h : halfedges_around_face(halfedge(f, g), g))
      corners.push_back(index[target(h, g)]);
    if(corners.size() != 3)
      throw Error(INVALID_ARGUMENT, "hexahedral_mesh: the surface has a face with " + std::to_string(corners.size()) +
                                      " vertices (triangulate it first, e.g. with Polygon_mesh_processing::triangulate_faces())");
    soup.triangles.push_back({{corners[0], corners[1], corners[2]}});
  }
  return soup;
}

// a run whose input could not even be converted: the report says why (and
// `stage_results`, if given, has the error's code and that report)
template <typename NamedParameters>
Report input_error(const Error& e, Hex_mesh& hex_mesh, const std::string& input, const NamedParameters& np)
{
  Pipeline_result r;
  r.code = e.code();
  r.report.input = input;
  r.report.errors.push_back(e.what());
  return finish_one_call(std::move(r), hex_mesh, np);
}

} // namespace internal

/// \ingroup PkgHexahedralMeshingRef
/// meshes the volume bounded by the closed triangle surface `surface` with hexahedra.
/// `TriangleMesh` is a model of `FaceGraph` whose faces are triangles (a `Surface_mesh`, a
/// `Polyhedron_3`).  Runs every stage (`run_pipeline()`) and returns the report
/// (`Report::valid` tells whether `hex_mesh` received a valid mesh; otherwise `hex_mesh` is
/// empty and `Report::errors` says why).  Never throws for bad input.
///
/// Named parameters (sizes relative to the bounding-box diagonal, as on the command line):
/// - `hex_size` (0.05), `tet_size` (0.03), `feature_angle` (degrees, 30), `repair_surface`
///   (false), `number_of_threads` (1; results do not depend on it), `memory_limit` (MiB,
///   0: what the machine has), `progress_callback` (called after every stage with its name,
///   its seconds and a one-line summary);
/// - the option structs of the stages: `pipeline_options` (all of them at once),
///   `tetrahedralization_options`, `frame_field_options`, `correction_options`,
///   `map_options`, `post_processing_options`;
/// - `vertex_point_map` (of `surface`; default: its internal point map);
/// - `stage_results`: a `Pipeline_result*` that receives everything else the run produced
///   (the tet mesh, both singularity graphs, the map and its figures, the report; the hexes
///   are in `hex_mesh` only).  `pipeline_options.stop_after` may end the run before the
///   hexes (then `hex_mesh` is empty and the report not valid): the command line's
///   `--stop-after`.
template <typename TriangleMesh, typename NamedParameters = parameters::Default_named_parameters>
Report hexahedral_mesh(const TriangleMesh& surface, Hex_mesh& hex_mesh,
                       const NamedParameters& np = parameters::default_values())
{
  Triangle_soup soup;
  try
  {
    soup = internal::triangle_soup_of(surface, np);
  }
  catch(const Error& e)
  {
    return internal::input_error(e, hex_mesh, "surface", np);
  }
  return internal::finish_one_call(run_pipeline(soup, internal::pipeline_options_from(np)), hex_mesh, np);
}

/// \ingroup PkgHexahedralMeshingRef
/// the same on a surface given as a `Triangle_soup`
template <typename NamedParameters = parameters::Default_named_parameters>
Report hexahedral_mesh(const Triangle_soup& surface, Hex_mesh& hex_mesh,
                       const NamedParameters& np = parameters::default_values())
{
  return internal::finish_one_call(run_pipeline(surface, internal::pipeline_options_from(np)), hex_mesh, np);
}

/// \ingroup PkgHexahedralMeshingRef
/// the same on a tetrahedral mesh (raw `points` and `cells` are prepared first, see
/// `run_pipeline()`; a Mesh_3 complex converts with `tetrahedral_mesh_from_c3t3()`)
template <typename NamedParameters = parameters::Default_named_parameters>
Report hexahedral_mesh(const Tetrahedral_mesh& tets, Hex_mesh& hex_mesh,
                       const NamedParameters& np = parameters::default_values())
{
  return internal::finish_one_call(run_pipeline(tets, internal::pipeline_options_from(np)), hex_mesh, np);
}

/// \ingroup PkgHexahedralMeshingRef
/// the same on a polygon soup: `points` (each with `x()`, `y()`, `z()`) and `polygons`
/// (ranges of three point indices each)
template <typename PointRange, typename PolygonRange, typename NamedParameters = parameters::Default_named_parameters>
Report hexahedral_mesh_from_polygon_soup(const PointRange& points, const PolygonRange& polygons, Hex_mesh& hex_mesh,
                                         const NamedParameters& np = parameters::default_values())
{
  Triangle_soup soup;
  soup.name = "polygon soup";
  for(const auto& p : points) soup.points.emplace_back(p.x(), p.y(), p.z());
  for(const auto& polygon : polygons)
  {
    std::vector<int> corners;
    for(const auto& i : polygon) corners.push_back(int(i));
    if(corners.size() != 3)
      return internal::input_error(Error(INVALID_ARGUMENT, "hexahedral_mesh: a polygon has " + std::to_string(corners.size()) +
                                                             " vertices (triangles only)"),
                                   hex_mesh, soup.name, np);
    for(int i : corners)
      if(i < 0 || std::size_t(i) >= soup.points.size())
        return internal::input_error(Error(INVALID_ARGUMENT, "hexahedral_mesh: a polygon refers to point " +
                                                               std::to_string(i) + " of " +
                                                               std::to_string(soup.points.size())),
                                     hex_mesh, soup.name, np);
    soup.triangles.push_back({{corners[0], corners[1], corners[2]}});
  }
  return hexahedral_mesh(soup, hex_mesh, np);
}

} // namespace Hexahedral_meshing
} // namespace CGAL

#endif // CGAL_HEXAHEDRAL_MESHING_H

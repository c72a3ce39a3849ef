// Copyright (c) 2026 The Hexahedral_meshing developers.
// This file is part of the Hexahedral_meshing package for CGAL.
// SPDX-License-Identifier: GPL-3.0-or-later OR LicenseRef-Commercial
//
// Stage 0: closed surface -> tetrahedral mesh (Mesh_3 with sharp features), and the
// conversion of a user's `Mesh_complex_3_in_triangulation_3` into the compact mesh.
// This is the package's only instantiation of Mesh_3.

#ifndef CGAL_HEXAHEDRAL_MESHING_TETRAHEDRALIZE_H
#define CGAL_HEXAHEDRAL_MESHING_TETRAHEDRALIZE_H

#include <CGAL/Hexahedral_meshing/internal/config.h>
#include <CGAL/Hexahedral_meshing/Tetrahedral_mesh.h>
#include <CGAL/Hexahedral_meshing/Triangle_soup.h>
#include <CGAL/Hexahedral_meshing/surface_repair.h>
#include <CGAL/Hexahedral_meshing/parameters.h>

#include <CGAL/Unique_hash_map.h>

#include <CGAL/Hexahedral_meshing/feature_curves.h>

#include <map>
#include <string>
#include <vector>

namespace CGAL {
namespace Hexahedral_meshing {

/// \ingroup PkgHexahedralMeshingRef
/// Options of `tetrahedralize()`; each has a named parameter of the same name.
struct Tetrahedralization_options
{
  /// target tet edge length, relative to the bounding-box diagonal of the surface: the
  /// largest; smaller at thin parts and narrow gaps (see `thickness_fraction`)
  double tet_size = 0.03;
  /// the tets at a round thin part (a tube, a finger, a ball) are this fraction of its
  /// width, growing by `thickness_grading` per unit distance from its wall: about eight
  /// tets across.  Such a part has the frame field's singular lines inside, which need tets
  /// between them and the wall; with eight the tet mesh of a tube no longer depends on
  /// `tet_size` (user manual, sizes from the shape)
  double thickness_fraction = 0.12, thickness_grading = 0.1;
  /// the same for a flat thin part (a plate: every ray tilted from the inner normal is
  /// longer than the normal one) and a narrow gap, which only need to keep the surface's
  /// topology: about 2.5 tets across (no singular line crosses a plate, and more tets there
  /// cost time without helping the map)
  double flat_thickness_fraction = 0.4, flat_thickness_grading = 0.5;
  /// the smallest tet edge length those sizes may ask for, relative to the diagonal (the
  /// lower bound that keeps the tet count finite)
  double minimum_tet_size = 0.005;
  /// refuse (`Error(INPUT_TOO_LARGE)`) before meshing when the estimated number of tets
  /// exceeds this (0: no limit); `run_pipeline()` sets it from the memory limit
  double maximum_tets = 0;
  /// sharp-feature threshold in degrees, in (0, 180): an edge is a candidate crease if its
  /// two triangle normals differ by more than this (`detect_feature_curves()`).  30 rather
  /// than CGAL's usual 60: a crease between 120 and 150 degrees that is left unprotected
  /// gets a jagged tet boundary, and the frames of its cells then switch between the two
  /// ways of turning across it (at 135 degrees both are 45 degrees off), which puts singular
  /// lines just under the surface
  double feature_angle = 30.;
  /// the length scale of the features, about one hex edge, relative to the bounding-box
  /// diagonal (`Feature_curve_options::scale`): a candidate crease whose neighbours within
  /// half of it share its turning is a facet of a tessellated smooth surface, and curves
  /// shorter than it with a free end are dropped
  double feature_scale = 0.05;
  /// protect the feature curves of `detect_feature_curves()` (edges and corners)
  bool detect_features = true;
  /// refine a coarse tessellation of a smooth surface before meshing, until no two
  /// triangles that meet outside a feature curve turn by more than this (degrees): each
  /// step is one step of Loop subdivision, the feature curves (and edges sharper than 60
  /// degrees) kept as creases; the result lies slightly inside the input's convex parts.
  /// The frames follow the tet boundary's facets, which lie on these triangles.  0: the
  /// surface as given
  double refinement_angle = 0.;
  /// at most this many refinement steps, and no step beyond `refinement_triangles`
  int refinement_steps = 3;
  std::size_t refinement_triangles = 400000;
  /// repair a surface that fails `check_surface()` instead of refusing it
  bool repair_surface = false;
  /// `sliver_bound` of `perturb_mesh_3()` and `exude_mesh_3()` (degrees); 0 skips both
  double sliver_bound = 10.;
  /// seed of the random generator used by Mesh_3 (determinism)
  unsigned int random_seed = 0;
};

/// \ingroup PkgHexahedralMeshingRef
/// What `tetrahedralize()` did.
struct Tetrahedralization_info
{
  /// the checks of the surface that was meshed (after repair, if any)
  Surface_check surface;
  /// the surface that was meshed (the input, or its repair): the reference for distances
  Triangle_soup meshed_surface;
  /// repair steps and warnings, one line each
  std::vector<std::string> log;
  /// number of Mesh_3 feature edges protected
  std::size_t feature_polylines = 0;
  /// refinement steps of the surface (`Tetrahedralization_options::refinement_angle`) and
  /// the largest turn between neighbouring triangles outside feature curves before and after
  int refinement_steps = 0;
  double refinement_turn_before_deg = 0, refinement_turn_after_deg = 0;
  /// the smallest tet size the sizing field asked for, relative to the diagonal, and the
  /// number of tets estimated from it before meshing
  double smallest_tet_size = 0, estimated_tets = 0;
  /// the feature curves of the meshed surface (kept and dropped) and their figures
  std::vector<Feature_curve> feature_curves;
  Feature_curve_info feature_curve_info;
  double seconds_mesh_3 = 0, seconds_optimisation = 0;
  /// the sizes from the shape: building the thickness field and its queries during
  /// Mesh_3 (part of `seconds_mesh_3`); the surface refinement
  double seconds_sizing = 0, seconds_refinement = 0;
  /// the boundary checks of the result
  Tetrahedral_mesh_check check;
};

namespace internal {

// The conversion behind tetrahedral_mesh_from_c3t3(); also returns the vertex handle of
// every compact vertex.
template <typename C3T3>
Tetrahedral_mesh c3t3_to_mesh(const C3T3& c3t3,
                              std::vector<typename C3T3::Triangulation::Vertex_handle>* handles)
{
  typedef typename C3T3::Triangulation Tr;
  typedef typename Tr::Vertex_handle Vertex_handle;
  typedef typename Tr::Cell_handle Cell_handle;
  const Tr& tr = c3t3.triangulation();
  Tetrahedral_mesh m;
  CGAL::Unique_hash_map<Vertex_handle, int> vid(-1, tr.number_of_vertices());
  CGAL::Unique_hash_map<Cell_handle, int> cid(-1, c3t3.number_of_cells_in_complex());
  if(handles) handles->clear();
  auto vertex_index = [&](Vertex_handle v) {
    int& i = vid[v];
    if(i < 0)
    {
      i = int(m.points.size());
      const auto& p = tr.point(v);
      m.points.emplace_back(CGAL::to_double(p.x()), CGAL::to_double(p.y()), CGAL::to_double(p.z()));
      if(handles) handles->push_back(v);
    }
    return i;
  };
  for(auto c = c3t3.cells_in_complex_begin(); c != c3t3.cells_in_complex_end(); ++c)
  {
    Cell_handle ch = c;
    cid[ch] = int(m.cells.size());
    m.cells.push_back({{vertex_index(ch->vertex(0)), vertex_index(ch->vertex(1)),
                        vertex_index(ch->vertex(2)), vertex_index(ch->vertex(3))}});
  }
  m.build_adjacency();
  // surface patches, numbered in the order of their index values
  typedef typename C3T3::Surface_patch_index Patch;
  std::map<Patch, int> patch_id;
  for(auto f = c3t3.facets_in_complex_begin(); f != c3t3.facets_in_complex_end(); ++f)
    patch_id.emplace(c3t3.surface_patch_index(*f), 0);
  int n = 0;
  for(auto& p : patch_id) p.second = n++;
  m.facet_patches.assign(m.cells.size(), {{-1, -1, -1, -1}});
  for(auto f = c3t3.facets_in_complex_begin(); f != c3t3.facets_in_complex_end(); ++f)
  {
    Cell_handle ch = f->first;
    int i = f->second;
    if(cid[ch] < 0)
    {
      Cell_handle o = ch->neighbor(i);
      i = o->index(ch);
      ch = o;
    }
    if(cid[ch] >= 0 && m.neighbors[cid[ch]][i] < 0)
      m.facet_patches[cid[ch]][i] = patch_id[c3t3.surface_patch_index(*f)];
  }
  for(auto e = c3t3.edges_in_complex_begin(); e != c3t3.edges_in_complex_end(); ++e)
  {
    int a = vid[e->first->vertex(e->second)], b = vid[e->first->vertex(e->third)];
    if(a >= 0 && b >= 0) m.feature_edges.push_back({{std::min(a, b), std::max(a, b)}});
  }
  for(auto v = c3t3.vertices_in_complex_begin(); v != c3t3.vertices_in_complex_end(); ++v)
  {
    int i = vid[Vertex_handle(v)];
    if(i >= 0) m.feature_corners.push_back(i);
  }
  complete_boundary_annotations(m);
  return m;
}

} // namespace internal

/// \ingroup PkgHexahedralMeshingRef
/// converts the cells in the complex of `c3t3` (as returned by `CGAL::make_mesh_3()`)
/// into the compact mesh: cells in triangulation order, vertices numbered by first use,
/// boundary facets with their surface patch, feature edges (edges in complex) and
/// corners (vertices in complex) that lie on the boundary.  The adjacency is built; call
/// `check_tetrahedral_mesh()` to validate it.
/// \tparam C3T3 a model of `MeshComplexWithFeatures_3InTriangulation_3`
template <typename C3T3>
Tetrahedral_mesh tetrahedral_mesh_from_c3t3(const C3T3& c3t3)
{
  return internal::c3t3_to_mesh(c3t3, nullptr);
}

/// \ingroup PkgHexahedralMeshingRef
/// meshes the volume bounded by `surface` with tetrahedra: `CGAL::make_mesh_3()` on a
/// `Polyhedral_mesh_domain_with_features_3` (sharp edges detected at `feature_angle` and
/// protected), sizes `tet_size` x bounding-box diagonal, then `perturb_mesh_3()` and
/// `exude_mesh_3()` with `sliver_bound`.  The surface is first checked with
/// `check_surface()`; a failing surface is refused with `Error` (its code, e.g.
/// `SELF_INTERSECTING`), unless `repair_surface` is set, in which case it is repaired with
/// `repair_surface()`.  The result is checked: every cell positively oriented, the
/// boundary a closed 2-manifold with the Euler characteristic of the surface; otherwise
/// `Error(MESHING_FAILED)` (with `repair_surface`, one more attempt is made on an
/// `Alpha_wrap_3` envelope first).
CGAL_HM_INLINE Tetrahedral_mesh tetrahedralize(const Triangle_soup& surface,
                                               const Tetrahedralization_options& options = Tetrahedralization_options(),
                                               Tetrahedralization_info* info = nullptr);

/// \ingroup PkgHexahedralMeshingRef
/// the same, with named parameters.
/// \cgalNamedParamsBegin
///   \cgalParamNBegin{tet_size} \cgalParamDescription{target edge length relative to the bounding-box diagonal}
///     \cgalParamType{double} \cgalParamDefault{0.03} \cgalParamNEnd
///   \cgalParamNBegin{feature_angle} \cgalParamDescription{sharp-edge threshold in degrees}
///     \cgalParamType{double} \cgalParamDefault{30} \cgalParamNEnd
///   \cgalParamNBegin{detect_features} \cgalParamType{bool} \cgalParamDefault{true} \cgalParamNEnd
///   \cgalParamNBegin{repair_surface} \cgalParamType{bool} \cgalParamDefault{false} \cgalParamNEnd
///   \cgalParamNBegin{sliver_bound} \cgalParamType{double} \cgalParamDefault{10} \cgalParamNEnd
///   \cgalParamNBegin{random_seed} \cgalParamType{unsigned int} \cgalParamDefault{0} \cgalParamNEnd
/// \cgalNamedParamsEnd
template <typename NamedParameters>
Tetrahedral_mesh tetrahedralize(const Triangle_soup& surface, const NamedParameters& np)
{
  using parameters::choose_parameter;
  using parameters::get_parameter;
  Tetrahedralization_options o;
  o.tet_size = choose_parameter(get_parameter(np, internal_np::tet_size), o.tet_size);
  o.feature_angle = choose_parameter(get_parameter(np, internal_np::feature_angle), o.feature_angle);
  o.detect_features = choose_parameter(get_parameter(np, internal_np::detect_features), o.detect_features);
  o.repair_surface = choose_parameter(get_parameter(np, internal_np::repair_surface), o.repair_surface);
  o.sliver_bound = choose_parameter(get_parameter(np, internal_np::sliver_bound), o.sliver_bound);
  o.random_seed = choose_parameter(get_parameter(np, CGAL::internal_np::random_seed), o.random_seed);
  return tetrahedralize(surface, o);
}

} // namespace Hexahedral_meshing
} // namespace CGAL

#if !defined(CGAL_HEXAHEDRAL_MESHING_SEPARATE_COMPILATION) || \
    defined(CGAL_HEXAHEDRAL_MESHING_COMPILE_TETRAHEDRALIZE)
#include <CGAL/Hexahedral_meshing/internal/tetrahedralize_impl.h>
#endif

#endif // CGAL_HEXAHEDRAL_MESHING_TETRAHEDRALIZE_H

// Copyright (c) 2026 The Hexahedral_meshing developers.
// This file is part of the Hexahedral_meshing package for CGAL.
// SPDX-License-Identifier: GPL-3.0-or-later OR LicenseRef-Commercial
//
// Implementation of <CGAL/Hexahedral_meshing/tetrahedralize.h> (instantiates Mesh_3).

#ifndef CGAL_HEXAHEDRAL_MESHING_INTERNAL_TETRAHEDRALIZE_IMPL_H
#define CGAL_HEXAHEDRAL_MESHING_INTERNAL_TETRAHEDRALIZE_IMPL_H

#include <CGAL/Hexahedral_meshing/tetrahedralize.h>
#include <CGAL/Hexahedral_meshing/Report.h>
#include <CGAL/Hexahedral_meshing/internal/thickness_sizing.h>
#include <CGAL/Hexahedral_meshing/internal/surface_refinement.h>
#include <CGAL/Hexahedral_meshing/memory_estimate.h>

#include <CGAL/Mesh_triangulation_3.h>
#include <CGAL/Mesh_complex_3_in_triangulation_3.h>
#include <CGAL/Mesh_criteria_3.h>
#include <CGAL/Polyhedral_mesh_domain_with_features_3.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/make_mesh_3.h>
#include <CGAL/Random.h>
#include <CGAL/Real_timer.h>

#include <chrono>
#include <cmath>
#include <limits>
#include <memory>

namespace CGAL {
namespace Hexahedral_meshing {
namespace internal {

typedef CGAL::Surface_mesh<Point_3> Mesh_3_surface;
typedef CGAL::Polyhedral_mesh_domain_with_features_3<Kernel, Mesh_3_surface> Mesh_3_domain;
typedef CGAL::Mesh_triangulation_3<Mesh_3_domain, CGAL::Default, CGAL::Sequential_tag>::type Mesh_3_tr;
// The Corner and Curve index arguments are needed for the features to be kept in the complex.
typedef CGAL::Mesh_complex_3_in_triangulation_3<Mesh_3_tr, Mesh_3_domain::Corner_index,
                                                Mesh_3_domain::Curve_index> Mesh_3_c3t3;
typedef CGAL::Mesh_criteria_3<Mesh_3_tr> Mesh_3_criteria;

// Fills the regions of outside cells that are enclosed by the complex (not connected to
// the infinite vertex) and whose volume is below `fraction` of the complex's volume.
// Returns the number of regions filled.
inline std::size_t fill_small_cavities(Mesh_3_c3t3& c3t3, double fraction = 1e-4)
{
  typedef Mesh_3_tr::Cell_handle Cell_handle;
  const Mesh_3_tr& tr = c3t3.triangulation();
  auto volume = [&tr](Cell_handle c) {
    Point_3 p[4];
    for(int k = 0; k < 4; ++k)
    {
      const auto& w = tr.point(c, k);
      p[k] = Point_3(CGAL::to_double(w.x()), CGAL::to_double(w.y()), CGAL::to_double(w.z()));
    }
    return std::abs(CGAL::volume(p[0], p[1], p[2], p[3]));
  };
  double total = 0;
  Mesh_3_c3t3::Subdomain_index sub = 0;
  for(auto c = c3t3.cells_in_complex_begin(); c != c3t3.cells_in_complex_end(); ++c)
  {
    total += volume(c);
    sub = c3t3.subdomain_index(c);
  }
  CGAL::Unique_hash_map<Cell_handle, int> seen(0, tr.number_of_cells());
  std::size_t filled = 0;
  for(auto c = tr.all_cells_begin(); c != tr.all_cells_end(); ++c)
  {
    Cell_handle s = c;
    if(seen[s] || c3t3.is_in_complex(s)) continue;
    std::vector<Cell_handle> region(1, s), stack(1, s);
    seen[s] = 1;
    bool open = false;
    double vol = 0;
    while(!stack.empty())
    {
      Cell_handle u = stack.back(); stack.pop_back();
      if(tr.is_infinite(u)) open = true; else vol += volume(u);
      for(int i = 0; i < 4; ++i)
      {
        Cell_handle w = u->neighbor(i);
        if(!seen[w] && !c3t3.is_in_complex(w)) { seen[w] = 1; stack.push_back(w); region.push_back(w); }
      }
    }
    if(!open && vol < fraction * total)
    {
      for(Cell_handle u : region) c3t3.add_to_complex(u, sub);
      ++filled;
    }
  }
  return filled;
}

// Mesh_3 may leave a boundary that is not a 2-manifold where feature protection balls
// crowd or the domain is thin: an edge with four boundary facets, a vertex where two
// sheets touch.  Each such star is made manifold by filling it (adding the outside cells
// around it to the complex) or carving it (removing the inside cells), whichever moves less
// volume; filling is impossible next to the infinite vertex.  A few rounds usually suffice;
// the boundary's Euler characteristic is checked afterwards.
inline Tetrahedral_mesh repair_c3t3_manifoldness(Mesh_3_c3t3& c3t3, Tetrahedralization_info& info)
{
  typedef Mesh_3_tr::Vertex_handle Vertex_handle;
  typedef Mesh_3_tr::Cell_handle Cell_handle;
  const Mesh_3_tr& tr = c3t3.triangulation();
  std::vector<Vertex_handle> handles;
  std::size_t fixes = 0;
  bool cavities_filled = false;
  for(int round = 0;; ++round)
  {
    Tetrahedral_mesh m = c3t3_to_mesh(c3t3, &handles);
    info.check = check_tetrahedral_mesh(m);
    const bool fixable = info.check.inverted_cells == 0 && info.check.degenerate_cells == 0 &&
                         info.check.folded_facets == 0 &&
                         (!info.check.non_manifold_edge_list.empty() || !info.check.non_manifold_vertex_list.empty());
    if(info.check.valid && !cavities_filled)
    {
      // Carving or filling can enclose tiny bubbles of outside cells; fill those that are
      // negligible (the input's own cavities are not: they are far larger).
      cavities_filled = true;
      std::size_t n = fill_small_cavities(c3t3);
      if(n)
      {
        info.log.push_back("Mesh_3 output: " + std::to_string(n) + " tiny enclosed cavities filled");
        continue;
      }
    }
    if(info.check.valid || !fixable || round == 20)
    {
      if(fixes)
        info.log.push_back("Mesh_3 output made manifold: " + std::to_string(fixes) +
                           " non-manifold boundary stars filled or carved");
      return m;
    }
    auto volume = [&tr](Cell_handle c) {
      Point_3 p[4];
      for(int k = 0; k < 4; ++k)
      {
        const auto& w = tr.point(c, k);
        p[k] = Point_3(CGAL::to_double(w.x()), CGAL::to_double(w.y()), CGAL::to_double(w.z()));
      }
      return std::abs(CGAL::volume(p[0], p[1], p[2], p[3]));
    };
    auto fix_star = [&](const std::vector<Cell_handle>& star) {
      std::vector<Cell_handle> in, out;
      bool infinite = false;
      for(Cell_handle c : star)
      {
        if(tr.is_infinite(c)) { infinite = true; continue; }
        (c3t3.is_in_complex(c) ? in : out).push_back(c);
      }
      if(in.empty()) return false;
      double vin = 0, vout = 0;
      for(Cell_handle c : in) vin += volume(c);
      for(Cell_handle c : out) vout += volume(c);
      if(!infinite && !out.empty() && vout <= vin)
      {
        const auto sub = c3t3.subdomain_index(in.front());
        for(Cell_handle c : out) c3t3.add_to_complex(c, sub);
      }
      else
        for(Cell_handle c : in) c3t3.remove_from_complex(c);
      ++fixes;
      return true;
    };
    bool changed = false;
    for(const auto& e : info.check.non_manifold_edge_list)
    {
      Cell_handle c;
      int i, j;
      if(!tr.is_edge(handles[e[0]], handles[e[1]], c, i, j)) continue;
      std::vector<Cell_handle> star;
      auto circ = tr.incident_cells(c, i, j), done = circ;
      do { star.push_back(circ); } while(++circ != done);
      changed |= fix_star(star);
    }
    if(!changed) // vertices only once the edges are clean: their stars overlap
      for(int v : info.check.non_manifold_vertex_list)
      {
        std::vector<Cell_handle> star;
        tr.incident_cells(handles[v], std::back_inserter(star));
        changed |= fix_star(star);
      }
    if(!changed) return m;
  }
}

// the options of detect_feature_curves() for a surface of diagonal `diag`
inline Feature_curve_options feature_curve_options_for(const Tetrahedralization_options& o, double diag)
{
  Feature_curve_options fo;
  fo.feature_angle = o.feature_angle;
  fo.scale = o.feature_scale * diag;
  return fo;
}

// One Mesh_3 run on a surface that passed check_surface().  Throws MESHING_FAILED if the
// result is not a valid manifold tet mesh with the surface's Euler characteristic.
inline Tetrahedral_mesh mesh_checked_surface(const Triangle_soup& soup, long euler,
                                             const Tetrahedralization_options& o, Tetrahedralization_info& info)
{
  Mesh_3_surface sm;
  sm.reserve(soup.points.size(), 3 * soup.triangles.size() / 2, soup.triangles.size());
  for(const Point_3& p : soup.points) sm.add_vertex(p);
  for(const auto& t : soup.triangles)
    sm.add_face(Mesh_3_surface::Vertex_index(t[0]), Mesh_3_surface::Vertex_index(t[1]),
                Mesh_3_surface::Vertex_index(t[2]));

  const double diag = soup.bbox_diagonal();
  const double size = o.tet_size * diag;

  CGAL::Random rng(o.random_seed);
  Mesh_3_domain domain(sm, &rng);
  if(o.detect_features)
  {
    // the package's own curves (creases, not the facets of a tessellated smooth surface),
    // given to Mesh_3 as polylines to protect
    info.feature_curves = detect_feature_curves(soup, feature_curve_options_for(o, diag), &info.feature_curve_info);
    std::vector<std::vector<Point_3> > polylines;
    for(const Feature_curve& c : info.feature_curves)
    {
      if(c.status != Feature_curve::KEPT) continue;
      polylines.emplace_back();
      for(int v : c.vertices) polylines.back().push_back(soup.points[v]);
    }
    if(!polylines.empty()) domain.add_features(polylines.begin(), polylines.end());
  }

  namespace p = CGAL::parameters;
  // sizes from the shape: below `tet_size` where the solid is thin or a gap narrow, down to
  // `minimum_tet_size` (relative), so that Mesh_3 keeps the surface's topology
  const double smallest = (std::min)(size, o.minimum_tet_size * diag);
  CGAL::Real_timer sizing_timer;
  sizing_timer.start();
  const Thickness_sizing thickness(soup, size, smallest, {o.thickness_fraction, o.thickness_grading},
                                   {o.flat_thickness_fraction, o.flat_thickness_grading});
  info.seconds_sizing += sizing_timer.time();
  // Mesh_3 copies its criteria: the copies add the time of their queries to one total, and
  // share the last query (a facet's size and distance criteria ask at the same point).
  // Sequential Mesh_3 only: the copies are not called concurrently
  struct Sizing_state
  {
    double seconds = 0;
    Point_3 last_point = Point_3(std::numeric_limits<double>::quiet_NaN(), 0, 0);
    double last_size = 0;
  };
  const std::shared_ptr<Sizing_state> state = std::make_shared<Sizing_state>();
  const auto sizing = [thickness, state](const Point_3& q, int, const Mesh_3_domain::Index&) {
    if(q == state->last_point) return state->last_size;
    const auto start = std::chrono::steady_clock::now();
    state->last_size = thickness(q);
    state->last_point = q;
    state->seconds += std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    return state->last_size;
  };
  info.smallest_tet_size = thickness.smallest_size() / diag;
  info.estimated_tets = estimate_number_of_tets(soup, o.tet_size) + thickness.additional_tets();
  if(o.maximum_tets > 0 && info.estimated_tets > o.maximum_tets)
    throw Error(INPUT_TOO_LARGE, soup.name + ": about " + std::to_string(long(info.estimated_tets)) +
                                   " tets (tet size " + std::to_string(o.tet_size) + ", down to " +
                                   std::to_string(info.smallest_tet_size) + " at its thin parts) are more than the "
                                   "memory limit allows (" + std::to_string(long(o.maximum_tets)) +
                                   "); use a larger --tet-size, or --max-memory MIB to change the limit");
  const auto distance = [sizing](const Point_3& q, int d, const Mesh_3_domain::Index& i) { return 0.1 * sizing(q, d, i); };
  Mesh_3_criteria criteria(p::edge_size = sizing, p::facet_angle = 25, p::facet_size = sizing,
                           p::facet_distance = distance, p::cell_radius_edge_ratio = 3, p::cell_size = sizing);
  // Mesh_3 draws from the default generator too; seed it for determinism.
  CGAL::get_default_random() = CGAL::Random(o.random_seed);
  CGAL::Real_timer timer;
  timer.start();
  Mesh_3_c3t3 c3t3 = CGAL::make_mesh_3<Mesh_3_c3t3>(domain, criteria, p::no_perturb(), p::no_exude());
  info.seconds_mesh_3 += timer.time();
  info.seconds_sizing += state->seconds;
  if(c3t3.number_of_cells_in_complex() == 0)
    throw Error(MESHING_FAILED, soup.name + ": Mesh_3 produced no tetrahedra (tet size too large?)");
  info.feature_polylines = std::size_t(c3t3.number_of_edges_in_complex());
  timer.reset();
  Tetrahedral_mesh m;
  if(o.sliver_bound > 0)
  {
    // Repair before the optimisers, so that they improve the cells the repair added, and
    // again after them (they relabel the cells they change).
    m = repair_c3t3_manifoldness(c3t3, info);
    // no time limit: a time limit would make the result depend on the machine's speed
    CGAL::perturb_mesh_3(c3t3, domain, p::sliver_bound = o.sliver_bound, p::time_limit = 0);
    CGAL::exude_mesh_3(c3t3, p::sliver_bound = o.sliver_bound, p::time_limit = 0);
  }
  m = repair_c3t3_manifoldness(c3t3, info);
  // the surface is one patch for Mesh_3 (its curves come as polylines): the patches are
  // the regions between the protected feature edges
  segment_boundary_patches(m);
  info.seconds_optimisation += timer.time();
  if(!info.check.valid)
    throw Error(MESHING_FAILED, soup.name + ": the tet mesh from Mesh_3 is not valid: " + info.check.summary());
  if(info.check.euler_characteristic != euler)
    throw Error(MESHING_FAILED, soup.name + ": the boundary of the tet mesh has Euler characteristic " +
                std::to_string(info.check.euler_characteristic) + " but the surface has " + std::to_string(euler) +
                " (thin parts lost or merged; try a smaller --tet-size, or --repair to mesh an envelope)");
  return m;
}

// the repair's sizes follow the tet size: an envelope finer than the tets costs time and
// keeps nothing the tets can show, a coarser one loses what they could.  At the default tet
// size (0.03 of the diagonal) alpha is 1/150 and the offset 1/2000 of the diagonal
inline Surface_repair_options repair_options_for(const Tetrahedralization_options& o, bool force_wrap)
{
  Surface_repair_options ro;
  ro.force_wrap = force_wrap;
  ro.wrap_alpha = o.tet_size * (2. / 9.);
  ro.wrap_offset = o.tet_size * (1. / 60.);
  ro.envelope_edge_length = o.tet_size / 3.;
  return ro;
}

// the surface refined where it is smooth and coarse (`refine_smooth_surface()`); `soup`
// itself if nothing needs it, or if the refined surface fails the checks
inline Triangle_soup refined_surface(const Triangle_soup& soup, const Tetrahedralization_options& o,
                                     Tetrahedralization_info& info)
{
  info.refinement_steps = 0;
  info.refinement_turn_before_deg = info.refinement_turn_after_deg = 0;
  if(!(o.refinement_angle > 0) || o.refinement_steps <= 0) return soup;
  const double diag = soup.bbox_diagonal();
  std::vector<Feature_curve> curves;
  if(o.detect_features) curves = detect_feature_curves(soup, feature_curve_options_for(o, diag));
  Surface_refinement r;
  Triangle_soup refined =
    refine_smooth_surface(soup, curves, o.refinement_angle, 60., o.refinement_steps, o.refinement_triangles, r);
  info.refinement_turn_before_deg = r.largest_turn_before_deg;
  info.refinement_turn_after_deg = r.largest_turn_before_deg;
  if(r.steps == 0) return soup;
  const Surface_check check = check_surface(refined);
  if(!check.ok() || check.euler_characteristic != info.surface.euler_characteristic)
  {
    // the surface checks' advice (the repair option) is not for this surface: the input passed
    const std::string problem = check.ok() ? std::string("another Euler characteristic")
                                           : check.problem.substr(0, check.problem.find("; use"));
    info.log.push_back("refinement: the refined surface fails the checks (" + problem +
                       "): the surface is meshed as given");
    return soup;
  }
  info.refinement_steps = r.steps;
  info.refinement_turn_after_deg = r.largest_turn_after_deg;
  info.log.push_back("refinement: " + std::to_string(r.steps) + " steps, " + std::to_string(soup.triangles.size()) +
                     " -> " + std::to_string(refined.triangles.size()) +
                     " triangles; largest turn between neighbours off the feature curves " +
                     fixed(r.largest_turn_before_deg, 1) + " -> " + fixed(r.largest_turn_after_deg, 1) +
                     " deg; distance to the input: " + surface_distance(refined, soup, diag));
  refined.warnings.clear();
  return refined;
}

} // namespace internal

CGAL_HM_INLINE Tetrahedral_mesh tetrahedralize(const Triangle_soup& surface, const Tetrahedralization_options& o,
                                               Tetrahedralization_info* info_ptr)
{
  Tetrahedralization_info local;
  Tetrahedralization_info& info = info_ptr ? *info_ptr : local;
  if(!(o.tet_size > 0) || !(o.tet_size <= 1))
    throw Error(INVALID_ARGUMENT, "tet size must be in (0, 1] (relative to the bounding-box diagonal)");
  if(!(o.feature_angle > 0) || !(o.feature_angle < 180))
    throw Error(INVALID_ARGUMENT, "feature angle must be in (0, 180) degrees");
  if(!(o.feature_scale > 0) || !(o.feature_scale <= 1))
    throw Error(INVALID_ARGUMENT, "feature scale must be in (0, 1] (relative to the bounding-box diagonal)");
  if(!(o.sliver_bound >= 0) || !(o.sliver_bound < 90))
    throw Error(INVALID_ARGUMENT, "sliver bound must be in [0, 90) degrees");
  for(double f : {o.thickness_fraction, o.flat_thickness_fraction})
    if(!(f > 0) || !(f <= 1)) throw Error(INVALID_ARGUMENT, "thickness fractions must be in (0, 1]");
  for(double g : {o.thickness_grading, o.flat_thickness_grading})
    if(!(g > 0) || !std::isfinite(g)) throw Error(INVALID_ARGUMENT, "thickness gradings must be finite numbers > 0");

  Triangle_soup soup = surface;
  soup.warnings.clear();
  info.surface = check_surface(soup);
  info.log.insert(info.log.end(), soup.warnings.begin(), soup.warnings.end());
  if(!info.surface.ok())
  {
    if(!o.repair_surface)
      throw Error(info.surface.code, surface.name + ": " + info.surface.problem);
    soup = repair_surface(surface, internal::repair_options_for(o, false), &info.log);
    soup.warnings.clear();
    info.surface = check_surface(soup);
  }
  CGAL::Real_timer refinement_timer;
  refinement_timer.start();
  soup = internal::refined_surface(soup, o, info);
  info.seconds_refinement = refinement_timer.time();
  try
  {
    info.meshed_surface = soup;
    return internal::mesh_checked_surface(soup, info.surface.euler_characteristic, o, info);
  }
  catch(const Error& e)
  {
    if(!o.repair_surface || e.code() != MESHING_FAILED) throw;
    // thin parts: mesh an envelope instead
    info.log.push_back(std::string("repair: ") + e.what());
    const long euler = info.surface.euler_characteristic;
    soup = repair_surface(surface, internal::repair_options_for(o, true), &info.log);
    soup.warnings.clear();
    info.surface = check_surface(soup);
    if(info.surface.euler_characteristic != euler)
      info.log.push_back("repair: the envelope has Euler characteristic " + std::to_string(info.surface.euler_characteristic) +
                         ", the surface " + std::to_string(euler) +
                         ": the gaps and tunnels narrower than the envelope's alpha are closed");
    info.meshed_surface = soup;
    return internal::mesh_checked_surface(soup, info.surface.euler_characteristic, o, info);
  }
}

} // namespace Hexahedral_meshing
} // namespace CGAL

#endif // CGAL_HEXAHEDRAL_MESHING_INTERNAL_TETRAHEDRALIZE_IMPL_H

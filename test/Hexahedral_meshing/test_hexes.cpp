// Tests of hex extraction and post-processing: the cube gives exactly n^3 perfect
// hexes with its boundary on the box, the box with a hole, the cylinder, the torus and the
// sphere valid meshes, the hex count matches the parameter volume, and extraction does not
// depend on the cell order.
#include <CGAL/hexahedral_meshing.h>
#include <CGAL/Hexahedral_meshing/pipeline.h>
#include "hexmesh_input.h"
#include <CGAL/Surface_mesh.h>
#include <CGAL/Hexahedral_meshing/hex_extraction.h>
#include <CGAL/Hexahedral_meshing/hex_quality.h>
#include <CGAL/Hexahedral_meshing/post_processing.h>
#include <CGAL/Hexahedral_meshing/local_refinement.h>

#include "test_support.h"

#include <algorithm>
#include <cstdio>
#include <fstream>
#include <iostream>
#include <limits>
#include <random>

namespace HM = CGAL::Hexahedral_meshing;

// the pipeline on a file or shape:NAME, read as hexmesh reads it
static HM::Pipeline_result run_file(const std::string& input, const HM::Pipeline_options& o)
{
  return HM::run_pipeline(HM::read_hexmesh_input(input, o.tetrahedralization.feature_angle), o);
}

static HM::Pipeline_result mapped(const std::string& input, double tet_size, double hex_size)
{
  HM::Pipeline_options o;
  o.tetrahedralization.tet_size = tet_size;
  o.hex_size = hex_size;
  o.stop_after = HM::STAGE_MAP;
  HM::Pipeline_result r = run_file(input, o);
  HM_CHECK_EQ(int(r.code), int(HM::SUCCESS));
  return r;
}

// the hex centroids, sorted: a description of a hex mesh that does not depend on numbering
static std::vector<std::array<double, 3> > centroids(const HM::Hex_mesh& h)
{
  std::vector<std::array<double, 3> > c;
  for(const auto& hex : h.hexes)
  {
    std::array<double, 3> s = {{0, 0, 0}};
    for(int v : hex)
    {
      s[0] += h.points[v].x() / 8;
      s[1] += h.points[v].y() / 8;
      s[2] += h.points[v].z() / 8;
    }
    c.push_back(s);
  }
  std::sort(c.begin(), c.end());
  return c;
}

static void test_cube()
{
  // unit cube, axis-aligned field: h = diag * 0.1 gives k = round(1/h) hexes per side
  const double rel = 0.1, h = rel * std::sqrt(3.);
  const int k = int(std::round(1. / h));
  HM::Pipeline_result r = mapped("shape:cube", 0.1, rel);
  HM::Extraction_info ei;
  HM::Hex_mesh hex = HM::extract_hexahedra(r.tets, r.map, &ei);
  HM_CHECK_EQ(long(hex.hexes.size()), long(k * k * k));
  HM_CHECK_EQ(ei.failed_walks, 0L);
  HM_CHECK_EQ(ei.collapsed_hexes, 0L);
  HM_CHECK_EQ(ei.spatial_merges, 0L);
  HM_CHECK_EQ(long(hex.points.size()), long((k + 1) * (k + 1) * (k + 1)));
  HM::post_process(hex, r.tets, r.surface);
  const HM::Hex_mesh_check chk = HM::check_hex_mesh(hex);
  HM_CHECK(chk.valid);
  const HM::Hex_quality q = HM::evaluate_hex_quality(hex, &r.surface);
  HM_CHECK(std::abs(q.sj_min - 1) < 1e-12);
  HM_CHECK(q.hausdorff_rel < 1e-12); // the boundary is the box
  // every vertex is a grid point of the box: coordinates multiples of 1/k
  double off = 0;
  for(const HM::Point_3& p : hex.points)
    for(double x : {p.x(), p.y(), p.z()}) off = std::max(off, std::abs(x * k - std::round(x * k)));
  HM_CHECK(off < 1e-9);
}

static void test_box_with_hole_and_order()
{
  HM::Pipeline_result r = mapped("shape:box-with-hole", 0.05, 0.05);
  HM::Extraction_info ei;
  HM::Hex_mesh hex = HM::extract_hexahedra(r.tets, r.map, &ei);
  // the hexes tile the parameter domain: their number is its volume (to 10%)
  HM_CHECK(std::abs(double(hex.hexes.size()) - r.map_info.parameter_volume) <= 0.1 * r.map_info.parameter_volume);
  HM_CHECK_EQ(ei.failed_walks, 0L);
  HM::Post_processing_info pi;
  HM::Hex_mesh processed = hex;
  HM::post_process(processed, r.tets, r.surface, HM::Post_processing_options(), &pi);
  const HM::Hex_mesh_check chk = HM::check_hex_mesh(processed);
  hm_test::report(chk.valid, "box with a hole: valid hex mesh", __FILE__, __LINE__, chk.summary());
  HM_CHECK_EQ(chk.euler_characteristic, 0L); // genus 1 boundary
  const HM::Hex_quality q = HM::evaluate_hex_quality(processed, &r.surface);
  HM_CHECK(q.hausdorff_rel <= 2e-3);
  HM_CHECK(q.sj_min >= pi.sj_min_before - 1e-12); // smoothing never lowers the minimum
  // the same stages with named parameters: the same hexes and figures
  {
    HM::Extraction_info ei2;
    HM::Hex_mesh h2 = HM::extract_hexahedra(r.tets, r.map, HM::parameters::stage_info(&ei2));
    HM_CHECK(h2.hexes == hex.hexes && h2.points == hex.points && ei2.grid_points == ei.grid_points);
    HM::Post_processing_info pi2;
    HM::post_process(h2, r.tets, r.surface,
                     HM::parameters::post_processing_options(HM::Post_processing_options()).stage_info(&pi2));
    HM_CHECK(h2.points == processed.points && pi2.smoothing_moves == pi.smoothing_moves);
  }
  std::cout << "box-with-hole: " << processed.hexes.size() << " hexes, SJ min " << q.sj_min << " mean " << q.sj_mean
            << ", Hausdorff " << q.hausdorff_rel << std::endl;

  // shuffle the cells (and their per-cell map data consistently): the same hexes
  const std::size_t n = r.tets.cells.size();
  std::vector<int> perm(n);
  for(std::size_t i = 0; i < n; ++i) perm[i] = int(i);
  std::mt19937 rng(3);
  std::shuffle(perm.begin(), perm.end(), rng);
  std::vector<int> inv(n);
  for(std::size_t i = 0; i < n; ++i) inv[perm[i]] = int(i);
  HM::Tetrahedral_mesh t2 = r.tets;
  HM::Integer_grid_map m2 = r.map;
  for(std::size_t i = 0; i < n; ++i)
  {
    const int o = perm[i];
    t2.cells[i] = r.tets.cells[o];
    t2.neighbors[i] = r.tets.neighbors[o];
    for(int& nb : t2.neighbors[i])
      if(nb >= 0) nb = inv[nb];
    m2.parameters[i] = r.map.parameters[o];
    m2.transitions[i] = r.map.transitions[o];
    m2.translations[i] = r.map.translations[o];
  }
  HM::Hex_mesh hex2 = HM::extract_hexahedra(t2, m2);
  HM_CHECK_EQ(hex2.hexes.size(), hex.hexes.size());
  const auto c1 = centroids(hex), c2 = centroids(hex2);
  double d = c1.size() == c2.size() ? 0 : 1;
  for(std::size_t i = 0; i < std::min(c1.size(), c2.size()); ++i)
    for(int k = 0; k < 3; ++k) d = std::max(d, std::abs(c1[i][k] - c2[i][k]));
  HM_CHECK(d < 1e-12);
}

// the cylinder: four valence-3 singular lines; the whole pipeline gives a valid hex mesh
// (at hex size 0.05 the rims are not met within 2e-3; main() checks hex size 0.035)
static void test_cylinder()
{
  HM::Pipeline_options o;
  o.hex_size = 0.05;
  const HM::Pipeline_result r = run_file("shape:cylinder", o);
  HM_CHECK_EQ(int(r.code), int(HM::SUCCESS));
  HM_CHECK(r.report.valid);
  const HM::Hex_mesh_check chk = HM::check_hex_mesh(r.hexes);
  hm_test::report(chk.valid, "cylinder: valid hex mesh", __FILE__, __LINE__, chk.summary());
  HM_CHECK_EQ(chk.euler_characteristic, 2L);
  HM_CHECK(r.report.quality && r.report.quality->sj_min > 0);
  std::cout << "cylinder: " << r.hexes.hexes.size() << " hexes, SJ min " << r.report.quality->sj_min << " mean "
            << r.report.quality->sj_mean << ", Hausdorff " << r.report.quality->hausdorff_rel << std::endl;

  // the pattern search after the Laplacian sweeps raises the minimum and the mean, the mesh
  // stays valid and on the surface, and the result is deterministic
  const HM::Hex_mesh raw = HM::extract_hexahedra(r.tets, r.map);
  HM::Hex_mesh plain = raw, optimised = raw, again = raw;
  HM::Post_processing_options no_search;
  no_search.optimization_sweeps = 0;
  HM::Post_processing_info pi0, pi1;
  HM::post_process(plain, r.tets, r.surface, no_search, &pi0);
  HM::post_process(optimised, r.tets, r.surface, HM::Post_processing_options(), &pi1);
  HM::post_process(again, r.tets, r.surface);
  const HM::Hex_quality q0 = HM::evaluate_hex_quality(plain, &r.surface);
  const HM::Hex_quality q1 = HM::evaluate_hex_quality(optimised, &r.surface);
  std::cout << "cylinder smoothing: SJ min / mean " << q0.sj_min << " / " << q0.sj_mean << " without the pattern search, "
            << q1.sj_min << " / " << q1.sj_mean << " with it; Hausdorff " << q0.hausdorff_rel << " / "
            << q1.hausdorff_rel << std::endl;
  HM_CHECK(HM::check_hex_mesh(optimised).valid);
  HM_CHECK(q1.sj_min > q0.sj_min + 0.02); // measured 0.794 -> 0.863
  HM_CHECK(q1.sj_min >= pi1.sj_min_before - 1e-12);
  HM_CHECK(q1.sj_mean > q0.sj_mean);       // measured 0.9656 -> 0.9697
  HM_CHECK(q1.hausdorff_rel <= q0.hausdorff_rel * 1.05); // boundary vertices stay on the surface (3.16e-3 -> 2.97e-3)
  HM_CHECK(again.points == optimised.points);
}

// curved models whose singularity graphs are not a product of lines: the torus (genus 1,
// a valence-3 loop in its field without diffusion) and the sphere.  Both gave thousands of
// flipped map cells before the field's diffusion steps; now a valid mesh whose hex count
// is the parameter volume
static HM::Pipeline_result check_curved(const std::string& input, double tet_size, long euler,
                                        double hex_size = HM::Pipeline_options().hex_size, double max_hausdorff = 0)
{
  HM::Pipeline_options o;
  o.tetrahedralization.tet_size = tet_size;
  o.hex_size = hex_size;
  const HM::Pipeline_result r = run_file(input, o);
  hm_test::report(r.code == HM::SUCCESS, "valid hex mesh", __FILE__, __LINE__,
                  input + ": " + (r.report.errors.empty() ? std::string() : r.report.errors.front()));
  if(r.code != HM::SUCCESS) return r;
  HM_CHECK(r.report.valid);
  const HM::Hex_mesh_check chk = HM::check_hex_mesh(r.hexes);
  hm_test::report(chk.valid, "valid hex mesh", __FILE__, __LINE__, input + ": " + chk.summary());
  HM_CHECK_EQ(chk.euler_characteristic, euler);
  HM_CHECK(r.report.quality && r.report.quality->sj_min > 0);
  HM_CHECK(std::abs(double(r.hexes.hexes.size()) - r.map_info.parameter_volume) <= 0.1 * r.map_info.parameter_volume);
  // the package's distance goal (2e-3 of the diagonal), where the hexes are fine enough
  // for the curvature
  if(max_hausdorff > 0) HM_CHECK(r.report.quality->hausdorff_rel <= max_hausdorff);
  std::cout << input << ": " << r.tets.number_of_cells() << " tets, " << r.hexes.hexes.size() << " hexes, SJ min "
            << r.report.quality->sj_min << " mean " << r.report.quality->sj_mean << ", Hausdorff "
            << r.report.quality->hausdorff_rel << std::endl;
  return r;
}

// A plate thinner than the default hex size (0.06 across, hex size 0.071): with the map's
// hex sizes from the shape it gets at least two hexes across (a layer of vertices inside)
// and a valid mesh whose boundary is the plate.
static void test_thin_plate()
{
  const std::string path = "thin_plate.off";
  {
    std::ofstream f(path);
    f << "OFF\n8 12 0\n0 0 0\n1 0 0\n1 1 0\n0 1 0\n0 0 0.06\n1 0 0.06\n1 1 0.06\n0 1 0.06\n"
      << "3 0 2 1\n3 0 3 2\n3 4 5 6\n3 4 6 7\n3 0 1 5\n3 0 5 4\n3 1 2 6\n3 1 6 5\n3 2 3 7\n3 2 7 6\n3 3 0 4\n3 3 4 7\n";
  }
  HM::Pipeline_options o;
  o.map.hex_sizes_from_shape = true;
  const HM::Pipeline_result r = run_file(path, o);
  std::remove(path.c_str());
  HM_CHECK_EQ(int(r.code), int(HM::SUCCESS));
  HM_CHECK(r.report.valid);
  HM_CHECK(HM::check_hex_mesh(r.hexes).valid);
  long inside = 0;
  for(const HM::Point_3& p : r.hexes.points)
  {
    HM_CHECK(p.z() > -1e-9 && p.z() < 0.06 + 1e-9);
    inside += p.z() > 0.01 && p.z() < 0.05;
  }
  std::cout << "thin plate: " << r.hexes.hexes.size() << " hexes, " << inside << " vertices inside the plate" << std::endl;
  HM_CHECK(inside > 0);
  const HM::Hex_quality q = HM::evaluate_hex_quality(r.hexes, &r.surface);
  HM_CHECK(q.sj_min > 0.9);
  // sizes that do not fit the mesh are refused, not read out of bounds
  HM::Map_options bad;
  bad.cell_hex_sizes.assign(r.tets.number_of_cells() + 1, 0.05);
  HM_CHECK_THROWS(HM::compute_integer_grid_map(r.tets, r.singularities_after, bad), HM::INVALID_ARGUMENT);
  bad.cell_hex_sizes.assign(r.tets.number_of_cells(), 0.05);
  bad.cell_hex_sizes.back() = -1;
  HM_CHECK_THROWS(HM::compute_integer_grid_map(r.tets, r.singularities_after, bad), HM::INVALID_ARGUMENT);
}

// The one call gives what the pipeline gives, from every kind of input; bad input gets a
// report that says why and no hexes.
static void test_one_call()
{
  const HM::Triangle_soup cube = HM::make_analytic_shape("cube");
  HM::Pipeline_options o;
  o.tetrahedralization.tet_size = 0.1;
  o.hex_size = 0.1;
  // the library's own entry, which the one call must match
  const HM::Pipeline_result reference = HM::run_pipeline(cube, o);
  HM_CHECK(reference.report.valid);
  // a Surface_mesh
  CGAL::Surface_mesh<HM::Point_3> sm;
  std::vector<CGAL::Surface_mesh<HM::Point_3>::Vertex_index> v;
  for(const HM::Point_3& p : cube.points) v.push_back(sm.add_vertex(p));
  for(const auto& t : cube.triangles) sm.add_face(v[t[0]], v[t[1]], v[t[2]]);
  std::vector<std::string> stages;
  HM::Hex_mesh hexes;
  const HM::Report rep = HM::hexahedral_mesh(sm, hexes, HM::parameters::hex_size(0.1).tet_size(0.1).progress_callback(
    [&](const std::string& stage, double, const std::string&) { stages.push_back(stage); }));
  HM_CHECK(rep.valid);
  HM_CHECK(rep.errors.empty());
  HM_CHECK_EQ(hexes.hexes.size(), reference.hexes.hexes.size());
  HM_CHECK(hexes.points == reference.hexes.points);
  HM_CHECK(hexes.hexes == reference.hexes.hexes);
  HM_CHECK_EQ(stages.size(), std::size_t(6));
  // what the stages produced, on request; a run stopped after the map gives no hexes
  {
    HM::Pipeline_result stages_out;
    HM::Hex_mesh h2;
    const HM::Report r2 = HM::hexahedral_mesh(sm, h2, HM::parameters::hex_size(0.1).tet_size(0.1).stage_results(&stages_out));
    HM_CHECK(r2.valid && h2.hexes == hexes.hexes);
    HM_CHECK_EQ(stages_out.tets.cells.size(), reference.tets.cells.size());
    HM_CHECK(!stages_out.map.parameters.empty() && stages_out.hexes.hexes.empty());
    HM_CHECK(stages_out.report.valid && stages_out.report.hexes == r2.hexes);
    HM::Pipeline_options upto_map = o;
    upto_map.stop_after = HM::STAGE_MAP;
    HM::Pipeline_result mapped_out;
    HM::Hex_mesh none_yet = reference.hexes;
    const HM::Report r3 = HM::hexahedral_mesh(sm, none_yet, HM::parameters::pipeline_options(upto_map).stage_results(&mapped_out));
    HM_CHECK(!r3.valid && r3.errors.empty() && none_yet.hexes.empty());
    HM_CHECK(mapped_out.completed == int(HM::STAGE_MAP) && !mapped_out.map.parameters.empty());
  }
  // a polygon soup
  HM::Hex_mesh from_soup;
  std::vector<std::vector<std::size_t> > polygons;
  for(const auto& t : cube.triangles) polygons.push_back({std::size_t(t[0]), std::size_t(t[1]), std::size_t(t[2])});
  HM_CHECK(HM::hexahedral_mesh_from_polygon_soup(cube.points, polygons, from_soup,
                                                 HM::parameters::hex_size(0.1).tet_size(0.1)).valid);
  HM_CHECK(from_soup.hexes == reference.hexes.hexes);
  // a quad, an index out of range: refused, no hexes
  polygons.push_back({0, 1, 2, 3});
  HM::Hex_mesh none = reference.hexes;
  HM::Report bad = HM::hexahedral_mesh_from_polygon_soup(cube.points, polygons, none);
  HM_CHECK(!bad.valid);
  HM_CHECK_EQ(bad.errors.size(), std::size_t(1));
  HM_CHECK(bad.errors.front().find("4 vertices") != std::string::npos);
  HM_CHECK(none.hexes.empty() && none.points.empty());
  {
    HM::Pipeline_result refused;
    HM::hexahedral_mesh_from_polygon_soup(cube.points, polygons, none, HM::parameters::stage_results(&refused));
    HM_CHECK(refused.code == HM::INVALID_ARGUMENT && refused.report.errors == bad.errors && refused.completed == -1);
  }
  polygons.back() = {0, 1, 99};
  bad = HM::hexahedral_mesh_from_polygon_soup(cube.points, polygons, none);
  HM_CHECK(!bad.valid && bad.errors.front().find("point 99") != std::string::npos);
  // a tet mesh as raw arrays: the same hexes as from the surface it came from
  HM::Pipeline_options tets_only = o;
  tets_only.stop_after = HM::STAGE_TETS;
  const HM::Pipeline_result t = HM::run_pipeline(cube, tets_only);
  HM::Tetrahedral_mesh raw;
  raw.points = t.tets.points;
  raw.cells = t.tets.cells;
  HM::Hex_mesh from_tets;
  HM_CHECK(HM::hexahedral_mesh(raw, from_tets, HM::parameters::hex_size(0.1)).valid);
  HM_CHECK(!from_tets.hexes.empty());
  // a degenerate tet (four coplanar corners): a clear error, no hexes
  raw.points.push_back(HM::Point_3(0.5, 0.5, 0.5));
  raw.points.push_back(HM::Point_3(0.6, 0.5, 0.5));
  raw.points.push_back(HM::Point_3(0.7, 0.5, 0.5));
  raw.points.push_back(HM::Point_3(0.8, 0.5, 0.5));
  const int n = int(raw.points.size());
  raw.cells.push_back({{n - 4, n - 3, n - 2, n - 1}});
  bad = HM::hexahedral_mesh(raw, from_tets);
  HM_CHECK(!bad.valid && !bad.errors.empty() && from_tets.hexes.empty());
  std::cout << "one call: " << hexes.hexes.size() << " hexes from a Surface_mesh, the soup and the pipeline alike; "
            << "degenerate tet: " << bad.errors.front() << std::endl;
}

// The ridge's crease marked as two-hex, but with frames that do not cross it with two hexes
// (a field computed without the rule, given as the user's): the pipeline refuses to map it,
// naming the crease, instead of mapping a flat crease as a one-hex one
static void test_two_hex_check()
{
  HM::Tetrahedral_mesh marked = HM::tetrahedralize(HM::make_ridge_surface(), HM::parameters::tet_size(0.04));
  HM::refine_boundary_cells(marked);
  HM::Tetrahedral_mesh plain = marked;
  HM::compute_frame_field(marked);
  HM_CHECK(!marked.two_hex_feature_edges.empty());
  HM::Frame_field_options off;
  off.two_hex_flat_chains = false;
  HM::compute_frame_field(plain, off);
  HM::Tetrahedral_mesh given = marked;
  given.frames = plain.frames;
  HM::Pipeline_options o;
  o.use_input_frames = true;
  o.stop_after = HM::STAGE_CORRECTION;
  const HM::Pipeline_result r = HM::run_pipeline(given, o);
  const bool refused = r.code == HM::CORRECTION_FAILED && !r.report.errors.empty() &&
                       r.report.errors.front().find("flat creases") != std::string::npos;
  hm_test::report(refused, "a flat crease left singular is refused", __FILE__, __LINE__,
                  r.report.errors.empty() ? std::string("no error") : r.report.errors.front());
  // with the field that crosses it with two hexes, the same run passes the correction
  HM::Tetrahedral_mesh own = marked;
  const HM::Pipeline_result ok = HM::run_pipeline(own, o);
  HM_CHECK_EQ(int(ok.code), int(HM::SUCCESS));
}

// Two tubes in a T: its continuous map untangles to no fold, but the rounded map re-solved
// by least squares keeps flipped cells near the junction that no repair removes.  Started
// from the untangled continuous map with the integers set (and one integer a step to the
// other side), the map has none: a valid mesh, and the restart is what made it.
static void test_tube_junction()
{
  const HM::Pipeline_result r = run_file(std::string(HM_DATA_DIR) + "/t-junction.off", HM::Pipeline_options());
  hm_test::report(r.code == HM::SUCCESS, "valid hex mesh", __FILE__, __LINE__,
                  r.report.errors.empty() ? std::string() : r.report.errors.front());
  HM_CHECK_EQ(r.map_info.flipped_cells_untangled, 0L);
  HM_CHECK(r.map_info.continuous_restarts > 0);
  if(r.code != HM::SUCCESS) return;
  const HM::Hex_mesh_check chk = HM::check_hex_mesh(r.hexes);
  HM_CHECK(chk.valid);
  HM_CHECK_EQ(chk.euler_characteristic, 2L);
  HM_CHECK(r.report.quality && r.report.quality->sj_min > 0.2);
  std::cout << "t-junction: " << r.hexes.hexes.size() << " hexes, SJ min " << r.report.quality->sj_min << ", "
            << r.map_info.continuous_restarts << " restarts" << std::endl;
}

int main()
{
  test_tube_junction();
  test_two_hex_check();
  test_one_call();
  test_thin_plate();
  check_curved("shape:torus", 0.03, 0);
  // its tube 5 tets across at 0.04: the frame field put a line twice round it (no hex mesh
  // has that) until the sizes from the shape gave the tube eight tets across
  check_curved("shape:torus", 0.04, 0);
  check_curved(std::string(HM_DATA_DIR) + "/sphere.off", 0.04, 2);
  // the default tet size: one flipped map cell until separate_singular_lines()
  check_curved(std::string(HM_DATA_DIR) + "/sphere.off", HM::Tetrahedralization_options().tet_size, 2);
  // 128k tets, 10727 hexes: the extraction's walks used to go round a singular line there
  // and collapse two hexes (a cavity, 8 inverted neighbours); they follow the segment now
  check_curved(std::string(HM_DATA_DIR) + "/sphere.off", 0.015, 2, 0.02);
  // fine enough for the 2e-3 distance goal (measured 1.89e-3 and 1.95e-3; at hex size 0.05
  // the chords of the rims and of the tube are 2.97e-3 and 14e-3 off; the torus at 0.018
  // is at 2.04e-3 with the field's diffusion started at a third of its tube's radius)
  check_curved("shape:cylinder", HM::Tetrahedralization_options().tet_size, 2, 0.035, 2e-3);
  check_curved("shape:torus", 0.015, 0, 0.0175, 2e-3);
  // a flat crease whose angle crosses 135 degrees: crossed by two hexes along its length,
  // its sides one boundary plane of the map (closest frames switch along it, and the map
  // folds there)
  // Its two sides share a boundary plane where two hexes cross it: the map keeps that part
  // on an integer iso-line (every edge of it), so hex vertices lie on the crease up to its
  // ends, corners of the solid (without: the corner at x = 1 missed by 0.0036, or by 0.01
  // with the Hausdorff distance at 2.3e-3 on another tet mesh)
  const HM::Pipeline_result ridge =
    check_curved("shape:ridge", HM::Tetrahedralization_options().tet_size, 2, HM::Pipeline_options().hex_size, 2e-3);
  HM_CHECK(ridge.map_info.crease_line_edges > 0);
  HM_CHECK_EQ(ridge.map_info.crease_line_edges_free, 0L);
  for(const HM::Point_3& corner : {HM::Point_3(0, 0, 1), HM::Point_3(1, 0, 1)})
  {
    double nearest = std::numeric_limits<double>::infinity();
    for(const HM::Point_3& p : ridge.hexes.points) nearest = (std::min)(nearest, CGAL::squared_distance(p, corner));
    hm_test::report(std::sqrt(nearest) < 1e-9, "a hex vertex at each end of the ridge", __FILE__, __LINE__,
                    "nearest " + std::to_string(std::sqrt(nearest)));
  }
  test_cylinder();
  test_cube();
  test_box_with_hole_and_order();
  return hm_test::finish("test_hexes");
}

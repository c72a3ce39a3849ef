// Tests of the integer-grid map: exact affine map on a cube, exact transitions,
// boundary and singularity constraints after sanitisation on every model, the cut of genus-1
// shapes, tree alignment keeping edge classes, determinism.
#include <CGAL/Hexahedral_meshing/integer_grid_map.h>
#include "analytic_shapes.h"
#include <CGAL/Hexahedral_meshing/frame_field.h>
#include <CGAL/Hexahedral_meshing/local_refinement.h>
#include <CGAL/Hexahedral_meshing/pipeline.h>
#include <CGAL/Hexahedral_meshing/singularity_correction.h>
#include <CGAL/Hexahedral_meshing/tetrahedralize.h>
#include <CGAL/Hexahedral_meshing/IO/surface_io.h>
#include <CGAL/Hexahedral_meshing/internal/map_untangling.h>
#include <CGAL/Hexahedral_meshing/internal/map_folds.h>

#include "test_meshes.h"
#include "test_support.h"

#include <Eigen/Geometry>

#include <algorithm>
#include <iostream>
#include <random>
#include <set>

namespace HM = CGAL::Hexahedral_meshing;
typedef HM::Octahedral_group G;
static const std::string data_dir = HM_DATA_DIR;

using hm_test::kuhn_cube;
using hm_test::random_rotation;

// the cube with an axis-aligned field and h = side / n: the map is x -> x / h up to an
// integer translation, every corner exactly (to 1e-9), n^3 units of parameter volume
static void test_cube_affine()
{
  std::mt19937 rng(7);
  for(int trial = 0; trial < 3; ++trial)
  {
    const Eigen::Matrix3d Q = trial == 0 ? Eigen::Matrix3d::Identity() : random_rotation(rng);
    const int n = 4;
    const double side = 2.;
    HM::Tetrahedral_mesh m = kuhn_cube(n, Q);
    if(trial == 2)
    {
      // the same field, each frame re-expressed by a random element of the group: every
      // matching becomes non-trivial, the tree alignment must undo it
      std::uniform_int_distribution<int> pick(0, 23);
      for(Eigen::Matrix3d& F : m.frames) F = F * G::to_matrix3d(G::Element(pick(rng)));
      HM::compute_matchings(m);
    }
    for(auto& p : m.points) p = HM::Point_3(p.x() * side / n, p.y() * side / n, p.z() * side / n);
    const HM::Singularity_graph g = HM::compute_singularity_graph(m);
    HM::Map_info info;
    const HM::Integer_grid_map map = HM::compute_integer_grid_map(m, g, HM::parameters::hex_edge_length(side / n), &info);
    HM_CHECK_EQ(info.cut_facets, 0L);      // identity matchings everywhere: nothing to cut
    HM_CHECK_EQ(info.flipped_cells, 0L);
    HM_CHECK_EQ(info.degenerate_cells, 0L);
    HM_CHECK_NEAR(info.parameter_volume, double(n * n * n), 1e-9);
    // the frames ask for n^3 hexes and the continuous map, exact here, has that volume
    HM_CHECK_NEAR(info.target_volume, double(n * n * n), 1e-9);
    HM_CHECK_NEAR(info.continuous_volume, double(n * n * n), 1e-9);
    HM_CHECK(info.energy < 1e-20);
    HM_CHECK(HM::check_integer_grid_map(m, g, map).valid());
    // f(x) = A_c Q^T x / h + t: the parameters of a cell are those of the aligned frame
    // F_c P_c = Q A_c^T, one signed permutation A for the whole (connected) cube
    Eigen::Vector3d t(0, 0, 0);
    bool first = true;
    double err = 0;
    for(std::size_t c = 0; c < m.cells.size(); ++c)
      for(int l = 0; l < 4; ++l)
      {
        const HM::Point_3& p = m.points[m.cells[c][l]];
        const Eigen::Matrix3d A = (m.frames[c] * G::to_matrix3d(map.alignment[c])).transpose() * Q;
        HM_CHECK((A - (m.frames[0] * G::to_matrix3d(map.alignment[0])).transpose() * Q).norm() < 1e-9);
        const Eigen::Vector3d x = A * Q.transpose() * Eigen::Vector3d(p.x(), p.y(), p.z()) / (side / n);
        const Eigen::Vector3d d = map.parameters[c][l] - x;
        if(first) { t = d; first = false; }
        err = std::max(err, (d - t).norm());
      }
    HM_CHECK(err < 1e-9);
    for(int k = 0; k < 3; ++k) HM_CHECK_NEAR(t[k], std::round(t[k]), 1e-9);
  }
}

static bool is_integer(double x) { return std::floor(x) == x; }

struct Prepared
{
  HM::Tetrahedral_mesh mesh;
  HM::Singularity_graph graph;
};

static Prepared prepare(const HM::Triangle_soup& surface, double tet_size,
                        const HM::Correction_options& co = HM::Correction_options(),
                        double feature_angle = HM::Tetrahedralization_options().feature_angle,
                        bool separate = true, bool split_spanning = true)
{
  Prepared p;
  p.mesh = HM::tetrahedralize(surface, HM::parameters::tet_size(tet_size).feature_angle(feature_angle));
  HM::refine_boundary_cells(p.mesh);
  HM::compute_frame_field(p.mesh);
  HM::compute_matchings(p.mesh);
  p.graph = HM::correct_singularities(p.mesh, co);
  // as run_pipeline() does
  if(split_spanning) HM::split_boundary_spanning_edges(p.mesh, p.graph);
  if(separate) HM::separate_singular_lines(p.mesh, p.graph);
  HM::straighten_singular_lines(p.mesh, p.graph);
  return p;
}

// every cut facet's transition holds exactly, every boundary facet's constrained coordinate
// is one integer, every singular edge's transverse coordinates are integers -- read off the
// parameters directly here, not only through check_integer_grid_map()
static void check_exact(const HM::Tetrahedral_mesh& m, const HM::Singularity_graph& g, const HM::Integer_grid_map& map,
                        const std::string& name)
{
  long bad_transitions = 0, bad_boundary = 0, bad_singular = 0, cut = 0;
  for(std::size_t c = 0; c < m.cells.size(); ++c)
    for(int i = 0; i < 4; ++i)
    {
      const int n = m.neighbors[c][i];
      const auto& fl = HM::Tetrahedral_mesh::facet_local_vertices(i);
      if(n < 0)
      {
        const int a = map.boundary_axes[c][i];
        HM_CHECK(a >= 0 && a < 3);
        const double x0 = map.parameters[c][fl[0]][a];
        for(int l : fl)
          if(map.parameters[c][l][a] != x0 || !is_integer(x0)) ++bad_boundary;
        continue;
      }
      if(map.cut[c][i]) ++cut;
      else HM_CHECK(map.transitions[c][i] == G::identity);
      const Eigen::Matrix3d R = G::to_matrix3d(map.transitions[c][i]);
      for(int l : fl)
      {
        const Eigen::Vector3d& xs = map.parameters[c][l];
        const Eigen::Vector3d& xt = map.parameters[n][m.local_index(n, m.cells[c][l])];
        const Eigen::Vector3d y = R.transpose() * xs; // entries are +-xs[k]: exact
        for(int d = 0; d < 3; ++d)
          if(xt[d] != y[d] + double(map.translations[c][i][d])) ++bad_transitions;
      }
    }
  for(const HM::Singular_edge& e : g.edges)
  {
    if(e.surface) continue;
    const Eigen::Vector3d axis = G::to_matrix3d(map.alignment[e.cell]).transpose().col(G::axis(e.type));
    for(int v : e.vertices)
    {
      const Eigen::Vector3d& x = map.parameters[e.cell][m.local_index(e.cell, v)];
      for(int d = 0; d < 3; ++d)
        if(axis[d] == 0 && !is_integer(x[d])) ++bad_singular;
    }
  }
  std::cout << name << ": " << cut / 2 << " cut facets, violations " << bad_transitions << " / " << bad_boundary << " / "
            << bad_singular << std::endl;
  HM_CHECK_EQ(bad_transitions, 0L);
  HM_CHECK_EQ(bad_boundary, 0L);
  HM_CHECK_EQ(bad_singular, 0L);
  const HM::Map_check chk = HM::check_integer_grid_map(m, g, map);
  HM_CHECK_EQ(chk.transition_violations, 0L);
  HM_CHECK_EQ(chk.boundary_violations, 0L);
  HM_CHECK_EQ(chk.singular_violations, 0L);
}

// tree alignment re-expresses frames, so interior edge types are conjugated: same class
static void check_classes_kept(const HM::Tetrahedral_mesh& m, const HM::Integer_grid_map& map)
{
  HM::Tetrahedral_mesh a = m;
  for(std::size_t c = 0; c < m.cells.size(); ++c)
  {
    a.frames[c] = m.frames[c] * G::to_matrix3d(map.alignment[c]);
    for(int i = 0; i < 4; ++i)
      if(m.neighbors[c][i] >= 0) a.matchings[c][i] = map.transitions[c][i];
  }
  long checked = 0, changed = 0;
  for(std::size_t c = 0; c < m.cells.size(); c += 7)
    for(int i = 0; i < 4; ++i)
      for(int j = i + 1; j < 4; ++j)
      {
        const int u = std::min(m.cells[c][i], m.cells[c][j]), v = std::max(m.cells[c][i], m.cells[c][j]);
        bool boundary = false;
        HM::Singular_edge e0, e1;
        const bool s0 = HM::internal::classify_edge(m, u, v, int(c), e0, &boundary);
        if(boundary) continue;
        const bool s1 = HM::internal::classify_edge(a, u, v, int(c), e1);
        ++checked;
        if(s0 != s1 || (s0 && e0.type_class != e1.type_class)) ++changed;
      }
  HM_CHECK(checked > 100);
  HM_CHECK_EQ(changed, 0L);
}

static void test_models()
{
  // name, surface, tet size, must the map have no flipped cell (where it
  // holds today; see the manual for the others)
  struct Model { std::string name; HM::Triangle_soup surface; double tet_size; bool no_flip; };
  std::vector<Model> models = {
    {"cube", HM::make_analytic_shape("cube"), 0.08, true},
    {"box-with-hole", HM::make_analytic_shape("box-with-hole"), 0.05, true},
    {"cylinder", HM::make_analytic_shape("cylinder"), 0.03, true},
    {"torus", HM::make_analytic_shape("torus"), 0.03, false}, // h = 0.1 is coarse for its tube: test_hexes maps it at 0.05
    {"sphere", HM::IO::read_surface(data_dir + "/sphere.off"), 0.04, true},
    {"fandisk", HM::IO::read_surface(data_dir + "/fandisk.off"), 0.03, false}};
  for(const Model& md : models)
  {
    Prepared p = prepare(md.surface, md.tet_size);
    HM::Map_info info;
    const double h = 0.1 * p.mesh.bbox_diagonal();
    const HM::Integer_grid_map map = HM::compute_integer_grid_map(p.mesh, p.graph, HM::parameters::hex_edge_length(h), &info);
    std::cout << md.name << ": " << p.mesh.cells.size() << " tets, " << info.free_variables << " unknowns, "
              << info.integer_variables << " integer, " << info.patches << " patches, flipped " << info.flipped_cells
              << ", degenerate " << info.degenerate_cells << " (pinned by the constraints " << info.pinned_cells
              << "), energy " << info.energy << ", " << info.seconds << " s" << std::endl;
    // a cell flat in every solution is flat in this one; the cube's field pins nothing
    HM_CHECK(info.pinned_cells <= info.degenerate_cells);
    if(md.name == "cube") HM_CHECK_EQ(info.pinned_cells, 0L);
    check_exact(p.mesh, p.graph, map, md.name);
    HM_CHECK_EQ(info.relaxed_integer_constraints, 0L);
    HM_CHECK(info.redundant_constraints > 0); // transitions around regular edges repeat each other
    if(md.no_flip) HM_CHECK_EQ(info.flipped_cells, 0L);
    // the graph's convex crease ends (no hex mesh has one) and the map's pinning lines are
    // two views of one defect: every crease end is an improper end of a line that pins cells
    // (fandisk: its two crease switches); the models that map have none
    std::cout << md.name << ": " << p.graph.crease_ends.size() << " crease ends, " << info.pinning_lines
              << " pinning lines with " << info.pinning_line_ends.size() << " improper ends" << std::endl;
    for(int v : p.graph.crease_ends)
    {
      HM_CHECK(std::binary_search(info.pinning_line_ends.begin(), info.pinning_line_ends.end(), v));
      int surface_edges = 0;
      for(const HM::Singular_edge& e : p.graph.edges)
        if(e.surface && (e.vertices[0] == v || e.vertices[1] == v)) ++surface_edges;
      HM_CHECK_EQ(surface_edges, 1);
    }
    if(md.no_flip) HM_CHECK(p.graph.crease_ends.empty());
    if(md.name == "box-with-hole" || md.name == "torus")
    {
      // genus 1: the ball-like cut must keep a patch across the handle.  Its facets have an
      // identity matching (they are cut for topology, not for a jump).
      long identity_cut = 0;
      for(std::size_t c = 0; c < p.mesh.cells.size(); ++c)
        for(int i = 0; i < 4; ++i)
          if(map.cut[c][i] && map.transitions[c][i] == G::identity) ++identity_cut;
      HM_CHECK(identity_cut > 0);
      HM_CHECK(info.patches >= 1);
    }
    if(md.name == "cube")
    {
      // the unit cube with its axis-aligned field: faces at integers 1/h rounded apart, the
      // map exactly affine in between
      const double k = std::round(1. / h);
      HM_CHECK_NEAR(info.parameter_volume, k * k * k, 1e-6);
      HM_CHECK(info.energy < std::pow(k * h - 1, 2) + 1e-9);
    }
    if(md.name == "sphere")
    {
      check_classes_kept(p.mesh, map);
      // determinism: the same input gives the same map
      const HM::Integer_grid_map again = HM::compute_integer_grid_map(p.mesh, p.graph, HM::parameters::hex_edge_length(h));
      HM_CHECK(again.parameters == map.parameters);
    }
  }
}

// Synthetic fields whose seamless map is known to exist: the map must find it.  On the
// cylinder (axis z through the origin), frames Rz(s phi / 4) have one singular line of
// valence 3 (s = 1) or 5 (s = -1) along the axis, the field of the cone maps z^(3/4) and
// z^(5/4); on the torus the frames (e_rho, e_phi, e_z) have no singularity but a handle.
// Only cells touching the singular line may flip (its staircase), the energy stays small.
static void test_synthetic_fields()
{
  const HM::Triangle_soup cyl = HM::make_analytic_shape("cylinder");
  const HM::Triangle_soup tor = HM::make_analytic_shape("torus");
  for(int field = 0; field < 3; ++field)
  {
    HM::Tetrahedral_mesh m = HM::tetrahedralize(field < 2 ? cyl : tor, HM::parameters::tet_size(0.04));
    for(std::size_t c = 0; c < m.cells.size(); ++c)
    {
      double x = 0, y = 0;
      for(int v : m.cells[c]) { x += m.points[v].x() / 4; y += m.points[v].y() / 4; }
      const double phi = std::atan2(y, x);
      if(field < 2)
        m.frames.push_back(Eigen::AngleAxisd((field == 0 ? 1 : -1) * phi / 4, Eigen::Vector3d::UnitZ()).toRotationMatrix());
      else
        m.frames.push_back(Eigen::AngleAxisd(phi, Eigen::Vector3d::UnitZ()).toRotationMatrix());
    }
    HM::compute_matchings(m);
    HM::Singularity_graph g = HM::compute_singularity_graph(m);
    // the field is not boundary-aligned: its surface edges do not matter, the boundary is free
    g.edges.erase(std::remove_if(g.edges.begin(), g.edges.end(), [](const HM::Singular_edge& e) { return e.surface; }),
                  g.edges.end());
    std::vector<char> on_line(m.points.size(), 0);
    int valence = 0;
    for(const HM::Singular_edge& e : g.edges)
    {
      on_line[e.vertices[0]] = on_line[e.vertices[1]] = 1;
      valence = e.valence;
    }
    HM::Map_options o;
    o.hex_edge_length = 0.05;
    o.boundary_constraints = false;
    HM::Map_info info;
    const HM::Integer_grid_map map = HM::compute_integer_grid_map(m, g, o, &info);
    long flipped_off_line = 0, flipped = 0;
    for(std::size_t c = 0; c < m.cells.size(); ++c)
    {
      const auto& u = map.parameters[c];
      const HM::Point_3 p[4] = {{u[0][0], u[0][1], u[0][2]}, {u[1][0], u[1][1], u[1][2]},
                                {u[2][0], u[2][1], u[2][2]}, {u[3][0], u[3][1], u[3][2]}};
      if(CGAL::orientation(p[0], p[1], p[2], p[3]) != CGAL::NEGATIVE) continue;
      ++flipped;
      bool touches = false;
      for(int v : m.cells[c]) touches = touches || on_line[v];
      if(!touches) ++flipped_off_line;
    }
    std::cout << "synthetic field " << field << ": " << g.edges.size() << " singular edges (valence " << valence
              << "), " << info.cut_facets << " cut facets, flipped " << flipped << " of " << m.cells.size()
              << ", energy " << info.energy << ", continuous volume " << info.continuous_volume << " of "
              << info.target_volume << std::endl;
    // a field with a seamless map: the continuous map keeps most of the volume the frames ask
    // for (the collapse measure is not set off by a meshable singular line)
    HM_CHECK(info.target_volume > 0);
    HM_CHECK(info.continuous_volume > 0.7 * info.target_volume);
    if(field < 2)
    {
      HM_CHECK(!g.edges.empty());
      HM_CHECK_EQ(valence, field == 0 ? 3 : 5);
      HM_CHECK(info.cut_facets > 0);
    }
    else
      HM_CHECK(g.edges.empty());
    HM_CHECK_EQ(flipped_off_line, 0L);
    HM_CHECK(flipped * 100 < long(m.cells.size()));
    HM_CHECK(info.energy < 0.05);
    const HM::Map_check chk = HM::check_integer_grid_map(m, g, map);
    HM_CHECK_EQ(chk.transition_violations, 0L);
    HM_CHECK_EQ(chk.singular_violations, 0L);
  }
}

// The untangling on its own (map_untangling.h): the star of one free vertex inside an
// octahedron, the vertex started far outside so that half of the eight cells are inverted.
// The gradient must match finite differences, and the untangled star must be positive.
static void test_untangling()
{
  using namespace HM::internal;
  const Eigen::Vector3d ring[6] = {{1, 0, 0}, {0, 1, 0}, {-1, 0, 0}, {0, -1, 0}, {0, 0, 1}, {0, 0, -1}};
  Untangling_problem p;
  p.variables = 3;
  // cells (v, a, b, pole): a, b consecutive on the equator, the pole up or down, oriented
  // so that the cell is positive with v at the origin
  std::vector<std::array<Eigen::Vector3d, 3> > cells;
  for(int k = 0; k < 4; ++k)
  {
    const Eigen::Vector3d a = ring[k], b = ring[(k + 1) % 4];
    cells.push_back({{a, b, ring[4]}});
    cells.push_back({{b, a, ring[5]}});
  }
  for(const auto& t : cells)
  {
    // corner 0 is the free vertex: coordinate d is y[d]; corners 1..3 are constants
    for(int l = 0; l < 4; ++l)
      for(int d = 0; d < 3; ++d)
      {
        p.start.push_back(int(p.var.size()));
        if(l == 0) { p.var.push_back(d); p.coef.push_back(1.); p.constant.push_back(0.); }
        else p.constant.push_back(t[l - 1][d]);
      }
    // the reference cell is the same tet with v at the origin: G = inverse of its edge matrix
    Eigen::Matrix3d E;
    for(int l = 0; l < 3; ++l) E.col(l) = t[l];
    Eigen::Matrix<double, 4, 3> G;
    const Eigen::Matrix3d Ei = E.inverse();
    G.row(0) = -Ei.colwise().sum();
    G.bottomRows<3>() = Ei;
    p.G.push_back(G);
    p.weight.push_back(1.);
    p.active.push_back(1);
  }
  p.start.push_back(int(p.var.size()));
  auto min_det = [&](const std::vector<double>& y) {
    double md;
    untangling_energy(p, y, 1e-12, nullptr, md);
    return md;
  };
  std::vector<double> y = {3., 0.4, 0.2};
  HM_CHECK(min_det(y) < 0);
  // gradient against central differences, at a tangled point and a small eps
  for(double eps : {0.5, 1e-2})
  {
    std::vector<double> g;
    double md;
    untangling_energy(p, y, eps, &g, md);
    for(int d = 0; d < 3; ++d)
    {
      std::vector<double> a = y, b = y;
      a[d] += 1e-6;
      b[d] -= 1e-6;
      const double fd = (untangling_energy(p, a, eps, nullptr, md) - untangling_energy(p, b, eps, nullptr, md)) / 2e-6;
      HM_CHECK_NEAR(g[d], fd, 1e-4 * std::max(1., std::abs(fd))); // central differences are good to ~1e-5 here
    }
  }
  const Untangling_info info = untangle_map(p, y, 2000);
  std::cout << "untangling: min det " << info.min_det_before << " -> " << info.min_det_after << " in "
            << info.lbfgs_iterations << " iterations, vertex at " << y[0] << " " << y[1] << " " << y[2] << std::endl;
  HM_CHECK(info.min_det_before < 0);
  HM_CHECK(min_det(y) > 0);
  HM_CHECK(std::abs(y[0]) < 1 && std::abs(y[1]) < 1 && std::abs(y[2]) < 1);
}

// The fold sites of a map: the identity map of a Kuhn cube with two groups of cells turned
// inside out (two corners swapped), far apart: two clusters, the larger first, each centred
// on its cells and naming the nearest singular edge and feature edge
static void test_fold_sites()
{
  HM::Tetrahedral_mesh m = kuhn_cube(4);
  m.feature_edges.clear(); // the cube's edges: one is put back below
  HM::internal::Corner_parameters par(m.cells.size());
  for(std::size_t c = 0; c < m.cells.size(); ++c)
    for(int l = 0; l < 4; ++l)
    {
      const HM::Point_3& p = m.points[m.cells[c][l]];
      par[c][l] = Eigen::Vector3d(p.x(), p.y(), p.z());
    }
  auto centroid = [&](std::size_t c) {
    Eigen::Vector3d s = Eigen::Vector3d::Zero();
    for(int v : m.cells[c]) s += Eigen::Vector3d(m.points[v].x(), m.points[v].y(), m.points[v].z());
    return Eigen::Vector3d(s / 4.);
  };
  // the six cells of the unit cube at the origin and the one nearest to (3.5, 3.5, 3.5)
  std::vector<std::size_t> near_low;
  std::size_t high = 0;
  for(std::size_t c = 0; c < m.cells.size(); ++c)
  {
    if((centroid(c) - Eigen::Vector3d(0.5, 0.5, 0.5)).norm() < 0.4) near_low.push_back(c);
    if((centroid(c) - Eigen::Vector3d(3.5, 3.5, 3.5)).norm() < (centroid(high) - Eigen::Vector3d(3.5, 3.5, 3.5)).norm())
      high = c;
  }
  HM_CHECK_EQ(near_low.size(), std::size_t(6));
  for(std::size_t c : near_low) std::swap(par[c][0], par[c][1]);
  std::swap(par[high][0], par[high][1]);
  HM::Singularity_graph g;
  g.edges.resize(1);
  g.edges[0].vertices = {{m.cells[high][0], m.cells[high][1]}};
  const std::vector<HM::Map_fold> folds = HM::internal::map_folds(m, g, par, 5);
  HM_CHECK_EQ(folds.size(), std::size_t(2));
  if(folds.size() != 2) return;
  HM_CHECK_EQ(folds[0].cells, long(near_low.size()));
  HM_CHECK_EQ(folds[1].cells, 1L);
  Eigen::Vector3d mean = Eigen::Vector3d::Zero();
  for(std::size_t c : near_low) mean += centroid(c) / double(near_low.size());
  for(int d = 0; d < 3; ++d) HM_CHECK_NEAR(folds[0].centre[d], mean[d], 1e-12);
  HM_CHECK_EQ(folds[1].nearest_edge, 0);
  HM_CHECK(folds[1].edge_distance < 1.);
  // without feature edges none is named; with one, it is
  HM_CHECK_EQ(folds[0].nearest_feature_edge[0], -1);
  m.feature_edges = {{{m.cells[near_low[0]][0], m.cells[near_low[0]][1]}}};
  if(m.feature_edges[0][0] > m.feature_edges[0][1]) std::swap(m.feature_edges[0][0], m.feature_edges[0][1]);
  const std::vector<HM::Map_fold> again = HM::internal::map_folds(m, g, par, 1);
  HM_CHECK_EQ(again.size(), std::size_t(1));
  HM_CHECK(again[0].nearest_feature_edge == m.feature_edges[0] && again[0].feature_distance < 1.);
}

// A sheet of quarter turns about z on one unit square of the plane z = 2 of a Kuhn cube,
// touching the face x = 0: its edge (0,1,2)-(1,1,2) is singular with transverse
// coordinates x and y, and x is the face's integer at (0,1,2).  The tet with three corners
// on that face and its fourth at (1,1,2) is then flat in x in every solution: pinned.
static void test_pinned_cells()
{
  HM::Tetrahedral_mesh m = kuhn_cube(4);
  const G::Element Q = G::rotation_about_axis(2, 1);
  int sheet = 0;
  for(std::size_t c = 0; c < m.cells.size(); ++c)
    for(int i = 0; i < 4; ++i)
    {
      const int nb = m.neighbors[c][i];
      if(nb < int(c)) continue; // interior facets once (boundary ones have nb < 0)
      double cx = 0, cy = 0;
      bool in_plane = true;
      for(int v : m.facet(int(c), i))
      {
        in_plane = in_plane && m.points[v].z() == 2.;
        cx += m.points[v].x() / 3;
        cy += m.points[v].y() / 3;
      }
      if(!in_plane || cx > 1 || cy < 1 || cy > 2) continue;
      HM::apply_facet_transformation(m, int(c), i, Q);
      ++sheet;
    }
  HM_CHECK_EQ(sheet, 2);
  const HM::Singularity_graph g = HM::compute_singularity_graph(m);
  HM::Map_info info;
  const HM::Integer_grid_map map = HM::compute_integer_grid_map(m, g, HM::parameters::hex_edge_length(1.), &info);
  std::cout << "pinned line: " << info.pinned_cells << " pinned, " << info.degenerate_cells << " degenerate, "
            << info.flipped_cells << " flipped" << std::endl;
  HM_CHECK(info.pinned_cells > 0);
  HM_CHECK(info.pinned_cells <= info.degenerate_cells);
  auto vertex = [](int i, int j, int k) { return (i * 5 + j) * 5 + k; };
  // the line through the pinned cells is named, with its end on the face x = 0, where its
  // axis (z) is tangent to the face; nothing was spent on repairs that cannot help
  HM_CHECK(info.pinning_lines > 0);
  HM_CHECK(std::binary_search(info.pinning_line_ends.begin(), info.pinning_line_ends.end(), vertex(0, 1, 2)));
  for(int v : info.pinning_line_ends) HM_CHECK_EQ(m.points[v].x(), 0.);
  HM_CHECK_EQ(info.stiffening_rounds + info.local_stiffening_rounds + info.integer_search_moves, 0L);
  HM_CHECK_EQ(info.untangling_iterations, 0L);
  // the tet (0,0,1) (0,0,2) (0,1,2) (1,1,2): one coordinate equal on its four corners
  std::array<int, 4> t = {{vertex(0, 0, 1), vertex(0, 0, 2), vertex(0, 1, 2), vertex(1, 1, 2)}};
  std::sort(t.begin(), t.end());
  int found = -1;
  for(std::size_t c = 0; c < m.cells.size(); ++c)
  {
    std::array<int, 4> s = m.cells[c];
    std::sort(s.begin(), s.end());
    if(s == t) found = int(c);
  }
  HM_CHECK(found >= 0);
  if(found >= 0)
  {
    bool flat = false;
    for(int d = 0; d < 3; ++d)
    {
      const auto& p = map.parameters[found];
      flat = flat || (p[0][d] == p[1][d] && p[0][d] == p[2][d] && p[0][d] == p[3][d]);
    }
    HM_CHECK(flat);
  }
}

// Fandisk's singular lines run through smooth boundary vertices with their axis along the
// surface, which pins them to the boundary plane.  Lifting them off (correction) must lower
// the cells the constraints make flat; where a lifted line lies one tet layer under the
// face, the guarded rounding must keep it off the face's integer and be kept only if it
// collapses fewer cells than the plain rounding.
static void test_lifted_lines_and_guards()
{
  const HM::Triangle_soup fandisk = HM::IO::read_surface(data_dir + "/fandisk.off");
  HM::Map_options mo;
  mo.stiffening_rounds = 0; // the rounding alone is compared
  mo.integer_search_passes = 0;
  mo.untangling_iterations = 0;
  HM::Correction_options no_lift;
  no_lift.lift_lines = false;
  long pinned[2] = {0, 0};
  for(int lift = 0; lift < 2; ++lift)
  {
    Prepared p = prepare(fandisk, 0.025, lift ? HM::Correction_options() : no_lift);
    mo.hex_edge_length = 0.05 * p.mesh.bbox_diagonal();
    mo.separation_guards = true;
    HM::Map_info guarded, plain;
    const HM::Integer_grid_map map = HM::compute_integer_grid_map(p.mesh, p.graph, mo, &guarded);
    mo.separation_guards = false;
    HM::compute_integer_grid_map(p.mesh, p.graph, mo, &plain);
    pinned[lift] = guarded.pinned_cells;
    std::cout << "fandisk 0.025, lifts " << lift << ": pinned " << guarded.pinned_cells << ", guards "
              << guarded.separation_guards << " (" << guarded.guarded_roundings << " roundings moved): flipped "
              << guarded.flipped_cells << " degenerate " << guarded.degenerate_cells << ", without guards "
              << plain.flipped_cells << " / " << plain.degenerate_cells << std::endl;
    HM_CHECK_EQ(guarded.pinned_cells, plain.pinned_cells); // the guards act on the rounding only
    // the guarded rounding is kept only if it collapses fewer cells for good, or as many and
    // flips fewer; otherwise the map is the plain one
    if(guarded.guarded_roundings > 0)
      HM_CHECK(guarded.collapsed_cells_guarded < guarded.collapsed_cells_plain ||
               (guarded.collapsed_cells_guarded == guarded.collapsed_cells_plain &&
                guarded.flipped_cells <= plain.flipped_cells));
    else
    {
      HM_CHECK_EQ(guarded.flipped_cells, plain.flipped_cells);
      HM_CHECK_EQ(guarded.degenerate_cells, plain.degenerate_cells);
    }
    if(lift)
    {
      // the lifted lines lie one tet layer under a face: guards exist and were used
      HM_CHECK(guarded.separation_guards > 0);
      HM_CHECK(guarded.guarded_roundings > 0);
      HM_CHECK(guarded.degenerate_cells < plain.degenerate_cells);
    }
    check_exact(p.mesh, p.graph, map, "fandisk 0.025");
  }
  HM_CHECK(pinned[1] < pinned[0]);
}

// The default feature angle (30) protects fandisk's creases of 120-150 degrees, whose
// unprotected, jagged tet boundary made the frames switch regime along them and start singular
// lines just under the surface: with the whole map (stiffening, untangling) the flipped cells
// at the default size must be well under those at 60 degrees (measured 30 against 142).
static void test_feature_angle()
{
  const HM::Triangle_soup fandisk = HM::IO::read_surface(data_dir + "/fandisk.off");
  HM_CHECK_EQ(HM::Tetrahedralization_options().feature_angle, 30.);
  long flipped[2] = {0, 0};
  const double angle[2] = {30., 60.};
  for(int k = 0; k < 2; ++k)
  {
    Prepared p = prepare(fandisk, 0.03, HM::Correction_options(), angle[k]);
    HM::Map_options mo;
    mo.hex_edge_length = 0.05 * p.mesh.bbox_diagonal();
    mo.repair_when_pinned = true; // as measured, with the repairs
    HM::Map_info mi;
    const HM::Integer_grid_map map = HM::compute_integer_grid_map(p.mesh, p.graph, mo, &mi);
    flipped[k] = long(mi.flipped_cells);
    std::cout << "fandisk 0.03, feature angle " << angle[k] << ": " << p.mesh.feature_edges.size()
              << " feature edges, flipped " << mi.flipped_cells << ", pinned " << mi.pinned_cells << std::endl;
    check_exact(p.mesh, p.graph, map, "fandisk feature angle");
    if(k == 0 && mi.pinning_lines > 0 && mi.flipped_cells > 0)
    {
      // where lines pin cells, by default the repairs are skipped (none of their rounds or
      // iterations); forced they run, and they never do worse
      HM_CHECK(mi.local_stiffening_rounds + mi.stiffening_rounds > 0);
      HM::Map_options fast = mo;
      fast.repair_when_pinned = false;
      HM::Map_info fi;
      HM::compute_integer_grid_map(p.mesh, p.graph, fast, &fi);
      std::cout << "fandisk 0.03, repairs skipped: flipped " << fi.flipped_cells << " (with them " << mi.flipped_cells
                << "), " << fi.seconds << " s instead of " << mi.seconds << " s" << std::endl;
      HM_CHECK_EQ(fi.stiffening_rounds + fi.local_stiffening_rounds + fi.integer_search_moves, 0L);
      HM_CHECK_EQ(fi.untangling_iterations, 0L);
      HM_CHECK_EQ(fi.pinned_cells, mi.pinned_cells);
      HM_CHECK_EQ(fi.pinning_lines, mi.pinning_lines);
      HM_CHECK(fi.flipped_cells >= mi.flipped_cells);
    }
  }
  HM_CHECK(2 * flipped[0] < flipped[1]);
}

// separate_singular_lines() on the sphere at its default size: the edges joining two line
// vertices are split, the singular edges stay the same, every cell stays positive, and the
// map has no flipped cell -- without the splits (rounding and stiffening) it has some.
static void test_separation()
{
  const HM::Triangle_soup sphere = HM::IO::read_surface(data_dir + "/sphere.off");
  const double tet = HM::Tetrahedralization_options().tet_size, hex = HM::Pipeline_options().hex_size;
  Prepared p = prepare(sphere, tet, HM::Correction_options(), HM::Tetrahedralization_options().feature_angle, false);
  HM::Map_options mo;
  mo.hex_edge_length = hex * p.mesh.bbox_diagonal();
  mo.untangling_iterations = 0;
  HM::Map_info plain;
  HM::compute_integer_grid_map(p.mesh, p.graph, mo, &plain);
  auto edge_sets = [](const HM::Singularity_graph& g) {
    std::set<std::array<int, 3> > s;
    for(const auto& e : g.edges)
      s.insert({{(std::min)(e.vertices[0], e.vertices[1]), (std::max)(e.vertices[0], e.vertices[1]), e.surface ? 1 : 0}});
    return s;
  };
  const auto before = edge_sets(p.graph);
  const std::size_t vertices = p.mesh.number_of_vertices();
  const std::size_t splits = HM::separate_singular_lines(p.mesh, p.graph);
  HM_CHECK(splits > 0);
  HM_CHECK_EQ(p.mesh.number_of_vertices(), vertices + splits);
  HM_CHECK(edge_sets(p.graph) == before);
  HM_CHECK(HM::check_tetrahedral_mesh(p.mesh).valid); // every cell positive (exact), manifold
  std::vector<char> on_line(p.mesh.number_of_vertices(), 0);
  for(const auto& e : p.graph.edges)
    if(!e.surface) on_line[e.vertices[0]] = on_line[e.vertices[1]] = 1;
  long joining = 0;
  for(const auto& t : p.mesh.cells)
    for(int i = 0; i < 4; ++i)
      for(int j = i + 1; j < 4; ++j)
        if(on_line[t[i]] && on_line[t[j]] &&
           !before.count({{(std::min)(t[i], t[j]), (std::max)(t[i], t[j]), 0}}) &&
           !before.count({{(std::min)(t[i], t[j]), (std::max)(t[i], t[j]), 1}}))
          ++joining;
  HM_CHECK_EQ(joining, 0L);
  HM::straighten_singular_lines(p.mesh, p.graph);
  HM::Map_info separated;
  const HM::Integer_grid_map map = HM::compute_integer_grid_map(p.mesh, p.graph, mo, &separated);
  std::cout << "sphere " << tet << " / hex " << hex << ": flipped " << plain.flipped_cells << " without separation, "
            << separated.flipped_cells << " after " << splits << " splits" << std::endl;
  HM_CHECK(plain.flipped_cells > 0);
  HM_CHECK_EQ(separated.flipped_cells, 0L);
  check_exact(p.mesh, p.graph, map, "sphere separated");
}

// The local stiffening repairs the sphere's rounding without a global refactorisation:
// flipped cells after the rounding alone, none after the local rounds, no global round run.
static void test_local_stiffening()
{
  Prepared p = prepare(HM::IO::read_surface(data_dir + "/sphere.off"), 0.04);
  HM::Map_options mo;
  mo.hex_edge_length = 0.05 * p.mesh.bbox_diagonal();
  mo.integer_search_passes = 0;
  mo.untangling_iterations = 0;
  mo.stiffening_rounds = 0;
  HM::Map_info rounded, stiffened;
  HM::compute_integer_grid_map(p.mesh, p.graph, mo, &rounded);
  mo.stiffening_rounds = HM::Map_options().stiffening_rounds;
  const HM::Integer_grid_map map = HM::compute_integer_grid_map(p.mesh, p.graph, mo, &stiffened);
  std::cout << "sphere 0.04: flipped " << rounded.flipped_cells << " after rounding, " << stiffened.flipped_cells
            << " after " << stiffened.local_stiffening_rounds << " local and " << stiffened.stiffening_rounds
            << " global stiffening rounds" << std::endl;
  HM_CHECK(rounded.flipped_cells > 0);
  HM_CHECK_EQ(stiffened.flipped_cells, 0L);
  HM_CHECK(stiffened.local_stiffening_rounds > 0);
  HM_CHECK_EQ(stiffened.stiffening_rounds, 0L);
  check_exact(p.mesh, p.graph, map, "sphere stiffened");
}

// The U-shaped corpus model has a singular line under half a hex from a boundary face in
// its continuous map: rounding that line onto the face's integer flattens the cells between
// them and flips the ones around the line, which nothing after the rounding can undo.  The
// continuous map, once untangled, has no fold (a collapse is the rounding's); the rounding
// kept must collapse no cell for good, and the map must then be valid.
static void test_rounding_without_collapse()
{
  Prepared p = prepare(HM::IO::read_surface(data_dir + "/corpus/u.off"), 0.03);
  HM::Map_info info;
  const double h = 0.05 * p.mesh.bbox_diagonal();
  const HM::Integer_grid_map map = HM::compute_integer_grid_map(p.mesh, p.graph, HM::parameters::hex_edge_length(h), &info);
  std::cout << "u: continuous map flipped " << info.flipped_cells_continuous << " (" << info.flipped_cells_untangled
            << " untangled), collapsed after the plain rounding "
            << info.collapsed_cells_plain << ", after the guarded one " << info.collapsed_cells_guarded
            << "; flipped " << info.flipped_cells << ", degenerate " << info.degenerate_cells << std::endl;
  HM_CHECK_EQ(info.pinned_cells, 0L);
  HM_CHECK_EQ(info.flipped_cells_untangled, 0L);
  HM_CHECK(info.separation_guards > 0);
  HM_CHECK_EQ(std::min(info.collapsed_cells_plain, info.collapsed_cells_guarded), 0L);
  HM_CHECK_EQ(info.flipped_cells, 0L);
  check_exact(p.mesh, p.graph, map, "u");
  const HM::Map_check chk = HM::check_integer_grid_map(p.mesh, p.graph, map);
  HM_CHECK_EQ(chk.flipped_cells, 0L);
}

// The torus's tet mesh has cells with their four corners on the boundary, which the
// boundary planes pin flat; after the splits of the interior edges of such cells none is
// pinned, no line is tied to a boundary plane, and the map is valid.
static void test_boundary_spanning_splits()
{
  const HM::Triangle_soup torus = HM::make_analytic_shape("torus");
  Prepared before = prepare(torus, 0.03, HM::Correction_options(), 30., true, false);
  HM::Map_info b;
  const double h = 0.05 * before.mesh.bbox_diagonal();
  HM::compute_integer_grid_map(before.mesh, before.graph, HM::parameters::hex_edge_length(h), &b);
  Prepared p = prepare(torus, 0.03);
  HM::Map_info info;
  const HM::Integer_grid_map map = HM::compute_integer_grid_map(p.mesh, p.graph, HM::parameters::hex_edge_length(h), &info);
  std::cout << "torus: pinned " << b.pinned_cells << " without the splits, " << info.pinned_cells << " with them ("
            << p.mesh.cells.size() - before.mesh.cells.size() << " cells more); flipped " << info.flipped_cells
            << std::endl;
  HM_CHECK(b.pinned_cells > 0); // the configuration the test is about
  HM_CHECK_EQ(info.pinned_cells, 0L);
  HM_CHECK_EQ(info.tied_lines, 0L);
  HM_CHECK_EQ(info.flipped_cells, 0L);
  HM_CHECK(HM::check_tetrahedral_mesh(p.mesh).valid);
  check_exact(p.mesh, p.graph, map, "torus, split");
  // no cell is left with its four corners on the boundary and an interior edge to split
  HM::Singularity_graph g = p.graph;
  HM_CHECK_EQ(HM::split_boundary_spanning_edges(p.mesh, g), std::size_t(0));
}

// A map whose least-squares solution has zero signed volume: its constraints fold every map
// they allow onto itself, so the untangling and the repairs are skipped (the corpus's star,
// whose crease labels admit no hex layout, spent 16 s on them and stayed collapsed).  The
// flag must agree with the volumes; where it is set nothing may have run
static void test_collapsed_map_skips_repairs()
{
  HM::Pipeline_options o;
  o.stop_after = HM::STAGE_MAP;
  const HM::Pipeline_result r = HM::run_pipeline(HM::IO::read_surface(std::string(HM_DATA_DIR) + "/corpus/star.off"), o);
  const HM::Map_info& mi = r.map_info;
  HM_CHECK(mi.target_volume > 0);
  HM_CHECK_EQ(mi.collapsed, std::abs(mi.continuous_volume) < 1e-9 * mi.target_volume);
  std::cout << "star: continuous volume " << mi.continuous_volume << " of " << mi.target_volume
            << (mi.collapsed ? ", collapsed: no repair ran" : ", not collapsed: the property does not apply") << std::endl;
  if(!mi.collapsed) return;
  HM_CHECK_EQ(mi.continuous_untangling_iterations, 0L);
  HM_CHECK_EQ(mi.untangling_iterations, 0L);
  HM_CHECK_EQ(mi.stiffening_rounds, 0L);
  HM_CHECK_EQ(mi.integer_search_moves, 0L);
  HM_CHECK_EQ(mi.flipped_cells_untangled, mi.flipped_cells_continuous);
  HM_CHECK(mi.flipped_cells + mi.degenerate_cells > 0); // a map of zero volume is never valid
}

int main()
{
  test_fold_sites();
  test_boundary_spanning_splits();
  test_rounding_without_collapse();
  test_local_stiffening();
  test_separation();
  test_feature_angle();
  test_untangling();
  test_pinned_cells();
  test_lifted_lines_and_guards();
  test_cube_affine();
  test_synthetic_fields();
  test_models();
  test_collapsed_map_skips_repairs();
  return hm_test::finish("test_map");
}

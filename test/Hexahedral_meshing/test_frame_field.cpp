// Tests of the frame field, the matchings and the singularity graph:
// conventions on random frames, hand-derived singularity counts on the analytic shapes,
// Gauss-Bonnet on every model, no dangling interior singular line, boundary alignment,
// determinism.

#include "test_support.h"
#include "test_meshes.h"

#include <CGAL/Hexahedral_meshing/frame_field.h>
#include <CGAL/Hexahedral_meshing/singularity_graph.h>
#include <CGAL/Hexahedral_meshing/IO/frame_field_io.h>
#include <CGAL/Hexahedral_meshing/IO/singularity_graph_io.h>
#include <CGAL/Hexahedral_meshing/IO/tet_io.h>
#include <CGAL/Hexahedral_meshing/tetrahedralize.h>
#include <CGAL/Hexahedral_meshing/local_refinement.h>
#include "analytic_shapes.h"
#include <CGAL/Hexahedral_meshing/IO/surface_io.h>
#include <CGAL/Hexahedral_meshing/internal/spherical_harmonics.h>

#include <Eigen/Geometry>

#include <cstdio>
#include <fstream>
#include <map>
#include <random>
#include <set>

namespace HM = CGAL::Hexahedral_meshing;
typedef HM::Octahedral_group G;
typedef HM::Point_3 Point_3;

static const std::string data_dir = HM_DATA_DIR;

static Eigen::Matrix3d random_rotation(std::mt19937& rng)
{
  std::normal_distribution<double> n(0, 1);
  Eigen::Quaterniond q(n(rng), n(rng), n(rng), n(rng));
  q.normalize();
  return q.toRotationMatrix();
}

static HM::Tetrahedral_mesh mesh_of(const HM::Triangle_soup& s, double size)
{
  HM::Tetrahedralization_options o;
  o.tet_size = size;
  return HM::tetrahedralize(s, o);
}

// ------------------------------------------------------------ spherical harmonics
static void test_spherical_harmonics()
{
  using namespace HM::internal;
  const SH9 q = sh_of_frame(Eigen::Matrix3d::Identity());
  SH9 ref = SH9::Zero();
  ref[4] = std::sqrt(7. / 12.);
  ref[8] = std::sqrt(5. / 12.);
  HM_CHECK((q - ref).norm() < 1e-14);
  std::mt19937 rng(3);
  for(int t = 0; t < 50; ++t)
  {
    const Eigen::Matrix3d R = random_rotation(rng);
    const SH9 qr = sh_of_frame(R);
    HM_CHECK_NEAR(qr.norm(), 1., 1e-12);
    // the octahedral symmetry: q(R g) = q(R) for every g of the group
    for(int g = 0; g < 24; ++g) HM_CHECK((sh_of_frame(R * G::to_matrix3d(G::Element(g))) - qr).norm() < 1e-12);
    // projection recovers the frame up to the group, from a perturbed start
    const Eigen::Matrix3d start = Eigen::AngleAxisd(0.3, Eigen::Vector3d(1, 1, 0).normalized()).toRotationMatrix() * R;
    const Eigen::Matrix3d P = sh_project(qr, start);
    HM_CHECK((sh_of_frame(P) - qr).norm() < 1e-9);
    // the generators: J^T J = 20/3 I at every frame
    Eigen::Matrix3d JtJ;
    for(int i = 0; i < 3; ++i)
      for(int j = 0; j < 3; ++j)
        JtJ(i, j) = (SH_generators::get().L[i] * qr).dot(SH_generators::get().L[j] * qr);
    HM_CHECK((JtJ - 20. / 3. * Eigen::Matrix3d::Identity()).norm() < 1e-6);
    // the circle of frames with an axis along n
    const Eigen::Vector3d n = R.col(0);
    SH_normal_circle circle(n);
    for(double phi : {0.1, 0.7, 2.0})
    {
      const Eigen::Matrix3d F = circle.frame(phi);
      HM_CHECK((F.col(2) - n).norm() < 1e-12);
      HM_CHECK_NEAR(F.determinant(), 1., 1e-12);
      const SH9 expected = circle.u + std::cos(4 * phi) * circle.v1 + std::sin(4 * phi) * circle.v2;
      HM_CHECK((sh_of_frame(F) - expected).norm() < 1e-12);
      HM_CHECK((sh_of_frame(circle.closest(sh_of_frame(F))) - sh_of_frame(F)).norm() < 1e-12);
    }
  }
}

// ------------------------------------------------------------ conventions on random frames
static void test_conventions()
{
  HM::Tetrahedral_mesh m = mesh_of(HM::make_cube_surface(), 0.2);
  std::mt19937 rng(11);
  m.frames.resize(m.cells.size());
  for(auto& F : m.frames) F = random_rotation(rng);
  HM::compute_matchings(m);
  // the matching minimises ||F_t - F_s R|| over the 24, and both sides are inverse
  int not_min = 0, not_inverse = 0;
  for(std::size_t c = 0; c < m.cells.size(); ++c)
    for(int i = 0; i < 4; ++i)
    {
      const int t = m.neighbors[c][i];
      if(t < 0) continue;
      const double d = (m.frames[t] - m.frames[c] * G::to_matrix3d(m.matchings[c][i])).norm();
      for(int g = 0; g < 24; ++g)
        if((m.frames[t] - m.frames[c] * G::to_matrix3d(G::Element(g))).norm() < d - 1e-12) ++not_min;
      if(m.matchings[t][m.mirror_index(int(c), i)] != G::inverse(m.matchings[c][i])) ++not_inverse;
    }
  HM_CHECK_EQ(not_min, 0);
  HM_CHECK_EQ(not_inverse, 0);
  // holonomy: conjugation when the start cell changes, inverse when the edge is reversed,
  // class invariant; checked against a direct walk around interior edges
  HM::Singularity_graph g = HM::compute_singularity_graph(m);
  HM_CHECK(g.edges.size() > 20); // random frames: many singular edges
  int bad_conj = 0, bad_inverse = 0, bad_class = 0, checked = 0;
  for(const HM::Singular_edge& e : g.edges)
  {
    const int a = e.vertices[0], b = e.vertices[1];
    const G::Element M0 = HM::edge_type(m, a, b, e.cell);
    HM_CHECK_EQ(int(M0), int(e.type));
    // all cells of the ring
    std::vector<int> ring;
    for(std::size_t c = 0; c < m.cells.size(); ++c)
      if(m.local_index(int(c), a) >= 0 && m.local_index(int(c), b) >= 0) ring.push_back(int(c));
    for(int c : ring)
    {
      const G::Element Mc = HM::edge_type(m, a, b, c);
      if(G::class_of(Mc) != G::class_of(M0)) ++bad_class;
      if(HM::edge_type(m, b, a, c) != G::inverse(Mc)) ++bad_inverse;
      if(e.surface) continue;
      // direct walk from c, crossing the facet opposite x with orientation(a,b,x,y) > 0
      G::Element W = G::identity;
      int cur = c;
      for(std::size_t step = 0; step < ring.size(); ++step)
      {
        int ia = m.local_index(cur, a), ib = m.local_index(cur, b), x = -1, y = -1;
        for(int k = 0; k < 4; ++k)
          if(k != ia && k != ib) { if(x < 0) x = k; else y = k; }
        if(CGAL::orientation(m.points[a], m.points[b], m.points[m.cells[cur][x]], m.points[m.cells[cur][y]]) != CGAL::POSITIVE)
          std::swap(x, y);
        W = G::product(W, m.matchings[cur][x]);
        cur = m.neighbors[cur][x];
      }
      HM_CHECK_EQ(cur, c); // back to the start after the whole ring
      if(W != Mc) ++bad_conj;
      ++checked;
    }
  }
  HM_CHECK(checked > 20);
  HM_CHECK_EQ(bad_conj, 0);
  HM_CHECK_EQ(bad_inverse, 0);
  HM_CHECK_EQ(bad_class, 0);
  // conjugation explicitly: M_c = A^-1 M_c0 A with A the transport c0 -> c
  for(const HM::Singular_edge& e : g.edges)
  {
    if(e.surface) continue;
    const int a = e.vertices[0], b = e.vertices[1];
    int cur = e.cell;
    G::Element A = G::identity;
    for(int step = 0; step < 3; ++step)
    {
      int ia = m.local_index(cur, a), ib = m.local_index(cur, b), x = -1, y = -1;
      for(int k = 0; k < 4; ++k)
        if(k != ia && k != ib) { if(x < 0) x = k; else y = k; }
      if(CGAL::orientation(m.points[a], m.points[b], m.points[m.cells[cur][x]], m.points[m.cells[cur][y]]) != CGAL::POSITIVE)
        std::swap(x, y);
      A = G::product(A, m.matchings[cur][x]);
      cur = m.neighbors[cur][x];
      HM_CHECK_EQ(int(HM::edge_type(m, a, b, cur)), int(G::product(G::product(G::inverse(A), e.type), A)));
    }
    break;
  }
}

// ------------------------------------------------------------ checks shared by every model
struct Model_checks
{
  HM::Singularity_graph graph;
  HM::Frame_field_info field;
};

static Model_checks check_model(HM::Tetrahedral_mesh& m, long chi, const std::string& name)
{
  Model_checks r;
  HM::refine_boundary_cells(m);
  HM::compute_frame_field(m, HM::Frame_field_options(), &r.field);
  HM::compute_matchings(m);
  r.graph = HM::compute_singularity_graph(m);
  const HM::Singularity_graph& g = r.graph;
  // Gauss-Bonnet in the parameter domain, in integer quarter turns
  long sum = 0;
  for(const HM::Singular_vertex& v : g.boundary_vertices) sum += v.quarter_turns;
  hm_test::report(sum == 4 * chi, "sum of boundary angle defects = 2 pi chi", __FILE__, __LINE__,
                  name + ": " + hm_test::values(sum, 4 * chi));
  HM_CHECK_EQ(g.total_quarter_turns, sum);
  // no interior singular line ends inside the volume
  std::vector<int> interior_degree(m.points.size(), 0);
  std::vector<char> on_boundary(m.points.size(), 0);
  for(std::size_t c = 0; c < m.cells.size(); ++c)
    for(int i = 0; i < 4; ++i)
      if(m.neighbors[c][i] < 0) for(int v : m.facet(int(c), i)) on_boundary[v] = 1;
  for(const HM::Singular_edge& e : g.edges)
    if(!e.surface) for(int v : e.vertices) ++interior_degree[v];
  std::size_t dangling = 0;
  for(std::size_t v = 0; v < m.points.size(); ++v)
    if(!on_boundary[v] && interior_degree[v] == 1) ++dangling;
  hm_test::report(dangling == 0, "no interior singular polyline ends inside the volume", __FILE__, __LINE__,
                  name + ": " + std::to_string(dangling));
  for(const HM::Singular_polyline& p : g.polylines)
  {
    if(p.surface) continue;
    const int a = p.vertices.front(), b = p.vertices.back();
    const bool ok = p.closed || ((on_boundary[a] || interior_degree[a] != 1) && (on_boundary[b] || interior_degree[b] != 1));
    HM_CHECK(ok);
  }
  // boundary alignment
  hm_test::report(r.field.misalignment_mean_deg <= 1., "mean boundary misalignment <= 1 degree", __FILE__, __LINE__,
                  name + ": " + std::to_string(r.field.misalignment_mean_deg));
  // every frame a rotation
  std::size_t bad = 0;
  for(const Eigen::Matrix3d& F : m.frames)
    if((F.transpose() * F - Eigen::Matrix3d::Identity()).norm() > 1e-9 || F.determinant() < 0) ++bad;
  HM_CHECK_EQ(bad, std::size_t(0));
  const HM::Singularity_counts c = g.counts();
  std::cout << name << ": " << m.cells.size() << " tets, field energy " << r.field.energy << ", misalignment "
            << r.field.misalignment_mean_deg << " deg; " << c.singular_edges << " singular edges (" << c.compound
            << " compound), zigzags " << c.zigzag_inner << "+" << c.zigzag_surface << ", " << g.polylines.size()
            << " polylines, " << g.boundary_vertices.size() << " singular boundary vertices, defect sum " << sum
            << std::endl;
  return r;
}

static std::size_t count_if_edges(const HM::Singularity_graph& g, bool surface)
{
  std::size_t n = 0;
  for(const HM::Singular_edge& e : g.edges) n += e.surface == surface;
  return n;
}

static void test_cube(const HM::Triangle_soup& cube, const std::string& name)
{
  HM::Tetrahedral_mesh m = mesh_of(cube, 0.1);
  Model_checks r = check_model(m, 2, name);
  const HM::Singularity_graph& g = r.graph;
  // zero interior singular edges; the surface singular edges are exactly the feature edges
  HM_CHECK_EQ(count_if_edges(g, false), std::size_t(0));
  HM_CHECK_EQ(count_if_edges(g, true), m.feature_edges.size());
  for(const HM::Singular_edge& e : g.edges)
  {
    HM_CHECK(e.surface && e.admissible && !e.compound && !e.fold);
    HM_CHECK_EQ(e.valence, 1); // convex sharp edge: one hex around it
    HM_CHECK(m.is_feature_edge(e.vertices[0], e.vertices[1]));
    HM_CHECK(e.axis_angle_deg < 1e-3);
  }
  // the 12 box edges, as 12 polylines between the corners
  HM_CHECK_EQ(g.polylines.size(), std::size_t(12));
  // 8 corners with +pi/2, nothing else
  HM_CHECK_EQ(g.boundary_vertices.size(), std::size_t(8));
  for(const HM::Singular_vertex& v : g.boundary_vertices)
  {
    HM_CHECK_EQ(v.quarter_turns, 1);
    HM_CHECK(m.is_feature_corner(v.vertex));
  }
  HM_CHECK(g.zigzags.empty());
  HM_CHECK(r.field.energy < 1e-8);
}

static void test_analytic_shapes()
{
  test_cube(HM::make_cube_surface(), "cube");
  {
    std::mt19937 rng(5);
    HM::Triangle_soup r = HM::make_cube_surface();
    const Eigen::Matrix3d R = random_rotation(rng);
    for(Point_3& p : r.points)
    {
      const Eigen::Vector3d x = R * Eigen::Vector3d(p.x(), p.y(), p.z());
      p = Point_3(x[0], x[1], x[2]);
    }
    test_cube(r, "rotated cube");
  }
  // box with a square hole (genus 1): 24 sharp edges -- the 12 of the box, the 4 walls
  // of the hole (concave: 3 hexes around) and its 8 rims; corners: 8 convex (+1), 8 at
  // the hole (-1: two convex rims and one concave wall); no interior singularity
  {
    HM::Tetrahedral_mesh m = mesh_of(HM::make_box_with_hole_surface(), 0.05);
    Model_checks r = check_model(m, 0, "box-with-hole");
    const HM::Singularity_graph& g = r.graph;
    HM_CHECK_EQ(count_if_edges(g, false), std::size_t(0));
    HM_CHECK_EQ(g.polylines.size(), std::size_t(24));
    std::size_t concave = 0;
    for(const HM::Singular_polyline& p : g.polylines)
    {
      const HM::Singular_edge& e = g.edges[p.edges.front()];
      HM_CHECK(e.surface && e.admissible);
      for(int k : p.edges) HM_CHECK_EQ(g.edges[k].valence, e.valence);
      if(e.valence == 3) ++concave;
      else HM_CHECK_EQ(e.valence, 1);
    }
    HM_CHECK_EQ(concave, std::size_t(4));
    int plus = 0, minus = 0;
    for(const HM::Singular_vertex& v : g.boundary_vertices) (v.quarter_turns == 1 ? plus : minus) += 1;
    HM_CHECK_EQ(plus, 8);
    HM_CHECK_EQ(minus, 8);
    HM_CHECK_EQ(g.boundary_vertices.size(), std::size_t(16));
    // the 24 feature curves, one per sharp edge of the solid, each with one hex count: one
    // hex across the 20 convex ones, three across the hole's walls
    std::size_t curves = 0;
    const std::vector<int> curve = HM::feature_edge_curves(m, &curves);
    HM_CHECK_EQ(curves, std::size_t(24));
    HM_CHECK_EQ(curve.size(), m.feature_edges.size());
    const HM::Curve_hex_counts k = HM::curve_hex_counts(m, g);
    HM_CHECK(k.curves == 24 && k.one == 20 && k.three == 4 && k.two == 0 && k.mixed == 0);
    // a graph without one singular edge of a hole wall: that curve has two hexes across
    // that edge and three across the others, so it switches
    HM::Singularity_graph changed = g;
    for(HM::Singular_edge& e : changed.edges)
      if(e.surface && e.valence == 3) { e = changed.edges.back(); changed.edges.pop_back(); break; }
    const HM::Curve_hex_counts k2 = HM::curve_hex_counts(m, changed);
    HM_CHECK(k2.curves == 24 && k2.one == 20 && k2.three == 3 && k2.mixed == 1);
  }
  // cylinder: the two rims are convex sharp loops; each flat cap carries a cross field
  // aligned with its circle, of total index 1 (a disc): four +1/4 singularities, the
  // ends of four valence-3 lines from cap to cap
  {
    HM::Tetrahedral_mesh m = mesh_of(HM::make_cylinder_surface(), 0.05);
    Model_checks r = check_model(m, 2, "cylinder");
    const HM::Singularity_graph& g = r.graph;
    std::size_t rims = 0, lines = 0;
    for(const HM::Singular_polyline& p : g.polylines)
    {
      if(p.surface)
      {
        ++rims;
        HM_CHECK(p.closed);
        for(int k : p.edges) HM_CHECK(g.edges[k].admissible && g.edges[k].valence == 1);
      }
      else
      {
        ++lines;
        HM_CHECK(!p.closed);
        // valence 3 where the edge runs along the rotation axis (a zigzagging edge across
        // the line has no meaningful valence of its own)
        for(int k : p.edges)
          if(g.edges[k].axis_angle_deg < 45) HM_CHECK_EQ(g.edges[k].valence, 3);
        const Point_3 &a = m.points[p.vertices.front()], &b = m.points[p.vertices.back()];
        HM_CHECK(std::abs(std::abs(a.z() - b.z()) - 1.) < 1e-9); // from one cap to the other
      }
    }
    HM_CHECK_EQ(rims, std::size_t(2));
    HM_CHECK_EQ(lines, std::size_t(4));
    HM_CHECK_EQ(g.boundary_vertices.size(), std::size_t(8));
    for(const HM::Singular_vertex& v : g.boundary_vertices) HM_CHECK_EQ(v.quarter_turns, 1);
  }
  // torus: genus 1, no boundary defect in total
  {
    HM::Tetrahedral_mesh m = mesh_of(HM::make_torus_surface(), 0.03);
    check_model(m, 0, "torus");
  }
}

static void test_models()
{
  for(const char* f : {"sphere", "fandisk"})
  {
    HM::Triangle_soup s = HM::IO::read_surface(data_dir + "/" + f + ".off");
    HM::Tetrahedral_mesh m1 = mesh_of(s, 0.03), m2 = mesh_of(s, 0.03);
    Model_checks a = check_model(m1, 2, f);
    HM::refine_boundary_cells(m2);
    HM::compute_frame_field(m2);
    HM::compute_matchings(m2);
    HM::Singularity_graph b = HM::compute_singularity_graph(m2);
    // determinism: the same frames, the same graph
    HM_CHECK(m1.frames == m2.frames);
    HM_CHECK_EQ(a.graph.counts().compound, b.counts().compound);
    HM_CHECK_EQ(a.graph.counts().zigzag_inner, b.counts().zigzag_inner);
    HM_CHECK_EQ(a.graph.counts().zigzag_surface, b.counts().zigzag_surface);
    HM_CHECK_EQ(a.graph.edges.size(), b.edges.size());
  }
  {
    HM::Tetrahedralization_options o;
    o.repair_surface = true;
    HM::Tetrahedral_mesh m = HM::tetrahedralize(HM::IO::read_surface(data_dir + "/elk.off"), o);
    check_model(m, 0, "elk");
  }
}

// ------------------------------------------------------------ user frames, named parameters, I/O
static void test_user_frames()
{
  HM::Tetrahedral_mesh m = mesh_of(HM::make_cube_surface(), 0.2);
  std::vector<Eigen::Matrix3d> frames(m.cells.size(), Eigen::Matrix3d::Identity());
  HM::compute_frame_field(m, HM::parameters::cell_frames(frames));
  HM_CHECK(m.frames == frames);
  frames[0](0, 0) = 2; // not a rotation
  HM_CHECK_THROWS(HM::set_frame_field(m, frames), HM::INVALID_ARGUMENT);
  frames.pop_back();
  HM_CHECK_THROWS(HM::set_frame_field(m, frames), HM::INVALID_ARGUMENT);
  // file round trip
  HM::compute_frame_field(m, HM::parameters::boundary_weight(50.).number_of_iterations(2));
  HM::IO::write_frame_field("frames_tmp.txt", m);
  HM::Tetrahedral_mesh r = m;
  r.frames.clear();
  HM::IO::read_frame_field("frames_tmp.txt", r);
  double diff = 0;
  for(std::size_t c = 0; c < m.cells.size(); ++c) diff = std::max(diff, (r.frames[c] - m.frames[c]).norm());
  HM_CHECK(diff < 1e-14);
  std::ofstream("frames_bad.txt") << "1 0 0 0 1 0 0 0\n";
  HM_CHECK_THROWS(HM::IO::read_frame_field("frames_bad.txt", r), HM::PARSE_ERROR);
  // the singularity graph file
  HM::compute_matchings(m);
  HM::Singularity_graph g = HM::compute_singularity_graph(m);
  HM::IO::write_singularity_graph("graph_tmp.vtk", m, {{&g, 0}, {&g, 1}});
  std::ifstream in("graph_tmp.vtk");
  std::string all((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  HM_CHECK(all.find("SCALARS stage int 1") != std::string::npos);
  HM_CHECK(all.find("CELLS " + std::to_string(2 * (g.edges.size() + g.boundary_vertices.size()))) != std::string::npos);
  in.close();
  for(const char* f : {"frames_tmp.txt", "frames_bad.txt", "graph_tmp.vtk"}) std::remove(f);
}

// a flat crease whose angle crosses 135 degrees along it is crossed by two hexes along its
// whole length: the field marks it, no edge of it is singular (no switch), and its frames keep
// an axis along the bisector of its two sides
static void test_flat_crease()
{
  // 52 degrees between the normals at x = 0, 32 at x = 1: 42 on average
  HM::Tetrahedral_mesh m = mesh_of(HM::make_ridge_surface(26., 16.), 0.04);
  HM::Frame_field_info info;
  HM::compute_frame_field(m, HM::Frame_field_options(), &info);
  HM_CHECK_EQ(info.two_hex_chains, std::size_t(1));
  HM_CHECK(info.two_hex_feature_edges >= 5);
  HM_CHECK_EQ(info.two_hex_feature_edges, m.two_hex_feature_edges.size());
  for(const auto& e : m.two_hex_feature_edges)
  {
    HM_CHECK(m.is_feature_edge(e[0], e[1]));
    HM_CHECK(std::abs(m.points[e[0]].y()) < 1e-9 && std::abs(m.points[e[1]].y()) < 1e-9);
  }
  HM::compute_matchings(m);
  const HM::Singularity_graph g = HM::compute_singularity_graph(m);
  std::size_t singular_on_ridge = 0;
  for(const HM::Singular_edge& e : g.edges)
    if(e.surface && m.is_two_hex_feature_edge(e.vertices[0], e.vertices[1])) ++singular_on_ridge;
  HM_CHECK_EQ(singular_on_ridge, std::size_t(0));
  HM_CHECK_EQ(HM::curve_hex_counts(m, g).mixed, std::size_t(0));
  // the cells on the ridge alone: an axis within a degree of the bisector (0, 0, 1) of its sides
  std::size_t ridge_cells = 0, off = 0;
  for(std::size_t c = 0; c < m.cells.size(); ++c)
  {
    const auto& t = m.cells[c];
    bool on_ridge = false, on_other = false; // the corners' cells fit the rims too
    for(int i = 0; i < 4; ++i)
      for(int j = i + 1; j < 4; ++j)
      {
        on_ridge = on_ridge || m.is_two_hex_feature_edge(t[i], t[j]);
        on_other = on_other || (m.is_feature_edge(t[i], t[j]) && !m.is_two_hex_feature_edge(t[i], t[j]));
      }
    if(!on_ridge || on_other) continue;
    ++ridge_cells;
    const double best = m.frames[c].row(2).cwiseAbs().maxCoeff(); // |z| of the axis closest to z
    if(best < std::cos(CGAL_PI / 180.)) ++off;
  }
  HM_CHECK(ridge_cells > 0);
  HM_CHECK_EQ(off, std::size_t(0));
  // the Medit file gives the two-hex edges reference 2, the other feature edges 1
  {
    const std::string file = "test_flat_crease.tets.mesh";
    HM::IO::write_tetrahedral_mesh(file, m);
    std::ifstream in(file);
    std::string word;
    while(in >> word && word != "Edges") {}
    std::size_t count = 0, twos = 0, bad = 0;
    in >> count;
    for(std::size_t k = 0; k < count; ++k)
    {
      int a, b, ref;
      in >> a >> b >> ref;
      twos += ref == 2;
      bad += (ref == 2) != m.is_two_hex_feature_edge(a - 1, b - 1);
    }
    HM_CHECK_EQ(count, m.feature_edges.size());
    HM_CHECK_EQ(twos, m.two_hex_feature_edges.size());
    HM_CHECK_EQ(bad, std::size_t(0));
    std::remove(file.c_str());
  }
  // off, nothing is marked, and the closest frames switch along this ridge: the geometry is
  // one the rule must change, or the checks above would prove nothing
  HM::Tetrahedral_mesh plain = mesh_of(HM::make_ridge_surface(26., 16.), 0.04);
  HM::Frame_field_options o;
  o.two_hex_flat_chains = false;
  HM::compute_frame_field(plain, o);
  HM::compute_matchings(plain);
  HM_CHECK(plain.two_hex_feature_edges.empty());
  const std::size_t plain_switching = HM::curve_hex_counts(plain, HM::compute_singularity_graph(plain)).mixed;
  HM_CHECK(plain_switching > 0);
  const HM::Curve_hex_counts k = HM::curve_hex_counts(m, g);
  std::cout << "ridge: " << m.cells.size() << " tets, " << info.two_hex_feature_edges << " two-hex edges, curves "
            << k.one << " / " << k.two << " / " << k.three << " / " << k.mixed << "; without the rule "
            << plain_switching << " switching" << std::endl;
}

// The first diffusion length: a third of the inscribed radius (the largest distance from the
// boundary to a vertex along the tet edges), at most a tenth of the diagonal
static void test_first_diffusion_length()
{
  // the cube [0,8]^3 of Kuhn tets: its centre vertex is 4 edges of length 1 from a face
  HM::Tetrahedral_mesh cube = hm_test::kuhn_cube(8);
  HM::Frame_field_info info;
  HM::compute_frame_field(cube, HM::Frame_field_options(), &info);
  const double diagonal = 8 * std::sqrt(3.);
  HM_CHECK(std::abs(info.inscribed_radius - 4 / diagonal) < 1e-12);
  HM_CHECK(std::abs(info.first_diffusion_length - 0.34 * 4 / diagonal) < 1e-12);
  // the torus's tube (radius 0.4 of a diagonal of 4.04): well below a tenth
  HM::Tetrahedral_mesh torus = mesh_of(HM::make_torus_surface(), 0.04);
  HM::compute_frame_field(torus, HM::Frame_field_options(), &info);
  std::cout << "first diffusion length: cube " << 0.34 * 4 / diagonal << ", torus " << info.first_diffusion_length
            << " (inscribed radius " << info.inscribed_radius << ")" << std::endl;
  HM_CHECK(info.inscribed_radius > 0.06 && info.inscribed_radius < 0.11);
  HM_CHECK(std::abs(info.first_diffusion_length - 0.34 * info.inscribed_radius) < 1e-12);
  // 0: a tenth of the diagonal, whatever the shape; a negative fraction is refused
  HM::Frame_field_options tenth;
  tenth.diffusion_start = 0;
  HM::compute_frame_field(torus, tenth, &info);
  HM_CHECK(std::abs(info.first_diffusion_length - 0.1) < 1e-12);
  HM::Frame_field_options bad;
  bad.diffusion_start = -1;
  HM_CHECK_THROWS(HM::compute_frame_field(torus, bad, &info), HM::INVALID_ARGUMENT);
}

int main()
{
  test_spherical_harmonics();
  test_conventions();
  test_analytic_shapes();
  test_models();
  test_user_frames();
  test_flat_crease();
  test_first_diffusion_length();
  return hm_test::finish("test_frame_field");
}

// Tests of the singularity correction: the atomic operation as a property,
// hand-built configurations (a zigzag staircase, two crossing sheets that make a compound
// edge, a compound loop that cannot be split, a line arching under the surface), the
// corrected models, operation counts, and
// the singularity graph update the fix steps use (against whole builds).

#include "test_meshes.h"
#include "test_support.h"

#include <CGAL/Hexahedral_meshing/singularity_correction.h>
#include <CGAL/Hexahedral_meshing/singularity_graph.h>
#include <CGAL/Hexahedral_meshing/integer_grid_map.h>
#include <CGAL/Hexahedral_meshing/frame_field.h>
#include <CGAL/Hexahedral_meshing/local_refinement.h>
#include <CGAL/Hexahedral_meshing/tetrahedralize.h>
#include "analytic_shapes.h"
#include <CGAL/Hexahedral_meshing/IO/surface_io.h>

#include <Eigen/Geometry>

#include <map>
#include <random>
#include <set>

namespace HM = CGAL::Hexahedral_meshing;
typedef HM::Octahedral_group G;
typedef HM::Point_3 Point_3;

static const std::string data_dir = HM_DATA_DIR;

using hm_test::kuhn_cube;
using hm_test::random_rotation;

// the interior facets on the plane level(p) = 0 (exactly) whose centroid passes `inside`,
// each seen from its cell on the side level < 0
template <typename Level, typename Inside>
static std::vector<std::pair<int, int> > level_facets(const HM::Tetrahedral_mesh& m, Level level, Inside inside)
{
  std::vector<std::pair<int, int> > out;
  for(std::size_t c = 0; c < m.cells.size(); ++c)
    for(int i = 0; i < 4; ++i)
    {
      if(m.neighbors[c][i] < 0) continue;
      const std::array<int, 3> f = m.facet(int(c), i);
      bool on = true;
      double centroid[3] = {0, 0, 0};
      for(int v : f)
      {
        on = on && level(m.points[v]) == 0;
        for(int d = 0; d < 3; ++d) centroid[d] += m.points[v][d] / 3;
      }
      if(!on || level(m.points[m.cells[c][i]]) > 0) continue; // the opposite vertex below
      if(inside(centroid)) out.push_back({int(c), i});
    }
  return out;
}

// the same on the plane coordinate `axis` = `value`
template <typename Inside>
static std::vector<std::pair<int, int> > plane_facets(const HM::Tetrahedral_mesh& m, int axis, double value, Inside inside)
{
  return level_facets(m, [axis, value](const HM::Point_3& p) { return p[axis] - value; }, inside);
}

static std::map<std::pair<int, int>, G::Element> all_edge_types(const HM::Tetrahedral_mesh& m)
{
  std::map<std::pair<int, int>, G::Element> t;
  static const int ce[6][2] = {{0, 1}, {0, 2}, {0, 3}, {1, 2}, {1, 3}, {2, 3}};
  for(std::size_t c = 0; c < m.cells.size(); ++c)
    for(const auto& e : ce)
    {
      int a = m.cells[c][e[0]], b = m.cells[c][e[1]];
      if(a > b) std::swap(a, b);
      if(!t.count({a, b})) t[{a, b}] = HM::edge_type(m, a, b, int(c));
    }
  return t;
}

// ------------------------------------------------------------ the atomic operation
static void test_atomic_operation()
{
  HM::Tetrahedral_mesh m = HM::tetrahedralize(HM::make_cube_surface(), HM::parameters::tet_size(0.2));
  std::mt19937 rng(17);
  m.frames.resize(m.cells.size());
  for(auto& F : m.frames) F = random_rotation(rng);
  HM::compute_matchings(m);
  // random matchings too: the property must hold whatever they are
  std::uniform_int_distribution<int> g24(0, 23);
  for(std::size_t c = 0; c < m.cells.size(); ++c)
    for(int i = 0; i < 4; ++i)
      if(m.neighbors[c][i] < 0 || m.neighbors[c][i] > int(c)) m.set_matching(int(c), i, G::Element(g24(rng)));
  int bad_facet_edges = 0, bad_other_edges = 0, trials = 0, boundary_trials = 0, surface_edges = 0, gauge_changes = 0;
  for(int trial = 0; trial < 60; ++trial)
  {
    std::uniform_int_distribution<int> pc(0, int(m.cells.size()) - 1), pf(0, 3);
    int c = pc(rng), i = pf(rng);
    if(trial % 3 == 0) // make sure boundary facets are tried
      for(int k = 0; k < 4; ++k)
        if(m.neighbors[c][k] < 0) i = k;
    const G::Element Q = G::Element(1 + g24(rng) % 23);
    const auto before = all_edge_types(m);
    const std::array<int, 3> f = m.facet(c, i);
    G::Element facet_before[3];
    for(int k = 0; k < 3; ++k) facet_before[k] = HM::edge_type(m, f[k], f[(k + 1) % 3], c);
    HM::apply_facet_transformation(m, c, i, Q);
    for(int k = 0; k < 3; ++k)
    {
      const G::Element after = HM::edge_type(m, f[k], f[(k + 1) % 3], c), rule = G::product(Q, facet_before[k]);
      HM::Singular_edge e;
      bool surface = false;
      HM::internal::classify_edge(m, std::min(f[k], f[(k + 1) % 3]), std::max(f[k], f[(k + 1) % 3]), c, e, &surface);
      if(!surface)
      {
        if(after != rule) ++bad_facet_edges;
        continue;
      }
      // a surface edge: the same up to the closing transition outside, a rotation about
      // the normal axis (the gauge the type takes at its best), so about one coordinate
      // axis; and that choice never leaves it compound (flat, sharp or fold only)
      const G::Element Z = G::product(G::inverse(rule), after);
      const G::Class k_z = G::class_of(Z);
      if(k_z != G::IDENTITY && k_z != G::AXIS_QUARTER_TURN && k_z != G::AXIS_HALF_TURN) ++bad_facet_edges;
      if(e.compound) ++bad_facet_edges;
      ++surface_edges;
      gauge_changes += Z != G::identity;
    }
    const auto after = all_edge_types(m);
    for(const auto& e : before)
    {
      bool in_facet = false;
      for(int k = 0; k < 3; ++k)
        if(std::minmax(f[k], f[(k + 1) % 3]) == std::minmax(e.first.first, e.first.second)) in_facet = true;
      if(!in_facet && after.at(e.first) != e.second) ++bad_other_edges;
    }
    ++trials;
    boundary_trials += m.neighbors[c][i] < 0;
  }
  HM_CHECK_EQ(bad_facet_edges, 0);
  HM_CHECK_EQ(bad_other_edges, 0);
  HM_CHECK(boundary_trials > 5 && trials - boundary_trials > 5);
  // random frames: the best closing transition often differs from the one before
  HM_CHECK(surface_edges > 20 && gauge_changes > 0);
  std::cout << "atomic operation: " << trials << " trials, " << surface_edges << " surface edges ("
            << gauge_changes << " closed by another transition)" << std::endl;
}

// The type of a surface edge does not depend on how the boundary frames turn about their
// normals: the map constrains only the normal coordinate of a boundary facet.  A frame
// turned by 50 degrees about its facet's normal (matchings kept) would, with the closing
// transition read from the frames, make its facet's edges quarter turns about the normal
// (compound) and its vertices a +1/-1 pair of defects.
static void test_surface_gauge()
{
  HM::Tetrahedral_mesh m = HM::tetrahedralize(HM::make_cube_surface(), HM::parameters::tet_size(0.1));
  HM::compute_frame_field(m);
  HM::compute_matchings(m);
  const HM::Singularity_graph before = HM::compute_singularity_graph(m);
  std::vector<char> on_feature(m.points.size(), 0);
  for(const auto& e : m.feature_edges) on_feature[e[0]] = on_feature[e[1]] = 1;
  int turned = 0;
  for(std::size_t c = 0; c < m.cells.size() && turned < 3; ++c)
  {
    int boundary = -1, n = 0;
    for(int i = 0; i < 4; ++i)
      if(m.neighbors[c][i] < 0) { boundary = i; ++n; }
    if(n != 1) continue;
    const std::array<int, 3> f = m.facet(int(c), boundary);
    if(on_feature[f[0]] || on_feature[f[1]] || on_feature[f[2]]) continue;
    auto at = [&](int v) { return Eigen::Vector3d(m.points[v].x(), m.points[v].y(), m.points[v].z()); };
    const Eigen::Vector3d normal = (at(f[1]) - at(f[0])).cross(at(f[2]) - at(f[0])).normalized();
    m.frames[c] = Eigen::AngleAxisd(50. * CGAL_PI / 180., normal).toRotationMatrix() * m.frames[c];
    ++turned;
    c += 50; // far apart
  }
  HM_CHECK_EQ(turned, 3);
  const HM::Singularity_graph after = HM::compute_singularity_graph(m);
  HM_CHECK_EQ(after.edges.size(), before.edges.size());
  for(std::size_t k = 0; k < std::min(after.edges.size(), before.edges.size()); ++k)
  {
    HM_CHECK(after.edges[k].vertices == before.edges[k].vertices);
    HM_CHECK_EQ(int(after.edges[k].type), int(before.edges[k].type));
  }
  HM_CHECK_EQ(after.boundary_vertices.size(), before.boundary_vertices.size());
  for(std::size_t k = 0; k < std::min(after.boundary_vertices.size(), before.boundary_vertices.size()); ++k)
  {
    HM_CHECK_EQ(after.boundary_vertices[k].vertex, before.boundary_vertices[k].vertex);
    HM_CHECK_EQ(after.boundary_vertices[k].quarter_turns, before.boundary_vertices[k].quarter_turns);
  }
  HM_CHECK_EQ(after.counts().compound, 0L);
  HM_CHECK_EQ(after.defect_mismatches, std::size_t(0));
}

static bool all_cells_positive(const HM::Tetrahedral_mesh& m)
{
  for(const auto& t : m.cells)
    if(CGAL::orientation(m.points[t[0]], m.points[t[1]], m.points[t[2]], m.points[t[3]]) != CGAL::POSITIVE) return false;
  return true;
}

// removes zigzag z of t by hand: the atomic operation with X^-1 (read counter-clockwise)
// on its facet must make both of its edges regular.  Returns whether p -> x runs
// counter-clockwise in the facet; X is the type of both edges before.
static bool remove_zigzag_by_hand(HM::Tetrahedral_mesh& t, const HM::Zigzag& z, G::Element& X)
{
  const int p = z.path[0], x = z.path[1], q = z.path[2], c = z.cell;
  X = HM::edge_type(t, p, x, c);
  HM_CHECK(X != G::identity && X == HM::edge_type(t, x, q, c));
  const std::array<int, 3> f = t.facet(c, z.facet);
  const bool ccw = (f[0] == p && f[1] == x) || (f[1] == p && f[2] == x) || (f[2] == p && f[0] == x);
  HM::apply_facet_transformation(t, c, z.facet, ccw ? G::inverse(X) : X);
  HM_CHECK_EQ(int(HM::edge_type(t, p, x, c)), 0);
  HM_CHECK_EQ(int(HM::edge_type(t, x, q, c)), 0);
  return ccw;
}

// ------------------------------------------------------------ hand-built configurations
static void test_zigzag_staircase()
{
  // a sheet of quarter turns on the plane z = 2 over an L of three unit squares of a 6x6
  // grid: its boundary is a simple singular loop along grid lines; at its convex corners
  // two boundary edges lie in one triangle -- zigzags, straightened onto the diagonals
  HM::Tetrahedral_mesh m = kuhn_cube(6);
  const auto sheet = plane_facets(m, 2, 3., [](const double* c) {
    const int i = int(std::floor(c[0])), j = int(std::floor(c[1]));
    return (i == 2 && j == 2) || (i == 3 && j == 2) || (i == 2 && j == 3);
  });
  HM_CHECK_EQ(sheet.size(), std::size_t(6));
  const G::Element Q = G::rotation_about_axis(2, 1);
  for(const auto& f : sheet) HM::apply_facet_transformation(m, f.first, f.second, Q);
  const HM::Singularity_graph before = HM::compute_singularity_graph(m);
  // (the cube's own sharp edges are surface singular edges: not part of this)
  std::size_t interior_before = 0;
  for(const HM::Singular_edge& e : before.edges)
    if(!e.surface)
    {
      ++interior_before;
      for(int v : e.vertices) HM_CHECK_EQ(m.points[v].z(), 3.); // the loop, in the plane
    }
  HM_CHECK_EQ(interior_before, std::size_t(8)); // the perimeter of the L
  HM_CHECK(before.counts().zigzag_inner > 0);
  HM_CHECK_EQ(before.counts().compound, 0L);
  // one removal by hand: the zigzag p -> x -> q of type X is straightened onto p-q, which
  // gets X^-1 Y (Y its old type)
  {
    HM::Tetrahedral_mesh t = m;
    const HM::Zigzag& z = before.zigzags.front();
    const int p = z.path[0], q = z.path[2], c = z.cell;
    const G::Element Y = HM::edge_type(t, q, p, c);
    G::Element X;
    const bool ccw = remove_zigzag_by_hand(t, z, X);
    // read counter-clockwise, q -> p changes by the same element X^-1
    if(ccw) HM_CHECK_EQ(int(HM::edge_type(t, q, p, c)), int(G::product(G::inverse(X), Y)));
    else HM_CHECK_EQ(int(HM::edge_type(t, p, q, c)), int(G::product(X, G::inverse(Y))));
  }
  const std::size_t ops = HM::remove_zigzags(m);
  const HM::Singularity_graph after = HM::compute_singularity_graph(m);
  HM_CHECK_EQ(after.counts().zigzag_inner + after.counts().zigzag_surface, 0L);
  HM_CHECK(ops > 0 && ops <= interior_before); // every step removes at least one singular edge
  // the loop bounded a disc of facets in a regular field: cutting its corners one zigzag
  // after the other removes it entirely; the cube's sharp edges are untouched
  std::size_t interior_after = 0;
  for(const HM::Singular_edge& e : after.edges) interior_after += !e.surface;
  HM_CHECK_EQ(interior_after, std::size_t(0));
  HM_CHECK_EQ(after.edges.size(), before.edges.size() - interior_before);
}

static void test_crossing_sheets()
{
  // quarter turns about z on z = 2 (x < 2) and about x on x = 2 (z < 2): along the line
  // x = z = 2 both boundaries meet, the edges there get a body-diagonal (compound) type;
  // the compound polyline ends at nodes with admissible edges, so it can be split
  HM::Tetrahedral_mesh m = kuhn_cube(4);
  const auto a = plane_facets(m, 2, 2., [](const double* c) { return c[0] > 0 && c[0] < 2 && c[1] > 1 && c[1] < 3; });
  const auto b = plane_facets(m, 0, 2., [](const double* c) { return c[2] > 0 && c[2] < 2 && c[1] > 1 && c[1] < 3; });
  for(const auto& f : a) HM::apply_facet_transformation(m, f.first, f.second, G::rotation_about_axis(2, 1));
  for(const auto& f : b) HM::apply_facet_transformation(m, f.first, f.second, G::rotation_about_axis(0, 1));
  const HM::Singularity_graph before = HM::compute_singularity_graph(m);
  const long compound_before = before.counts().compound;
  HM_CHECK(compound_before > 0);
  const std::size_t cells_before = m.cells.size();
  HM::Correction_options o;
  o.resmooth = false; // frames are not part of this configuration
  HM::Correction_info info;
  const HM::Singularity_graph after = HM::correct_singularities(m, o, &info);
  HM_CHECK_EQ(after.counts().compound, 0L);
  HM_CHECK_EQ(after.counts().zigzag_inner + after.counts().zigzag_surface, 0L);
  HM_CHECK(info.compound_splits > 0 && info.compound_splits <= compound_before);
  HM_CHECK_EQ(long(m.cells.size() - cells_before), info.cells_added);
  HM_CHECK(HM::check_tetrahedral_mesh(m).valid);
  HM_CHECK(all_cells_positive(m));
  // the singularities did not vanish: admissible lines are left
  HM_CHECK(!after.edges.empty());
}

static void test_mixed_zigzag()
{
  // a sheet of quarter turns on one unit square of the plane z = 2 that touches the face
  // x = 0: its loop runs inside and, for one edge, on the flat face.  At a corner on the
  // face an interior edge and that surface edge (no feature) lie in one facet with equal
  // types: a mixed zigzag, removed like the others, after which nothing of the loop is left
  HM::Tetrahedral_mesh m = kuhn_cube(4);
  const std::size_t sharp_edges = HM::compute_singularity_graph(m).edges.size(); // the cube's own
  const auto sheet = plane_facets(m, 2, 2., [](const double* c) { return c[0] < 1 && c[1] > 1 && c[1] < 2; });
  HM_CHECK_EQ(sheet.size(), std::size_t(2));
  for(const auto& f : sheet) HM::apply_facet_transformation(m, f.first, f.second, G::rotation_about_axis(2, 1));
  const HM::Singularity_graph before = HM::compute_singularity_graph(m);
  long mixed = 0, smooth_surface = 0;
  for(const HM::Zigzag& z : before.zigzags) mixed += z.mixed;
  for(const HM::Singular_edge& e : before.edges)
    smooth_surface += e.surface && !m.is_feature_edge(e.vertices[0], e.vertices[1]);
  HM_CHECK_EQ(smooth_surface, 1L);
  HM_CHECK(mixed > 0);
  // the mixed one removed by hand: the atomic operation on its (interior) facet makes the
  // interior edge and the surface edge regular together
  for(const HM::Zigzag& z : before.zigzags)
  {
    if(!z.mixed) continue;
    HM::Tetrahedral_mesh t = m;
    HM_CHECK(t.neighbors[z.cell][z.facet] >= 0);
    HM_CHECK(before.edges[z.edges[0]].surface != before.edges[z.edges[1]].surface);
    G::Element X;
    remove_zigzag_by_hand(t, z, X);
    long smooth_left = 0;
    for(const HM::Singular_edge& e : HM::compute_singularity_graph(t).edges)
      smooth_left += e.surface && !t.is_feature_edge(e.vertices[0], e.vertices[1]);
    HM_CHECK_EQ(smooth_left, 0L);
  }
  HM_CHECK(HM::remove_zigzags(m) > 0);
  const HM::Singularity_graph after = HM::compute_singularity_graph(m);
  HM_CHECK_EQ(after.counts().zigzag_inner + after.counts().zigzag_surface, 0L);
  HM_CHECK_EQ(after.edges.size(), sharp_edges);
}

static void test_lift()
{
  // a sheet of quarter turns about z on the plane z = 2 over the block [1,2]x[1,3] and the
  // triangle (0,2) (1,2) (1,3): its loop passes through the vertex (0,2,2) of the flat face
  // x = 0 with two interior edges, its axis along the face.  The lift moves it off.
  HM::Tetrahedral_mesh m = kuhn_cube(4);
  const auto sheet = plane_facets(m, 2, 2., [](const double* c) {
    return (c[0] > 1 && c[0] < 2 && c[1] > 1 && c[1] < 3) || (c[0] < 1 && c[1] > 2 && c[1] < 3 && c[0] > c[1] - 2);
  });
  HM_CHECK_EQ(sheet.size(), std::size_t(5));
  for(const auto& f : sheet) HM::apply_facet_transformation(m, f.first, f.second, G::rotation_about_axis(2, 1));
  const std::vector<char> boundary = HM::internal::boundary_vertex_flags(m);
  auto touching = [&](const HM::Singularity_graph& g) {
    std::map<int, int> n; // boundary vertex -> interior singular edges at it
    for(const HM::Singular_edge& e : g.edges)
      if(!e.surface)
        for(int v : e.vertices)
          if(v < int(boundary.size()) && boundary[v]) ++n[v];
    return n;
  };
  const HM::Singularity_graph before = HM::compute_singularity_graph(m);
  const auto touch_before = touching(before);
  HM_CHECK_EQ(touch_before.size(), std::size_t(1));
  if(!touch_before.empty())
  {
    const int x = touch_before.begin()->first;
    HM_CHECK_EQ(touch_before.begin()->second, 2);
    HM_CHECK(m.points[x] == HM::Point_3(0, 2, 2));
  }
  long interior_before = 0;
  for(const HM::Singular_edge& e : before.edges) interior_before += !e.surface;
  const std::size_t cells_before = m.cells.size();
  const std::size_t lifts = HM::lift_singular_lines(m);
  const HM::Singularity_graph after = HM::compute_singularity_graph(m);
  HM_CHECK_EQ(lifts, std::size_t(1));
  HM_CHECK(touching(after).empty()); // no interior singular edge at a boundary vertex
  HM_CHECK_EQ(after.counts().compound, 0L);
  HM_CHECK_EQ(after.total_quarter_turns, before.total_quarter_turns);
  // x, p and q span a facet (the triangle's), so the sweep is that facet alone: the loop
  // becomes the block's perimeter, one edge shorter, and stays off the face x = 0
  long interior_after = 0;
  for(const HM::Singular_edge& e : after.edges)
    if(!e.surface)
    {
      ++interior_after;
      for(int v : e.vertices) HM_CHECK(m.points[v].x() >= 1. && m.points[v].z() == 2.);
    }
  HM_CHECK_EQ(interior_after, interior_before - 1);
  HM_CHECK(HM::check_tetrahedral_mesh(m).valid);
  HM_CHECK(all_cells_positive(m));
  std::cout << "lift: " << interior_before << " -> " << interior_after << " interior singular edges, +"
            << m.cells.size() - cells_before << " cells" << std::endl;
  // nothing left to lift: a second call changes nothing
  HM_CHECK_EQ(HM::lift_singular_lines(m), std::size_t(0));
}

// A sheet of quarter turns about z on the diagonal plane x = y between the cube's edge
// x = y = 0 and x = y = 1, for 1 <= z <= 3: its loop is an interior line (1,1,z) one layer
// from the faces x = 0 and y = 0, axis z along it, joined at z = 1 and z = 3 to the edge
// (a feature, whose type changes there) with its axis along both faces.  In the map the
// line would lie on that edge in parameter space; the drop puts it on a face.
static void test_drop_tangent_lines()
{
  HM::Tetrahedral_mesh m = kuhn_cube(4);
  // the facets of x = y, seen from the side x < y
  const auto sheet = level_facets(m, [](const HM::Point_3& p) { return p.x() - p.y(); },
                                  [](const double* c) { return c[0] < 1 && c[2] > 1 && c[2] < 3; });
  HM_CHECK(!sheet.empty());
  for(const auto& f : sheet) HM::apply_facet_transformation(m, f.first, f.second, G::rotation_about_axis(2, 1));
  const std::vector<char> boundary = HM::internal::boundary_vertex_flags(m);
  auto interior_edges = [&](const HM::Singularity_graph& g) {
    long n = 0;
    for(const HM::Singular_edge& e : g.edges) n += !e.surface;
    return n;
  };
  const HM::Singularity_graph before = HM::compute_singularity_graph(m);
  HM_CHECK(interior_edges(before) > 0);
  HM_CHECK_EQ(before.counts().compound, 0L);
  // the configuration: the interior edges within one layer of the edge, an end on it
  const std::vector<char> proper = HM::internal::proper_line_ends(m, before);
  bool tangent_end = false;
  for(const HM::Singular_edge& e : before.edges)
    if(!e.surface)
      for(int v : e.vertices)
      {
        HM_CHECK(m.points[v].x() <= 1. && m.points[v].y() <= 1.);
        tangent_end = tangent_end || (boundary[v] && !proper[v]);
      }
  HM_CHECK(tangent_end);
  HM::Map_options mo;
  mo.hex_edge_length = 1.;
  HM::Map_info map_before, map_after;
  HM::compute_integer_grid_map(m, before, mo, &map_before);
  const std::size_t drops = HM::drop_tangent_lines(m);
  const HM::Singularity_graph after = HM::compute_singularity_graph(m);
  HM::compute_integer_grid_map(m, after, mo, &map_after);
  std::cout << "drop: map pinned cells " << map_before.pinned_cells << " -> " << map_after.pinned_cells
            << ", flipped after rounding " << map_before.flipped_cells << " -> " << map_after.flipped_cells << std::endl;
  HM_CHECK(map_before.pinned_cells > 0);
  HM_CHECK_EQ(map_after.pinned_cells, 0L);
  std::cout << "drop: " << interior_edges(before) << " -> " << interior_edges(after) << " interior singular edges, "
            << drops << " vertices moved" << std::endl;
  HM_CHECK(drops > 0);
  HM_CHECK_EQ(interior_edges(after), 0L); // the whole line is on the face
  HM_CHECK_EQ(after.counts().compound, 0L);
  HM_CHECK_EQ(after.total_quarter_turns, before.total_quarter_turns);
  for(const HM::Singular_edge& e : after.edges)
    for(int v : e.vertices) HM_CHECK(boundary[v]);
  HM_CHECK(HM::check_tetrahedral_mesh(m).valid);
  HM_CHECK(all_cells_positive(m));
  HM_CHECK_EQ(HM::drop_tangent_lines(m), std::size_t(0)); // nothing left to drop
}

// An arch: the frames of the bottom layer of cells (0 <= z <= 1) turn about z, the normal of
// the face z = 0, as a cross field with a +1/4 and a -1/4 singularity near (3, 4) and
// (5, 4); above, they are constant.  So two lines leave the face z = 0 along its normal at
// the two singularities and join one layer up, where they run across their axis: one line
// whose two surface ends have opposite quarter turns, which no hex mesh has (a valence-3 line
// ends at two valence-3 surface vertices).  The drop puts it on the face, where the pair
// cancels.
static void test_surface_arch()
{
  HM::Tetrahedral_mesh m = kuhn_cube(8);
  for(std::size_t c = 0; c < m.cells.size(); ++c)
  {
    double x = 0, y = 0, z = 0;
    for(int v : m.cells[c]) { x += m.points[v].x() / 4; y += m.points[v].y() / 4; z += m.points[v].z() / 4; }
    if(z > 1) continue;
    const double theta = 0.25 * (std::atan2(y - 4.4, x - 3.3) - std::atan2(y - 4.4, x - 4.7));
    m.frames[c] = Eigen::AngleAxisd(theta, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  }
  HM::compute_matchings(m);
  const std::vector<char> boundary = HM::internal::boundary_vertex_flags(m);
  const HM::Singularity_graph before = HM::compute_singularity_graph(m);
  long interior_before = 0;
  for(const HM::Singular_edge& e : before.edges) interior_before += !e.surface;
  // the lines whose two ends are singular boundary vertices of opposite quarter turns
  auto opposite_ends = [&](const HM::Singularity_graph& g) {
    std::map<int, int> turns;
    for(const HM::Singular_vertex& v : g.boundary_vertices) turns[v.vertex] = v.quarter_turns;
    long n = 0;
    for(const HM::Singular_polyline& pl : g.polylines)
    {
      const int a = pl.vertices.front(), b = pl.vertices.back();
      n += !pl.surface && !pl.closed && boundary[a] && boundary[b] && turns.count(a) && turns.count(b) && turns[a] == -turns[b];
    }
    return n;
  };
  HM_CHECK_EQ(opposite_ends(before), 1L);
  HM_CHECK(interior_before > 0);
  HM_CHECK_EQ(before.counts().compound, 0L);
  HM::Map_options mo;
  mo.hex_edge_length = 2.;
  HM::Map_info map_before, map_after;
  HM::compute_integer_grid_map(m, before, mo, &map_before);
  HM_CHECK(map_before.flipped_cells_continuous > 0); // the map folds around the arch
  const std::size_t drops = HM::drop_tangent_lines(m);
  const HM::Singularity_graph after = HM::compute_singularity_graph(m);
  HM::compute_integer_grid_map(m, after, mo, &map_after);
  long interior_after = 0;
  for(const HM::Singular_edge& e : after.edges) interior_after += !e.surface;
  std::cout << "arch: " << drops << " vertices moved, interior singular edges " << interior_before << " -> "
            << interior_after << ", singular boundary vertices " << before.boundary_vertices.size() << " -> "
            << after.boundary_vertices.size() << ", flipped cells of the continuous map "
            << map_before.flipped_cells_continuous << " -> " << map_after.flipped_cells_continuous << std::endl;
  HM_CHECK(drops > 0);
  HM_CHECK_EQ(opposite_ends(after), 0L);
  HM_CHECK_EQ(interior_after, 0L);
  // the pair cancelled: the cube's eight corners are the only singular boundary vertices
  HM_CHECK_EQ(after.boundary_vertices.size(), std::size_t(8));
  for(const HM::Singular_vertex& v : after.boundary_vertices)
    for(int d = 0; d < 3; ++d) HM_CHECK(m.points[v.vertex][d] == 0. || m.points[v.vertex][d] == 8.);
  HM_CHECK_EQ(after.total_quarter_turns, before.total_quarter_turns);
  HM_CHECK_EQ(after.counts().compound, 0L);
  HM_CHECK_EQ(map_after.pinned_cells, 0L);
  HM_CHECK_EQ(map_after.flipped_cells_continuous, 0L);
  HM_CHECK_EQ(map_after.flipped_cells, 0L);
  HM_CHECK(HM::check_tetrahedral_mesh(m).valid);
  HM_CHECK(all_cells_positive(m));
  HM_CHECK_EQ(HM::drop_tangent_lines(m), std::size_t(0)); // nothing left to drop
}

// The corpus model `handle` (a smooth genus-1 solid) gets fields whose line network has a
// node on a smooth boundary vertex (two or more lines end there), which ties the lines to
// that boundary plane in the map.  The correction moves such nodes one layer inward: afterwards no
// boundary vertex off the features has two interior singular edges, each former node keeps
// one edge to the surface with its axis along it, and the boundary defects are unchanged.
static void test_push_nodes()
{
  const HM::Triangle_soup handle = HM::IO::read_surface(data_dir + "/corpus/handle.off");
  double size = 0;
  auto prepare = [&]() {
    HM::Tetrahedral_mesh m = HM::tetrahedralize(handle, HM::parameters::tet_size(size));
    HM::refine_boundary_cells(m);
    HM::compute_frame_field(m);
    HM::compute_matchings(m);
    return m;
  };
  // boundary vertices other than corners (smooth ones and those on a feature curve)
  auto nodes_on_surface = [](const HM::Tetrahedral_mesh& m, const HM::Singularity_graph& g) {
    const std::vector<char> boundary = HM::internal::boundary_vertex_flags(m);
    std::map<int, std::vector<const HM::Singular_edge*> > at;
    for(const HM::Singular_edge& e : g.edges)
      if(!e.surface)
        for(int v : e.vertices)
          if(boundary[v] && !m.is_feature_corner(v)) at[v].push_back(&e);
    return at;
  };
  HM::Correction_options off;
  off.push_nodes = false;
  // the first of a few tet sizes whose field has such a node
  std::vector<int> nodes;
  HM::Singularity_graph g0;
  for(double s : {0.03, 0.025, 0.035, 0.04, 0.02})
  {
    size = s;
    HM::Tetrahedral_mesh m0 = prepare();
    g0 = HM::correct_singularities(m0, off);
    for(const auto& v : nodes_on_surface(m0, g0))
      if(v.second.size() >= 2) nodes.push_back(v.first);
    if(!nodes.empty()) break;
  }
  HM::Tetrahedral_mesh m1 = prepare();
  HM::Correction_info info;
  const HM::Singularity_graph g1 = HM::correct_singularities(m1, HM::Correction_options(), &info);
  {
    // with named parameters: the same correction
    HM::Tetrahedral_mesh m2 = prepare();
    HM::Correction_info info2;
    const HM::Singularity_graph g2 =
      HM::correct_singularities(m2, HM::parameters::correction_options(HM::Correction_options()).stage_info(&info2));
    HM_CHECK(m2.matchings == m1.matchings && g2.edges.size() == g1.edges.size() && info2.node_pushes == info.node_pushes);
  }
  std::cout << "push nodes: tet size " << size << ", " << nodes.size() << " nodes on the surface without the push, "
            << info.node_pushes << " pushes" << std::endl;
  HM_CHECK(!nodes.empty()); // the configuration the test is about
  HM_CHECK(info.node_pushes >= long(nodes.size()));
  HM_CHECK_EQ(info.after.compound, 0L);
  HM_CHECK_EQ(g1.total_quarter_turns, g0.total_quarter_turns);
  const auto at = nodes_on_surface(m1, g1);
  for(const auto& v : at) HM_CHECK_EQ(v.second.size(), std::size_t(1));
  // vertices keep their indices (refinement only appends): each former node is now off
  // the lines (two lines that only met there, now joined inside) or the surface end of one
  // line, whose axis runs along its edge
  for(int x : nodes)
  {
    const auto it = at.find(x);
    if(it == at.end()) continue;
    const HM::Singular_edge& e = *it->second.front();
    HM_CHECK(e.admissible);
    HM_CHECK(e.axis_angle_deg < 45);
  }
  HM_CHECK(HM::check_tetrahedral_mesh(m1).valid);
  HM_CHECK(all_cells_positive(m1));
}

static void test_compound_loop()
{
  // two sheets on the same square: its boundary loop carries Rx * Rz, a body-diagonal
  // rotation, and has no node: it cannot be split; the correction must say so, not loop
  HM::Tetrahedral_mesh m = kuhn_cube(4);
  const auto s = plane_facets(m, 2, 2., [](const double* c) { return c[0] > 1 && c[0] < 3 && c[1] > 1 && c[1] < 3; });
  const G::Element Q = G::product(G::rotation_about_axis(0, 1), G::rotation_about_axis(2, 1));
  HM_CHECK_EQ(int(G::class_of(Q)), int(G::BODY_DIAGONAL_TURN));
  for(const auto& f : s) HM::apply_facet_transformation(m, f.first, f.second, Q);
  HM_CHECK(HM::compute_singularity_graph(m).counts().compound > 0);
  HM::Correction_options o;
  o.resmooth = false;
  HM_CHECK_THROWS(HM::correct_singularities(m, o), HM::CORRECTION_FAILED);
}

// ------------------------------------------------------------ re-smoothing
// A known minimiser: the cube's tet mesh with identity matchings and each boundary facet's
// normal axis along its (axis-aligned) normal has F = I everywhere at energy zero.  Frames
// turned away from I by up to 0.3 rad must come back, by either method, and the paper's
// Gauss-Newton must reach the minimum to a millionth of the energy it started from.
static void test_resmoothing_known_minimum()
{
  HM::Tetrahedral_mesh m = HM::tetrahedralize(HM::make_cube_surface(), HM::parameters::tet_size(0.1));
  const std::size_t n = m.cells.size();
  m.frames.assign(n, Eigen::Matrix3d::Identity());
  m.matchings.assign(n, {{G::identity, G::identity, G::identity, G::identity}});
  m.normal_axes.assign(n, {{-1, -1, -1, -1}});
  for(std::size_t c = 0; c < n; ++c)
    for(int i = 0; i < 4; ++i)
      if(m.neighbors[c][i] < 0)
      {
        const std::array<int, 3> f = m.facet(int(c), i);
        auto at = [&](int v) { return Eigen::Vector3d(m.points[v].x(), m.points[v].y(), m.points[v].z()); };
        const Eigen::Vector3d nv = (at(f[1]) - at(f[0])).cross(at(f[2]) - at(f[0]));
        int k = 0;
        for(int a = 1; a < 3; ++a)
          if(std::abs(nv[a]) > std::abs(nv[k])) k = a;
        m.normal_axes[c][i] = std::int8_t(2 * k + (nv[k] < 0));
      }
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> u(-1., 1.);
  std::vector<Eigen::Matrix3d> turned(n);
  for(std::size_t c = 0; c < n; ++c)
  {
    Eigen::Vector3d w(u(rng), u(rng), u(rng));
    w *= 0.3 * std::abs(u(rng)) / w.norm();
    turned[c] = Eigen::AngleAxisd(w.norm(), w.normalized()).toRotationMatrix();
  }
  // Gauss-Newton (both phases), the Euler-angle phase alone, Gauss-Seidel
  for(int run = 0; run < 3; ++run)
  {
    m.frames = turned;
    HM::Correction_options o;
    o.resmoothing_method = run < 2 ? HM::RESMOOTHING_GAUSS_NEWTON : HM::RESMOOTHING_GAUSS_SEIDEL;
    o.gauss_newton_iterations = run == 0 ? 30 : 0; // to the minimum, not to the pipeline's stopping rule
    o.euler_iterations = 30;
    HM::Resmoothing_info info;
    HM::resmooth_frames(m, o, &info);
    const std::string name = run == 0 ? "Gauss-Newton" : run == 1 ? "Euler angles alone" : "Gauss-Seidel";
    HM_CHECK(info.energy_before > 0);
    hm_test::report(info.energy_after < info.energy_before, "re-smoothing lowers the energy", __FILE__, __LINE__, name);
    double worst = 0; // degrees from I
    for(const Eigen::Matrix3d& F : m.frames)
    {
      HM_CHECK((F.transpose() * F - Eigen::Matrix3d::Identity()).norm() < 1e-9);
      HM_CHECK(F.determinant() > 0);
      worst = std::max(worst, std::acos(std::max(-1., std::min(1., 0.5 * (F.trace() - 1)))) * 180. / CGAL_PI);
    }
    std::cout << name << ": energy " << info.energy_before << " -> " << info.energy_after << ", worst frame "
              << worst << " deg from I; steps " << info.gauss_newton_steps << " + " << info.euler_steps
              << ", orthonormality error after the penalty " << info.orthonormality_error << std::endl;
    hm_test::report(worst < 5., "frames back near the minimiser", __FILE__, __LINE__, name);
    if(run < 2)
    {
      hm_test::report(info.energy_after < 1e-6 * info.energy_before, "Gauss-Newton reaches the minimum", __FILE__,
                      __LINE__, name);
      HM_CHECK(worst < 0.1);
    }
    if(run == 0)
    {
      HM_CHECK(info.gauss_newton_steps > 0);
      HM_CHECK(info.orthonormality_error > 0); // the penalty phase leaves SO(3), the Euler phase returns
    }
    if(run == 1) HM_CHECK(info.gauss_newton_steps == 0 && info.euler_steps > 0);
  }
  // bad options are refused, and leave the frames as they were
  m.frames = turned;
  HM::Correction_options bad;
  bad.orthonormality_weight = 0;
  HM_CHECK_THROWS(HM::resmooth_frames(m, bad), HM::INVALID_ARGUMENT);
  HM_CHECK(m.frames == turned);
}

// On the corrected sphere both methods lower the same energy; Gauss-Newton, which solves
// for all frames at once, must end at least as low as the sweeps
static void test_resmoothing_methods()
{
  HM::Tetrahedral_mesh m = HM::tetrahedralize(HM::IO::read_surface(data_dir + "/sphere.off"), HM::parameters::tet_size(0.03));
  HM::refine_boundary_cells(m);
  HM::compute_frame_field(m);
  HM::compute_matchings(m);
  HM::Correction_options o;
  o.resmooth = false;
  HM::correct_singularities(m, o);
  double energy[2] = {0, 0};
  for(int k = 0; k < 2; ++k)
  {
    HM::Tetrahedral_mesh copy = m;
    HM::Correction_options r;
    r.resmoothing_method = k == 0 ? HM::RESMOOTHING_GAUSS_NEWTON : HM::RESMOOTHING_GAUSS_SEIDEL;
    HM::Resmoothing_info info;
    const double angle_before = HM::max_matched_angle(copy);
    HM::resmooth_frames(copy, r, &info);
    energy[k] = info.energy_after;
    HM_CHECK(info.energy_after < info.energy_before);
    if(k == 0) HM_CHECK(info.gauss_newton_steps > 0 && info.euler_steps > 0);
    HM_CHECK(HM::max_matched_angle(copy) < angle_before);
    for(const Eigen::Matrix3d& F : copy.frames) HM_CHECK((F.transpose() * F - Eigen::Matrix3d::Identity()).norm() < 1e-9);
  }
  std::cout << "sphere re-smoothing energy: Gauss-Newton " << energy[0] << ", Gauss-Seidel " << energy[1] << std::endl;
  HM_CHECK(energy[0] <= energy[1]);
}

// ------------------------------------------------------------ models
static void check_corrected(HM::Tetrahedral_mesh& m, const std::string& name, bool max_angle_drops = true)
{
  HM::refine_boundary_cells(m);
  HM::compute_frame_field(m);
  HM::compute_matchings(m);
  const HM::Singularity_graph before = HM::compute_singularity_graph(m);
  HM::Correction_info info;
  const HM::Singularity_graph after = HM::correct_singularities(m, HM::Correction_options(), &info);
  const HM::Singularity_counts c = after.counts();
  hm_test::report(c.compound == 0 && c.zigzag_inner + c.zigzag_surface == 0, "no compound edge or zigzag left",
                  __FILE__, __LINE__, name);
  HM_CHECK(all_cells_positive(m));
  HM::Tetrahedral_mesh_check chk = HM::check_tetrahedral_mesh(m);
  hm_test::report(chk.valid, "mesh still valid", __FILE__, __LINE__, name + ": " + chk.summary());
  HM_CHECK_EQ(after.total_quarter_turns, before.total_quarter_turns);
  // operation counts: a removal lowers the singular edges by one at least (plus what the
  // splits add: one path per split); a split consumes a compound edge, and a removal can
  // create at most one (q-p gets X^-1 Y)
  HM_CHECK(info.zigzag_removals <= long(before.edges.size()) + info.cells_added);
  HM_CHECK(info.compound_splits <= before.counts().compound + info.zigzag_removals);
  // re-smoothing: frames are rotations, closer to their matchings than right after it (in
  // sum; the largest angle too, except where two boundary facets on either side of a part
  // one tet thick meet one interior facet: the elk's 1-2 tet thick antlers)
  HM_CHECK(info.energy_after_resmoothing <= info.energy_before_resmoothing + 1e-9);
  HM_CHECK(info.resmoothing.energy_after <= info.resmoothing.energy_before + 1e-9); // the energy it minimises
  if(max_angle_drops) HM_CHECK(info.matched_angle_after_resmoothing <= info.matched_angle_after_correction + 1e-9);
  for(const Eigen::Matrix3d& F : m.frames) HM_CHECK((F.transpose() * F - Eigen::Matrix3d::Identity()).norm() < 1e-9);
  std::cout << name << ": " << before.counts().compound << " compound, " << before.counts().fold << " folds, " << before.counts().zigzag_inner << "+"
            << before.counts().zigzag_surface << " zigzags -> " << info.zigzag_removals << " removals, "
            << info.compound_splits << " splits, " << info.line_lifts << " lifts (+" << info.cells_added << " cells), " << info.surface_relabels
            << " relabels, " << c.fold << " folds left; matched angle " << info.matched_angle_before << " -> " << info.matched_angle_after_correction
            << " -> " << info.matched_angle_after_resmoothing << " (energy " << info.energy_before_resmoothing << " -> "
            << info.energy_after_resmoothing << "); fix " << info.seconds_fix << " s, resmoothing "
            << info.seconds_resmoothing << " s" << std::endl;
}

static void test_models()
{
  const struct { const char* name; double size; } shapes[] = {
    {"cube", 0.1}, {"box-with-hole", 0.06}, {"cylinder", 0.05}, {"torus", 0.03}};
  for(const auto& s : shapes)
  {
    HM::Tetrahedral_mesh m = HM::tetrahedralize(HM::make_analytic_shape(s.name), HM::parameters::tet_size(s.size));
    check_corrected(m, s.name);
  }
  for(const char* f : {"sphere", "fandisk"})
  {
    HM::Tetrahedral_mesh m = HM::tetrahedralize(HM::IO::read_surface(data_dir + "/" + f + ".off"), HM::parameters::tet_size(0.03));
    check_corrected(m, f);
  }
  // the elk (dirty input, repaired; thin parts one or two tets thick): corrected too
  {
    HM::Tetrahedralization_options o;
    o.repair_surface = true;
    HM::Tetrahedral_mesh m = HM::tetrahedralize(HM::IO::read_surface(data_dir + "/elk.off"), o);
    check_corrected(m, "elk", false);
  }
}


// ------------------------------------------------------------ the graph update
// update_singularity_graph() (what the fix steps use) against a whole new graph, after
// random matching changes on interior and boundary facets, turned frames and edge splits
static bool same_graph(const HM::Singularity_graph& a, const HM::Singularity_graph& b)
{
  if(a.edges.size() != b.edges.size() || a.boundary_vertices.size() != b.boundary_vertices.size() ||
     a.nodes != b.nodes || a.polylines.size() != b.polylines.size() || a.zigzags.size() != b.zigzags.size() ||
     a.interior_edge_count != b.interior_edge_count || a.boundary_edge_count != b.boundary_edge_count ||
     a.boundary_vertex_count != b.boundary_vertex_count || a.total_quarter_turns != b.total_quarter_turns ||
     a.defect_mismatches != b.defect_mismatches)
    return false;
  for(std::size_t i = 0; i < a.edges.size(); ++i)
  {
    const HM::Singular_edge &e = a.edges[i], &f = b.edges[i];
    if(e.vertices != f.vertices || e.cell != f.cell || e.type != f.type || e.type_class != f.type_class ||
       e.surface != f.surface || e.admissible != f.admissible || e.compound != f.compound || e.fold != f.fold ||
       e.valence != f.valence || e.zigzag != f.zigzag || e.axis_angle_deg != f.axis_angle_deg ||
       e.boundary_facets != f.boundary_facets)
      return false;
  }
  for(std::size_t i = 0; i < a.boundary_vertices.size(); ++i)
    if(a.boundary_vertices[i].vertex != b.boundary_vertices[i].vertex ||
       a.boundary_vertices[i].quarter_turns != b.boundary_vertices[i].quarter_turns)
      return false;
  for(std::size_t i = 0; i < a.polylines.size(); ++i)
    if(a.polylines[i].edges != b.polylines[i].edges || a.polylines[i].vertices != b.polylines[i].vertices ||
       a.polylines[i].closed != b.polylines[i].closed || a.polylines[i].surface != b.polylines[i].surface)
      return false;
  for(std::size_t i = 0; i < a.zigzags.size(); ++i)
    if(a.zigzags[i].cell != b.zigzags[i].cell || a.zigzags[i].facet != b.zigzags[i].facet ||
       a.zigzags[i].path != b.zigzags[i].path || a.zigzags[i].edges != b.zigzags[i].edges ||
       a.zigzags[i].surface != b.zigzags[i].surface || a.zigzags[i].mixed != b.zigzags[i].mixed)
      return false;
  return true;
}

static void test_graph_update()
{
  HM::Tetrahedral_mesh m = HM::tetrahedralize(HM::make_analytic_shape("torus"), HM::parameters::tet_size(0.06));
  HM::compute_frame_field(m);
  HM::compute_matchings(m);
  HM::internal::Graph_edge_cache cache;
  HM_CHECK(same_graph(HM::internal::update_singularity_graph(m, cache), HM::compute_singularity_graph(m)));
  std::mt19937 rng(7);
  std::vector<int> boundary_cells;
  for(std::size_t c = 0; c < m.cells.size(); ++c)
    for(int j = 0; j < 4; ++j)
      if(m.neighbors[c][j] < 0) { boundary_cells.push_back(int(c)); break; }
  std::size_t changed_graphs = 0, changed_defects = 0, refinements = 0;
  std::vector<HM::Singular_vertex> defects_before = HM::compute_singularity_graph(m).boundary_vertices;
  std::size_t singular_before = HM::compute_singularity_graph(m).edges.size();
  for(int round = 0; round < 40; ++round)
  {
    const int ops = 1 + int(rng() % 4);
    for(int k = 0; k < ops; ++k)
    {
      const int c = int(rng() % m.cells.size()), i = int(rng() % 4);
      switch(rng() % 3)
      {
      case 0: // any facet, boundary ones included (their ghost matching: the normal axis)
        HM::apply_facet_transformation(m, c, i, G::Element(rng() % 24));
        break;
      case 1: // a turned frame
        m.frames[c] = m.frames[c] * Eigen::AngleAxisd(0.3, Eigen::Vector3d::UnitZ()).toRotationMatrix();
        break;
      default: // a cell at the boundary: the ghost matching of its boundary facets (which
               // axis is normal) and its frame, which the surface transitions read
      {
        const int b = boundary_cells[rng() % boundary_cells.size()];
        for(int j = 0; j < 4; ++j)
          if(m.neighbors[b][j] < 0) HM::apply_facet_transformation(m, b, j, G::Element(rng() % 24));
        m.frames[b] = random_rotation(rng);
      }
      }
    }
    if(round % 4 == 3) // a refinement: an edge of a random cell split at its midpoint
    {
      const int c = int(rng() % m.cells.size());
      if(HM::split_edge(m, m.cells[c][0], m.cells[c][1]) >= 0) ++refinements;
    }
    const HM::Singularity_graph updated = HM::internal::update_singularity_graph(m, cache);
    const HM::Singularity_graph whole = HM::compute_singularity_graph(m);
    HM_CHECK(same_graph(updated, whole));
    changed_graphs += whole.edges.size() != singular_before;
    singular_before = whole.edges.size();
    bool same_defects = whole.boundary_vertices.size() == defects_before.size();
    for(std::size_t k = 0; same_defects && k < defects_before.size(); ++k)
      same_defects = whole.boundary_vertices[k].vertex == defects_before[k].vertex &&
                     whole.boundary_vertices[k].quarter_turns == defects_before[k].quarter_turns;
    changed_defects += !same_defects;
    defects_before = whole.boundary_vertices;
  }
  HM_CHECK(changed_graphs > 10); // the changes did change the graph
  HM_CHECK(changed_defects >= 2); // and the boundary vertices' defects (3 with this seed)
  HM_CHECK(refinements >= 5);
  std::cout << "graph update: 40 rounds, " << changed_graphs << " changed the singular edges, " << changed_defects
            << " the boundary defects, " << refinements
            << " refinements; same graph as a whole build" << std::endl;
}

int main()
{
  test_graph_update();
  test_atomic_operation();
  test_surface_gauge();
  test_zigzag_staircase();
  test_crossing_sheets();
  test_mixed_zigzag();
  test_lift();
  test_push_nodes();
  test_drop_tangent_lines();
  test_surface_arch();
  test_compound_loop();
  test_resmoothing_known_minimum();
  test_resmoothing_methods();
  test_models();
  return hm_test::finish("test_correction");
}

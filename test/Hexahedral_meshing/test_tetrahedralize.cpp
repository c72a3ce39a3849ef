// Tests of the tetrahedralization stage (Mesh_3 with features) on the analytic shapes and
// the bundled models: valid manifold meshes with the right topology, features kept,
// determinism, dirty input refused or repaired.

#include "test_support.h"

#include <CGAL/Hexahedral_meshing/tetrahedralize.h>
#include <CGAL/Hexahedral_meshing/feature_curves.h>
#include "analytic_shapes.h"
#include <CGAL/Hexahedral_meshing/surface_repair.h>
#include <CGAL/Hexahedral_meshing/hex_quality.h>
#include <CGAL/Hexahedral_meshing/IO/surface_io.h>
#include <CGAL/Hexahedral_meshing/internal/thickness_sizing.h>
#include <CGAL/Random.h>
#include <CGAL/AABB_tree.h>
#include <CGAL/AABB_traits.h>
#include <CGAL/AABB_triangle_primitive.h>

#include <Eigen/Geometry>

#include <algorithm>
#include <cmath>
#include <limits>
#include <set>

namespace HM = CGAL::Hexahedral_meshing;
typedef HM::Point_3 Point_3;

static const std::string data_dir = HM_DATA_DIR;

struct Expected
{
  long euler;
  int corners; // -1: do not check
  bool features;
};

static HM::Tetrahedral_mesh check_meshing(const HM::Triangle_soup& surface, double size, const Expected& e,
                                          HM::Tetrahedralization_options o = HM::Tetrahedralization_options())
{
  o.tet_size = size;
  HM::Tetrahedralization_info info;
  HM::Tetrahedral_mesh m = HM::tetrahedralize(surface, o, &info);
  const std::string name = surface.name;
  HM::Tetrahedral_mesh_check c = HM::check_tetrahedral_mesh(m);
  hm_test::report(c.valid, "valid tet mesh", __FILE__, __LINE__, name + ": " + c.summary());
  hm_test::report(c.euler_characteristic == e.euler, "boundary Euler characteristic", __FILE__, __LINE__,
                  name + ": " + hm_test::values(c.euler_characteristic, e.euler));
  HM_CHECK_EQ(c.components, std::size_t(1));
  HM_CHECK_EQ(info.surface.euler_characteristic, e.euler);
  // every cell positively oriented (exact predicate), every facet of the boundary in one cell
  std::size_t negative = 0;
  for(const auto& t : m.cells)
    if(CGAL::orientation(m.points[t[0]], m.points[t[1]], m.points[t[2]], m.points[t[3]]) != CGAL::POSITIVE) ++negative;
  HM_CHECK_EQ(negative, std::size_t(0));
  // every boundary facet has a patch, features lie on the boundary
  std::size_t unlabelled = 0;
  for(std::size_t c2 = 0; c2 < m.cells.size(); ++c2)
    for(int i = 0; i < 4; ++i)
      if(m.neighbors[c2][i] < 0 && m.facet_patches[c2][i] < 0) ++unlabelled;
  HM_CHECK_EQ(unlabelled, std::size_t(0));
  hm_test::report(e.features == !m.feature_edges.empty(), "feature edges as expected", __FILE__, __LINE__,
                  name + ": " + std::to_string(m.feature_edges.size()));
  if(e.corners >= 0)
    hm_test::report(int(m.feature_corners.size()) == e.corners, "corners", __FILE__, __LINE__,
                    name + ": " + hm_test::values(m.feature_corners.size(), e.corners));
  // the boundary vertices lie on the surface (within the Mesh_3 facet distance)
  HM::Triangle_soup b = HM::boundary_surface(m);
  const double diag = m.bbox_diagonal();
  const double d = HM::hausdorff_distance(b, info.meshed_surface, diag / 100);
  // (creases left unprotected, facets of a tessellated smooth surface or short curves, may
  // be cut across by up to a third of a tet)
  const HM::Feature_curve_info& fc = info.feature_curve_info;
  const double bound = (fc.tessellation_edges > 0 || fc.curves_dropped > 0 ? 0.3 : 0.2) * size;
  hm_test::report(d <= bound * diag, "boundary close to the surface", __FILE__, __LINE__,
                  name + ": " + hm_test::values(d / diag, bound));
  std::cout << name << ": " << m.cells.size() << " tets, " << m.feature_edges.size() << " feature edges, "
            << m.feature_corners.size() << " corners, chi " << c.euler_characteristic << ", Hausdorff "
            << d / diag << " x diag, Mesh_3 " << info.seconds_mesh_3 << " s" << std::endl;
  return m;
}

static void test_analytic_shapes()
{
  // the generated surfaces themselves
  const struct { const char* name; long chi; } shapes[] = {{"cube", 2}, {"box-with-hole", 0}, {"cylinder", 2}, {"torus", 0}};
  for(const auto& s : shapes)
  {
    HM::Triangle_soup soup = HM::make_analytic_shape(s.name);
    HM::Surface_check c = HM::check_surface(soup);
    hm_test::report(c.ok(), "analytic surface valid", __FILE__, __LINE__, std::string(s.name) + ": " + c.problem);
    HM_CHECK_EQ(c.euler_characteristic, s.chi);
    HM_CHECK(soup.warnings.empty()); // generated outward and consistent
  }
  HM_CHECK_THROWS(HM::make_analytic_shape("sphere"), HM::UNKNOWN_FORMAT);

  // cube: 12 sharp edges meeting at 8 corners, 6 patches
  HM::Tetrahedral_mesh cube = check_meshing(HM::make_cube_surface(), 0.1, {2, 8, true});
  std::set<int> patches;
  for(const auto& f : cube.facet_patches) for(int p : f) if(p >= 0) patches.insert(p);
  HM_CHECK_EQ(patches.size(), std::size_t(6));
  // the corners are the cube's corners, the feature edges lie on its edges
  for(int v : cube.feature_corners)
  {
    const Point_3& p = cube.points[v];
    HM_CHECK((p.x() == 0 || p.x() == 1) && (p.y() == 0 || p.y() == 1) && (p.z() == 0 || p.z() == 1));
  }
  for(const auto& e : cube.feature_edges)
  {
    int on_planes = 0;
    const Point_3 &p = cube.points[e[0]], &q = cube.points[e[1]];
    for(int k = 0; k < 3; ++k)
      on_planes += (std::abs(p[k]) < 1e-12 || std::abs(p[k] - 1) < 1e-12) &&
                   (std::abs(q[k] - p[k]) < 1e-12);
    HM_CHECK_EQ(on_planes, 2);
  }
  // a rotated cube keeps its features
  {
    HM::Triangle_soup r = HM::make_cube_surface();
    const Eigen::Matrix3d R = Eigen::AngleAxisd(0.7, Eigen::Vector3d(1, 2, 3).normalized()).toRotationMatrix();
    for(Point_3& p : r.points)
    {
      Eigen::Vector3d x = R * Eigen::Vector3d(p.x(), p.y(), p.z());
      p = Point_3(x[0], x[1], x[2]);
    }
    r.name = "rotated cube";
    check_meshing(r, 0.1, {2, 8, true});
  }
  check_meshing(HM::make_box_with_hole_surface(), 0.05, {0, 16, true});
  // cylinder: two circular sharp curves, no corner where three curves meet
  HM::Tetrahedral_mesh cyl = check_meshing(HM::make_cylinder_surface(), 0.06, {2, -1, true});
  {
    std::set<int> p;
    for(const auto& f : cyl.facet_patches) for(int x : f) if(x >= 0) p.insert(x);
    HM_CHECK_EQ(p.size(), std::size_t(3)); // side, bottom, top
    for(const auto& e : cyl.feature_edges)
    {
      const Point_3 &a = cyl.points[e[0]], &b = cyl.points[e[1]];
      HM_CHECK(std::abs(a.z() - b.z()) < 1e-12 && (std::abs(a.z()) < 1e-12 || std::abs(a.z() - 1) < 1e-12)); // on a rim
    }
  }
  check_meshing(HM::make_torus_surface(), 0.05, {0, 0, false});

  // finer size: more cells, roughly the cube of the size ratio
  HM::Tetrahedral_mesh fine = check_meshing(HM::make_cube_surface(), 0.05, {2, 8, true});
  HM_CHECK(fine.cells.size() > 4 * cube.cells.size());

  // named parameters
  HM::Tetrahedral_mesh np = HM::tetrahedralize(HM::make_cube_surface(), HM::parameters::tet_size(0.1).random_seed(0u));
  HM_CHECK(np.cells == cube.cells);
  HM_CHECK_THROWS(HM::tetrahedralize(HM::make_cube_surface(), HM::parameters::tet_size(0.)), HM::INVALID_ARGUMENT);
  HM_CHECK_THROWS(HM::tetrahedralize(HM::make_cube_surface(), HM::parameters::feature_angle(200.)), HM::INVALID_ARGUMENT);
}

static void test_models()
{
  const HM::Triangle_soup sphere = HM::IO::read_surface(data_dir + "/sphere.off");
  check_meshing(sphere, 0.05, {2, 0, false});

  const HM::Triangle_soup fandisk = HM::IO::read_surface(data_dir + "/fandisk.off");
  HM::Tetrahedral_mesh f1 = check_meshing(fandisk, 0.03, {2, -1, true});
  HM_CHECK(f1.feature_corners.size() >= 8);
  // determinism: the same input and options give the same mesh
  HM::Tetrahedral_mesh f2 = HM::tetrahedralize(fandisk, HM::parameters::tet_size(0.03));
  HM_CHECK(f1.points == f2.points);
  HM_CHECK(f1.cells == f2.cells);
  HM_CHECK(f1.feature_edges == f2.feature_edges);

  // elk: self-intersecting, refused unless repaired
  const HM::Triangle_soup elk = HM::IO::read_surface(data_dir + "/elk.off");
  HM_CHECK_THROWS(HM::tetrahedralize(elk), HM::SELF_INTERSECTING);
  HM::Tetrahedralization_options o;
  o.repair_surface = true;
  check_meshing(elk, 0.03, {0, -1, true}, o);
}

// Feature curves: a prism of 10 facets turns 36 degrees at each side edge and 90 at its
// rims.  At the scale of a hex edge of 0.8 or 0.4 the side edges' neighbours (0.31 away)
// share their turning: a tessellated cylinder, whose only creases are its two rims; at a
// scale of 0.2 the facets are wider than a hex and every edge is a crease, the rims split at
// the corners where three creases meet.  A cube has its 12 edges.  Short curves with a free
// end go; a bad angle is refused.
static void test_feature_curves()
{
  const HM::Triangle_soup prism = HM::make_cylinder_surface(0.5, 1., 10);
  HM::Feature_curve_info info;
  HM::Feature_curve_options o;
  o.scale = 0.8;
  std::vector<HM::Feature_curve> curves = HM::detect_feature_curves(prism, o, &info);
  std::cout << "prism 10, scale 0.8: " << info.candidate_edges << " candidates, " << info.tessellation_edges
            << " tessellation edges, " << info.curves_kept << " curves" << std::endl;
  HM_CHECK_EQ(info.candidate_edges, 30L);
  HM_CHECK_EQ(info.tessellation_edges, 10L);
  HM_CHECK_EQ(info.curves_kept, 2L);
  HM_CHECK_EQ(info.feature_edges, 20L);
  for(const HM::Feature_curve& c : curves)
  {
    HM_CHECK(c.status == HM::Feature_curve::KEPT);
    HM_CHECK(c.closed);
    HM_CHECK_EQ(c.vertices.size(), std::size_t(11));
    HM_CHECK(std::abs(c.angle_mean_deg - 90.) < 1e-6);
    HM_CHECK(!c.concave);
    const double z = prism.points[c.vertices.front()].z();
    for(int v : c.vertices) HM_CHECK_EQ(prism.points[v].z(), z); // a rim
  }
  // the same with named parameters
  const std::vector<HM::Feature_curve> np_curves =
    HM::detect_feature_curves(prism, HM::parameters::feature_angle(30.).hex_edge_length(0.8));
  HM_CHECK_EQ(np_curves.size(), curves.size());
  // at a scale of 0.4 the facets (0.31 wide) are wider than half a hex edge: a coarse
  // tessellation, whose neighbours are one triangle height away; the test looks that far
  // (up to a whole hex edge) and still finds the side edges alike
  o.scale = 0.4;
  HM::detect_feature_curves(prism, o, &info);
  HM_CHECK_EQ(info.tessellation_edges, 10L);
  HM_CHECK_EQ(info.curves_kept, 2L);
  o.scale = 0.2;
  curves = HM::detect_feature_curves(prism, o, &info);
  HM_CHECK_EQ(info.tessellation_edges, 0L);
  HM_CHECK_EQ(info.curves_kept, 30L); // 10 side edges, each rim in 10 pieces
  for(const HM::Feature_curve& c : curves) HM_CHECK(!c.closed && c.vertices.size() == 2);
  // a cube: 12 curves of length 1 between its 8 corners
  curves = HM::detect_feature_curves(HM::make_cube_surface(1., 3), HM::Feature_curve_options(), &info);
  HM_CHECK_EQ(info.curves_kept, 12L);
  for(const HM::Feature_curve& c : curves) HM_CHECK(std::abs(c.length - 1.) < 1e-12);
  // a minimum length above the cube's side: every curve is between two corners, no free
  // end, so none goes
  o = HM::Feature_curve_options();
  o.minimum_length = 2;
  HM::detect_feature_curves(HM::make_cube_surface(1., 3), o, &info);
  HM_CHECK_EQ(info.curves_kept, 12L);
  // the prism's rims are closed: shorter than the minimum length, they go
  o.scale = 0.8;
  o.minimum_length = 4;
  curves = HM::detect_feature_curves(prism, o, &info);
  HM_CHECK_EQ(info.curves_kept, 0L);
  HM_CHECK_EQ(info.curves_dropped, 2L);
  for(const HM::Feature_curve& c : curves) HM_CHECK(c.status == HM::Feature_curve::TOO_SHORT);
  for(double bad : {0., 180., -5., std::nan("")})
  {
    o = HM::Feature_curve_options();
    o.feature_angle = bad;
    bool thrown = false;
    try { HM::detect_feature_curves(prism, o); }
    catch(const HM::Error& e) { thrown = e.code() == HM::INVALID_ARGUMENT; }
    HM_CHECK(thrown);
  }
  // the tet mesh protects the rims only: every feature edge lies in a cap's plane
  HM::Tetrahedralization_options to;
  to.feature_scale = 0.8 / std::sqrt(3.); // the bounding-box diagonal is sqrt(3)
  HM::Tetrahedral_mesh m = HM::tetrahedralize(prism, to);
  HM_CHECK(!m.feature_edges.empty());
  for(const auto& e : m.feature_edges)
    HM_CHECK(m.points[e[0]].z() == m.points[e[1]].z() && (m.points[e[0]].z() == 0. || m.points[e[0]].z() == 1.));
}

// Sizes from the shape: the corpus's triceratops has horns and legs thinner than a few tets
// of the default size, which merged in a uniform mesh (its boundary lost its topology).  The
// sizing field refines them: the tet mesh keeps the surface's Euler characteristic, the
// sizes went below the default where the solid is thin, and the estimate made before
// meshing bounds the count.  An estimate over a given maximum is refused before meshing.
static void test_sizes_from_shape()
{
  const HM::Triangle_soup tri = HM::IO::read_surface(data_dir + "/corpus/triceratops.off");
  HM::Tetrahedralization_options o;
  HM::Tetrahedralization_info info;
  const HM::Tetrahedral_mesh m = HM::tetrahedralize(tri, o, &info);
  const HM::Tetrahedral_mesh_check c = HM::check_tetrahedral_mesh(m);
  std::cout << "triceratops: " << m.cells.size() << " tets (estimated " << info.estimated_tets << "), smallest size "
            << info.smallest_tet_size << ", chi " << c.euler_characteristic << std::endl;
  HM_CHECK(c.valid);
  HM_CHECK_EQ(c.euler_characteristic, info.surface.euler_characteristic);
  HM_CHECK(info.smallest_tet_size < o.tet_size);
  HM_CHECK(info.smallest_tet_size >= o.minimum_tet_size);
  HM_CHECK(double(m.cells.size()) <= info.estimated_tets);
  // the field answers without a query far from the refined triangles: the value of a
  // nearest triangle (found by brute force) at points all over the bounding box
  const CGAL::Bbox_3 bb = tri.bbox();
  const double diag = std::sqrt(CGAL::square(bb.xmax() - bb.xmin()) + CGAL::square(bb.ymax() - bb.ymin()) +
                                CGAL::square(bb.zmax() - bb.zmin()));
  const HM::internal::Thickness_sizing sizing(tri, o.tet_size * diag, o.minimum_tet_size * diag,
                                              {o.thickness_fraction, o.thickness_grading},
                                              {o.flat_thickness_fraction, o.flat_thickness_grading});
  HM_CHECK(sizing.smallest_size() < sizing.largest_size());
  CGAL::Random rng(7);
  int differ = 0, refined = 0;
  for(int k = 0; k < 1500; ++k)
  {
    const Point_3 p(rng.get_double(bb.xmin(), bb.xmax()), rng.get_double(bb.ymin(), bb.ymax()),
                    rng.get_double(bb.zmin(), bb.zmax()));
    std::vector<double> d2(tri.triangles.size());
    for(std::size_t f = 0; f < tri.triangles.size(); ++f)
    {
      const auto& t = tri.triangles[f];
      d2[f] = CGAL::squared_distance(p, HM::Kernel::Triangle_3(tri.points[t[0]], tri.points[t[1]], tri.points[t[2]]));
    }
    const double best = *std::min_element(d2.begin(), d2.end());
    // where the nearest point is a vertex or an edge, the triangles sharing it tie
    double low = sizing.largest_size(), high = 0;
    for(std::size_t f = 0; f < d2.size(); ++f)
      if(d2[f] <= best * (1 + 1e-9) + 1e-30)
      {
        const double v = (std::min)(sizing.largest_size(), sizing.triangle_size(f) + sizing.triangle_grading(f) * std::sqrt(best));
        low = (std::min)(low, v);
        high = (std::max)(high, v);
      }
    refined += low < sizing.largest_size();
    const double s = sizing(p);
    differ += s < low - 1e-9 * diag || s > high + 1e-9 * diag;
  }
  std::cout << "triceratops sizing: " << refined << " of 1500 points below the largest size" << std::endl;
  HM_CHECK(refined > 0);
  HM_CHECK_EQ(differ, 0);
  o.maximum_tets = 0.5 * info.estimated_tets;
  HM_CHECK_THROWS(HM::tetrahedralize(tri, o), HM::INPUT_TOO_LARGE);
}

// The thickness rays' hierarchy hands the kernel a few candidates; the nearest exact
// intersection among them is AABB_tree's first intersection, bit for bit (the sizes, and so
// the tet meshes, do not change with it): rays from the triangles' centroids against their
// normals (as the sizing casts them, the triangle itself skipped) and from random points in
// random directions, on a surface of tubes (curved, with near-tangent hits)
static void test_triangle_ray_tree()
{
  const HM::Triangle_soup s = HM::IO::read_surface(data_dir + "/t-junction.off");
  std::vector<HM::Kernel::Triangle_3> tris;
  for(const auto& t : s.triangles) tris.emplace_back(s.points[t[0]], s.points[t[1]], s.points[t[2]]);
  typedef std::vector<HM::Kernel::Triangle_3>::const_iterator Iterator;
  typedef CGAL::AABB_tree<CGAL::AABB_traits<HM::Kernel, CGAL::AABB_triangle_primitive<HM::Kernel, Iterator> > > Tree;
  const Tree tree(tris.cbegin(), tris.cend());
  const HM::internal::Triangle_ray_tree rays(tris);
  CGAL::Random rng(11);
  const CGAL::Bbox_3 bb = s.bbox();
  int differ = 0, hits = 0;
  std::vector<std::pair<double, int> > candidates;
  for(int k = 0; k < 4000; ++k)
  {
    const int f = k < 2000 ? int(std::size_t(k) * tris.size() / 2000) : -1;
    Point_3 o;
    HM::Vector_3 u;
    if(f >= 0)
    {
      const HM::Kernel::Triangle_3& t = tris[std::size_t(f)];
      o = CGAL::centroid(t[0], t[1], t[2]);
      u = -CGAL::normal(t[0], t[1], t[2]);
    }
    else
    {
      o = Point_3(rng.get_double(bb.xmin(), bb.xmax()), rng.get_double(bb.ymin(), bb.ymax()), rng.get_double(bb.zmin(), bb.zmax()));
      u = HM::Vector_3(rng.get_double(-1, 1), rng.get_double(-1, 1), rng.get_double(-1, 1));
    }
    u = u / std::sqrt(u.squared_length());
    const HM::Kernel::Ray_3 ray(o, u);
    const auto skip = [&](Iterator it) { return int(it - tris.cbegin()) == f; };
    const auto first = tree.first_intersection(ray, skip);
    const Point_3* q = first ? boost::get<Point_3>(&first->first) : nullptr;
    const double expected = q ? CGAL::squared_distance(o, *q) : std::numeric_limits<double>::infinity();
    rays.first_hit_candidates(o, u, [f](int g) { return g == f; }, candidates);
    double found = std::numeric_limits<double>::infinity();
    for(const auto& c : candidates)
    {
      const auto hit = CGAL::intersection(ray, tris[std::size_t(c.second)]);
      const Point_3* h = hit ? boost::get<Point_3>(&*hit) : nullptr;
      if(h) found = (std::min)(found, CGAL::squared_distance(o, *h));
    }
    hits += q != nullptr;
    differ += !(found == expected);
  }
  std::cout << "ray tree: " << hits << " of 4000 rays hit, " << differ << " differ from AABB_tree" << std::endl;
  HM_CHECK(hits > 2000);
  HM_CHECK_EQ(differ, 0);
}

// The sizes of a thin part follow its shape: across a thin tube (a cylinder of radius 0.05)
// eight tets, nearly as fine at its axis as at its wall (the round rule); across a plate as
// thin (0.06) the 2.5 tets that keep its topology (the flat rule: no singular line crosses a
// plate).  A sizing that took one rule for both fails one of the two.
static void test_round_and_flat_parts()
{
  const HM::internal::Thickness_rule round{0.12, 0.1}, flat{0.4, 0.5};
  const HM::Triangle_soup tube = HM::make_cylinder_surface(0.05, 1., 48);
  const HM::internal::Thickness_sizing t(tube, 0.1, 0.001, round, flat);
  int walls = 0;
  for(std::size_t f = 0; f < tube.triangles.size(); ++f)
  {
    const auto& tr = tube.triangles[f];
    const double dz = std::abs(tube.points[tr[0]].z() - tube.points[tr[1]].z()) +
                      std::abs(tube.points[tr[1]].z() - tube.points[tr[2]].z());
    if(dz == 0) continue; // a cap: the tube's length under it, the largest size
    ++walls;
    HM_CHECK(t.triangle_grading(f) == round.grading);
    HM_CHECK(std::abs(t.triangle_size(f) - round.fraction * 0.1) < 0.05 * round.fraction * 0.1);
  }
  HM_CHECK(walls > 0);
  const HM::Triangle_soup plate = HM::internal::voxel_surface({{{0, 0, 0}}}, 1., "plate");
  HM::Triangle_soup thin = plate;
  for(HM::Point_3& p : thin.points) p = HM::Point_3(p.x(), p.y(), 0.06 * p.z());
  const HM::internal::Thickness_sizing q(thin, 0.1, 0.001, round, flat);
  int faces = 0;
  for(std::size_t f = 0; f < thin.triangles.size(); ++f)
  {
    const auto& tr = thin.triangles[f];
    if(thin.points[tr[0]].z() != thin.points[tr[1]].z() || thin.points[tr[1]].z() != thin.points[tr[2]].z()) continue;
    ++faces;
    HM_CHECK(q.triangle_grading(f) == flat.grading);
    HM_CHECK(std::abs(q.triangle_size(f) - flat.fraction * 0.06) < 1e-9);
  }
  HM_CHECK_EQ(faces, 4);
  std::cout << "round and flat parts: " << walls << " tube walls, " << faces << " plate faces" << std::endl;
}

// Two unit cubes 3e-5 apart (about 1e-5 of the diagonal): no tet size keeps them apart, so the mesh is
// refused (its boundary's Euler characteristic is not the surface's); with the repair the
// two are meshed as one envelope, and the log says that the topology changed.  A surface
// that needs no repair is wrapped only when asked.
static void test_envelope_of_touching_parts()
{
  HM::Triangle_soup a = HM::make_cube_surface(1.0);
  const HM::Triangle_soup b = HM::make_cube_surface(1.0);
  const std::size_t n = a.points.size();
  for(const Point_3& p : b.points) a.points.emplace_back(p.x() + 1.0 + 3e-5, p.y(), p.z());
  for(const auto& t : b.triangles)
    a.triangles.push_back({{t[0] + int(n), t[1] + int(n), t[2] + int(n)}});
  a.name = "two cubes";
  HM::Triangle_soup checked = a;
  HM_CHECK(HM::check_surface(checked).ok());
  HM_CHECK_EQ(HM::check_surface(checked).euler_characteristic, 4L);
  HM::Tetrahedralization_options o;
  o.tet_size = 0.1;
  HM_CHECK_THROWS(HM::tetrahedralize(a, o), HM::MESHING_FAILED);
  o.repair_surface = true;
  HM::Tetrahedralization_info info;
  const HM::Tetrahedral_mesh m = HM::tetrahedralize(a, o, &info);
  const HM::Tetrahedral_mesh_check c = HM::check_tetrahedral_mesh(m);
  HM_CHECK(c.valid);
  HM_CHECK_EQ(c.components, std::size_t(1));
  HM_CHECK_EQ(c.euler_characteristic, 2L);
  HM_CHECK_EQ(info.surface.euler_characteristic, 2L);
  // the envelope's sizes follow the tet size (alpha 2/9 of it, the offset 1/60)
  bool sized = false;
  for(const std::string& line : info.log)
    sized = sized || line.find("alpha = 0.022222 x diagonal, offset = 0.001667 x diagonal") != std::string::npos;
  HM_CHECK(sized);
  HM_CHECK(std::find(info.log.begin(), info.log.end(),
                     "repair: the envelope has Euler characteristic 2, the surface 4: the gaps and tunnels narrower "
                     "than the envelope's alpha are closed") != info.log.end());
  // wrapping only when asked
  std::vector<std::string> log;
  const HM::Triangle_soup cube = HM::make_cube_surface(1.0);
  HM_CHECK(HM::repair_surface(cube, HM::Surface_repair_options(), &log).triangles == cube.triangles);
  HM_CHECK(log == std::vector<std::string>(1, "the surface needed no repair"));
  HM::Surface_repair_options force;
  force.force_wrap = true;
  const HM::Triangle_soup wrapped = HM::repair_surface(cube, force, &log);
  HM::Triangle_soup w = wrapped;
  HM_CHECK(HM::check_surface(w).ok());
  HM_CHECK(wrapped.triangles.size() > cube.triangles.size());
  // the wrap, its remeshing and smoothing, and how far the result is from the input
  HM_CHECK(log.size() == 5 && log[1] == "repair: wrapping as asked");
  HM_CHECK(log.size() == 5 && log[3].find("repair: the envelope remeshed") == 0);
  HM_CHECK(log.size() == 5 && log[4].find("repair: distance from the envelope to the input: largest ") == 0);
}

// Refinement of a coarse smooth surface: the prism's sides (36 degrees between facets) are
// refined until neighbours turn by at most 10 degrees, its rims kept as creases: the caps
// stay in their planes, the surface stays closed and near the input, and the tet mesh
// still protects the rims.  A cube (flat faces between creases) needs no refinement.
static void test_surface_refinement()
{
  const HM::Triangle_soup prism = HM::make_cylinder_surface(0.5, 1., 10);
  HM::Tetrahedralization_options o;
  o.feature_scale = 0.8 / std::sqrt(3.);
  o.refinement_angle = 10.;
  HM::Tetrahedralization_info info;
  const HM::Tetrahedral_mesh m = HM::tetrahedralize(prism, o, &info);
  const HM::Triangle_soup& r = info.meshed_surface;
  std::cout << "prism refined: " << info.refinement_steps << " steps, " << r.triangles.size() << " triangles, turn "
            << info.refinement_turn_before_deg << " -> " << info.refinement_turn_after_deg << " deg" << std::endl;
  HM_CHECK(std::abs(info.refinement_turn_before_deg - 36.) < 1e-6);
  HM_CHECK(info.refinement_turn_after_deg <= 10.);
  HM_CHECK(info.refinement_steps >= 2 && info.refinement_steps <= o.refinement_steps);
  HM_CHECK_EQ(r.triangles.size(), prism.triangles.size() << (2 * info.refinement_steps));
  HM::Triangle_soup copy = r;
  const HM::Surface_check sc = HM::check_surface(copy);
  HM_CHECK(sc.ok());
  HM_CHECK_EQ(sc.euler_characteristic, 2L);
  std::size_t on_caps = 0;
  for(const Point_3& p : r.points)
  {
    HM_CHECK(p.z() >= 0. && p.z() <= 1.);
    on_caps += p.z() == 0. || p.z() == 1.;
    const double radius = std::sqrt(p.x() * p.x() + p.y() * p.y());
    HM_CHECK(radius <= 0.5 + 1e-12);
    // the facets of the input are 0.5 cos 18 = 0.476 from the axis: the sides move inward
    // by a fraction of that at most
    if(p.z() > 0. && p.z() < 1.) HM_CHECK(radius > 0.45);
  }
  HM_CHECK(on_caps > 0);
  HM_CHECK(std::find_if(info.log.begin(), info.log.end(), [](const std::string& l) {
             return l.find("refinement: ") == 0 && l.find("distance to the input: largest ") != std::string::npos;
           }) != info.log.end());
  HM_CHECK(HM::check_tetrahedral_mesh(m).valid);
  HM_CHECK(!m.feature_edges.empty());
  for(const auto& e : m.feature_edges)
    HM_CHECK(m.points[e[0]].z() == m.points[e[1]].z() && (m.points[e[0]].z() == 0. || m.points[e[0]].z() == 1.));
  // the cube's faces are flat: nothing to refine, the surface meshed as given
  const HM::Triangle_soup cube = HM::make_cube_surface(1., 3);
  HM::tetrahedralize(cube, o, &info);
  HM_CHECK_EQ(info.refinement_steps, 0);
  HM_CHECK(info.meshed_surface.triangles == cube.triangles);
}

int main()
{
  test_surface_refinement();
  test_envelope_of_touching_parts();
  test_sizes_from_shape();
  test_round_and_flat_parts();
  test_triangle_ray_tree();
  test_feature_curves();
  test_analytic_shapes();
  test_models();
  return hm_test::finish("test_tetrahedralize");
}

// Tests of the package foundation: the octahedral group, the readers and writers, the
// tet-mesh checks and clean-up, the hex quality module, named parameters, the report.
// (Mesh_3 is tested in test_tetrahedralize.cpp; the Verdict comparison and the command
// line in the Python tests.)

#include "test_meshes.h"
#include "test_support.h"

#include <CGAL/Hexahedral_meshing/Octahedral_group.h>
#include <CGAL/Hexahedral_meshing/Tetrahedral_mesh.h>
#include <CGAL/Hexahedral_meshing/Hex_mesh.h>
#include <CGAL/Hexahedral_meshing/hex_quality.h>
#include <CGAL/Hexahedral_meshing/surface_repair.h>
#include "analytic_shapes.h"
#include <CGAL/Hexahedral_meshing/parameters.h>
#include <CGAL/Hexahedral_meshing/Report.h>
#include <CGAL/Hexahedral_meshing/IO/surface_io.h>
#include <CGAL/Hexahedral_meshing/IO/tet_io.h>
#include <CGAL/Hexahedral_meshing/IO/hex_io.h>
#include <CGAL/Hexahedral_meshing/internal/io_utils.h>
#include <CGAL/Hexahedral_meshing/local_refinement.h>
#include <CGAL/Hexahedral_meshing/singularity_graph.h>

#include <Eigen/Geometry>

#include <cstring>
#include <fstream>
#include <limits>
#include <map>
#include <random>
#include <set>
#include <sys/stat.h>

namespace HM = CGAL::Hexahedral_meshing;
typedef HM::Octahedral_group G;
typedef HM::Point_3 Point_3;
typedef HM::Vector_3 Vector_3;

static const std::string tmp = "foundation_tmp/";

static void write_text(const std::string& name, const std::string& content)
{
  std::ofstream out(tmp + name, std::ios::binary);
  out << content;
}

// --------------------------------------------------------------------- octahedral group
using hm_test::random_rotation;

// the edges of a closed surface whose two triangles' normals differ by more than `deg`
static std::size_t creased_edges(const HM::Triangle_soup& s, double deg)
{
  std::map<std::pair<int, int>, std::vector<Vector_3> > normals;
  for(const auto& t : s.triangles)
  {
    Vector_3 n = CGAL::cross_product(s.points[t[1]] - s.points[t[0]], s.points[t[2]] - s.points[t[0]]);
    n = n / std::sqrt(n.squared_length());
    for(int k = 0; k < 3; ++k)
      normals[std::make_pair((std::min)(t[k], t[(k + 1) % 3]), (std::max)(t[k], t[(k + 1) % 3]))].push_back(n);
  }
  std::size_t creased = 0;
  for(const auto& e : normals)
    if(e.second.size() == 2 && e.second[0] * e.second[1] < std::cos(deg * CGAL_PI / 180.)) ++creased;
  return creased;
}

// the largest distance from the vertices of `a` to the triangles of `b`
static double distance_to_soup(const HM::Triangle_soup& a, const HM::Triangle_soup& b)
{
  double largest = 0;
  for(const Point_3& p : a.points)
  {
    double d2 = std::numeric_limits<double>::infinity();
    for(const auto& t : b.triangles)
      d2 = (std::min)(d2, CGAL::to_double(CGAL::squared_distance(
                            p, HM::Kernel::Triangle_3(b.points[t[0]], b.points[t[1]], b.points[t[2]]))));
    largest = (std::max)(largest, std::sqrt(d2));
  }
  return largest;
}

static void test_octahedral_group()
{
  // 24 distinct signed permutation matrices of determinant +1, identity first
  std::set<G::Matrix> seen;
  for(int g = 0; g < G::order; ++g)
  {
    const G::Matrix& m = G::matrix(G::Element(g));
    seen.insert(m);
    int nonzero = 0;
    for(int i = 0; i < 3; ++i)
    {
      int row = 0;
      for(int j = 0; j < 3; ++j)
      {
        HM_CHECK(m[i][j] == 0 || m[i][j] == 1 || m[i][j] == -1);
        row += m[i][j] != 0;
      }
      HM_CHECK_EQ(row, 1);
      nonzero += row;
    }
    HM_CHECK_EQ(nonzero, 3);
    HM_CHECK_NEAR(G::to_matrix3d(G::Element(g)).determinant(), 1., 0);
  }
  HM_CHECK_EQ(seen.size(), std::size_t(24));
  HM_CHECK(G::to_matrix3d(G::identity).isIdentity());

  // closure, matrix product, identity, inverses
  for(int a = 0; a < 24; ++a)
  {
    HM_CHECK_EQ(int(G::product(G::Element(a), G::identity)), a);
    HM_CHECK_EQ(int(G::product(G::identity, G::Element(a))), a);
    HM_CHECK_EQ(int(G::product(G::Element(a), G::inverse(G::Element(a)))), 0);
    HM_CHECK_EQ(int(G::product(G::inverse(G::Element(a)), G::Element(a))), 0);
    HM_CHECK(G::to_matrix3d(G::inverse(G::Element(a))).isApprox(G::to_matrix3d(G::Element(a)).transpose()));
    for(int b = 0; b < 24; ++b)
    {
      const G::Element ab = G::product(G::Element(a), G::Element(b));
      HM_CHECK(ab < 24);
      HM_CHECK((G::to_matrix3d(G::Element(a)) * G::to_matrix3d(G::Element(b)) - G::to_matrix3d(ab)).norm() == 0);
    }
  }
  // associativity over all triples
  int assoc_failures = 0;
  for(int a = 0; a < 24; ++a)
    for(int b = 0; b < 24; ++b)
      for(int c = 0; c < 24; ++c)
        if(G::product(G::product(G::Element(a), G::Element(b)), G::Element(c)) !=
           G::product(G::Element(a), G::product(G::Element(b), G::Element(c))))
          ++assoc_failures;
  HM_CHECK_EQ(assoc_failures, 0);

  // classes: counts, traces, invariance under conjugation, axes
  int count[5] = {0, 0, 0, 0, 0};
  for(int g = 0; g < 24; ++g)
  {
    const G::Element e = G::Element(g);
    const G::Class c = G::class_of(e);
    ++count[c];
    const int tr = G::trace(e);
    const G::Matrix& m = G::matrix(e);
    switch(c)
    {
    case G::IDENTITY: HM_CHECK_EQ(tr, 3); break;
    case G::AXIS_QUARTER_TURN: HM_CHECK_EQ(tr, 1); break;
    case G::AXIS_HALF_TURN: HM_CHECK_EQ(tr, -1); break;
    case G::BODY_DIAGONAL_TURN: HM_CHECK_EQ(tr, 0); break;
    case G::FACE_DIAGONAL_HALF_TURN: HM_CHECK_EQ(tr, -1); break;
    }
    if(c == G::AXIS_QUARTER_TURN || c == G::AXIS_HALF_TURN)
    {
      const int k = G::axis(e);
      HM_CHECK(k >= 0 && k < 3);
      for(int i = 0; i < 3; ++i) HM_CHECK_EQ(m[i][k], i == k ? 1 : 0);
    }
    else
      HM_CHECK_EQ(G::axis(e), -1);
    // the order of the element matches its class
    int order = 1;
    G::Element p = e;
    while(p != G::identity) { p = G::product(p, e); ++order; }
    const int expected_order[5] = {1, 4, 2, 3, 2};
    HM_CHECK_EQ(order, expected_order[c]);
    for(int h = 0; h < 24; ++h)
    {
      const G::Element conj = G::product(G::product(G::Element(h), e), G::inverse(G::Element(h)));
      HM_CHECK_EQ(int(G::class_of(conj)), int(c));
    }
  }
  HM_CHECK_EQ(count[G::IDENTITY], 1);
  HM_CHECK_EQ(count[G::AXIS_QUARTER_TURN], 6);
  HM_CHECK_EQ(count[G::AXIS_HALF_TURN], 3);
  HM_CHECK_EQ(count[G::BODY_DIAGONAL_TURN], 8);
  HM_CHECK_EQ(count[G::FACE_DIAGONAL_HALF_TURN], 6);

  // rotation about axis k: right-handed, sign recorded, four quarter turns = identity
  for(int k = 0; k < 3; ++k)
  {
    const G::Element q = G::rotation_about_axis(k, 1);
    HM_CHECK_EQ(int(G::class_of(q)), int(G::AXIS_QUARTER_TURN));
    HM_CHECK_EQ(G::axis(q), k);
    HM_CHECK_EQ(G::quarter_turn_sign(q), 1);
    HM_CHECK_EQ(G::quarter_turn_sign(G::inverse(q)), -1);
    const Eigen::Matrix3d r = Eigen::AngleAxisd(CGAL_PI / 2, Eigen::Vector3d::Unit(k)).toRotationMatrix();
    HM_CHECK((G::to_matrix3d(q) - r).norm() < 1e-12);
    HM_CHECK_EQ(int(G::rotation_about_axis(k, 4)), 0);
    HM_CHECK_EQ(int(G::rotation_about_axis(k, -1)), int(G::inverse(q)));
    HM_CHECK_EQ(int(G::class_of(G::rotation_about_axis(k, 2))), int(G::AXIS_HALF_TURN));
  }

  // closest(): brute-force minimiser of ||F_t - F_s R||_F, recovers a perturbed element
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> small(-0.2, 0.2);
  int wrong = 0, not_min = 0;
  for(int trial = 0; trial < 2000; ++trial)
  {
    const Eigen::Matrix3d Fs = random_rotation(rng);
    const G::Element g = G::Element(trial % 24);
    const Eigen::Matrix3d noise = Eigen::AngleAxisd(small(rng), Eigen::Vector3d(small(rng), 1, small(rng)).normalized()).toRotationMatrix();
    const Eigen::Matrix3d Ft = Fs * G::to_matrix3d(g) * noise;
    const G::Element r = G::closest(Fs, Ft);
    if(r != g) ++wrong;
    const Eigen::Matrix3d Fr = random_rotation(rng);
    const G::Element best = G::closest(Fs, Fr);
    const double d = (Fr - Fs * G::to_matrix3d(best)).norm();
    for(int h = 0; h < 24; ++h)
      if((Fr - Fs * G::to_matrix3d(G::Element(h))).norm() < d - 1e-12) ++not_min;
  }
  HM_CHECK_EQ(wrong, 0);
  HM_CHECK_EQ(not_min, 0);
  HM_CHECK_EQ(G::find(G::matrix(G::Element(17))), 17);
  G::Matrix reflection = {{{-1, 0, 0}, {0, 1, 0}, {0, 0, 1}}};
  HM_CHECK_EQ(G::find(reflection), -1);
}

// --------------------------------------------------------------------- surface readers
static void test_surface_readers()
{
  const HM::Triangle_soup cube = HM::make_cube_surface(2.0, 1);
  HM_CHECK_EQ(cube.triangles.size(), std::size_t(12));
  // OFF (written by the package, read back exactly)
  HM::IO::write_off(tmp + "cube.off", cube);
  {
    HM::Triangle_soup s = HM::IO::read_surface(tmp + "cube.off");
    HM_CHECK(s.points == cube.points);
    HM_CHECK(s.triangles == cube.triangles);
  }
  // OFF with comments, counts on the header line, a quad, extra colour values
  write_text("quads.off",
             "OFF 8 6 0 # a cube with quads\n"
             "0 0 0\n1 0 0\n1 1 0\n0 1 0\n0 0 1\n1 0 1\n1 1 1\n0 1 1\n"
             "4 0 3 2 1\n4 4 5 6 7 255 0 0\n4 0 1 5 4\n4 1 2 6 5\n4 2 3 7 6\n4 3 0 4 7\n");
  // OBJ with slashes, negative indices, quads
  write_text("quads.obj",
             "# cube\nv 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\nv 0 0 1\nv 1 0 1\nv 1 1 1\nv 0 1 1\nvn 0 0 1\n"
             "f 1/1/1 4/1/1 3/1/1 2/1/1\nf 5//1 6//1 7//1 8//1\nf -8 -7 -3 -4\nf 2 3 7 6\nf 3 4 8 7\nf 4 1 5 8\n");
  // ASCII STL
  {
    std::string stl = "solid cube\n";
    for(const auto& t : cube.triangles)
    {
      stl += " facet normal 0 0 0\n  outer loop\n";
      for(int v : t)
      {
        std::ostringstream s;
        s.precision(17);
        s << "   vertex " << cube.points[v].x() << " " << cube.points[v].y() << " " << cube.points[v].z() << "\n";
        stl += s.str();
      }
      stl += "  endloop\n endfacet\n";
    }
    write_text("cube_ascii.stl", stl + "endsolid cube\n");
  }
  // binary STL, with a header that starts with "solid" (some exporters do that)
  {
    std::string b(80, ' ');
    b.replace(0, 5, "solid");
    HM::internal::store<std::uint32_t>(b, std::uint32_t(cube.triangles.size()), true);
    for(const auto& t : cube.triangles)
    {
      for(int k = 0; k < 3; ++k) HM::internal::store<float>(b, 0.f, true);
      for(int v : t)
        for(int d = 0; d < 3; ++d) HM::internal::store<float>(b, float(cube.points[v][d]), true);
      b.append(2, '\0');
    }
    write_text("cube_binary.stl", b);
  }
  // PLY: ASCII, binary little endian (float, uchar/int list), big endian (double, int/uint list)
  {
    std::ostringstream a;
    a << "ply\nformat ascii 1.0\ncomment cube\nelement vertex 8\nproperty float x\nproperty float y\n"
         "property float z\nproperty uchar red\nelement face 6\nproperty list uchar int vertex_indices\nend_header\n"
         "0 0 0 1\n1 0 0 1\n1 1 0 1\n0 1 0 1\n0 0 1 1\n1 0 1 1\n1 1 1 1\n0 1 1 1\n"
         "4 0 3 2 1\n4 4 5 6 7\n4 0 1 5 4\n4 1 2 6 5\n4 2 3 7 6\n4 3 0 4 7\n";
    write_text("quads.ply", a.str());
    for(int big = 0; big < 2; ++big)
    {
      std::string b = std::string("ply\nformat ") + (big ? "binary_big_endian" : "binary_little_endian") +
                      " 1.0\nelement vertex 8\n" +
                      (big ? "property double x\nproperty double y\nproperty double z\n"
                           : "property float x\nproperty float y\nproperty float z\n") +
                      "element face 12\n" +
                      (big ? "property list int uint vertex_indices\n" : "property list uchar int vertex_indices\n") +
                      "end_header\n";
      const bool le = !big;
      for(const Point_3& p : cube.points)
        for(int d = 0; d < 3; ++d)
        {
          if(big) HM::internal::store<double>(b, p[d], le);
          else HM::internal::store<float>(b, float(p[d]), le);
        }
      for(const auto& t : cube.triangles)
      {
        if(big) HM::internal::store<std::int32_t>(b, 3, le);
        else HM::internal::store<std::uint8_t>(b, 3, le);
        for(int v : t)
        {
          if(big) HM::internal::store<std::uint32_t>(b, std::uint32_t(v), le);
          else HM::internal::store<std::int32_t>(b, v, le);
        }
      }
      write_text(big ? "cube_be.ply" : "cube_le.ply", b);
    }
  }
  for(const char* f : {"quads.off", "quads.obj", "cube_ascii.stl", "cube_binary.stl", "quads.ply", "cube_le.ply",
                       "cube_be.ply"})
  {
    HM::Triangle_soup s = HM::IO::read_surface(tmp + f);
    HM_CHECK_EQ(s.points.size(), std::size_t(8));
    HM_CHECK_EQ(s.triangles.size(), std::size_t(12));
    HM::Surface_check c = HM::check_surface(s);
    hm_test::report(c.ok(), "surface from reader is valid", __FILE__, __LINE__, std::string(f) + ": " + c.problem);
    HM_CHECK_EQ(c.euler_characteristic, 2L);
    double lo = 1e9, hi = -1e9;
    for(const Point_3& p : s.points) { lo = std::min(lo, p.x()); hi = std::max(hi, p.x()); }
    HM_CHECK_EQ(lo, 0.);
    HM_CHECK((hi == 1. || hi == 2.));
  }
  {
    // the cube's six quads fan-triangulated, and said so
    const std::vector<std::string> w = HM::IO::read_surface(tmp + "quads.off").warnings;
    HM_CHECK_EQ(w.size(), std::size_t(1));
    HM_CHECK(!w.empty() && w.front() == "6 polygons with more than 3 corners were fan-triangulated");
  }
  HM_CHECK(HM::IO::is_surface_file("A.STL") && HM::IO::is_surface_file("x.Ply") && !HM::IO::is_surface_file("x.mesh"));
}

// --------------------------------------------------------------------- bad surfaces
static void test_bad_surfaces()
{
  HM_CHECK_THROWS(HM::IO::read_surface(tmp + "does_not_exist.off"), HM::FILE_NOT_FOUND);
  write_text("empty.off", "");
  HM_CHECK_THROWS(HM::IO::read_surface(tmp + "empty.off"), HM::PARSE_ERROR);
  write_text("x.xyz", "1 2 3\n");
  HM_CHECK_THROWS(HM::IO::read_surface(tmp + "x.xyz"), HM::UNKNOWN_FORMAT);
  write_text("notoff.off", "PLY\n3 1 0\n");
  HM_CHECK_THROWS(HM::IO::read_surface(tmp + "notoff.off"), HM::UNKNOWN_FORMAT);
  write_text("truncated.off", "OFF\n8 12 0\n0 0 0\n1 0 0\n1 1 0\n");
  HM_CHECK_THROWS(HM::IO::read_surface(tmp + "truncated.off"), HM::PARSE_ERROR);
  write_text("huge.off", "OFF\n1000000000 2000000000 0\n0 0 0\n");
  HM_CHECK_THROWS(HM::IO::read_surface(tmp + "huge.off"), HM::PARSE_ERROR);
  write_text("nan.off", "OFF\n4 4 0\n0 0 0\n1 0 0\nnan 1 0\n0 0 1\n3 0 2 1\n3 0 1 3\n3 1 2 3\n3 0 3 2\n");
  HM_CHECK_THROWS(HM::IO::read_surface(tmp + "nan.off"), HM::INVALID_GEOMETRY);
  write_text("inf.obj", "v 0 0 0\nv 1 0 0\nv 0 inf 0\nv 0 0 1\nf 1 3 2\nf 1 2 4\nf 2 3 4\nf 1 4 3\n");
  HM_CHECK_THROWS(HM::IO::read_surface(tmp + "inf.obj"), HM::INVALID_GEOMETRY);
  write_text("range.off", "OFF\n4 4 0\n0 0 0\n1 0 0\n0 1 0\n0 0 1\n3 0 2 1\n3 0 1 3\n3 1 2 7\n3 0 3 2\n");
  HM_CHECK_THROWS(HM::IO::read_surface(tmp + "range.off"), HM::INVALID_TOPOLOGY);
  write_text("negative.off", "OFF\n4 4 0\n0 0 0\n1 0 0\n0 1 0\n0 0 1\n3 0 2 1\n3 0 1 3\n3 1 2 -1\n3 0 3 2\n");
  HM_CHECK_THROWS(HM::IO::read_surface(tmp + "negative.off"), HM::INVALID_TOPOLOGY);
  write_text("short.stl", std::string(100, '\x01'));
  HM_CHECK_THROWS(HM::IO::read_surface(tmp + "short.stl"), HM::PARSE_ERROR);
  write_text("garbage.ply", "ply\nformat binary_little_endian 1.0\nelement vertex 99999999\nproperty float x\n"
                            "property float y\nproperty float z\nend_header\n\x01\x02");
  HM_CHECK_THROWS(HM::IO::read_surface(tmp + "garbage.ply"), HM::PARSE_ERROR);

  // surfaces that read fine but do not bound a volume
  auto check = [](const std::string& off) {
    write_text("s.off", off);
    HM::Triangle_soup s = HM::IO::read_surface(tmp + "s.off");
    return HM::check_surface(s);
  };
  const std::string tet_pts = "0 0 0\n1 0 0\n0 1 0\n0 0 1\n";
  HM_CHECK(check("OFF\n4 4 0\n" + tet_pts + "3 0 2 1\n3 0 1 3\n3 1 2 3\n3 0 3 2\n").ok());
  HM_CHECK_EQ(int(check("OFF\n4 3 0\n" + tet_pts + "3 0 2 1\n3 0 1 3\n3 1 2 3\n").code), int(HM::INVALID_TOPOLOGY)); // too few / open
  HM_CHECK_EQ(int(check("OFF\n5 4 0\n" + tet_pts + "2 2 2\n3 0 2 1\n3 0 1 3\n3 1 2 3\n3 0 3 4\n").code),
              int(HM::INVALID_TOPOLOGY)); // open
  {
    // two tetrahedra sharing one vertex: non-manifold vertex
    HM::Surface_check c = check("OFF\n7 8 0\n" + tet_pts + "0 0 -1\n-1 0 0\n0 -1 0\n"
                                "3 0 2 1\n3 0 1 3\n3 1 2 3\n3 0 3 2\n3 0 4 5\n3 0 5 6\n3 0 6 4\n3 4 6 5\n");
    HM_CHECK_EQ(int(c.code), int(HM::INVALID_TOPOLOGY));
    HM_CHECK(c.problem.find("vertex") != std::string::npos);
  }
  {
    // three triangles on one edge: non-manifold edge
    HM::Surface_check c = check("OFF\n5 6 0\n" + tet_pts + "1 1 1\n3 0 2 1\n3 0 1 3\n3 1 2 3\n3 0 3 2\n3 0 1 4\n3 1 0 4\n");
    HM_CHECK(!c.ok());
  }
  HM_CHECK_EQ(int(check("OFF\n4 4 0\n0 0 0\n1 0 0\n2 0 0\n0 0 1\n3 0 2 1\n3 0 1 3\n3 1 2 3\n3 0 3 2\n").code),
              int(HM::INVALID_GEOMETRY)); // degenerate triangle
  HM_CHECK_EQ(int(check("OFF\n4 4 0\n0 0 0\n1 0 0\n0 1 0\n1 1 0\n3 0 2 1\n3 0 1 3\n3 1 2 3\n3 0 3 2\n").code),
              int(HM::INVALID_GEOMETRY)); // flat: zero volume
  {
    // inward-oriented tetrahedron: accepted, reoriented outward
    write_text("inward.off", "OFF\n4 4 0\n" + tet_pts + "3 0 1 2\n3 0 3 1\n3 1 3 2\n3 0 2 3\n");
    HM::Triangle_soup s = HM::IO::read_surface(tmp + "inward.off");
    HM::Surface_check c = HM::check_surface(s);
    HM_CHECK(c.ok());
    HM_CHECK_EQ(s.warnings.size(), std::size_t(1));
    HM_CHECK(!s.warnings.empty() && s.warnings.front() == "4 triangles were reversed to orient the surface outward");
    // outward: the first triangle is now (0, 2, 1) up to rotation
    const auto& t = s.triangles[0];
    HM_CHECK(CGAL::orientation(s.points[t[0]], s.points[t[1]], s.points[t[2]], Point_3(0.2, 0.2, 0.2)) == CGAL::NEGATIVE);
  }
  {
    // two cubes overlapping: self-intersecting
    HM::Triangle_soup a = HM::make_cube_surface(1.0), b = HM::make_cube_surface(1.0);
    for(const Point_3& p : b.points) a.points.emplace_back(p.x() + 0.5, p.y() + 0.3, p.z() + 0.2);
    for(const auto& t : b.triangles) a.triangles.push_back({{t[0] + 8, t[1] + 8, t[2] + 8}});
    HM::Surface_check c = HM::check_surface(a);
    HM_CHECK_EQ(int(c.code), int(HM::SELF_INTERSECTING));
    HM_CHECK(c.self_intersecting_pairs > 0);
    HM_CHECK(c.problem.find("--repair") != std::string::npos);
    // the repair gives a valid surface (local repair cannot untangle two solids: wrapped)
    std::vector<std::string> log;
    HM::Triangle_soup r = HM::repair_surface(a, HM::Surface_repair_options(), &log);
    HM_CHECK(HM::check_surface(r).ok());
    HM_CHECK(!log.empty());
    // the smoothed envelope: fewer creased edges than the envelope as wrapped (whose facets
    // the alpha balls carve), still a valid surface, close to the input
    HM::Surface_repair_options raw;
    raw.smoothing_iterations = 0;
    HM::Triangle_soup w = HM::repair_surface(a, raw, nullptr);
    HM_CHECK(HM::check_surface(w).ok());
    const std::size_t creased_raw = creased_edges(w, 30.), creased_smooth = creased_edges(r, 30.);
    std::cout << "envelope of two cubes: " << creased_raw << " edges creased by more than 30 degrees as wrapped, "
              << creased_smooth << " smoothed" << std::endl;
    HM_CHECK(creased_smooth < creased_raw);
    // within 2% of the diagonal of the input, as on the corpus's femur (1%); the offset
    // alone puts it 1/2000 away
    const double diagonal = std::sqrt(1.5 * 1.5 + 1.3 * 1.3 + 1.2 * 1.2);
    const double largest = distance_to_soup(r, a) / diagonal;
    std::cout << "envelope of two cubes: largest distance to the input " << largest << " x diagonal" << std::endl;
    HM_CHECK(largest >= 1. / 2000. * 0.99 && largest < 0.02);
  }
}

// --------------------------------------------------------------------- tet meshes
// A cube [0,n]^3 split into 6 tets per unit cube (Kuhn subdivision: conforming).
static HM::Tetrahedral_mesh kuhn_cube(int n) { return hm_test::kuhn_cube_raw(n); }

static void test_tet_checks()
{
  {
    HM::Tetrahedral_mesh m = kuhn_cube(3);
    HM::Tetrahedral_mesh_preparation log = HM::prepare_tetrahedral_mesh(m);
    HM_CHECK_EQ(m.cells.size(), std::size_t(6 * 27));
    HM_CHECK(log.reoriented_cells > 0); // half of the Kuhn tets have negative orientation
    HM::Tetrahedral_mesh_check c = HM::check_tetrahedral_mesh(m);
    HM_CHECK(c.valid);
    HM_CHECK_EQ(c.euler_characteristic, 2L);
    HM_CHECK_EQ(c.components, std::size_t(1));
    HM_CHECK_EQ(c.boundary_facets, std::size_t(6 * 9 * 2));
    for(const auto& t : m.cells)
      HM_CHECK(CGAL::orientation(m.points[t[0]], m.points[t[1]], m.points[t[2]], m.points[t[3]]) == CGAL::POSITIVE);
    // every interior facet is seen from both sides
    for(std::size_t c2 = 0; c2 < m.cells.size(); ++c2)
      for(int i = 0; i < 4; ++i)
        if(m.neighbors[c2][i] >= 0) HM_CHECK_EQ(m.neighbors[m.neighbors[c2][i]][m.mirror_index(int(c2), i)], int(c2));
    // features at 60 degrees: the 12 cube edges (3 segments each), 8 corners, 6 patches
    HM_CHECK_EQ(m.feature_edges.size(), std::size_t(36));
    HM_CHECK_EQ(m.feature_corners.size(), std::size_t(8));
    std::set<int> patches;
    for(const auto& f : m.facet_patches) for(int p : f) if(p >= 0) patches.insert(p);
    HM_CHECK_EQ(patches.size(), std::size_t(6));
    HM_CHECK(m.is_feature_edge(0, 1) && !m.is_feature_edge(0, 5));
    const auto range = HM::dihedral_angle_range(m);
    HM_CHECK_NEAR(range.first, 45., 1e-9);
    HM_CHECK_NEAR(range.second, 90., 1e-9);
    HM::Triangle_soup b = HM::boundary_surface(m);
    HM_CHECK_EQ(b.triangles.size(), std::size_t(108));
    HM_CHECK(HM::check_surface(b).ok());
  }
  // matchings: set_matching keeps both sides inverse
  {
    HM::Tetrahedral_mesh m = kuhn_cube(1);
    HM::prepare_tetrahedral_mesh(m);
    m.matchings.assign(m.cells.size(), {{0, 0, 0, 0}});
    for(std::size_t c = 0; c < m.cells.size(); ++c)
      for(int i = 0; i < 4; ++i)
        if(m.neighbors[c][i] >= 0) m.set_matching(int(c), i, G::Element((c * 4 + i) % 24));
    for(std::size_t c = 0; c < m.cells.size(); ++c)
      for(int i = 0; i < 4; ++i)
        if(m.neighbors[c][i] >= 0)
          HM_CHECK_EQ(int(G::product(m.matchings[c][i], m.matchings[m.neighbors[c][i]][m.mirror_index(int(c), i)])), 0);
  }
  const std::vector<Point_3> pts = {Point_3(0, 0, 0), Point_3(1, 0, 0), Point_3(0, 1, 0), Point_3(0, 0, 1),
                                    Point_3(1, 1, 1), Point_3(-1, -1, -1), Point_3(0, 0, -1)};
  auto mesh = [&pts](std::vector<std::array<int, 4> > cells) {
    HM::Tetrahedral_mesh m;
    m.points = pts;
    m.cells = cells;
    return m;
  };
  {
    HM::Tetrahedral_mesh m = mesh({{{0, 1, 2, 3}}});
    HM::Tetrahedral_mesh_preparation log = HM::prepare_tetrahedral_mesh(m);
    HM_CHECK_EQ(m.points.size(), std::size_t(4)); // unused vertices dropped
    HM_CHECK_EQ(log.removed_unused_vertices, std::size_t(3));
  }
  {
    // an inverted tet: reoriented, with a warning
    HM::Tetrahedral_mesh m = mesh({{{0, 2, 1, 3}}});
    HM::Tetrahedral_mesh_preparation log = HM::prepare_tetrahedral_mesh(m);
    HM_CHECK_EQ(log.reoriented_cells, std::size_t(1));
    // (the helper's three spare points are dropped first)
    const std::vector<std::string> expected = {"3 unused vertices removed",
                                               "1 of 1 tetrahedra were inverted and have been reoriented"};
    HM_CHECK(log.warnings == expected);
  }
  {
    // two tets on the same side of their common facet: overlap
    HM::Tetrahedral_mesh m = mesh({{{0, 1, 2, 3}}, {{0, 1, 2, 4}}});
    HM_CHECK_THROWS(HM::prepare_tetrahedral_mesh(m), HM::INVALID_TOPOLOGY);
  }
  {
    // two tets touching at a vertex / along an edge: non-manifold
    HM::Tetrahedral_mesh a = mesh({{{0, 1, 2, 3}}, {{0, 5, 6, 2}}});
    HM_CHECK_THROWS(HM::prepare_tetrahedral_mesh(a), HM::INVALID_TOPOLOGY);
    HM::Tetrahedral_mesh b = mesh({{{0, 1, 2, 3}}, {{0, 1, 5, 6}}});
    HM_CHECK_THROWS(HM::prepare_tetrahedral_mesh(b), HM::INVALID_TOPOLOGY);
  }
  {
    HM::Tetrahedral_mesh m = mesh({{{0, 1, 2, 3}}, {{1, 2, 3, 4}}});
    HM::prepare_tetrahedral_mesh(m);
    HM_CHECK(HM::check_tetrahedral_mesh(m).valid);
  }
  {
    HM::Tetrahedral_mesh m = mesh({{{0, 1, 2, 3}}, {{0, 1, 2, 9}}});
    HM_CHECK_THROWS(HM::prepare_tetrahedral_mesh(m), HM::INVALID_TOPOLOGY); // index out of range
    HM::Tetrahedral_mesh d = mesh({{{0, 1, 2, 2}}});
    HM_CHECK_THROWS(HM::prepare_tetrahedral_mesh(d), HM::INVALID_GEOMETRY); // repeated vertex
    HM::Tetrahedral_mesh f = mesh({{{0, 1, 2, 3}}});
    f.points[3] = Point_3(0.5, 0.5, 0); // flat
    HM_CHECK_THROWS(HM::prepare_tetrahedral_mesh(f), HM::INVALID_GEOMETRY);
    HM::Tetrahedral_mesh dup = mesh({{{0, 1, 2, 3}}, {{1, 0, 3, 2}}});
    HM_CHECK_THROWS(HM::prepare_tetrahedral_mesh(dup), HM::INVALID_TOPOLOGY);
    HM::Tetrahedral_mesh nan = mesh({{{0, 1, 2, 3}}});
    nan.points[1] = Point_3(std::nan(""), 0, 0);
    HM_CHECK_THROWS(HM::prepare_tetrahedral_mesh(nan), HM::INVALID_GEOMETRY);
  }
  {
    // duplicate vertices (same coordinates) are merged: the two tets become neighbours
    HM::Tetrahedral_mesh m;
    m.points = {Point_3(0, 0, 0), Point_3(1, 0, 0), Point_3(0, 1, 0), Point_3(0, 0, 1),
                Point_3(1, 0, 0), Point_3(0, 1, 0), Point_3(0, 0, 1), Point_3(1, 1, 1)};
    m.cells = {{{0, 1, 2, 3}}, {{4, 5, 6, 7}}};
    HM::Tetrahedral_mesh_preparation log = HM::prepare_tetrahedral_mesh(m);
    HM_CHECK_EQ(log.merged_vertices, std::size_t(3));
    HM_CHECK_EQ(m.points.size(), std::size_t(5));
    int shared = 0;
    for(int i = 0; i < 4; ++i) shared += m.neighbors[0][i] == 1;
    HM_CHECK_EQ(shared, 1);
  }
}

// --------------------------------------------------------------------- local refinement
static double singular_length(const HM::Tetrahedral_mesh& m, const HM::Singularity_graph& g, bool surface)
{
  double l = 0;
  for(const HM::Singular_edge& e : g.edges)
    if(e.surface == surface) l += std::sqrt(CGAL::squared_distance(m.points[e.vertices[0]], m.points[e.vertices[1]]));
  return l;
}

static void test_local_refinement()
{
  HM::Tetrahedral_mesh m = kuhn_cube(3);
  HM::prepare_tetrahedral_mesh(m);
  std::mt19937 rng(21);
  m.frames.resize(m.cells.size());
  for(auto& F : m.frames) F = random_rotation(rng);
  HM::compute_matchings(m);
  const HM::Singularity_graph before = HM::compute_singularity_graph(m);
  const double interior_length = singular_length(m, before, false), surface_length = singular_length(m, before, true);
  HM_CHECK(!before.edges.empty());
  auto volume = [](const HM::Tetrahedral_mesh& t) {
    double v = 0;
    for(const auto& c : t.cells) v += CGAL::volume(t.points[c[0]], t.points[c[1]], t.points[c[2]], t.points[c[3]]);
    return v;
  };
  std::uniform_int_distribution<int> pick_edge(0, 5);
  static const int ce[6][2] = {{0, 1}, {0, 2}, {0, 3}, {1, 2}, {1, 3}, {2, 3}};
  int splits = 0;
  HM::Vertex_cell_index index(m);
  for(int k = 0; k < 60; ++k)
  {
    std::uniform_int_distribution<int> pick_cell(0, int(m.cells.size()) - 1);
    const int c = pick_cell(rng), e = pick_edge(rng);
    const int a = m.cells[c][ce[e][0]], b = m.cells[c][ce[e][1]];
    const std::size_t nv = m.points.size(), nc = m.cells.size();
    const int v = HM::split_edge(m, a, b, k % 2 ? &index : nullptr);
    if(k % 2 == 0) index = HM::Vertex_cell_index(m);
    if(v < 0) continue;
    ++splits;
    HM_CHECK_EQ(std::size_t(v), nv);
    HM_CHECK(m.cells.size() > nc);
    HM_CHECK_EQ(m.points[v], CGAL::midpoint(m.points[a], m.points[b]));
  }
  HM_CHECK(splits > 40);
  HM::Tetrahedral_mesh_check chk = HM::check_tetrahedral_mesh(m);
  HM_CHECK(chk.valid);
  HM_CHECK_EQ(chk.euler_characteristic, 2L);
  HM_CHECK_NEAR(volume(m), 27., 1e-10);
  std::size_t not_inverse = 0;
  for(std::size_t c = 0; c < m.cells.size(); ++c)
    for(int i = 0; i < 4; ++i)
    {
      const int n = m.neighbors[c][i];
      if(n >= 0 && m.matchings[n][m.mirror_index(int(c), i)] != G::inverse(m.matchings[c][i])) ++not_inverse;
      if(n < 0) HM_CHECK(m.facet_patches[c][i] >= 0 && m.normal_axes[c][i] >= 0);
    }
  HM_CHECK_EQ(not_inverse, std::size_t(0));
  // the adjacency kept by the splits is the one a rebuild finds
  {
    HM::Tetrahedral_mesh r = m;
    HM_CHECK_EQ(r.build_adjacency(), std::size_t(0));
    HM_CHECK(r.neighbors == m.neighbors);
  }
  // the singular set is only subdivided: same length, same boundary defects
  const HM::Singularity_graph after = HM::compute_singularity_graph(m);
  HM_CHECK_NEAR(singular_length(m, after, false), interior_length, 1e-9);
  HM_CHECK_NEAR(singular_length(m, after, true), surface_length, 1e-9);
  HM_CHECK_EQ(after.total_quarter_turns, before.total_quarter_turns);
  HM_CHECK_EQ(after.boundary_vertices.size(), before.boundary_vertices.size());
  // boundary-cell refinement: each of the 6 Kuhn tets of a cube has two boundary facets on
  // two faces of the cube; the edge opposite to their common edge is the cube diagonal,
  // shared by all six: one split, 12 cells with one boundary facet each
  {
    HM::Tetrahedral_mesh k = kuhn_cube(1);
    HM::prepare_tetrahedral_mesh(k);
    HM_CHECK_EQ(HM::refine_boundary_cells(k), std::size_t(1));
    HM_CHECK(HM::check_tetrahedral_mesh(k).valid);
    HM_CHECK_EQ(k.cells.size(), std::size_t(12));
    for(std::size_t c = 0; c < k.cells.size(); ++c)
    {
      int nb = 0;
      for(int i = 0; i < 4; ++i) nb += k.neighbors[c][i] < 0;
      HM_CHECK_EQ(nb, 1);
    }
    HM_CHECK_EQ(HM::refine_boundary_cells(k), std::size_t(0)); // nothing left to split
  }
}

// --------------------------------------------------------------------- tet I/O
static std::string vtk_binary_tets(const HM::Tetrahedral_mesh& m, bool v51)
{
  std::string s = std::string("# vtk DataFile Version ") + (v51 ? "5.1" : "4.2") + "\ntets\nBINARY\nDATASET UNSTRUCTURED_GRID\n";
  s += "POINTS " + std::to_string(m.points.size()) + " double\n";
  for(const Point_3& p : m.points) for(int d = 0; d < 3; ++d) HM::internal::store<double>(s, p[d], false);
  s += "\n";
  const std::size_t n = m.cells.size();
  if(v51)
  {
    s += "CELLS " + std::to_string(n + 1) + " " + std::to_string(4 * n) + "\nOFFSETS vtktypeint64\n";
    for(std::size_t i = 0; i <= n; ++i) HM::internal::store<std::int64_t>(s, std::int64_t(4 * i), false);
    s += "\nCONNECTIVITY vtktypeint64\n";
    for(const auto& c : m.cells) for(int v : c) HM::internal::store<std::int64_t>(s, v, false);
  }
  else
  {
    s += "CELLS " + std::to_string(n) + " " + std::to_string(5 * n) + "\n";
    for(const auto& c : m.cells)
    {
      HM::internal::store<std::int32_t>(s, 4, false);
      for(int v : c) HM::internal::store<std::int32_t>(s, v, false);
    }
  }
  s += "\nCELL_TYPES " + std::to_string(n) + "\n";
  for(std::size_t i = 0; i < n; ++i) HM::internal::store<std::int32_t>(s, 10, false);
  return s + "\nCELL_DATA " + std::to_string(n) + "\n";
}

static void test_tet_io()
{
  HM::Tetrahedral_mesh m = kuhn_cube(2);
  HM::prepare_tetrahedral_mesh(m);
  for(const char* ext : {".mesh", ".vtk"})
  {
    HM::IO::write_tetrahedral_mesh(tmp + "kuhn" + ext, m);
    HM::Tetrahedral_mesh r = HM::IO::read_tetrahedral_mesh(tmp + "kuhn" + ext);
    HM_CHECK(r.points == m.points);
    HM_CHECK(r.cells == m.cells);
    HM_CHECK(r.feature_edges == m.feature_edges);
  }
  for(int v51 = 0; v51 < 2; ++v51)
  {
    write_text("kuhn_bin.vtk", vtk_binary_tets(m, v51 == 1));
    HM::Tetrahedral_mesh r = HM::IO::read_tetrahedral_mesh(tmp + "kuhn_bin.vtk");
    HM_CHECK(r.points == m.points);
    HM_CHECK(r.cells == m.cells);
  }
  // an ASCII 5.1 file as VTK 9 writes it, with a triangle cell and METADATA
  write_text("v51.vtk", "# vtk DataFile Version 5.1\nvtk output\nASCII\nDATASET UNSTRUCTURED_GRID\n"
                        "POINTS 4 float\n0 0 0 1 0 0 0 1 0\n0 0 1\nMETADATA\nINFORMATION 0\n\n"
                        "CELLS 3 7\nOFFSETS vtktypeint64\n0 4 7\nCONNECTIVITY vtktypeint64\n0 1 2 3 0 1 2\n"
                        "CELL_TYPES 2\n10\n5\n");
  {
    std::vector<std::string> warnings;
    HM::Tetrahedral_mesh r = HM::IO::read_tetrahedral_mesh(tmp + "v51.vtk", 60., &warnings);
    HM_CHECK_EQ(r.cells.size(), std::size_t(1));
    HM_CHECK_EQ(warnings.size(), std::size_t(1)); // the ignored triangle
    HM_CHECK(!warnings.empty() && warnings.front() == "1 non-tetrahedral cells ignored");
  }
  // Medit with all inverted cells (reoriented), 1-based indices, extra sections
  write_text("inv.mesh", "MeshVersionFormatted 2\nDimension\n3\nVertices\n5\n0 0 0 0\n1 0 0 0\n0 1 0 0\n0 0 1 0\n"
                         "1 1 1 0\nTriangles\n1\n1 2 3 1\nTetrahedra\n2\n1 3 2 4 1\n2 4 3 5 1\nCorners\n1\n1\nEnd\n");
  {
    std::vector<std::string> warnings;
    HM::Tetrahedral_mesh r = HM::IO::read_tetrahedral_mesh(tmp + "inv.mesh", 60., &warnings);
    HM_CHECK_EQ(r.cells.size(), std::size_t(2));
    HM_CHECK(!warnings.empty() && warnings.front() == "2 of 2 tetrahedra were inverted and have been reoriented");
    HM_CHECK(HM::check_tetrahedral_mesh(r).valid);
  }
  // bad tet files
  write_text("range.mesh", "MeshVersionFormatted 1\nDimension 3\nVertices\n4\n0 0 0 0\n1 0 0 0\n0 1 0 0\n0 0 1 0\n"
                           "Tetrahedra\n1\n1 2 3 9 1\nEnd\n");
  HM_CHECK_THROWS(HM::IO::read_tetrahedral_mesh(tmp + "range.mesh"), HM::INVALID_TOPOLOGY);
  write_text("zero.mesh", "MeshVersionFormatted 1\nDimension 3\nVertices\n4\n0 0 0 0\n1 0 0 0\n2 0 0 0\n0 0 1 0\n"
                          "Tetrahedra\n1\n1 2 3 4 1\nEnd\n");
  HM_CHECK_THROWS(HM::IO::read_tetrahedral_mesh(tmp + "zero.mesh"), HM::INVALID_GEOMETRY);
  write_text("trunc.vtk", "# vtk DataFile Version 3.0\nx\nASCII\nDATASET UNSTRUCTURED_GRID\nPOINTS 4 double\n0 0 0 1 0 0\n");
  HM_CHECK_THROWS(HM::IO::read_tetrahedral_mesh(tmp + "trunc.vtk"), HM::PARSE_ERROR);
  write_text("huge.vtk", "# vtk DataFile Version 3.0\nx\nBINARY\nDATASET UNSTRUCTURED_GRID\nPOINTS 1000000000 double\n");
  HM_CHECK_THROWS(HM::IO::read_tetrahedral_mesh(tmp + "huge.vtk"), HM::PARSE_ERROR);
  write_text("poly.vtk", "# vtk DataFile Version 3.0\nx\nASCII\nDATASET POLYDATA\nPOINTS 1 double\n0 0 0\n");
  HM_CHECK_THROWS(HM::IO::read_tetrahedral_mesh(tmp + "poly.vtk"), HM::UNKNOWN_FORMAT);
  write_text("wedge.vtk", "# vtk DataFile Version 3.0\nx\nASCII\nDATASET UNSTRUCTURED_GRID\nPOINTS 6 double\n"
                          "0 0 0 1 0 0 0 1 0 0 0 1 1 0 1 0 1 1\nCELLS 1 7\n6 0 1 2 3 4 5\nCELL_TYPES 1\n13\n");
  HM_CHECK_THROWS(HM::IO::read_tetrahedral_mesh(tmp + "wedge.vtk"), HM::PARSE_ERROR);
  write_text("hexes.mesh", "MeshVersionFormatted 1\nDimension 3\nVertices\n8\n0 0 0 0\n1 0 0 0\n1 1 0 0\n0 1 0 0\n"
                           "0 0 1 0\n1 0 1 0\n1 1 1 0\n0 1 1 0\nHexahedra\n1\n1 2 3 4 5 6 7 8 1\nEnd\n");
  HM_CHECK_THROWS(HM::IO::read_tetrahedral_mesh(tmp + "hexes.mesh"), HM::INVALID_TOPOLOGY);
  HM_CHECK_EQ(HM::IO::read_hex_mesh(tmp + "hexes.mesh").hexes.size(), std::size_t(1));
  // atomic writes: no temporary file is left
  struct stat st;
  HM_CHECK(::stat((tmp + "kuhn.mesh.part").c_str(), &st) != 0);
  HM_CHECK_THROWS(HM::IO::write_tetrahedral_mesh(tmp + "no_such_dir/x.mesh", m), HM::INVALID_ARGUMENT);
}

// --------------------------------------------------------------------- hex quality
static HM::Hex_mesh hex_grid(int n, double h = 1.)
{
  HM::Hex_mesh g;
  auto id = [n](int i, int j, int k) { return (k * (n + 1) + j) * (n + 1) + i; };
  for(int k = 0; k <= n; ++k)
    for(int j = 0; j <= n; ++j)
      for(int i = 0; i <= n; ++i) g.points.emplace_back(h * i, h * j, h * k);
  for(int k = 0; k < n; ++k)
    for(int j = 0; j < n; ++j)
      for(int i = 0; i < n; ++i)
        g.hexes.push_back({{id(i, j, k), id(i + 1, j, k), id(i + 1, j + 1, k), id(i, j + 1, k), id(i, j, k + 1),
                            id(i + 1, j, k + 1), id(i + 1, j + 1, k + 1), id(i, j + 1, k + 1)}});
  return g;
}

static void test_hex_quality()
{
  const HM::Hex_mesh unit = hex_grid(1);
  std::array<Point_3, 8> c;
  for(int i = 0; i < 8; ++i) c[i] = unit.points[unit.hexes[0][i]];
  HM_CHECK_NEAR(HM::scaled_jacobian(c), 1., 1e-15);
  HM_CHECK(HM::is_positively_oriented(c));
  // a sheared parallelepiped: every Jacobian is sin(theta)
  for(double theta : {80., 45., 20.})
  {
    const double t = theta * CGAL_PI / 180;
    std::array<Point_3, 8> p;
    for(int i = 0; i < 8; ++i)
    {
      const Point_3& q = c[i];
      p[i] = Point_3(q.x() + q.y() * std::cos(t), q.y() * std::sin(t), q.z());
    }
    HM_CHECK_NEAR(HM::scaled_jacobian(p), std::sin(t), 1e-12);
  }
  // mirrored: inverted everywhere
  {
    std::array<Point_3, 8> p;
    for(int i = 0; i < 8; ++i) p[i] = Point_3(-c[i].x(), c[i].y(), c[i].z());
    HM_CHECK_NEAR(HM::scaled_jacobian(p), -1., 1e-15);
    HM_CHECK(!HM::is_positively_oriented(p));
  }
  // one corner pushed through the opposite face: negative corner Jacobian
  {
    std::array<Point_3, 8> p = c;
    p[6] = Point_3(0.2, 0.2, 0.2);
    HM_CHECK(HM::scaled_jacobian(p) < 0);
    HM_CHECK(!HM::is_positively_oriented(p));
  }
  // collapsed edge: Verdict returns its maximum value
  {
    std::array<Point_3, 8> p = c;
    p[1] = p[0];
    HM_CHECK_EQ(HM::scaled_jacobian(p), 1e30);
    HM_CHECK(!HM::is_positively_oriented(p));
  }
  // a flat-centre hex: corners positive but centre Jacobian exactly zero is not valid
  {
    std::array<Point_3, 8> p = c;
    for(int i = 4; i < 8; ++i) p[i] = Point_3(p[i].x(), p[i].y(), 0);
    HM_CHECK(!HM::is_positively_oriented(p));
  }

  // a 3x3x3 grid: valid, closed boundary, regular interior
  {
    HM::Hex_mesh g = hex_grid(3, 0.5);
    HM::Hex_mesh_check chk = HM::check_hex_mesh(g);
    HM_CHECK(chk.valid);
    HM_CHECK_EQ(chk.boundary_quads, std::size_t(54));
    HM_CHECK_EQ(chk.interior_quads, std::size_t(3 * 3 * 3 * 6 / 2 - 27));
    HM_CHECK_EQ(chk.euler_characteristic, 2L);
    HM::Triangle_soup box = HM::make_cube_surface(1.5, 1);
    HM::Hex_quality q = HM::evaluate_hex_quality(g, &box);
    HM_CHECK_NEAR(q.sj_min, 1., 1e-15);
    HM_CHECK_NEAR(q.sj_mean, 1., 1e-15);
    HM_CHECK_NEAR(q.edge_ratio_mean, 1., 1e-15);
    HM_CHECK_NEAR(q.dihedral_min_deg, 90., 1e-9);
    HM_CHECK_NEAR(q.dihedral_max_deg, 90., 1e-9);
    HM_CHECK_NEAR(q.hausdorff_rel, 0., 1e-12);
    HM_CHECK_EQ(q.interior_vertices, std::size_t(8));
    HM_CHECK_NEAR(q.regular_vertex_fraction, 1., 0);
    HM_CHECK_EQ(q.singular_interior_edges, std::size_t(0));
    HM_CHECK_EQ(q.sj_below_0_3, 0.);
    // against a box 0.1 larger in x: the distance is 0.1 / diagonal
    HM::Triangle_soup wide = box;
    for(Point_3& p : wide.points) if(p.x() > 1) p = Point_3(1.6, p.y(), p.z());
    double d = std::sqrt(1.6 * 1.6 + 2 * 1.5 * 1.5);
    HM_CHECK_NEAR(HM::evaluate_hex_quality(g, &wide).hausdorff_rel, 0.1 / d, 1e-9);
  }
  // invalid meshes
  {
    HM::Hex_mesh g = hex_grid(2);
    g.hexes.push_back(g.hexes[0]); // a quad in three hexes, quads with the same orientation
    HM::Hex_mesh_check chk = HM::check_hex_mesh(g);
    HM_CHECK(!chk.valid);
    HM_CHECK(chk.non_manifold_quads > 0 || chk.misoriented_quads > 0);
  }
  {
    HM::Hex_mesh g = hex_grid(2);
    std::swap(g.hexes[3][0], g.hexes[3][1]); // a twisted hex
    HM_CHECK(!HM::check_hex_mesh(g).valid);
  }
  {
    HM::Hex_mesh g = hex_grid(2);
    g.hexes.erase(g.hexes.begin() + 1);
    g.hexes.erase(g.hexes.begin() + 1); // hexes 0 and 3 now touch along an edge only
    HM_CHECK(!HM::check_hex_mesh(g).valid);
  }
  {
    HM::Hex_mesh g = hex_grid(2);
    g.points[13] = Point_3(1.2, 1.1, 0.9); // the centre vertex moved a little: still valid
    HM::Hex_mesh_check chk = HM::check_hex_mesh(g);
    HM_CHECK(chk.valid);
    g.points[13] = Point_3(1.9, 1.9, 1.9); // far out: inverts the opposite hexes
    HM_CHECK(HM::check_hex_mesh(g).inverted_hexes > 0);
  }
  // hex I/O round trip, VTK cell data
  {
    HM::Hex_mesh g = hex_grid(2);
    HM::IO::write_hex_mesh(tmp + "grid.vtk", g, {{"scaled_jacobian", std::vector<double>(8, 1.)}});
    HM::IO::write_hex_mesh(tmp + "grid.mesh", g);
    for(const char* f : {"grid.vtk", "grid.mesh"})
    {
      HM::Hex_mesh r = HM::IO::read_hex_mesh(tmp + f);
      HM_CHECK(r.points == g.points);
      HM_CHECK(r.hexes == g.hexes);
    }
    HM_CHECK_THROWS(HM::IO::write_hex_mesh(tmp + "bad.vtk", g, {{"x", std::vector<double>(3, 1.)}}), HM::INVALID_ARGUMENT);
    HM::IO::write_polylines_vtk(tmp + "lines.vtk", g.points, {{{0, 1}}, {{1, 2}}}, {{"class", {1., 2.}}});
    std::ifstream in(tmp + "lines.vtk");
    std::string all((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    HM_CHECK(all.find("CELL_TYPES 2\n3\n3\n") != std::string::npos);
    HM_CHECK(all.find("SCALARS class int 1") != std::string::npos);
  }
}

// --------------------------------------------------------------------- named parameters, report
template <typename NP>
static double get_tet_size(const NP& np)
{
  using CGAL::parameters::choose_parameter;
  using CGAL::parameters::get_parameter;
  return choose_parameter(get_parameter(np, HM::internal_np::tet_size), 0.03);
}
template <typename NP>
static unsigned get_seed(const NP& np)
{
  using CGAL::parameters::choose_parameter;
  using CGAL::parameters::get_parameter;
  return choose_parameter(get_parameter(np, CGAL::internal_np::random_seed), 0u);
}

static void test_parameters_and_report()
{
  HM_CHECK_EQ(get_tet_size(CGAL::parameters::default_values()), 0.03);
  HM_CHECK_EQ(get_tet_size(HM::parameters::tet_size(0.5)), 0.5);
  HM_CHECK_EQ(get_tet_size(HM::parameters::feature_angle(30.).tet_size(0.25).random_seed(9u)), 0.25);
  HM_CHECK_EQ(get_seed(HM::parameters::feature_angle(30.).tet_size(0.25).random_seed(9u)), 9u);
  HM_CHECK_EQ(get_seed(HM::parameters::tet_size(0.25)), 0u);

  HM::Report r;
  r.input = "a \"quoted\"\nname";
  r.tets = 10;
  r.stages.emplace_back("tets", 1.5);
  r.errors.push_back("x");
  r.quality = HM::Quality_summary();
  const std::string j = r.to_json();
  HM_CHECK(j.find("\"input\": \"a \\\"quoted\\\"\\nname\"") != std::string::npos);
  HM_CHECK(j.find("\"tets\": 10") != std::string::npos);
  HM_CHECK(j.find("\"hexes\": null") != std::string::npos);
  HM_CHECK(j.find("\"hausdorff_rel\": null") != std::string::npos); // NaN is not JSON
  HM_CHECK(j.find("{\"name\": \"tets\", \"seconds\": 1.5}") != std::string::npos);
  HM_CHECK(HM::is_input_error(HM::PARSE_ERROR) && !HM::is_input_error(HM::MAP_FAILED) &&
           !HM::is_input_error(HM::SUCCESS));
  HM_CHECK(std::string(HM::error_code_name(HM::SELF_INTERSECTING)) == "self-intersecting surface");
}

int main()
{
  ::mkdir(tmp.c_str(), 0755);
  test_octahedral_group();
  test_surface_readers();
  test_bad_surfaces();
  test_tet_checks();
  test_local_refinement();
  test_tet_io();
  test_hex_quality();
  test_parameters_and_report();
  return hm_test::finish("test_foundation");
}

// Copyright (c) 2026 The Hexahedral_meshing developers.
// This file is part of the Hexahedral_meshing package for CGAL.
// SPDX-License-Identifier: GPL-3.0-or-later OR LicenseRef-Commercial
//
// The compact tetrahedral mesh every stage works on (the manual's "Introduction"), its validity checks
// and the clean-up applied to tet meshes that come from files or from the user.

#ifndef CGAL_HEXAHEDRAL_MESHING_TETRAHEDRAL_MESH_H
#define CGAL_HEXAHEDRAL_MESHING_TETRAHEDRAL_MESH_H

#include <CGAL/Hexahedral_meshing/internal/config.h>
#include <CGAL/Hexahedral_meshing/internal/kernel.h>
#include <CGAL/Hexahedral_meshing/Error_code.h>
#include <CGAL/Hexahedral_meshing/Octahedral_group.h>
#include <CGAL/Hexahedral_meshing/Triangle_soup.h>

#include <Eigen/Core>

#include <algorithm>
#include <array>
#include <cstdint>
#include <string>
#include <vector>

namespace CGAL {
namespace Hexahedral_meshing {

/// \ingroup PkgHexahedralMeshingRef
/// A tetrahedral mesh with contiguous indices.  Cells are positively oriented
/// (`CGAL::orientation(p0,p1,p2,p3) == POSITIVE`); facet i of a cell is the one opposite
/// its corner i.  Per-cell data of the later stages (frames, matchings, parameters) lives
/// here too, so that local refinement can keep it consistent.
class Tetrahedral_mesh
{
public:
  typedef std::array<int, 4> Cell;
  typedef Octahedral_group::Element Matching;

  /// vertex positions
  std::vector<Point_3> points;
  /// cells, positively oriented
  std::vector<Cell> cells;
  /// `neighbors[c][i]`: the cell across facet i of c, or -1 on the boundary
  std::vector<std::array<int, 4> > neighbors;
  /// `facet_patches[c][i]`: the boundary patch of facet i of c (>= 0), -1 if interior
  std::vector<std::array<int, 4> > facet_patches;
  /// sharp feature edges as sorted vertex pairs (lower index first), sorted
  std::vector<std::array<int, 2> > feature_edges;
  /// feature corners (vertices), sorted
  std::vector<int> feature_corners;
  /// the feature edges that the frame field crosses with two hexes, not one or three: the
  /// flat creases (`compute_frame_field()` fills it, see
  /// `Frame_field_options::two_hex_flat_chains`); sorted, a subset of `feature_edges`
  std::vector<std::array<int, 2> > two_hex_feature_edges;

  /// per-cell frame (columns U, V, W), filled by the frame-field stage
  std::vector<Eigen::Matrix3d> frames;
  /// per-cell matchings `R_{c, neighbors[c][i]}` (the manual's "Conventions"); kept mutually inverse
  /// by `set_matching()`.  On a boundary facet the entry is the matching into a ghost
  /// cell outside (identity until the correction changes it): the facet's constrained
  /// parameter axis is then `matchings[c][i]` applied to its normal axis (see
  /// `parameter_normal_axis()`), and it enters the types of the facet's surface edges.
  std::vector<std::array<Matching, 4> > matchings;
  /// per boundary facet, the frame axis along its outward normal (the manual's "Conventions";
  /// near a two-hex feature edge, along the blend of that normal and the edge's bisector):
  /// `2 * k + (sign < 0)` for axis k of `frames[c]`; -1 on interior facets
  std::vector<std::array<std::int8_t, 4> > normal_axes;

  /// the normal axis k of boundary facet i of c and its sign (+1 or -1), as `normal_axes`
  /// records it
  std::pair<int, int> normal_axis(int c, int i) const
  {
    const int code = normal_axes[c][i];
    CGAL_precondition(code >= 0);
    return {code / 2, (code % 2) ? -1 : 1};
  }
  /// the axis (and sign) of cell c's parameters that is constant on boundary facet i: the
  /// normal axis carried by the facet's ghost matching, `K e_k` with K = matchings[c][i]
  std::pair<int, int> parameter_normal_axis(int c, int i) const
  {
    const std::pair<int, int> a = normal_axis(c, i);
    const Octahedral_group::Matrix& K = Octahedral_group::matrix(matchings[c][i]);
    for(int r = 0; r < 3; ++r)
      if(K[r][a.first] != 0) return {r, K[r][a.first] * a.second};
    return a;
  }

  std::size_t number_of_vertices() const { return points.size(); }
  std::size_t number_of_cells() const { return cells.size(); }

  /// the vertices of facet i (local indices), ordered so that the facet normal points
  /// out of the cell
  static const std::array<int, 3>& facet_local_vertices(int i)
  {
    static const std::array<int, 3> f[4] = {{{1, 2, 3}}, {{0, 3, 2}}, {{0, 1, 3}}, {{0, 2, 1}}};
    return f[i];
  }
  /// the vertices of facet i of cell c, outward oriented
  std::array<int, 3> facet(int c, int i) const
  {
    const std::array<int, 3>& l = facet_local_vertices(i);
    return {{cells[c][l[0]], cells[c][l[1]], cells[c][l[2]]}};
  }
  bool is_boundary_facet(int c, int i) const { return neighbors[c][i] < 0; }

  /// the index j such that `neighbors[neighbors[c][i]][j] == c`
  int mirror_index(int c, int i) const
  {
    const int n = neighbors[c][i];
    CGAL_precondition(n >= 0);
    for(int j = 0; j < 4; ++j)
      if(neighbors[n][j] == c)
        return j;
    CGAL_assertion_msg(false, "inconsistent adjacency");
    return -1;
  }
  /// the local index of vertex v in cell c, or -1
  int local_index(int c, int v) const
  {
    for(int i = 0; i < 4; ++i)
      if(cells[c][i] == v)
        return i;
    return -1;
  }

  /// sets `R_{c,n}` = g across facet i of c and `R_{n,c}` = g^-1 on the other side
  void set_matching(int c, int i, Matching g)
  {
    matchings[c][i] = g;
    const int n = neighbors[c][i];
    if(n >= 0)
      matchings[n][mirror_index(c, i)] = Octahedral_group::inverse(g);
  }

  /// whether {a,b} is a sharp feature edge
  bool is_feature_edge(int a, int b) const
  {
    std::array<int, 2> e = {{std::min(a, b), std::max(a, b)}};
    return std::binary_search(feature_edges.begin(), feature_edges.end(), e);
  }
  /// whether {a,b} is a feature edge crossed by two hexes (`two_hex_feature_edges`)
  bool is_two_hex_feature_edge(int a, int b) const
  {
    std::array<int, 2> e = {{std::min(a, b), std::max(a, b)}};
    return std::binary_search(two_hex_feature_edges.begin(), two_hex_feature_edges.end(), e);
  }
  bool is_feature_corner(int v) const
  {
    return std::binary_search(feature_corners.begin(), feature_corners.end(), v);
  }

  /// axis-aligned bounding-box diagonal of the vertices
  double bbox_diagonal() const;

  /// recomputes `neighbors` from `cells`.  Throws `Error(INVALID_TOPOLOGY)` if a facet is
  /// shared by more than two cells.  Returns the number of interior facets whose two cells
  /// induce the same orientation (folded, overlapping cells); 0 for a valid mesh.
  std::size_t build_adjacency();
};

/// \ingroup PkgHexahedralMeshingRef
/// What `check_tetrahedral_mesh()` found.
struct Tetrahedral_mesh_check
{
  bool valid = true;
  /// human-readable descriptions of the first problems found
  std::vector<std::string> problems;
  std::size_t inverted_cells = 0, degenerate_cells = 0, folded_facets = 0;
  std::size_t non_manifold_boundary_edges = 0, non_manifold_vertices = 0;
  std::size_t unused_vertices = 0;
  std::size_t boundary_vertices = 0, boundary_edges = 0, boundary_facets = 0;
  /// Euler characteristic V - E + F of the boundary surface
  long euler_characteristic = 0;
  /// connected components of cells (through facets)
  std::size_t components = 0;
  /// the non-manifold boundary edges and vertices found (at most 10000 each), so that a
  /// caller can repair them
  std::vector<std::array<int, 2> > non_manifold_edge_list;
  std::vector<int> non_manifold_vertex_list;

  /// one line: the first problem, and how many more
  std::string summary() const;
};

/// \ingroup PkgHexahedralMeshingRef
/// checks that `mesh` is a valid manifold tet mesh: indices in range, every cell
/// positively oriented (exact predicate), every facet in at most two cells with opposite
/// orientations, every vertex star connected, and the boundary a closed 2-manifold
/// (each edge in two boundary facets, each vertex link one cycle).  `neighbors` must be
/// up to date (see `Tetrahedral_mesh::build_adjacency()`).
CGAL_HM_INLINE Tetrahedral_mesh_check check_tetrahedral_mesh(const Tetrahedral_mesh& mesh);

/// \ingroup PkgHexahedralMeshingRef
/// What `prepare_tetrahedral_mesh()` changed.
struct Tetrahedral_mesh_preparation
{
  std::size_t merged_vertices = 0, removed_unused_vertices = 0, reoriented_cells = 0;
  std::vector<std::string> warnings;
};

/// \ingroup PkgHexahedralMeshingRef
/// turns raw arrays (`points`, `cells`) into a mesh the stages accept: rejects indices out
/// of range, repeated vertices in a cell, non-finite coordinates, degenerate (zero-volume)
/// and duplicate cells; merges vertices with identical coordinates, drops unused vertices,
/// reorients negatively oriented cells (with a warning); builds the adjacency and checks
/// the result with `check_tetrahedral_mesh()`; and, if the mesh has no feature edges,
/// detects them on the boundary with `detect_boundary_features()` and `feature_angle_deg`.
/// Throws `Error` with a one-line message on bad input.
CGAL_HM_INLINE Tetrahedral_mesh_preparation
prepare_tetrahedral_mesh(Tetrahedral_mesh& mesh, double feature_angle_deg = 30.);

/// \ingroup PkgHexahedralMeshingRef
/// marks as feature edges the boundary edges whose dihedral angle deviates from flat by
/// more than `angle_deg` (i.e. the angle between the two facet normals exceeds it),
/// splits the boundary into patches bounded by them (`facet_patches`) and marks as
/// corners the vertices with one or more than two incident feature edges.  The mesh
/// adjacency must be built.
CGAL_HM_INLINE void detect_boundary_features(Tetrahedral_mesh& mesh, double angle_deg);

/// \ingroup PkgHexahedralMeshingRef
/// numbers the boundary patches (`facet_patches`): the regions of boundary facets between
/// the feature edges.  The adjacency and the feature edges must be set.
CGAL_HM_INLINE void segment_boundary_patches(Tetrahedral_mesh& mesh);

namespace internal {
// Gives boundary facets without a patch (e.g. after cells were added to or removed from a
// Mesh_3 complex) the patch of a neighbouring boundary facet, and keeps only the feature
// edges and corners that lie on the boundary.  The adjacency must be built.
CGAL_HM_INLINE void complete_boundary_annotations(Tetrahedral_mesh& m);

inline Eigen::Vector3d eigen_point(const Point_3& p) { return Eigen::Vector3d(p.x(), p.y(), p.z()); }

// 1 for the vertices of feature edges and for the feature corners
inline std::vector<char> feature_vertex_flags(const Tetrahedral_mesh& m)
{
  std::vector<char> feature(m.points.size(), 0);
  for(const auto& f : m.feature_edges) feature[f[0]] = feature[f[1]] = 1;
  for(int v : m.feature_corners) feature[v] = 1;
  return feature;
}

// 1 for the vertices of boundary facets.  The adjacency must be built.
inline std::vector<char> boundary_vertex_flags(const Tetrahedral_mesh& m)
{
  std::vector<char> on_boundary(m.points.size(), 0);
  for(std::size_t c = 0; c < m.cells.size(); ++c)
    for(int i = 0; i < 4; ++i)
      if(m.neighbors[c][i] < 0)
        for(int v : m.facet(int(c), i)) on_boundary[v] = 1;
  return on_boundary;
}

// The normals the frames follow on the boundary.  Across a two-hex feature edge both sides
// carry one normal axis, so near it a facet follows a blend of its own normal and the
// bisector of the edge's two sides: the bisector on the crease, back to its own normal over
// a few rings of vertices, about 15 degrees per ring, so that the frames turn smoothly and
// no matching between neighbouring frames is a near tie (a sudden 45-degree turn would
// read as a quarter turn or not by chance).  Far from such edges, and on a mesh without
// them, every facet keeps its own normal.
struct Boundary_normal_targets
{
  std::vector<char> banded;             // per 4 c + i: the facet follows `target`
  std::vector<Eigen::Vector3d> target;  // per 4 c + i
  // the bisector of the two sides' unit normals at each two-hex feature edge (same order)
  std::vector<Eigen::Vector3d> bisector;
  Eigen::Vector3d operator()(int c, int i, const Eigen::Vector3d& own) const
  {
    const std::size_t f = std::size_t(c) * 4 + std::size_t(i);
    return f < banded.size() && banded[f] ? target[f] : own;
  }
};
// the targets of `m` (empty without two-hex feature edges).  The adjacency must be built
CGAL_HM_INLINE Boundary_normal_targets boundary_normal_targets(const Tetrahedral_mesh& m);

// the chains of feature edges: per edge of `feature_edges` the index of its chain, the edges
// joined at every vertex with exactly two of them (at a feature corner too if
// `through_corners`), the chains numbered in the order of their first edge; their number
// in `*chains` if given
CGAL_HM_INLINE std::vector<int> feature_edge_chains(const Tetrahedral_mesh& m, bool through_corners,
                                                    std::size_t* chains = nullptr);
} // namespace internal

/// \ingroup PkgHexahedralMeshingRef
/// the boundary facets of `mesh` as an outward-oriented triangle surface (only the
/// vertices it uses, numbered in order).  The adjacency must be built.
CGAL_HM_INLINE Triangle_soup boundary_surface(const Tetrahedral_mesh& mesh);

/// \ingroup PkgHexahedralMeshingRef
/// the smallest and largest dihedral angle of the cells, in degrees
CGAL_HM_INLINE std::pair<double, double> dihedral_angle_range(const Tetrahedral_mesh& mesh);

} // namespace Hexahedral_meshing
} // namespace CGAL

#if !defined(CGAL_HEXAHEDRAL_MESHING_SEPARATE_COMPILATION) || \
    defined(CGAL_HEXAHEDRAL_MESHING_COMPILE_TETRAHEDRAL_MESH)
#include <CGAL/Hexahedral_meshing/internal/Tetrahedral_mesh_impl.h>
#endif

#endif // CGAL_HEXAHEDRAL_MESHING_TETRAHEDRAL_MESH_H

// Copyright (c) 2026 The Hexahedral_meshing developers.
// This file is part of the Hexahedral_meshing package for CGAL.
// SPDX-License-Identifier: GPL-3.0-or-later OR LicenseRef-Commercial
//
// Stage 2: matchings, boundary normal axes and the complete singularity graph, internal
// and surface (the manual's "Conventions"; the paper's §4, eq. 5 and 6).

#ifndef CGAL_HEXAHEDRAL_MESHING_SINGULARITY_GRAPH_H
#define CGAL_HEXAHEDRAL_MESHING_SINGULARITY_GRAPH_H

#include <CGAL/Hexahedral_meshing/internal/config.h>
#include <CGAL/Hexahedral_meshing/Tetrahedral_mesh.h>
#include <CGAL/Hexahedral_meshing/Octahedral_group.h>
#include <CGAL/Hexahedral_meshing/Report.h>

#include <array>
#include <cstdint>
#include <string>
#include <unordered_map>
#include <utility>
#include <vector>

namespace CGAL {
namespace Hexahedral_meshing {

/// \ingroup PkgHexahedralMeshingRef
/// Statistics of `compute_matchings()`.
struct Matching_info
{
  /// the largest and mean angle (degrees) between the matched frames of neighbouring
  /// cells, i.e. the rotation angle of `(F_s R_st)^T F_t` over interior facets
  double max_matched_angle_deg = 0, mean_matched_angle_deg = 0;
};

/// \ingroup PkgHexahedralMeshingRef
/// computes the matching `R_st = argmin_R ||F_t - F_s R||` of every interior facet (stored
/// on both sides, mutually inverse) and the normal axis of every boundary facet (the frame
/// axis closest to its outward normal, or near a two-hex feature edge to the blend of that
/// normal and the edge's bisector, `Tetrahedral_mesh::two_hex_feature_edges`), from
/// `mesh.frames`.
CGAL_HM_INLINE Matching_info compute_matchings(Tetrahedral_mesh& mesh);

/// \ingroup PkgHexahedralMeshingRef
/// A singular edge (interior or on the boundary).
struct Singular_edge
{
  /// the vertices, lower index first: the type is that of the edge oriented from the first
  /// to the second
  std::array<int, 2> vertices;
  /// the cell the type is expressed in: the smallest cell index of an interior edge's ring,
  /// the first cell of a surface edge's fan (counter-clockwise about the edge)
  int cell = -1;
  /// the holonomy (eq. 5 for interior edges, eq. 6 for surface edges)
  Octahedral_group::Element type = 0;
  Octahedral_group::Class type_class = Octahedral_group::IDENTITY;
  bool surface = false;
  /// interior: rotation about a coordinate axis; surface: a quarter turn about a
  /// tangential axis (a sharp edge)
  bool admissible = false;
  /// interior: body- or face-diagonal rotation; surface: anything but flat, sharp or fold
  /// (never, with the closing transition of `compute_singularity_graph()`)
  bool compound = false;
  /// surface: a half turn (a fold)
  bool fold = false;
  /// interior edges: the hex valence the type implies, 3 or 5 (quarter turns), 2 or 6 (half
  /// turns).  Admissible surface edges: the interior dihedral angle in quarter turns,
  /// rounded (1 convex, 3 concave), a geometric reading: a quarter-turn surface edge between
  /// 135 and 225 degrees reads 2.  0 otherwise
  int valence = 0;
  /// part of a zigzag
  bool zigzag = false;
  /// admissible types: angle (degrees) between the rotation axis and the edge
  double axis_angle_deg = 0;
  /// surface edges: the two boundary facets (cell, local facet), first and last of the fan
  std::array<std::array<int, 2>, 2> boundary_facets = {{{{-1, -1}}, {{-1, -1}}}};
};

/// \ingroup PkgHexahedralMeshingRef
/// A boundary vertex whose parameter-domain angle defect is not zero, in quarter turns
/// (+1 at the corners of a cube, -1 at a saddle corner); only 0 and +-1 are admissible.
struct Singular_vertex
{
  int vertex = -1;
  int quarter_turns = 0;
  bool admissible() const { return quarter_turns == 1 || quarter_turns == -1; }
};

/// \ingroup PkgHexahedralMeshingRef
/// Two singular edges p-x and x-q in one facet, of equal types w.r.t. `cell` when read
/// as the path p -> x -> q (the manual's "Matchings and Singularity Graph").
struct Zigzag
{
  int cell = -1, facet = -1;
  std::array<int, 3> path;     ///< p, x, q
  std::array<int, 2> edges;    ///< indices into `Singularity_graph::edges`
  bool surface = false;        ///< at least one edge on the boundary
  /// one interior edge and one surface edge that is not a feature edge: an interior
  /// line ending on the surface where it meets a surface singularity of its own type
  /// (its axis is then tangent to the surface, which no hex mesh can follow)
  bool mixed = false;
};

/// \ingroup PkgHexahedralMeshingRef
/// A maximal chain of singular edges between nodes (or a closed loop).
struct Singular_polyline
{
  std::vector<int> edges;      ///< indices into `Singularity_graph::edges`, in order
  std::vector<int> vertices;   ///< edges.size() + 1 vertices (first == last if closed)
  bool closed = false;
  bool surface = false;
};

/// \ingroup PkgHexahedralMeshingRef
/// The singularity graph of a frame field with its matchings.
struct Singularity_graph
{
  std::vector<Singular_edge> edges;
  std::vector<Singular_vertex> boundary_vertices;
  /// graph nodes: vertices where polylines meet or end, or change kind
  std::vector<int> nodes;
  std::vector<Singular_polyline> polylines;
  std::vector<Zigzag> zigzags;
  /// boundary vertices where a convex crease of the field ends: one singular surface edge
  /// at the vertex, of valence 1 (sharper than 135 degrees: `Singular_edge::valence` is
  /// geometric, so an end on an edge flatter than that is not listed), and no other.  No hex mesh has such a vertex (a one-hex
  /// crease edge whose neighbouring surface edges are smooth goes on through its end; see
  /// the manual's "Integer-Grid Map"): the map pins cells there.  Fandisk's crease switches
  /// (where a fading crease's angle crosses 135 degrees) are such ends.
  std::vector<int> crease_ends;
  std::size_t interior_edge_count = 0, boundary_edge_count = 0, boundary_vertex_count = 0;
  /// sum of the boundary angle defects, in quarter turns (4 chi by Gauss-Bonnet)
  long total_quarter_turns = 0;
  /// boundary vertices whose defect disagrees (mod 4) with the product of the surface
  /// transitions around them: 0 unless the normal axes are inconsistent
  std::size_t defect_mismatches = 0;

  /// the paper's Table 1 counts
  Singularity_counts counts() const;
};

/// \ingroup PkgHexahedralMeshingRef
/// The curves of the feature edges of a tet mesh: maximal chains of `Tetrahedral_mesh::feature_edges`
/// through vertices with exactly two feature edges that are not feature corners (or closed
/// loops).  Returns the curve of every feature edge, in the order of `feature_edges`; curves
/// are numbered by their first feature edge.  `number_of_curves` receives their number.
CGAL_HM_INLINE std::vector<int> feature_edge_curves(const Tetrahedral_mesh& mesh, std::size_t* number_of_curves = nullptr);

/// \ingroup PkgHexahedralMeshingRef
/// How many hexes the field puts across each feature curve (`feature_edge_curves()`): an
/// edge has 2 if it is no singular edge (the two sides keep one normal axis), 1 or 3 if it
/// is an admissible surface edge of valence 1 (convex) or 3 (concave).  A curve whose edges
/// do not all have the same count switches somewhere along it: a crease end, or a change
/// no hex mesh has; a sharp type across a nearly flat edge (valence 2) or an inadmissible
/// one counts as such a switch too.
struct Curve_hex_counts
{
  std::size_t curves = 0;
  /// curves with one hex, two and three across every edge
  std::size_t one = 0, two = 0, three = 0;
  /// curves whose edges have different counts
  std::size_t mixed = 0;
  /// edges of `Tetrahedral_mesh::two_hex_feature_edges` that are singular (the field was
  /// to cross them with two hexes)
  std::size_t two_hex_singular = 0;
};

/// \ingroup PkgHexahedralMeshingRef
/// the hex counts of the feature curves of `mesh` under the singularity graph `graph`
CGAL_HM_INLINE Curve_hex_counts curve_hex_counts(const Tetrahedral_mesh& mesh, const Singularity_graph& graph);

/// \ingroup PkgHexahedralMeshingRef
/// computes the singularity graph of `mesh` from its frames, matchings and normal axes
/// (see `compute_matchings()`): the type of every interior edge (holonomy around it,
/// the manual's "Conventions") and of every boundary edge (the fan closed by the hinge rotation and the
/// one of the four transitions that keep the normal axes that makes the type closest to
/// admissible, the frames' alignment among equals, paper eq. 6), the angle defect
/// of every boundary vertex, the zigzags and the polylines.  Deterministic.
CGAL_HM_INLINE Singularity_graph compute_singularity_graph(const Tetrahedral_mesh& mesh);

/// \ingroup PkgHexahedralMeshingRef
/// the type of edge (a, b) oriented from a to b, expressed in cell c (which must contain
/// it): the interior holonomy, or the surface loop of eq. 6 started at c
CGAL_HM_INLINE Octahedral_group::Element edge_type(const Tetrahedral_mesh& mesh, int a, int b, int c);

namespace internal {
// whether p -> x -> q, two edges of a facet of cell c (`surface_*`: whether each is a
// surface edge), is a zigzag: both singular with equal types w.r.t. c, and not an interior
// edge with a feature edge (the graph's and the relabelling's rule)
CGAL_HM_INLINE bool is_zigzag(const Tetrahedral_mesh& mesh, int p, int x, int q, int c, bool surface_px, bool surface_xq);
// per vertex: whether an interior singular line may end there -- a smooth boundary vertex
// (on no feature edge) with an admissible angle defect, where the line's axis is normal to
// the surface.  At other boundary vertices its axis is tangent to a boundary facet, which
// puts the whole line in that facet's integer plane (the correction's lifts and the map's
// pinning lines use this rule)
CGAL_HM_INLINE std::vector<char> proper_line_ends(const Tetrahedral_mesh& mesh, const Singularity_graph& graph);
// the type and classification of edge a -> b (a < b) from a cell c containing it; returns
// true if the edge is singular (and fills e); `boundary` tells whether it is a surface edge
CGAL_HM_INLINE bool classify_edge(const Tetrahedral_mesh& mesh, int a, int b, int c, Singular_edge& e,
                                  bool* boundary = nullptr);

// What a graph build keeps so that the next one classifies again only the edges of the
// cells whose matchings, normal axes or frames changed in between: the correction builds
// a graph after every fix step, and a step changes a few hundred cells of 10^5
struct Graph_boundary_facet
{
  int cell, facet;
  std::array<int, 3> v;
  Eigen::Vector3d normal, tangent;
  double theta; // angle of the cross axis (k+1)%3, from `tangent`, about `normal`
};
// across a boundary edge, from its first facet to the other: kappa and the period jump p
struct Graph_boundary_jump { int from, to; double kappa; int p; Octahedral_group::Element T; }; // T: the closing transition from -> to
struct Graph_edge_cache
{
  std::vector<std::array<int, 3> > all; // unique edges (a < b, lexicographic) and their smallest cell
  std::vector<char> singular, is_boundary; // per edge of `all`
  std::unordered_map<std::uint64_t, Singular_edge> found; // the singular ones, by edge key
  // the boundary: facets (bf_index: 4 per cell, -1 inside), jumps per boundary edge, the
  // facets around each vertex (previous vertex, facet) and each vertex's defect
  std::vector<Graph_boundary_facet> bf;
  std::vector<int> bf_index;
  std::unordered_map<std::uint64_t, Graph_boundary_jump> jumps;
  std::vector<std::vector<std::pair<int, int> > > around;
  std::vector<int> quarter_turns;
  std::vector<char> mismatch;
  // the mesh as it was classified
  std::vector<Tetrahedral_mesh::Cell> cells;
  std::vector<std::array<int, 4> > neighbors;
  std::vector<Point_3> points;
  std::vector<std::array<Tetrahedral_mesh::Matching, 4> > matchings;
  std::vector<std::array<std::int8_t, 4> > normal_axes;
  std::vector<Eigen::Matrix3d> frames;
  bool valid = false;
  // buffers a refinement merges the edge list into
  std::vector<std::array<int, 3> > all_scratch;
  std::vector<char> singular_scratch, boundary_scratch;
};

// the graph of `mesh`, classifying again only the edges of the cells that changed since
// `cache` was filled (everything on its first use or after a refinement); same result as
// compute_singularity_graph()
CGAL_HM_INLINE Singularity_graph update_singularity_graph(const Tetrahedral_mesh& mesh, Graph_edge_cache& cache);
} // namespace internal

} // namespace Hexahedral_meshing
} // namespace CGAL

#if !defined(CGAL_HEXAHEDRAL_MESHING_SEPARATE_COMPILATION) || \
    defined(CGAL_HEXAHEDRAL_MESHING_COMPILE_SINGULARITY_GRAPH)
#include <CGAL/Hexahedral_meshing/internal/singularity_graph_impl.h>
#endif

#endif // CGAL_HEXAHEDRAL_MESHING_SINGULARITY_GRAPH_H

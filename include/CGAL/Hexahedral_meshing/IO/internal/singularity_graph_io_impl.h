// Copyright (c) 2026 The Hexahedral_meshing developers.
// This file is part of the Hexahedral_meshing package for CGAL.
// SPDX-License-Identifier: GPL-3.0-or-later OR LicenseRef-Commercial
//
// Implementation of <CGAL/Hexahedral_meshing/IO/singularity_graph_io.h>.

#ifndef CGAL_HEXAHEDRAL_MESHING_IO_INTERNAL_SINGULARITY_GRAPH_IO_IMPL_H
#define CGAL_HEXAHEDRAL_MESHING_IO_INTERNAL_SINGULARITY_GRAPH_IO_IMPL_H

#include <CGAL/Hexahedral_meshing/IO/singularity_graph_io.h>
#include <CGAL/Hexahedral_meshing/IO/hex_io.h>
#include <CGAL/Hexahedral_meshing/Error_code.h>

#include <array>
#include <vector>

namespace CGAL {
namespace Hexahedral_meshing {

namespace IO {

CGAL_HM_INLINE void write_singularity_graph(const std::string& filename, const Tetrahedral_mesh& m,
                                            const std::vector<std::pair<const Singularity_graph*, int> >& graphs)
{
  std::vector<int> id(m.points.size(), -1);
  std::vector<Point_3> pts;
  auto vid = [&](int v) {
    if(v < 0 || std::size_t(v) >= m.points.size())
      throw Error(INVALID_ARGUMENT, filename + ": the graph references a vertex the mesh does not have");
    if(id[v] < 0) { id[v] = int(pts.size()); pts.push_back(m.points[v]); }
    return id[v];
  };
  std::vector<std::array<int, 2> > segments;
  std::vector<int> vertex_cells;
  std::vector<double> cls, surface, admissible, compound, fold, valence, zigzag, defect, stage;
  std::vector<double> vcls, vsurface, vadm, vcomp, vfold, vval, vzz, vdef, vstage;
  for(const auto& gs : graphs)
  {
    for(const Singular_edge& e : gs.first->edges)
    {
      segments.push_back({{vid(e.vertices[0]), vid(e.vertices[1])}});
      cls.push_back(double(e.type_class));
      surface.push_back(e.surface);
      admissible.push_back(e.admissible);
      compound.push_back(e.compound);
      fold.push_back(e.fold);
      valence.push_back(e.valence);
      zigzag.push_back(e.zigzag);
      defect.push_back(0);
      stage.push_back(gs.second);
    }
    for(const Singular_vertex& v : gs.first->boundary_vertices)
    {
      vertex_cells.push_back(vid(v.vertex));
      vcls.push_back(-1);
      vsurface.push_back(1);
      vadm.push_back(v.admissible());
      vcomp.push_back(0);
      vfold.push_back(0);
      vval.push_back(0);
      vzz.push_back(0);
      vdef.push_back(v.quarter_turns);
      vstage.push_back(gs.second);
    }
  }
  auto cat = [](std::vector<double> a, const std::vector<double>& b) {
    a.insert(a.end(), b.begin(), b.end());
    return a;
  };
  Data_arrays data = {{"class", cat(cls, vcls)},         {"surface", cat(surface, vsurface)},
                      {"admissible", cat(admissible, vadm)}, {"compound", cat(compound, vcomp)},
                      {"fold", cat(fold, vfold)},          {"valence", cat(valence, vval)},
                      {"zigzag", cat(zigzag, vzz)},        {"defect_quarter_turns", cat(defect, vdef)},
                      {"stage", cat(stage, vstage)}};
  write_polylines_vtk(filename, pts, segments, data, vertex_cells);
}

} // namespace IO

} // namespace Hexahedral_meshing
} // namespace CGAL

#endif // CGAL_HEXAHEDRAL_MESHING_IO_INTERNAL_SINGULARITY_GRAPH_IO_IMPL_H

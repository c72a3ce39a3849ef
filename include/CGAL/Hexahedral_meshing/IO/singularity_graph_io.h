// Copyright (c) 2026 The Hexahedral_meshing developers.
// This file is part of the Hexahedral_meshing package for CGAL.
// SPDX-License-Identifier: GPL-3.0-or-later OR LicenseRef-Commercial
//
// Singularity graphs as VTK polylines, for viewing.

#ifndef CGAL_HEXAHEDRAL_MESHING_IO_SINGULARITY_GRAPH_IO_H
#define CGAL_HEXAHEDRAL_MESHING_IO_SINGULARITY_GRAPH_IO_H

#include <CGAL/Hexahedral_meshing/internal/config.h>
#include <CGAL/Hexahedral_meshing/Tetrahedral_mesh.h>
#include <CGAL/Hexahedral_meshing/singularity_graph.h>

#include <string>
#include <utility>
#include <vector>

namespace CGAL {
namespace Hexahedral_meshing {

namespace IO {
/// \ingroup PkgHexahedralMeshingIO
/// writes one or more singularity graphs of `mesh` as VTK: one VTK_LINE cell per singular
/// edge and one VTK_VERTEX cell per singular boundary vertex, with cell data `class` (the
/// class of the type, `Octahedral_group::Class`), `surface`, `admissible`, `compound`,
/// `fold`, `valence`, `zigzag`, `defect_quarter_turns` (vertex cells) and `stage` (the
/// second member of each pair, e.g. 0 before correction, 1 after).
CGAL_HM_INLINE void write_singularity_graph(const std::string& filename, const Tetrahedral_mesh& mesh,
                                            const std::vector<std::pair<const Singularity_graph*, int> >& graphs);
} // namespace IO

} // namespace Hexahedral_meshing
} // namespace CGAL

#if !defined(CGAL_HEXAHEDRAL_MESHING_SEPARATE_COMPILATION) || \
    defined(CGAL_HEXAHEDRAL_MESHING_COMPILE_IO)
#include <CGAL/Hexahedral_meshing/IO/internal/singularity_graph_io_impl.h>
#endif

#endif // CGAL_HEXAHEDRAL_MESHING_IO_SINGULARITY_GRAPH_IO_H

// Copyright (c) 2026 The Hexahedral_meshing developers.
// This file is part of the Hexahedral_meshing package for CGAL.
// SPDX-License-Identifier: GPL-3.0-or-later OR LicenseRef-Commercial
//
// Hexahedral meshes: Medit .mesh (Hexahedra) and VTK legacy .vtk (VTK_HEXAHEDRON).

#ifndef CGAL_HEXAHEDRAL_MESHING_IO_HEX_IO_H
#define CGAL_HEXAHEDRAL_MESHING_IO_HEX_IO_H

#include <CGAL/Hexahedral_meshing/internal/config.h>
#include <CGAL/Hexahedral_meshing/Hex_mesh.h>

#include <string>
#include <utility>
#include <vector>

namespace CGAL {
namespace Hexahedral_meshing {
namespace IO {

/// per-cell or per-point arrays written with a mesh: (name, one value per element)
typedef std::vector<std::pair<std::string, std::vector<double> > > Data_arrays;

/// \ingroup PkgHexahedralMeshingIO
/// writes `hexes` as Medit `.mesh` or VTK legacy ASCII `.vtk` (cell type 12,
/// VTK_HEXAHEDRON, corners in VTK order), by extension.  `cell_data` (VTK only) adds one
/// scalar array per entry, e.g. the scaled Jacobian of every hex.
CGAL_HM_INLINE void write_hex_mesh(const std::string& filename, const Hex_mesh& hexes,
                                   const Data_arrays& cell_data = Data_arrays());

/// \ingroup PkgHexahedralMeshingIO
/// reads the hexahedra of a Medit `.mesh` or VTK `.vtk` file (VTK_HEXAHEDRON and
/// VTK_VOXEL cells; other cells are ignored).  Checks indices and coordinates, not the
/// validity of the hexes (see `check_hex_mesh()`).
CGAL_HM_INLINE Hex_mesh read_hex_mesh(const std::string& filename);

/// \ingroup PkgHexahedralMeshingIO
/// writes line segments (pairs of point indices) as a VTK legacy unstructured grid of
/// VTK_LINE cells, followed by one VTK_VERTEX cell per entry of `vertex_cells`, with
/// cell-data arrays (one value per segment, then per vertex cell), e.g. the singularity
/// graph.
CGAL_HM_INLINE void write_polylines_vtk(const std::string& filename,
                                        const std::vector<Point_3>& points,
                                        const std::vector<std::array<int, 2> >& segments,
                                        const Data_arrays& cell_data = Data_arrays(),
                                        const std::vector<int>& vertex_cells = std::vector<int>());

} // namespace IO
} // namespace Hexahedral_meshing
} // namespace CGAL

#if !defined(CGAL_HEXAHEDRAL_MESHING_SEPARATE_COMPILATION) || \
    defined(CGAL_HEXAHEDRAL_MESHING_COMPILE_IO)
#include <CGAL/Hexahedral_meshing/IO/internal/volume_io_impl.h>
#endif

#endif // CGAL_HEXAHEDRAL_MESHING_IO_HEX_IO_H

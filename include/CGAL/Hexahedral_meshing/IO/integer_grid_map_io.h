// Copyright (c) 2026 The Hexahedral_meshing developers.
// This file is part of the Hexahedral_meshing package for CGAL.
// SPDX-License-Identifier: GPL-3.0-or-later OR LicenseRef-Commercial
//
// The parametrized tet mesh of an integer-grid map as VTK, for viewing.

#ifndef CGAL_HEXAHEDRAL_MESHING_IO_INTEGER_GRID_MAP_IO_H
#define CGAL_HEXAHEDRAL_MESHING_IO_INTEGER_GRID_MAP_IO_H

#include <CGAL/Hexahedral_meshing/internal/config.h>
#include <CGAL/Hexahedral_meshing/Tetrahedral_mesh.h>
#include <CGAL/Hexahedral_meshing/integer_grid_map.h>

#include <string>

namespace CGAL {
namespace Hexahedral_meshing {

namespace IO {
/// \ingroup PkgHexahedralMeshingIO
/// writes the parametrized tet mesh for viewing: an exploded VTK mesh (four points per
/// cell) with point data `uvw` (the corner parameters) and cell data `orientation`
/// (+1, 0, -1 in parameter space) and `cut_facets`
CGAL_HM_INLINE void write_integer_grid_map(const std::string& filename, const Tetrahedral_mesh& mesh,
                                           const Integer_grid_map& map);
} // namespace IO

} // namespace Hexahedral_meshing
} // namespace CGAL

#if !defined(CGAL_HEXAHEDRAL_MESHING_SEPARATE_COMPILATION) || \
    defined(CGAL_HEXAHEDRAL_MESHING_COMPILE_IO)
#include <CGAL/Hexahedral_meshing/IO/internal/integer_grid_map_io_impl.h>
#endif

#endif // CGAL_HEXAHEDRAL_MESHING_IO_INTEGER_GRID_MAP_IO_H

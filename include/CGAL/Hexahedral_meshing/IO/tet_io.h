// Copyright (c) 2026 The Hexahedral_meshing developers.
// This file is part of the Hexahedral_meshing package for CGAL.
// SPDX-License-Identifier: GPL-3.0-or-later OR LicenseRef-Commercial
//
// Tetrahedral meshes: Medit .mesh and VTK legacy .vtk (ASCII and binary; file versions
// up to 4.2 and 5.1).

#ifndef CGAL_HEXAHEDRAL_MESHING_IO_TET_IO_H
#define CGAL_HEXAHEDRAL_MESHING_IO_TET_IO_H

#include <CGAL/Hexahedral_meshing/internal/config.h>
#include <CGAL/Hexahedral_meshing/Tetrahedral_mesh.h>

#include <string>

namespace CGAL {
namespace Hexahedral_meshing {
namespace IO {

/// \ingroup PkgHexahedralMeshingIO
/// returns `true` if the extension of `filename` is .mesh or .vtk (case-insensitive).
CGAL_HM_INLINE bool is_volume_mesh_file(const std::string& filename);

/// \ingroup PkgHexahedralMeshingIO
/// reads the tetrahedra of a Medit `.mesh` or VTK legacy `.vtk` file (other cells such
/// as triangles and edges are ignored) and prepares them with
/// `prepare_tetrahedral_mesh()`: vertices merged and cleaned, inverted cells reoriented,
/// validity checked, boundary features detected with `feature_angle_deg`.  Warnings go to
/// `warnings` if it is not null.  Throws `Error` with a one-line message naming the file.
CGAL_HM_INLINE Tetrahedral_mesh read_tetrahedral_mesh(const std::string& filename,
                                                      double feature_angle_deg = 30.,
                                                      std::vector<std::string>* warnings = nullptr);

/// \ingroup PkgHexahedralMeshingIO
/// writes `mesh` as Medit `.mesh` (with its boundary triangles, referenced by patch + 1,
/// its feature edges and corners) or as VTK legacy ASCII `.vtk`, by extension.  The file is
/// written to a temporary name and renamed, so it is never left half-written.
CGAL_HM_INLINE void write_tetrahedral_mesh(const std::string& filename, const Tetrahedral_mesh& mesh);

} // namespace IO
} // namespace Hexahedral_meshing
} // namespace CGAL

#if !defined(CGAL_HEXAHEDRAL_MESHING_SEPARATE_COMPILATION) || \
    defined(CGAL_HEXAHEDRAL_MESHING_COMPILE_IO)
#include <CGAL/Hexahedral_meshing/IO/internal/volume_io_impl.h>
#endif

#endif // CGAL_HEXAHEDRAL_MESHING_IO_TET_IO_H

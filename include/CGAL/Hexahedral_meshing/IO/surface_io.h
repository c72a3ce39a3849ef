// Copyright (c) 2026 The Hexahedral_meshing developers.
// This file is part of the Hexahedral_meshing package for CGAL.
// SPDX-License-Identifier: GPL-3.0-or-later OR LicenseRef-Commercial
//
// Readers and writer for triangle surfaces: OFF, OBJ, STL (ASCII and binary),
// PLY (ASCII and binary).

#ifndef CGAL_HEXAHEDRAL_MESHING_IO_SURFACE_IO_H
#define CGAL_HEXAHEDRAL_MESHING_IO_SURFACE_IO_H

#include <CGAL/Hexahedral_meshing/internal/config.h>
#include <CGAL/Hexahedral_meshing/Triangle_soup.h>
#include <CGAL/Hexahedral_meshing/Error_code.h>

#include <string>

namespace CGAL {
namespace Hexahedral_meshing {
namespace IO {

/// \ingroup PkgHexahedralMeshingIO
/// returns `true` if the extension of `filename` is one of the surface formats
/// (.off, .obj, .stl, .ply; case-insensitive).
CGAL_HM_INLINE bool is_surface_file(const std::string& filename);

/// \ingroup PkgHexahedralMeshingIO
/// reads a triangle surface.  The format is chosen by the extension; polygons with more
/// than three corners are fan-triangulated (noted in `Triangle_soup::warnings`), STL
/// vertices with identical coordinates are merged.  The readers check what a file can get
/// wrong: counts that do not fit the file size, truncated data, non-numbers, non-finite
/// coordinates, indices out of range.  Throws `Error` with a one-line message that starts
/// with the file name.  (Whether the surface bounds a volume is checked by
/// `check_surface()`.)
CGAL_HM_INLINE Triangle_soup read_surface(const std::string& filename);

/// \ingroup PkgHexahedralMeshingIO
/// writes `soup` as an OFF file (coordinates with 17 significant digits).
CGAL_HM_INLINE void write_off(const std::string& filename, const Triangle_soup& soup);

} // namespace IO
} // namespace Hexahedral_meshing
} // namespace CGAL

#if !defined(CGAL_HEXAHEDRAL_MESHING_SEPARATE_COMPILATION) || \
    defined(CGAL_HEXAHEDRAL_MESHING_COMPILE_IO)
#include <CGAL/Hexahedral_meshing/IO/internal/surface_io_impl.h>
#endif

#endif // CGAL_HEXAHEDRAL_MESHING_IO_SURFACE_IO_H

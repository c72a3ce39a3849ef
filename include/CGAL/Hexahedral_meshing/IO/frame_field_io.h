// Copyright (c) 2026 The Hexahedral_meshing developers.
// This file is part of the Hexahedral_meshing package for CGAL.
// SPDX-License-Identifier: GPL-3.0-or-later OR LicenseRef-Commercial
//
// Frame fields: one frame per cell in a text file.

#ifndef CGAL_HEXAHEDRAL_MESHING_IO_FRAME_FIELD_IO_H
#define CGAL_HEXAHEDRAL_MESHING_IO_FRAME_FIELD_IO_H

#include <CGAL/Hexahedral_meshing/internal/config.h>
#include <CGAL/Hexahedral_meshing/Tetrahedral_mesh.h>
#include <CGAL/Hexahedral_meshing/frame_field.h>

#include <string>

namespace CGAL {
namespace Hexahedral_meshing {

namespace IO {
/// \ingroup PkgHexahedralMeshingIO
/// reads a frame field: a text file with one line per cell, the nine entries of its 3x3
/// frame row by row (columns are U, V, W); `#` starts a comment.  The number of frames
/// must equal the number of cells.  Installs it with `set_frame_field()`.
CGAL_HM_INLINE void read_frame_field(const std::string& filename, Tetrahedral_mesh& mesh);
/// \ingroup PkgHexahedralMeshingIO
/// writes `mesh.frames` in the format of `read_frame_field()`
CGAL_HM_INLINE void write_frame_field(const std::string& filename, const Tetrahedral_mesh& mesh);
} // namespace IO

} // namespace Hexahedral_meshing
} // namespace CGAL

#if !defined(CGAL_HEXAHEDRAL_MESHING_SEPARATE_COMPILATION) || \
    defined(CGAL_HEXAHEDRAL_MESHING_COMPILE_IO)
#include <CGAL/Hexahedral_meshing/IO/internal/frame_field_io_impl.h>
#endif

#endif // CGAL_HEXAHEDRAL_MESHING_IO_FRAME_FIELD_IO_H

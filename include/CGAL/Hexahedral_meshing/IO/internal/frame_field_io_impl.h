// Copyright (c) 2026 The Hexahedral_meshing developers.
// This file is part of the Hexahedral_meshing package for CGAL.
// SPDX-License-Identifier: GPL-3.0-or-later OR LicenseRef-Commercial
//
// Implementation of <CGAL/Hexahedral_meshing/IO/frame_field_io.h>.

#ifndef CGAL_HEXAHEDRAL_MESHING_IO_INTERNAL_FRAME_FIELD_IO_IMPL_H
#define CGAL_HEXAHEDRAL_MESHING_IO_INTERNAL_FRAME_FIELD_IO_IMPL_H

#include <CGAL/Hexahedral_meshing/IO/frame_field_io.h>
#include <CGAL/Hexahedral_meshing/Error_code.h>
#include <CGAL/Hexahedral_meshing/internal/io_utils.h>

#include <Eigen/Core>

#include <charconv>
#include <string_view>
#include <vector>

namespace CGAL {
namespace Hexahedral_meshing {

namespace IO {

CGAL_HM_INLINE void read_frame_field(const std::string& filename, Tetrahedral_mesh& m)
{
  using namespace Hexahedral_meshing::internal;
  const std::string text = read_whole_file(filename);
  Text_cursor cur(text);
  std::string_view line, tok[9];
  std::vector<Eigen::Matrix3d> frames;
  frames.reserve(m.cells.size());
  while(cur.next_line(line))
  {
    if(frames.size() >= m.cells.size())
      throw Error(PARSE_ERROR, filename + ": more frames than the " + std::to_string(m.cells.size()) + " cells");
    if(split_tokens(line, tok) != 9)
      throw Error(PARSE_ERROR, filename + ": line " + std::to_string(cur.line_number()) + ": a frame needs 9 numbers");
    Eigen::Matrix3d F;
    for(int k = 0; k < 9; ++k)
      if(!parse_double(tok[k], F(k / 3, k % 3)))
        throw Error(PARSE_ERROR, filename + ": line " + std::to_string(cur.line_number()) + ": invalid number");
    frames.push_back(F);
  }
  try
  {
    set_frame_field(m, frames);
  }
  catch(const Error& e)
  {
    throw Error(e.code(), filename + ": " + e.what());
  }
}

CGAL_HM_INLINE void write_frame_field(const std::string& filename, const Tetrahedral_mesh& m)
{
  std::string out;
  out += "# frame field: one frame per cell, row by row (columns are U, V, W)\n";
  for(const Eigen::Matrix3d& F : m.frames)
  {
    for(int k = 0; k < 9; ++k)
    {
      if(k) out += ' ';
      char buf[32];
      auto r = std::to_chars(buf, buf + sizeof(buf), F(k / 3, k % 3));
      out.append(buf, r.ptr);
    }
    out += '\n';
  }
  Hexahedral_meshing::internal::write_file_atomically(filename, out);
}

} // namespace IO

} // namespace Hexahedral_meshing
} // namespace CGAL

#endif // CGAL_HEXAHEDRAL_MESHING_IO_INTERNAL_FRAME_FIELD_IO_IMPL_H

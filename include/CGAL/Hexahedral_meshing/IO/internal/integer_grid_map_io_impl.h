// Copyright (c) 2026 The Hexahedral_meshing developers.
// This file is part of the Hexahedral_meshing package for CGAL.
// SPDX-License-Identifier: GPL-3.0-or-later OR LicenseRef-Commercial
//
// Implementation of <CGAL/Hexahedral_meshing/IO/integer_grid_map_io.h>.

#ifndef CGAL_HEXAHEDRAL_MESHING_IO_INTERNAL_INTEGER_GRID_MAP_IO_IMPL_H
#define CGAL_HEXAHEDRAL_MESHING_IO_INTERNAL_INTEGER_GRID_MAP_IO_IMPL_H

#include <CGAL/Hexahedral_meshing/IO/integer_grid_map_io.h>
#include <CGAL/Hexahedral_meshing/Error_code.h>

#include <fstream>
#include <sstream>

namespace CGAL {
namespace Hexahedral_meshing {

namespace IO {
CGAL_HM_INLINE void write_integer_grid_map(const std::string& filename, const Tetrahedral_mesh& m,
                                           const Integer_grid_map& map)
{
  const std::size_t nc = m.number_of_cells();
  std::ostringstream s;
  s.precision(17);
  s << "# vtk DataFile Version 4.2\nHexahedral_meshing integer-grid map (exploded, uvw per corner)\nASCII\n"
       "DATASET UNSTRUCTURED_GRID\nPOINTS "
    << 4 * nc << " double\n";
  for(std::size_t c = 0; c < nc; ++c)
    for(int l = 0; l < 4; ++l)
    {
      const Point_3& p = m.points[m.cells[c][l]];
      s << p.x() << ' ' << p.y() << ' ' << p.z() << '\n';
    }
  s << "CELLS " << nc << ' ' << 5 * nc << '\n';
  for(std::size_t c = 0; c < nc; ++c)
    s << "4 " << 4 * c << ' ' << 4 * c + 1 << ' ' << 4 * c + 2 << ' ' << 4 * c + 3 << '\n';
  s << "CELL_TYPES " << nc << '\n';
  for(std::size_t c = 0; c < nc; ++c) s << "10\n";
  s << "CELL_DATA " << nc << "\nSCALARS orientation int 1\nLOOKUP_TABLE default\n";
  for(std::size_t c = 0; c < nc; ++c) s << int(internal::parameter_orientation(map.parameters[c])) << '\n';
  s << "SCALARS cut_facets int 1\nLOOKUP_TABLE default\n";
  for(std::size_t c = 0; c < nc; ++c)
    s << int(map.cut[c][0]) + int(map.cut[c][1]) + int(map.cut[c][2]) + int(map.cut[c][3]) << '\n';
  s << "POINT_DATA " << 4 * nc << "\nVECTORS uvw double\n";
  for(std::size_t c = 0; c < nc; ++c)
    for(int l = 0; l < 4; ++l)
      s << map.parameters[c][l][0] << ' ' << map.parameters[c][l][1] << ' ' << map.parameters[c][l][2] << '\n';
  std::ofstream out(filename, std::ios::binary);
  if(!out) throw Error(FILE_NOT_FOUND, "cannot write " + filename);
  out << s.str();
  if(!out) throw Error(FILE_NOT_FOUND, "error while writing " + filename);
}
} // namespace IO

} // namespace Hexahedral_meshing
} // namespace CGAL

#endif // CGAL_HEXAHEDRAL_MESHING_IO_INTERNAL_INTEGER_GRID_MAP_IO_IMPL_H

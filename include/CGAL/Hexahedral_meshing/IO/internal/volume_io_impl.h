// Copyright (c) 2026 The Hexahedral_meshing developers.
// This file is part of the Hexahedral_meshing package for CGAL.
// SPDX-License-Identifier: GPL-3.0-or-later OR LicenseRef-Commercial
//
// Implementation of <CGAL/Hexahedral_meshing/IO/tet_io.h> and
// <CGAL/Hexahedral_meshing/IO/hex_io.h>: one reader for Medit and VTK volume meshes,
// and the writers.

#ifndef CGAL_HEXAHEDRAL_MESHING_IO_INTERNAL_VOLUME_IO_IMPL_H
#define CGAL_HEXAHEDRAL_MESHING_IO_INTERNAL_VOLUME_IO_IMPL_H

#include <CGAL/Hexahedral_meshing/IO/tet_io.h>
#include <CGAL/Hexahedral_meshing/IO/hex_io.h>
#include <CGAL/Hexahedral_meshing/internal/io_utils.h>

#include <charconv>
#include <cmath>
#include <vector>

namespace CGAL {
namespace Hexahedral_meshing {
namespace IO {
namespace internal {

using namespace CGAL::Hexahedral_meshing::internal;

// What a volume file holds, before any cleaning.
struct Volume_mesh_data
{
  std::vector<Point_3> points;
  std::vector<std::array<int, 4> > tets;
  std::vector<std::array<int, 8> > hexes;
  std::size_t other_cells = 0;
};

// A cursor over a buffer that mixes text lines and binary blocks (VTK legacy).
class Byte_cursor
{
public:
  Byte_cursor(const std::string& s, const std::string& file) : s_(s), file_(file) {}
  [[noreturn]] void fail(Error_code c, const std::string& what) const { throw Error(c, file_ + ": " + what); }

  // next line with content (skips blank lines); false at the end
  bool next_line(std::string_view& line)
  {
    while(pos_ < s_.size())
    {
      std::string_view l = raw_line();
      l = Text_cursor::strip(l);
      if(!l.empty()) { line = l; return true; }
    }
    return false;
  }
  // next line, possibly empty; false at the end
  bool next_raw_line(std::string_view& line)
  {
    if(pos_ >= s_.size()) return false;
    line = Text_cursor::strip(raw_line());
    return true;
  }
  // next whitespace-separated token; `#` comments are skipped when `comments`
  bool next_token(std::string_view& t, bool comments)
  {
    while(pos_ < s_.size())
    {
      char c = s_[pos_];
      if(Text_cursor::is_space(c)) { ++pos_; continue; }
      if(comments && c == '#')
      {
        while(pos_ < s_.size() && s_[pos_] != '\n') ++pos_;
        continue;
      }
      std::size_t b = pos_;
      while(pos_ < s_.size() && !Text_cursor::is_space(s_[pos_])) ++pos_;
      t = std::string_view(s_).substr(b, pos_ - b);
      return true;
    }
    return false;
  }
  const char* take(std::size_t n, const char* what)
  {
    if(n > s_.size() - pos_) fail(PARSE_ERROR, std::string("truncated binary data (") + what + ")");
    const char* p = s_.data() + pos_;
    pos_ += n;
    return p;
  }
  std::size_t remaining() const { return pos_ < s_.size() ? s_.size() - pos_ : 0; }

private:
  std::string_view raw_line()
  {
    std::size_t e = s_.find('\n', pos_);
    if(e == std::string::npos) e = s_.size();
    std::string_view l = std::string_view(s_).substr(pos_, e - pos_);
    pos_ = e + 1;
    return l;
  }
  const std::string& s_;
  const std::string& file_;
  std::size_t pos_ = 0;
};

inline void check_volume_count(const Byte_cursor& c, long long n, std::size_t bytes_each, const char* what)
{
  if(n < 0) c.fail(PARSE_ERROR, std::string("negative number of ") + what);
  if(n > (long long)(1u << 31) - 1 || std::uint64_t(n) * bytes_each > c.remaining())
    c.fail(PARSE_ERROR, std::string("the file declares ") + std::to_string(n) + " " + what +
           " but has only " + std::to_string(c.remaining()) + " bytes left (truncated or corrupt)");
}

inline void check_volume_data(const Byte_cursor& c, const Volume_mesh_data& d)
{
  const long long nv = (long long)(d.points.size());
  for(std::size_t v = 0; v < d.points.size(); ++v)
    for(int k = 0; k < 3; ++k)
      if(!std::isfinite(d.points[v][k]))
        c.fail(INVALID_GEOMETRY, "vertex " + std::to_string(v) + " has a non-finite coordinate (NaN or infinity)");
  auto check = [&](const int* idx, int n, std::size_t cell, const char* what) {
    for(int k = 0; k < n; ++k)
      if(idx[k] < 0 || idx[k] >= nv)
        c.fail(INVALID_TOPOLOGY, std::string(what) + " " + std::to_string(cell) + " references vertex " +
               std::to_string(idx[k]) + ", out of range [0, " + std::to_string(nv) + ")");
  };
  for(std::size_t i = 0; i < d.tets.size(); ++i) check(d.tets[i].data(), 4, i, "tetrahedron");
  for(std::size_t i = 0; i < d.hexes.size(); ++i) check(d.hexes[i].data(), 8, i, "hexahedron");
}

inline Volume_mesh_data read_medit(const std::string& text, const std::string& file)
{
  Byte_cursor c(text, file);
  Volume_mesh_data d;
  std::string_view t;
  auto integer = [&](const char* what) {
    long long x;
    if(!c.next_token(t, true)) c.fail(PARSE_ERROR, std::string("truncated (") + what + ")");
    if(!parse_int64(t, x)) c.fail(PARSE_ERROR, std::string("invalid integer '") + printable(t, 20) + "' (" + what + ")");
    return x;
  };
  auto real = [&](const char* what) {
    double x;
    if(!c.next_token(t, true)) c.fail(PARSE_ERROR, std::string("truncated (") + what + ")");
    if(!parse_double(t, x)) c.fail(PARSE_ERROR, std::string("invalid number '") + printable(t, 20) + "' (" + what + ")");
    return x;
  };
  if(!c.next_token(t, true) || t != "MeshVersionFormatted")
    c.fail(UNKNOWN_FORMAT, "not a Medit .mesh file (no 'MeshVersionFormatted'; binary .meshb is not supported)");
  integer("version");
  bool has_dimension = false;
  while(c.next_token(t, true))
  {
    if(t == "End") break;
    if(t == "Dimension")
    {
      if(integer("dimension") != 3) c.fail(UNKNOWN_FORMAT, "only 3D meshes are supported (Dimension is not 3)");
      has_dimension = true;
      continue;
    }
    int per_item = -1; // numbers per item of sections that are skipped
    if(t == "Vertices")
    {
      long long n = integer("number of vertices");
      check_volume_count(c, n, 8, "vertices");
      d.points.reserve(std::size_t(n));
      for(long long i = 0; i < n; ++i)
      {
        double x = real("vertex"), y = real("vertex"), z = real("vertex");
        integer("vertex reference");
        d.points.emplace_back(x, y, z);
      }
      continue;
    }
    if(t == "Tetrahedra" || t == "Hexahedra")
    {
      const bool tet = (t == "Tetrahedra");
      const int k = tet ? 4 : 8;
      long long n = integer("number of cells");
      check_volume_count(c, n, std::size_t(2 * (k + 1)), tet ? "tetrahedra" : "hexahedra");
      for(long long i = 0; i < n; ++i)
      {
        int idx[8];
        for(int j = 0; j < k; ++j)
        {
          long long v = integer("cell vertex");
          if(v < 1 || v > (long long)(1u << 31) - 1)
            c.fail(INVALID_TOPOLOGY, std::string(tet ? "tetrahedron " : "hexahedron ") + std::to_string(i) +
                   " references vertex " + std::to_string(v) + " (Medit indices start at 1)");
          idx[j] = int(v - 1);
        }
        integer("cell reference");
        if(tet) d.tets.push_back({{idx[0], idx[1], idx[2], idx[3]}});
        else d.hexes.push_back({{idx[0], idx[1], idx[2], idx[3], idx[4], idx[5], idx[6], idx[7]}});
      }
      continue;
    }
    if(t == "Triangles") per_item = 4;
    else if(t == "Quadrilaterals") per_item = 5;
    else if(t == "Edges") per_item = 3;
    else if(t == "Prisms") per_item = 7;
    else if(t == "Pyramids") per_item = 6;
    else if(t == "Corners" || t == "RequiredVertices" || t == "Ridges" || t == "RequiredEdges" ||
            t == "RequiredTriangles")
      per_item = 1;
    else if(t == "Normals" || t == "Tangents") per_item = 3;
    else if(t == "NormalAtVertices" || t == "TangentAtVertices") per_item = 2;
    else
      c.fail(PARSE_ERROR, "unknown Medit section '" + printable(t, 30) + "'");
    long long n = integer("section size");
    check_volume_count(c, n, std::size_t(2 * per_item), "section items");
    if(t == "Prisms" || t == "Pyramids") d.other_cells += std::size_t(n);
    for(long long i = 0; i < n * per_item; ++i) real("section data");
  }
  if(!has_dimension) c.fail(PARSE_ERROR, "no 'Dimension' keyword");
  check_volume_data(c, d);
  return d;
}

inline int vtk_type_size(std::string_view type, bool& is_float)
{
  is_float = false;
  if(type == "float") { is_float = true; return 4; }
  if(type == "double") { is_float = true; return 8; }
  if(type == "int" || type == "unsigned_int" || type == "vtktypeint32" || type == "vtktypeuint32") return 4;
  if(type == "long" || type == "unsigned_long" || type == "vtktypeint64" || type == "vtktypeuint64" ||
     type == "vtkIdType")
    return 8;
  if(type == "short" || type == "unsigned_short") return 2;
  if(type == "char" || type == "unsigned_char" || type == "bit") return 1;
  return 0;
}

// reads n numbers of a VTK data type, ASCII tokens or big-endian binary
inline void vtk_read_numbers(Byte_cursor& c, bool binary, std::string_view type, long long n,
                             std::vector<double>& out, const char* what)
{
  bool is_float;
  const int size = vtk_type_size(type, is_float);
  if(size == 0) c.fail(PARSE_ERROR, "unsupported VTK data type '" + printable(type, 30) + "'");
  check_volume_count(c, n, binary ? std::size_t(size) : 2, what);
  out.resize(std::size_t(n));
  if(binary)
  {
    const char* p = c.take(std::size_t(n) * std::size_t(size), what);
    const bool uns = type.substr(0, 8) == "unsigned" || type.substr(0, 8) == "vtktypeu";
    for(long long i = 0; i < n; ++i, p += size)
    {
      double x;
      if(is_float) x = size == 4 ? double(load<float>(p, false)) : load<double>(p, false);
      else if(size == 8) x = uns ? double(load<std::uint64_t>(p, false)) : double(load<std::int64_t>(p, false));
      else if(size == 4) x = uns ? double(load<std::uint32_t>(p, false)) : double(load<std::int32_t>(p, false));
      else if(size == 2) x = uns ? double(load<std::uint16_t>(p, false)) : double(load<std::int16_t>(p, false));
      else x = uns ? double(load<std::uint8_t>(p, false)) : double(load<std::int8_t>(p, false));
      out[std::size_t(i)] = x;
    }
    return;
  }
  std::string_view t;
  for(long long i = 0; i < n; ++i)
  {
    if(!c.next_token(t, false)) c.fail(PARSE_ERROR, std::string("truncated (") + what + ")");
    if(!parse_double(t, out[std::size_t(i)]))
      c.fail(PARSE_ERROR, "invalid number '" + printable(t, 20) + "' (" + what + ")");
  }
}

inline int vtk_index(const Byte_cursor& c, double x, const char* what)
{
  if(x != std::floor(x) || x < -1e9 || x > 2147483647.)
    c.fail(PARSE_ERROR, std::string("invalid index in ") + what);
  return int(x);
}

inline Volume_mesh_data read_vtk(const std::string& text, const std::string& file)
{
  Byte_cursor c(text, file);
  Volume_mesh_data d;
  std::string_view line, tok[4];
  if(!c.next_line(line) || line.substr(0, 5) != "# vtk")
    c.fail(UNKNOWN_FORMAT, "not a VTK legacy file (no '# vtk DataFile Version' line)");
  double version = 0;
  {
    std::size_t p = line.find("Version");
    if(p != std::string_view::npos)
    {
      std::string_view v = Text_cursor::strip(line.substr(p + 7));
      parse_double(v.substr(0, v.find(' ')), version);
    }
  }
  std::string_view title;
  if(!c.next_raw_line(title)) c.fail(PARSE_ERROR, "truncated header");
  if(!c.next_line(line)) c.fail(PARSE_ERROR, "truncated header");
  bool binary;
  if(line == "ASCII") binary = false;
  else if(line == "BINARY") binary = true;
  else c.fail(PARSE_ERROR, "third line must be ASCII or BINARY");
  if(!c.next_line(line)) c.fail(PARSE_ERROR, "truncated header");
  split_tokens(line, tok);
  if(tok[0] != "DATASET" || tok[1] != "UNSTRUCTURED_GRID")
    c.fail(UNKNOWN_FORMAT, "only DATASET UNSTRUCTURED_GRID is supported");
  std::vector<double> buf, offsets, conn, types;
  long long ncells = -1;
  bool have_cells = false;
  while(c.next_line(line))
  {
    std::size_t n = split_tokens(line, tok);
    if(tok[0] == "POINTS")
    {
      long long np;
      if(n < 3 || !parse_int64(tok[1], np)) c.fail(PARSE_ERROR, "invalid POINTS line");
      check_volume_count(c, np, 3, "points"); // before 3 * np can overflow
      vtk_read_numbers(c, binary, tok[2], 3 * np, buf, "point coordinates");
      d.points.reserve(std::size_t(np));
      for(long long i = 0; i < np; ++i)
        d.points.emplace_back(buf[3 * i], buf[3 * i + 1], buf[3 * i + 2]);
    }
    else if(tok[0] == "CELLS")
    {
      long long a, b;
      if(n < 3 || !parse_int64(tok[1], a) || !parse_int64(tok[2], b)) c.fail(PARSE_ERROR, "invalid CELLS line");
      if(version >= 5.0)
      {
        // CELLS <offsets count> <connectivity count>, then OFFSETS and CONNECTIVITY arrays
        for(int part = 0; part < 2; ++part)
        {
          if(!c.next_line(line)) c.fail(PARSE_ERROR, "truncated CELLS section");
          std::size_t m = split_tokens(line, tok);
          if(m < 2 || tok[0] != (part == 0 ? "OFFSETS" : "CONNECTIVITY"))
            c.fail(PARSE_ERROR, "expected OFFSETS and CONNECTIVITY after CELLS (VTK 5.1)");
          vtk_read_numbers(c, binary, tok[1], part == 0 ? a : b, part == 0 ? offsets : conn, "cells");
        }
        ncells = a - 1;
      }
      else
      {
        vtk_read_numbers(c, binary, "int", b, buf, "cells");
        ncells = a;
        // convert "k i_1 .. i_k" records to offsets/connectivity
        offsets.assign(1, 0.);
        conn.clear();
        std::size_t p = 0;
        for(long long i = 0; i < a; ++i)
        {
          if(p >= buf.size()) c.fail(PARSE_ERROR, "CELLS list shorter than declared");
          long long k = vtk_index(c, buf[p++], "CELLS");
          if(k < 0 || std::size_t(k) > buf.size() - p) c.fail(PARSE_ERROR, "CELLS list shorter than declared");
          for(long long j = 0; j < k; ++j) conn.push_back(buf[p++]);
          offsets.push_back(double(conn.size()));
        }
      }
      have_cells = true;
    }
    else if(tok[0] == "CELL_TYPES")
    {
      long long nt;
      if(n < 2 || !parse_int64(tok[1], nt)) c.fail(PARSE_ERROR, "invalid CELL_TYPES line");
      vtk_read_numbers(c, binary, "int", nt, types, "cell types");
    }
    else if(tok[0] == "METADATA")
    {
      // ends with an empty line
      while(c.next_raw_line(line) && !line.empty()) {}
    }
    else if(tok[0] == "CELL_DATA" || tok[0] == "POINT_DATA" || tok[0] == "FIELD")
      break; // attribute data is not needed
    else
      c.fail(PARSE_ERROR, "unexpected keyword '" + printable(tok[0], 30) + "'");
  }
  if(d.points.empty()) c.fail(PARSE_ERROR, "no POINTS");
  if(!have_cells) c.fail(PARSE_ERROR, "no CELLS");
  if((long long)(types.size()) != ncells)
    c.fail(PARSE_ERROR, "CELL_TYPES count (" + std::to_string(types.size()) + ") differs from the number of cells (" +
           std::to_string(ncells) + ")");
  for(long long i = 0; i < ncells; ++i)
  {
    long long b = vtk_index(c, offsets[std::size_t(i)], "OFFSETS"), e = vtk_index(c, offsets[std::size_t(i) + 1], "OFFSETS");
    if(b < 0 || e < b || std::size_t(e) > conn.size()) c.fail(PARSE_ERROR, "invalid cell offsets");
    const int type = vtk_index(c, types[std::size_t(i)], "CELL_TYPES");
    const long long k = e - b;
    auto idx = [&](long long j) { return vtk_index(c, conn[std::size_t(b + j)], "CONNECTIVITY"); };
    if(type == 10)
    {
      if(k != 4) c.fail(PARSE_ERROR, "tetrahedron " + std::to_string(i) + " has " + std::to_string(k) + " vertices");
      d.tets.push_back({{idx(0), idx(1), idx(2), idx(3)}});
    }
    else if(type == 12 || type == 11)
    {
      if(k != 8) c.fail(PARSE_ERROR, "hexahedron " + std::to_string(i) + " has " + std::to_string(k) + " vertices");
      if(type == 12) d.hexes.push_back({{idx(0), idx(1), idx(2), idx(3), idx(4), idx(5), idx(6), idx(7)}});
      else d.hexes.push_back({{idx(0), idx(1), idx(3), idx(2), idx(4), idx(5), idx(7), idx(6)}}); // voxel order
    }
    else if(type >= 1 && type <= 9)
      ++d.other_cells; // vertices, lines, triangles, quads: boundary or annotations
    else
      c.fail(PARSE_ERROR, "unsupported VTK cell type " + std::to_string(type) + " (cell " + std::to_string(i) + ")");
  }
  check_volume_data(c, d);
  return d;
}

inline Volume_mesh_data read_volume_mesh(const std::string& filename)
{
  const std::string e = file_extension(filename);
  if(e != ".mesh" && e != ".vtk")
    throw Error(UNKNOWN_FORMAT, filename + ": unknown volume-mesh extension '" + e + "' (expected .mesh or .vtk)");
  const std::string text = read_whole_file(filename);
  return e == ".mesh" ? read_medit(text, filename) : read_vtk(text, filename);
}

// Shortest round-trip decimal representation: exact and deterministic.
inline void append_number(std::string& out, double x)
{
  char buf[32];
  auto r = std::to_chars(buf, buf + sizeof(buf), x);
  out.append(buf, r.ptr);
}
inline void append_number(std::string& out, long long x)
{
  char buf[24];
  auto r = std::to_chars(buf, buf + sizeof(buf), x);
  out.append(buf, r.ptr);
}
inline void append_point(std::string& out, const Point_3& p)
{
  append_number(out, p.x()); out += ' ';
  append_number(out, p.y()); out += ' ';
  append_number(out, p.z());
}
template <std::size_t N>
inline void append_indices(std::string& out, const std::array<int, N>& a, int add)
{
  for(std::size_t i = 0; i < N; ++i)
  {
    if(i) out += ' ';
    append_number(out, (long long)(a[i]) + add);
  }
}

inline void vtk_header(std::string& out, const char* title, const std::vector<Point_3>& points)
{
  out += "# vtk DataFile Version 3.0\n";
  out += title;
  out += "\nASCII\nDATASET UNSTRUCTURED_GRID\nPOINTS ";
  append_number(out, (long long)(points.size()));
  out += " double\n";
  for(const Point_3& p : points) { append_point(out, p); out += '\n'; }
}

template <std::size_t N>
inline void vtk_cells(std::string& out, const std::vector<std::array<int, N> >& cells, int type)
{
  out += "CELLS ";
  append_number(out, (long long)(cells.size()));
  out += ' ';
  append_number(out, (long long)(cells.size() * (N + 1)));
  out += '\n';
  for(const auto& c : cells)
  {
    append_number(out, (long long)(N));
    out += ' ';
    append_indices(out, c, 0);
    out += '\n';
  }
  out += "CELL_TYPES ";
  append_number(out, (long long)(cells.size()));
  out += '\n';
  for(std::size_t i = 0; i < cells.size(); ++i) { append_number(out, (long long)(type)); out += '\n'; }
}

inline void vtk_cell_data(std::string& out, std::size_t ncells, const Data_arrays& data)
{
  if(data.empty()) return;
  out += "CELL_DATA ";
  append_number(out, (long long)(ncells));
  out += '\n';
  for(const auto& a : data)
  {
    if(a.second.size() != ncells)
      throw Error(INVALID_ARGUMENT, "cell-data array '" + a.first + "' has " + std::to_string(a.second.size()) +
                  " values for " + std::to_string(ncells) + " cells");
    bool integral = true;
    for(double x : a.second) if(x != std::floor(x) || std::abs(x) > 2e9) { integral = false; break; }
    out += "SCALARS " + a.first + (integral ? " int 1\n" : " double 1\n") + "LOOKUP_TABLE default\n";
    for(double x : a.second)
    {
      if(integral) append_number(out, (long long)(x));
      else append_number(out, x);
      out += '\n';
    }
  }
}

} // namespace internal

CGAL_HM_INLINE bool is_volume_mesh_file(const std::string& filename)
{
  const std::string e = Hexahedral_meshing::internal::file_extension(filename);
  return e == ".mesh" || e == ".vtk";
}

CGAL_HM_INLINE Tetrahedral_mesh read_tetrahedral_mesh(const std::string& filename, double feature_angle_deg,
                                                      std::vector<std::string>* warnings)
{
  internal::Volume_mesh_data d = internal::read_volume_mesh(filename);
  if(d.tets.empty())
    throw Error(INVALID_TOPOLOGY, filename + ": no tetrahedra" +
                (d.hexes.empty() ? std::string() : " (the file holds hexahedra)"));
  if(!d.hexes.empty() || d.other_cells > 0)
    if(warnings) warnings->push_back(std::to_string(d.hexes.size() + d.other_cells) + " non-tetrahedral cells ignored");
  Tetrahedral_mesh m;
  m.points.swap(d.points);
  m.cells.swap(d.tets);
  try
  {
    Tetrahedral_mesh_preparation log = prepare_tetrahedral_mesh(m, feature_angle_deg);
    if(warnings) warnings->insert(warnings->end(), log.warnings.begin(), log.warnings.end());
  }
  catch(const Error& e)
  {
    throw Error(e.code(), filename + ": " + e.what());
  }
  return m;
}

CGAL_HM_INLINE void write_tetrahedral_mesh(const std::string& filename, const Tetrahedral_mesh& m)
{
  using namespace internal;
  const std::string e = file_extension(filename);
  std::string out;
  out.reserve(64 * m.points.size() + 40 * m.cells.size());
  if(e == ".mesh")
  {
    out += "MeshVersionFormatted 1\nDimension 3\nVertices\n";
    append_number(out, (long long)(m.points.size()));
    out += '\n';
    for(const Point_3& p : m.points) { append_point(out, p); out += " 0\n"; }
    std::vector<std::array<int, 4> > tris; // boundary facets with patch reference
    for(std::size_t c = 0; c < m.cells.size(); ++c)
      for(int i = 0; i < 4; ++i)
        if(m.neighbors.size() == m.cells.size() && m.neighbors[c][i] < 0)
        {
          std::array<int, 3> f = m.facet(int(c), i);
          int ref = m.facet_patches.size() == m.cells.size() ? m.facet_patches[c][i] + 1 : 1;
          tris.push_back({{f[0], f[1], f[2], ref}});
        }
    if(!tris.empty())
    {
      out += "Triangles\n";
      append_number(out, (long long)(tris.size()));
      out += '\n';
      for(const auto& t : tris)
      {
        append_indices(out, std::array<int, 3>{{t[0], t[1], t[2]}}, 1);
        out += ' ';
        append_number(out, (long long)(t[3]));
        out += '\n';
      }
    }
    out += "Tetrahedra\n";
    append_number(out, (long long)(m.cells.size()));
    out += '\n';
    for(const auto& c : m.cells) { append_indices(out, c, 1); out += " 1\n"; }
    if(!m.feature_edges.empty())
    {
      out += "Edges\n";
      append_number(out, (long long)(m.feature_edges.size()));
      out += '\n';
      // reference 2: a flat crease the field crosses with two hexes (readers redetect the
      // features and the field recomputes the marking; the number is for viewers and scripts)
      for(const auto& fe : m.feature_edges)
      {
        append_indices(out, fe, 1);
        out += m.is_two_hex_feature_edge(fe[0], fe[1]) ? " 2\n" : " 1\n";
      }
    }
    if(!m.feature_corners.empty())
    {
      out += "Corners\n";
      append_number(out, (long long)(m.feature_corners.size()));
      out += '\n';
      for(int v : m.feature_corners) { append_number(out, (long long)(v) + 1); out += '\n'; }
    }
    out += "End\n";
  }
  else if(e == ".vtk")
  {
    vtk_header(out, "Hexahedral_meshing tetrahedral mesh", m.points);
    vtk_cells(out, m.cells, 10);
  }
  else
    throw Error(UNKNOWN_FORMAT, filename + ": unknown tet-mesh extension '" + e + "' (expected .mesh or .vtk)");
  write_file_atomically(filename, out);
}

CGAL_HM_INLINE void write_hex_mesh(const std::string& filename, const Hex_mesh& h, const Data_arrays& cell_data)
{
  using namespace internal;
  const std::string e = file_extension(filename);
  std::string out;
  out.reserve(64 * h.points.size() + 72 * h.hexes.size());
  if(e == ".mesh")
  {
    out += "MeshVersionFormatted 1\nDimension 3\nVertices\n";
    append_number(out, (long long)(h.points.size()));
    out += '\n';
    for(const Point_3& p : h.points) { append_point(out, p); out += " 0\n"; }
    out += "Hexahedra\n";
    append_number(out, (long long)(h.hexes.size()));
    out += '\n';
    for(const auto& c : h.hexes) { append_indices(out, c, 1); out += " 1\n"; }
    out += "End\n";
  }
  else if(e == ".vtk")
  {
    vtk_header(out, "Hexahedral_meshing hex mesh", h.points);
    vtk_cells(out, h.hexes, 12);
    vtk_cell_data(out, h.hexes.size(), cell_data);
  }
  else
    throw Error(UNKNOWN_FORMAT, filename + ": unknown hex-mesh extension '" + e + "' (expected .mesh or .vtk)");
  write_file_atomically(filename, out);
}

CGAL_HM_INLINE Hex_mesh read_hex_mesh(const std::string& filename)
{
  internal::Volume_mesh_data d = internal::read_volume_mesh(filename);
  if(d.hexes.empty())
    throw Error(INVALID_TOPOLOGY, filename + ": no hexahedra");
  Hex_mesh h;
  h.points.swap(d.points);
  h.hexes.swap(d.hexes);
  return h;
}

CGAL_HM_INLINE void write_polylines_vtk(const std::string& filename, const std::vector<Point_3>& points,
                                        const std::vector<std::array<int, 2> >& segments,
                                        const Data_arrays& cell_data, const std::vector<int>& vertex_cells)
{
  using namespace internal;
  for(const auto& s : segments)
    for(int v : s)
      if(v < 0 || std::size_t(v) >= points.size())
        throw Error(INVALID_ARGUMENT, filename + ": segment vertex out of range");
  for(int v : vertex_cells)
    if(v < 0 || std::size_t(v) >= points.size())
      throw Error(INVALID_ARGUMENT, filename + ": vertex cell out of range");
  std::string out;
  vtk_header(out, "Hexahedral_meshing polylines", points);
  const std::size_t n = segments.size() + vertex_cells.size();
  out += "CELLS ";
  append_number(out, (long long)(n));
  out += ' ';
  append_number(out, (long long)(3 * segments.size() + 2 * vertex_cells.size()));
  out += '\n';
  for(const auto& s : segments) { out += "2 "; append_indices(out, s, 0); out += '\n'; }
  for(int v : vertex_cells) { out += "1 "; append_number(out, (long long)(v)); out += '\n'; }
  out += "CELL_TYPES ";
  append_number(out, (long long)(n));
  out += '\n';
  for(std::size_t i = 0; i < segments.size(); ++i) out += "3\n";
  for(std::size_t i = 0; i < vertex_cells.size(); ++i) out += "1\n";
  vtk_cell_data(out, n, cell_data);
  write_file_atomically(filename, out);
}

} // namespace IO
} // namespace Hexahedral_meshing
} // namespace CGAL

#endif // CGAL_HEXAHEDRAL_MESHING_IO_INTERNAL_VOLUME_IO_IMPL_H

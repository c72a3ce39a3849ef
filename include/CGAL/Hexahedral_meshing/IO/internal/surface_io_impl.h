// Copyright (c) 2026 The Hexahedral_meshing developers.
// This file is part of the Hexahedral_meshing package for CGAL.
// SPDX-License-Identifier: GPL-3.0-or-later OR LicenseRef-Commercial
//
// Implementation of <CGAL/Hexahedral_meshing/IO/surface_io.h>.

#ifndef CGAL_HEXAHEDRAL_MESHING_IO_INTERNAL_SURFACE_IO_IMPL_H
#define CGAL_HEXAHEDRAL_MESHING_IO_INTERNAL_SURFACE_IO_IMPL_H

#include <CGAL/Hexahedral_meshing/IO/surface_io.h>
#include <CGAL/Hexahedral_meshing/internal/io_utils.h>

#include <cmath>
#include <iomanip>
#include <numeric>
#include <sstream>
#include <vector>

namespace CGAL {
namespace Hexahedral_meshing {
namespace IO {
namespace internal {

using namespace CGAL::Hexahedral_meshing::internal;

struct Soup_builder
{
  Triangle_soup soup;
  std::string file;
  std::size_t fanned = 0;

  [[noreturn]] void fail(Error_code code, const std::string& what) const
  {
    throw Error(code, file + ": " + what);
  }
  void add_point(double x, double y, double z, std::size_t index)
  {
    if(!std::isfinite(x) || !std::isfinite(y) || !std::isfinite(z))
      fail(INVALID_GEOMETRY, "vertex " + std::to_string(index) + " has a non-finite coordinate (NaN or infinity)");
    soup.points.emplace_back(x, y, z);
  }
  // adds a polygon given by 0-based indices, fan-triangulated
  void add_polygon(const std::vector<long long>& idx, std::size_t face)
  {
    if(idx.size() < 3)
      fail(PARSE_ERROR, "face " + std::to_string(face) + " has " + std::to_string(idx.size()) + " vertices (at least 3 needed)");
    for(long long v : idx)
      if(v < 0 || v >= (long long)(soup.points.size()))
        fail(INVALID_TOPOLOGY, "face " + std::to_string(face) + " references vertex " + std::to_string(v) +
             ", out of range [0, " + std::to_string(soup.points.size()) + ")");
    if(idx.size() > 3) ++fanned;
    for(std::size_t k = 1; k + 1 < idx.size(); ++k)
      soup.triangles.push_back({{int(idx[0]), int(idx[k]), int(idx[k + 1])}});
  }
  Triangle_soup finish()
  {
    if(soup.points.empty()) fail(PARSE_ERROR, "no vertices");
    if(soup.triangles.empty()) fail(PARSE_ERROR, "no faces");
    if(fanned)
      soup.warnings.push_back(std::to_string(fanned) + " polygons with more than 3 corners were fan-triangulated");
    soup.name = file;
    return std::move(soup);
  }
};

// Rejects counts that cannot fit in the remaining bytes (a corrupt header must not make
// the reader allocate gigabytes).
inline void check_count(const Soup_builder& b, long long count, const char* what,
                        std::size_t min_bytes_each, std::size_t remaining)
{
  if(count < 0)
    b.fail(PARSE_ERROR, std::string("negative number of ") + what + " in the header");
  if(count > (long long)(1u << 31) - 1 || std::uint64_t(count) * min_bytes_each > remaining)
    b.fail(PARSE_ERROR, std::string("the header declares ") + std::to_string(count) + " " + what +
           " but the file has only " + std::to_string(remaining) + " bytes left (truncated or corrupt)");
}

inline Triangle_soup read_off(const std::string& text, const std::string& file)
{
  Soup_builder b;
  b.file = file;
  Text_cursor cur(text);
  std::string_view line, tok[8];
  if(!cur.next_line(line)) b.fail(PARSE_ERROR, "file is empty");
  std::size_t n = split_tokens(line, tok);
  std::string head(tok[0]);
  if(head.size() < 3 || head.compare(head.size() - 3, 3, "OFF") != 0)
    b.fail(UNKNOWN_FORMAT, "not an OFF file (first word is '" + printable(head, 20) + "', expected 'OFF')");
  // COFF, NOFF, STOFF...: extra per-vertex values are ignored, only x y z are read
  if(head.find("4") != std::string::npos || head.find("n") != std::string::npos)
    b.fail(UNKNOWN_FORMAT, "'" + printable(head) + "' (non-3D OFF variant) is not supported");
  if(n > 1 && tok[1] == "BINARY")
    b.fail(UNKNOWN_FORMAT, "binary OFF is not supported");
  std::string_view counts[3];
  std::size_t nc = 0;
  for(std::size_t i = 1; i < n && nc < 3; ++i) counts[nc++] = tok[i];
  while(nc < 2)
  {
    if(!cur.next_line(line)) b.fail(PARSE_ERROR, "truncated header (no vertex and face counts)");
    std::size_t m = split_tokens(line, tok);
    for(std::size_t i = 0; i < m && nc < 3; ++i) counts[nc++] = tok[i];
  }
  long long nv, nf;
  if(!parse_int64(counts[0], nv) || !parse_int64(counts[1], nf))
    b.fail(PARSE_ERROR, "line " + std::to_string(cur.line_number()) + ": invalid vertex or face count");
  check_count(b, nv, "vertices", 6, cur.remaining_bytes());
  check_count(b, nf, "faces", 8, cur.remaining_bytes());
  b.soup.points.reserve(std::size_t(nv));
  b.soup.triangles.reserve(std::size_t(nf));
  for(long long v = 0; v < nv; ++v)
  {
    if(!cur.next_line(line))
      b.fail(PARSE_ERROR, "truncated: " + std::to_string(v) + " of " + std::to_string(nv) + " vertices read");
    std::size_t m = split_tokens(line, tok, 3);
    double x[3];
    if(m < 3 || !parse_double(tok[0], x[0]) || !parse_double(tok[1], x[1]) || !parse_double(tok[2], x[2]))
      b.fail(PARSE_ERROR, "line " + std::to_string(cur.line_number()) + ": vertex " + std::to_string(v) +
             " needs three numbers");
    b.add_point(x[0], x[1], x[2], std::size_t(v));
  }
  std::vector<long long> idx;
  for(long long f = 0; f < nf; ++f)
  {
    if(!cur.next_line(line))
      b.fail(PARSE_ERROR, "truncated: " + std::to_string(f) + " of " + std::to_string(nf) + " faces read");
    // a face line: k i_1 ... i_k [colour]
    std::size_t pos = 0;
    auto next_token = [&line, &pos](std::string_view& t) {
      while(pos < line.size() && Text_cursor::is_space(line[pos])) ++pos;
      if(pos >= line.size()) return false;
      std::size_t s = pos;
      while(pos < line.size() && !Text_cursor::is_space(line[pos])) ++pos;
      t = line.substr(s, pos - s);
      return true;
    };
    std::string_view t;
    long long k;
    if(!next_token(t) || !parse_int64(t, k) || k < 0 || k > 1000000)
      b.fail(PARSE_ERROR, "line " + std::to_string(cur.line_number()) + ": invalid face " + std::to_string(f));
    idx.clear();
    for(long long i = 0; i < k; ++i)
    {
      long long v;
      if(!next_token(t) || !parse_int64(t, v))
        b.fail(PARSE_ERROR, "line " + std::to_string(cur.line_number()) + ": face " + std::to_string(f) +
               " declares " + std::to_string(k) + " vertices but lists fewer");
      idx.push_back(v);
    }
    b.add_polygon(idx, std::size_t(f));
  }
  return b.finish();
}

inline Triangle_soup read_obj(const std::string& text, const std::string& file)
{
  Soup_builder b;
  b.file = file;
  Text_cursor cur(text);
  std::string_view line, tok[64];
  std::vector<std::vector<long long> > faces;
  std::vector<int> face_lines;
  while(cur.next_line(line))
  {
    std::size_t n = split_tokens(line, tok);
    if(tok[0] == "v")
    {
      double x[3];
      if(n < 4 || !parse_double(tok[1], x[0]) || !parse_double(tok[2], x[1]) || !parse_double(tok[3], x[2]))
        b.fail(PARSE_ERROR, "line " + std::to_string(cur.line_number()) + ": a vertex needs three numbers");
      b.add_point(x[0], x[1], x[2], b.soup.points.size());
    }
    else if(tok[0] == "f")
    {
      if(n == 64) b.fail(PARSE_ERROR, "line " + std::to_string(cur.line_number()) + ": face with too many corners");
      std::vector<long long> idx;
      for(std::size_t i = 1; i < n; ++i)
      {
        std::string_view t = tok[i].substr(0, tok[i].find('/'));
        long long v;
        if(!parse_int64(t, v) || v == 0)
          b.fail(PARSE_ERROR, "line " + std::to_string(cur.line_number()) + ": invalid vertex index '" +
                 printable(tok[i], 20) + "'");
        // 1-based; negative indices count back from the last vertex read so far
        idx.push_back(v > 0 ? v - 1 : (long long)(b.soup.points.size()) + v);
      }
      faces.push_back(idx);
      face_lines.push_back(cur.line_number());
    }
    // vt, vn, o, g, s, usemtl, mtllib, l, ...: not needed for the geometry
  }
  for(std::size_t f = 0; f < faces.size(); ++f)
    b.add_polygon(faces[f], f);
  return b.finish();
}

// Merges identical points (STL stores every triangle corner separately).
inline void add_stl_triangles(Soup_builder& b, const std::vector<std::array<double, 3> >& corners)
{
  const std::size_t n = corners.size();
  std::vector<int> order(n);
  std::iota(order.begin(), order.end(), 0);
  std::sort(order.begin(), order.end(), [&corners](int a, int c) {
    if(corners[a] != corners[c]) return corners[a] < corners[c];
    return a < c;
  });
  std::vector<int> id(n);
  for(std::size_t i = 0; i < n; ++i)
  {
    if(i == 0 || corners[order[i]] != corners[order[i - 1]])
    {
      const auto& p = corners[order[i]];
      b.add_point(p[0], p[1], p[2], b.soup.points.size());
    }
    id[order[i]] = int(b.soup.points.size()) - 1;
  }
  // keep the vertex numbering independent of the sort: renumber by first use
  std::vector<int> renum(b.soup.points.size(), -1);
  std::vector<Point_3> pts;
  for(std::size_t i = 0; i < n; ++i)
    if(renum[id[i]] < 0) { renum[id[i]] = int(pts.size()); pts.push_back(b.soup.points[id[i]]); }
  b.soup.points.swap(pts);
  for(std::size_t t = 0; t + 2 < n; t += 3)
    b.soup.triangles.push_back({{renum[id[t]], renum[id[t + 1]], renum[id[t + 2]]}});
}

inline Triangle_soup read_stl(const std::string& text, const std::string& file)
{
  Soup_builder b;
  b.file = file;
  std::vector<std::array<double, 3> > corners;
  const std::size_t size = text.size();
  bool binary = false;
  if(size >= 84)
  {
    std::uint32_t n = load<std::uint32_t>(text.data() + 80, true);
    if(84 + 50 * std::uint64_t(n) == size) binary = true;
  }
  std::string_view head = Text_cursor::strip(std::string_view(text).substr(0, 80));
  if(!binary && head.substr(0, 5) != "solid")
  {
    if(size >= 84)
    {
      std::uint32_t n = load<std::uint32_t>(text.data() + 80, true);
      b.fail(PARSE_ERROR, "binary STL declares " + std::to_string(n) + " triangles (" +
             std::to_string(84 + 50 * std::uint64_t(n)) + " bytes) but the file has " + std::to_string(size) +
             " bytes (truncated or corrupt)");
    }
    b.fail(PARSE_ERROR, "not an STL file (too short for binary, no 'solid' keyword)");
  }
  if(binary)
  {
    std::uint32_t n = load<std::uint32_t>(text.data() + 80, true);
    corners.reserve(3 * std::size_t(n));
    for(std::uint32_t t = 0; t < n; ++t)
    {
      const char* p = text.data() + 84 + 50 * std::size_t(t) + 12; // skip the normal
      for(int k = 0; k < 3; ++k)
      {
        std::array<double, 3> c;
        for(int d = 0; d < 3; ++d) c[d] = load<float>(p + 12 * k + 4 * d, true);
        if(!std::isfinite(c[0]) || !std::isfinite(c[1]) || !std::isfinite(c[2]))
          b.fail(INVALID_GEOMETRY, "triangle " + std::to_string(t) + " has a non-finite coordinate");
        corners.push_back(c);
      }
    }
  }
  else
  {
    Text_cursor cur(text, false);
    std::string_view line, tok[8];
    int in_loop = -1; // corners in the current loop, -1 outside
    bool ended = false;
    std::size_t facet = 0;
    while(cur.next_line(line))
    {
      std::size_t n = split_tokens(line, tok);
      if(tok[0] == "vertex")
      {
        std::array<double, 3> c;
        if(in_loop < 0 || n < 4 || !parse_double(tok[1], c[0]) || !parse_double(tok[2], c[1]) ||
           !parse_double(tok[3], c[2]))
          b.fail(PARSE_ERROR, "line " + std::to_string(cur.line_number()) + ": invalid vertex");
        if(!std::isfinite(c[0]) || !std::isfinite(c[1]) || !std::isfinite(c[2]))
          b.fail(INVALID_GEOMETRY, "line " + std::to_string(cur.line_number()) + ": non-finite coordinate");
        corners.push_back(c);
        ++in_loop;
      }
      else if(tok[0] == "outer") in_loop = 0;
      else if(tok[0] == "endloop")
      {
        if(in_loop != 3)
          b.fail(PARSE_ERROR, "line " + std::to_string(cur.line_number()) + ": facet " + std::to_string(facet) +
                 " has " + std::to_string((std::max)(in_loop, 0)) + " vertices (3 needed)");
        in_loop = -1;
        ++facet;
      }
      else if(tok[0] == "endsolid") { ended = true; break; }
    }
    if(in_loop >= 0) b.fail(PARSE_ERROR, "truncated: the last facet is incomplete");
    if(!ended) b.fail(PARSE_ERROR, "truncated: no 'endsolid'");
  }
  add_stl_triangles(b, corners);
  return b.finish();
}

// ----------------------------------------------------------------------------- PLY
struct Ply_property
{
  std::string name;
  int type = 0;      // size in bytes of a scalar, with sign/float information below
  bool is_float = false, is_signed = false;
  bool is_list = false;
  int count_type = 0;
  bool count_signed = false;
};
struct Ply_element
{
  std::string name;
  long long count = 0;
  std::vector<Ply_property> props;
};

inline bool ply_type(std::string_view t, int& size, bool& is_float, bool& is_signed)
{
  is_float = false;
  is_signed = true;
  if(t == "char" || t == "int8") size = 1;
  else if(t == "uchar" || t == "uint8") { size = 1; is_signed = false; }
  else if(t == "short" || t == "int16") size = 2;
  else if(t == "ushort" || t == "uint16") { size = 2; is_signed = false; }
  else if(t == "int" || t == "int32") size = 4;
  else if(t == "uint" || t == "uint32") { size = 4; is_signed = false; }
  else if(t == "float" || t == "float32") { size = 4; is_float = true; }
  else if(t == "double" || t == "float64") { size = 8; is_float = true; }
  else return false;
  return true;
}

class Ply_data
{
public:
  Ply_data(const std::string& text, std::size_t begin, int format, const Soup_builder& b)
    : text_(text), pos_(begin), format_(format), b_(b), cur_(std::string_view(text).substr(begin), false)
  {}
  double scalar(int size, bool is_float, bool is_signed)
  {
    if(format_ == 0)
    {
      std::string_view t = token();
      double x;
      if(!parse_double(t, x))
        b_.fail(PARSE_ERROR, "invalid number '" + printable(t, 20) + "' in the PLY data");
      return x;
    }
    if(pos_ + std::size_t(size) > text_.size())
      b_.fail(PARSE_ERROR, "truncated binary PLY data");
    const char* p = text_.data() + pos_;
    pos_ += std::size_t(size);
    const bool le = (format_ == 1);
    if(is_float) return size == 4 ? double(load<float>(p, le)) : load<double>(p, le);
    switch(size)
    {
    case 1: return is_signed ? double(load<std::int8_t>(p, le)) : double(load<std::uint8_t>(p, le));
    case 2: return is_signed ? double(load<std::int16_t>(p, le)) : double(load<std::uint16_t>(p, le));
    default: return is_signed ? double(load<std::int32_t>(p, le)) : double(load<std::uint32_t>(p, le));
    }
  }
  std::size_t remaining() const
  {
    return format_ == 0 ? cur_remaining() : (text_.size() > pos_ ? text_.size() - pos_ : 0);
  }

private:
  std::string_view token()
  {
    while(true)
    {
      while(tpos_ < line_.size() && Text_cursor::is_space(line_[tpos_])) ++tpos_;
      if(tpos_ < line_.size()) break;
      if(!cur_.next_line(line_)) b_.fail(PARSE_ERROR, "truncated ASCII PLY data");
      tpos_ = 0;
    }
    std::size_t s = tpos_;
    while(tpos_ < line_.size() && !Text_cursor::is_space(line_[tpos_])) ++tpos_;
    return line_.substr(s, tpos_ - s);
  }
  std::size_t cur_remaining() const { return cur_.remaining_bytes() + (line_.size() - tpos_); }

  const std::string& text_;
  std::size_t pos_;
  int format_; // 0 ascii, 1 little endian, 2 big endian
  const Soup_builder& b_;
  Text_cursor cur_;
  std::string_view line_;
  std::size_t tpos_ = 0;
};

inline Triangle_soup read_ply(const std::string& text, const std::string& file)
{
  Soup_builder b;
  b.file = file;
  if(text.compare(0, 3, "ply") != 0)
    b.fail(UNKNOWN_FORMAT, "not a PLY file (no 'ply' magic word)");
  std::size_t end = text.find("end_header");
  if(end == std::string::npos) b.fail(PARSE_ERROR, "truncated PLY header (no 'end_header')");
  std::size_t data = text.find('\n', end);
  data = (data == std::string::npos) ? text.size() : data + 1;
  Text_cursor hc(std::string_view(text).substr(0, end), false);
  std::string_view line, tok[8];
  int format = -1;
  std::vector<Ply_element> elements;
  hc.next_line(line); // "ply"
  while(hc.next_line(line))
  {
    std::size_t n = split_tokens(line, tok);
    if(tok[0] == "format")
    {
      if(n < 2) b.fail(PARSE_ERROR, "invalid PLY format line");
      if(tok[1] == "ascii") format = 0;
      else if(tok[1] == "binary_little_endian") format = 1;
      else if(tok[1] == "binary_big_endian") format = 2;
      else b.fail(UNKNOWN_FORMAT, "unknown PLY format '" + printable(tok[1], 30) + "'");
    }
    else if(tok[0] == "element")
    {
      Ply_element e;
      if(n < 3 || !parse_int64(tok[2], e.count) || e.count < 0)
        b.fail(PARSE_ERROR, "invalid PLY element line");
      e.name = std::string(tok[1]);
      elements.push_back(e);
    }
    else if(tok[0] == "property")
    {
      if(elements.empty()) b.fail(PARSE_ERROR, "PLY property before any element");
      Ply_property p;
      if(n >= 5 && tok[1] == "list")
      {
        p.is_list = true;
        bool f;
        if(!ply_type(tok[2], p.count_type, f, p.count_signed) || f ||
           !ply_type(tok[3], p.type, p.is_float, p.is_signed))
          b.fail(PARSE_ERROR, "invalid PLY list property");
        p.name = std::string(tok[4]);
      }
      else
      {
        if(n < 3 || !ply_type(tok[1], p.type, p.is_float, p.is_signed))
          b.fail(PARSE_ERROR, "invalid PLY property line");
        p.name = std::string(tok[2]);
      }
      elements.back().props.push_back(p);
    }
    // comment, obj_info: ignored
  }
  if(format < 0) b.fail(PARSE_ERROR, "PLY header without 'format' line");
  Ply_data d(text, data, format, b);
  for(const Ply_element& e : elements)
  {
    std::size_t min_bytes = 0;
    for(const Ply_property& p : e.props) min_bytes += format == 0 ? 2 : std::size_t(p.is_list ? p.count_type : p.type);
    check_count(b, e.count, (e.name + " elements").c_str(), (std::max<std::size_t>)(min_bytes, 1), d.remaining());
    const bool is_vertex = (e.name == "vertex"), is_face = (e.name == "face");
    int ix = -1, iy = -1, iz = -1, ilist = -1;
    for(std::size_t i = 0; i < e.props.size(); ++i)
    {
      const std::string& nm = e.props[i].name;
      if(nm == "x") ix = int(i);
      if(nm == "y") iy = int(i);
      if(nm == "z") iz = int(i);
      if(e.props[i].is_list && (nm == "vertex_indices" || nm == "vertex_index")) ilist = int(i);
    }
    if(is_vertex && (ix < 0 || iy < 0 || iz < 0)) b.fail(PARSE_ERROR, "PLY vertices without x, y, z");
    if(is_face && ilist < 0) b.fail(PARSE_ERROR, "PLY faces without a vertex_indices list");
    if(is_vertex) b.soup.points.reserve(std::size_t(e.count));
    std::vector<long long> idx;
    for(long long item = 0; item < e.count; ++item)
    {
      double xyz[3] = {0, 0, 0};
      for(std::size_t i = 0; i < e.props.size(); ++i)
      {
        const Ply_property& p = e.props[i];
        if(!p.is_list)
        {
          double x = d.scalar(p.type, p.is_float, p.is_signed);
          if(int(i) == ix) xyz[0] = x;
          if(int(i) == iy) xyz[1] = x;
          if(int(i) == iz) xyz[2] = x;
          continue;
        }
        double cnt = d.scalar(p.count_type, false, p.count_signed);
        if(cnt < 0 || cnt > 1000000 || cnt != std::floor(cnt))
          b.fail(PARSE_ERROR, "invalid list length in PLY " + e.name + " " + std::to_string(item));
        if(int(i) == ilist) idx.clear();
        for(long long k = 0; k < (long long)(cnt); ++k)
        {
          double v = d.scalar(p.type, p.is_float, p.is_signed);
          if(int(i) == ilist)
          {
            if(v != std::floor(v) || std::abs(v) > 4e9)
              b.fail(PARSE_ERROR, "non-integer vertex index in PLY face " + std::to_string(item));
            idx.push_back((long long)(v));
          }
        }
      }
      if(is_vertex) b.add_point(xyz[0], xyz[1], xyz[2], std::size_t(item));
      if(is_face) b.add_polygon(idx, std::size_t(item));
    }
  }
  return b.finish();
}

} // namespace internal

CGAL_HM_INLINE bool is_surface_file(const std::string& filename)
{
  const std::string e = Hexahedral_meshing::internal::file_extension(filename);
  return e == ".off" || e == ".obj" || e == ".stl" || e == ".ply";
}

CGAL_HM_INLINE Triangle_soup read_surface(const std::string& filename)
{
  const std::string e = Hexahedral_meshing::internal::file_extension(filename);
  if(!is_surface_file(filename))
    throw Error(UNKNOWN_FORMAT, filename + ": unknown surface extension '" + e +
                "' (expected .off, .obj, .stl or .ply)");
  const std::string text = Hexahedral_meshing::internal::read_whole_file(filename);
  if(e == ".off") return internal::read_off(text, filename);
  if(e == ".obj") return internal::read_obj(text, filename);
  if(e == ".stl") return internal::read_stl(text, filename);
  return internal::read_ply(text, filename);
}

CGAL_HM_INLINE void write_off(const std::string& filename, const Triangle_soup& soup)
{
  std::ostringstream out;
  out << std::setprecision(17);
  out << "OFF\n" << soup.points.size() << " " << soup.triangles.size() << " 0\n";
  for(const Point_3& p : soup.points) out << p.x() << " " << p.y() << " " << p.z() << "\n";
  for(const auto& t : soup.triangles) out << "3 " << t[0] << " " << t[1] << " " << t[2] << "\n";
  Hexahedral_meshing::internal::write_file_atomically(filename, out.str());
}

} // namespace IO
} // namespace Hexahedral_meshing
} // namespace CGAL

#endif // CGAL_HEXAHEDRAL_MESHING_IO_INTERNAL_SURFACE_IO_IMPL_H

// Copyright (c) 2026 The Hexahedral_meshing developers.
// This file is part of the Hexahedral_meshing package for CGAL.
// SPDX-License-Identifier: GPL-3.0-or-later OR LicenseRef-Commercial
//
// Small, defensive parsing helpers shared by the readers: whole-file reads with a size
// limit, a line/token cursor, locale-independent number parsing, endianness.

#ifndef CGAL_HEXAHEDRAL_MESHING_INTERNAL_IO_UTILS_H
#define CGAL_HEXAHEDRAL_MESHING_INTERNAL_IO_UTILS_H

#include <CGAL/Hexahedral_meshing/Error_code.h>

#include <algorithm>
#include <cctype>
#include <charconv>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <string>
#include <string_view>
#include <sys/stat.h>

namespace CGAL {
namespace Hexahedral_meshing {
namespace internal {

/// Files larger than this are refused before they are read (the readers keep the whole
/// file in memory; 4 GiB of text is far beyond what the later stages can mesh).
constexpr std::uint64_t max_input_file_bytes = std::uint64_t(4) << 30;

/// `s` cut to `max` characters with non-printable bytes replaced by '?', for messages
inline std::string printable(std::string_view s, std::size_t max = 30)
{
  std::string r(s.substr(0, max));
  for(char& c : r)
    if(static_cast<unsigned char>(c) < 0x20 || static_cast<unsigned char>(c) > 0x7e) c = '?';
  return r;
}

/// lower-case extension with the dot (".off"), or "" if none
inline std::string file_extension(const std::string& filename)
{
  std::size_t slash = filename.find_last_of("/\\");
  std::size_t dot = filename.find_last_of('.');
  if(dot == std::string::npos || (slash != std::string::npos && dot < slash)) return "";
  std::string e = filename.substr(dot);
  std::transform(e.begin(), e.end(), e.begin(), [](unsigned char c) { return char(std::tolower(c)); });
  return e;
}

/// the whole content of `filename`; throws FILE_NOT_FOUND, PARSE_ERROR (empty) or
/// INPUT_TOO_LARGE
inline std::string read_whole_file(const std::string& filename)
{
  struct stat st;
  if(::stat(filename.c_str(), &st) != 0)
    throw Error(FILE_NOT_FOUND, filename + ": cannot open file (does not exist)");
  if(S_ISDIR(st.st_mode))
    throw Error(FILE_NOT_FOUND, filename + ": is a directory, not a file");
  if(std::uint64_t(st.st_size) > max_input_file_bytes)
    throw Error(INPUT_TOO_LARGE, filename + ": file is " + std::to_string(st.st_size >> 20) +
                " MiB, above the limit of " + std::to_string(max_input_file_bytes >> 20) + " MiB");
  std::ifstream in(filename, std::ios::binary);
  if(!in)
    throw Error(FILE_NOT_FOUND, filename + ": cannot open file (permission denied?)");
  std::string data;
  data.resize(std::size_t(st.st_size));
  if(!data.empty()) in.read(&data[0], std::streamsize(data.size()));
  if(std::size_t(in.gcount()) != data.size())
    throw Error(PARSE_ERROR, filename + ": read error");
  if(data.empty())
    throw Error(PARSE_ERROR, filename + ": file is empty");
  return data;
}

/// Walks a text buffer line by line and token by token.  `#` starts a comment when
/// `hash_comments` is set.
class Text_cursor
{
public:
  Text_cursor(std::string_view text, bool hash_comments = true)
    : s_(text), pos_(0), line_(0), hash_(hash_comments)
  {}

  /// the next non-empty line (without comment), stripped; false at the end
  bool next_line(std::string_view& line)
  {
    while(pos_ < s_.size())
    {
      std::size_t e = s_.find('\n', pos_);
      if(e == std::string_view::npos) e = s_.size();
      std::string_view l = s_.substr(pos_, e - pos_);
      pos_ = e + 1;
      ++line_;
      if(hash_)
      {
        std::size_t h = l.find('#');
        if(h != std::string_view::npos) l = l.substr(0, h);
      }
      l = strip(l);
      if(!l.empty()) { line = l; return true; }
    }
    return false;
  }
  /// 1-based number of the last line returned
  int line_number() const { return line_; }
  std::size_t position() const { return pos_; }
  std::size_t remaining_bytes() const { return pos_ < s_.size() ? s_.size() - pos_ : 0; }

  static std::string_view strip(std::string_view l)
  {
    std::size_t b = 0, e = l.size();
    while(b < e && is_space(l[b])) ++b;
    while(e > b && is_space(l[e - 1])) --e;
    return l.substr(b, e - b);
  }
  static bool is_space(char c) { return c == ' ' || c == '\t' || c == '\r' || c == '\n' || c == '\f' || c == '\v'; }

private:
  std::string_view s_;
  std::size_t pos_;
  int line_;
  bool hash_;
};

/// splits a line into whitespace-separated tokens, at most `max_tokens` (the rest is
/// ignored); returns the number of tokens
template <std::size_t N>
inline std::size_t split_tokens(std::string_view line, std::string_view (&tokens)[N], std::size_t max_tokens = N)
{
  std::size_t n = 0, i = 0;
  max_tokens = (std::min)(max_tokens, N);
  while(i < line.size() && n < max_tokens)
  {
    while(i < line.size() && Text_cursor::is_space(line[i])) ++i;
    if(i >= line.size()) break;
    std::size_t b = i;
    while(i < line.size() && !Text_cursor::is_space(line[i])) ++i;
    tokens[n++] = line.substr(b, i - b);
  }
  return n;
}

inline bool parse_double(std::string_view t, double& x)
{
  if(!t.empty() && t[0] == '+') t.remove_prefix(1);
  if(t.empty()) return false;
  auto r = std::from_chars(t.data(), t.data() + t.size(), x);
  return r.ec == std::errc() && r.ptr == t.data() + t.size();
}

inline bool parse_int64(std::string_view t, long long& x)
{
  if(!t.empty() && t[0] == '+') t.remove_prefix(1);
  if(t.empty()) return false;
  auto r = std::from_chars(t.data(), t.data() + t.size(), x);
  return r.ec == std::errc() && r.ptr == t.data() + t.size();
}

inline bool host_is_little_endian()
{
  const std::uint16_t one = 1;
  unsigned char b;
  std::memcpy(&b, &one, 1);
  return b == 1;
}

/// reads a value of type T stored with the given endianness at `p`
template <typename T>
inline T load(const char* p, bool little_endian)
{
  char buf[sizeof(T)];
  std::memcpy(buf, p, sizeof(T));
  if(little_endian != host_is_little_endian()) std::reverse(buf, buf + sizeof(T));
  T v;
  std::memcpy(&v, buf, sizeof(T));
  return v;
}

template <typename T>
inline void store(std::string& out, T v, bool little_endian)
{
  char buf[sizeof(T)];
  std::memcpy(buf, &v, sizeof(T));
  if(little_endian != host_is_little_endian()) std::reverse(buf, buf + sizeof(T));
  out.append(buf, sizeof(T));
}

/// Writes `content` to `filename` through a temporary file renamed into place, so that a
/// failure never leaves a half-written file behind.  Throws `Error(INVALID_ARGUMENT)` if
/// the file cannot be written.
inline void write_file_atomically(const std::string& filename, const std::string& content)
{
  const std::string tmp = filename + ".part";
  {
    std::ofstream out(tmp, std::ios::binary | std::ios::trunc);
    if(!out)
      throw Error(INVALID_ARGUMENT, filename + ": cannot write file");
    out.write(content.data(), std::streamsize(content.size()));
    out.flush();
    if(!out)
    {
      out.close();
      std::remove(tmp.c_str());
      throw Error(INVALID_ARGUMENT, filename + ": write error (disk full?)");
    }
  }
  if(std::rename(tmp.c_str(), filename.c_str()) != 0)
  {
    std::remove(tmp.c_str());
    throw Error(INVALID_ARGUMENT, filename + ": cannot write file");
  }
}

} // namespace internal
} // namespace Hexahedral_meshing
} // namespace CGAL

#endif // CGAL_HEXAHEDRAL_MESHING_INTERNAL_IO_UTILS_H

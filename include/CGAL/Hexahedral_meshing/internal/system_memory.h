// Copyright (c) 2026 The Hexahedral_meshing developers.
// This file is part of the Hexahedral_meshing package for CGAL.
// SPDX-License-Identifier: GPL-3.0-or-later OR LicenseRef-Commercial
//
// What the operating system says about memory (Linux: /proc and the cgroup files), for
// <CGAL/Hexahedral_meshing/memory_estimate.h>.  Elsewhere nothing can be read, and the
// functions say so (infinity, 0) rather than guess.

#ifndef CGAL_HEXAHEDRAL_MESHING_INTERNAL_SYSTEM_MEMORY_H
#define CGAL_HEXAHEDRAL_MESHING_INTERNAL_SYSTEM_MEMORY_H

#include <algorithm>
#include <fstream>
#include <limits>
#include <sstream>
#include <string>

namespace CGAL {
namespace Hexahedral_meshing {
namespace internal {

// `MemAvailable` of /proc/meminfo in bytes, +infinity if it cannot be read
inline double meminfo_available_bytes()
{
  std::ifstream in("/proc/meminfo");
  std::string key, unit;
  double kb;
  while(in >> key >> kb)
  {
    std::getline(in, unit);
    if(key == "MemAvailable:") return kb * 1024.;
  }
  return std::numeric_limits<double>::infinity();
}

// a number from a one-value file ("max" and unreadable files are no number)
inline bool read_number_file(const char* file, double& x)
{
  std::ifstream in(file);
  std::string s;
  if(!(in >> s) || s == "max") return false;
  std::istringstream is(s);
  return bool(is >> x);
}

// what the cgroup (v2, else v1) still lets this process use, +infinity without a limit
inline double cgroup_available_bytes()
{
  double limit, used;
  if(read_number_file("/sys/fs/cgroup/memory.max", limit) && read_number_file("/sys/fs/cgroup/memory.current", used))
    return (std::max)(0., limit - used);
  if(read_number_file("/sys/fs/cgroup/memory/memory.limit_in_bytes", limit) &&
     read_number_file("/sys/fs/cgroup/memory/memory.usage_in_bytes", used) && limit < 1e18)
    return (std::max)(0., limit - used);
  return std::numeric_limits<double>::infinity();
}

// `VmHWM` of /proc/self/status in bytes, 0 if it cannot be read
inline double status_peak_resident_bytes()
{
  std::ifstream in("/proc/self/status");
  std::string line;
  while(std::getline(in, line))
    if(line.compare(0, 6, "VmHWM:") == 0)
    {
      std::istringstream is(line.substr(6));
      double kb = 0;
      is >> kb;
      return kb * 1024.;
    }
  return 0;
}

} // namespace internal
} // namespace Hexahedral_meshing
} // namespace CGAL

#endif // CGAL_HEXAHEDRAL_MESHING_INTERNAL_SYSTEM_MEMORY_H

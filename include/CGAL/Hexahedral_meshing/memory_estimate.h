// Copyright (c) 2026 The Hexahedral_meshing developers.
// This file is part of the Hexahedral_meshing package for CGAL.
// SPDX-License-Identifier: GPL-3.0-or-later OR LicenseRef-Commercial
//
// Up-front size limits: how many tets a surface will give at a tet size, how much memory
// the whole pipeline needs for them, and how much memory this machine has.  The pipeline
// refuses an input whose estimate exceeds the available memory before it allocates
// anything large, instead of being killed by the kernel half-way.

#ifndef CGAL_HEXAHEDRAL_MESHING_MEMORY_ESTIMATE_H
#define CGAL_HEXAHEDRAL_MESHING_MEMORY_ESTIMATE_H

#include <CGAL/Hexahedral_meshing/Triangle_soup.h>
#include <CGAL/Hexahedral_meshing/Error_code.h>
#include <CGAL/Hexahedral_meshing/internal/system_memory.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <string>

namespace CGAL {
namespace Hexahedral_meshing {

/// \ingroup PkgHexahedralMeshingRef
/// Peak resident memory of the whole pipeline per tet: the measured peak (the manual's
/// "Size limits" gives it; the map's Cholesky factor dominates at large sizes) rounded up
/// with a margin for models with more feature refinement.
constexpr double pipeline_bytes_per_tet = 6000.;
/// Memory the pipeline needs whatever the size (program, CGAL, small buffers).
constexpr double pipeline_base_bytes = 64. * (1 << 20);

/// \ingroup PkgHexahedralMeshingRef
/// the estimated number of tets `tetrahedralize()` makes of the volume bounded by `soup`
/// with the relative size `tet_size`: the enclosed volume divided by the volume of a
/// regular tet of that edge, times 0.6 (Mesh_3's tets are larger than regular ones; more
/// where features are refined).  Without a measurable enclosed
/// volume (an open soup) the bounding box's volume is used, an over-estimate.
inline double estimate_number_of_tets(const Triangle_soup& soup, double tet_size)
{
  if(soup.points.empty() || !(tet_size > 0)) return 0;
  const CGAL::Bbox_3 b = soup.bbox();
  const double lo[3] = {b.xmin(), b.ymin(), b.zmin()}, hi[3] = {b.xmax(), b.ymax(), b.zmax()};
  const double diag = std::sqrt((hi[0] - lo[0]) * (hi[0] - lo[0]) + (hi[1] - lo[1]) * (hi[1] - lo[1]) +
                                (hi[2] - lo[2]) * (hi[2] - lo[2]));
  // enclosed volume by the divergence theorem, about the box's corner to keep it accurate
  double volume = 0;
  for(const auto& t : soup.triangles)
  {
    const int n = int(soup.points.size());
    if(t[0] < 0 || t[1] < 0 || t[2] < 0 || t[0] >= n || t[1] >= n || t[2] >= n) continue;
    double a[3], b[3], c[3];
    for(int k = 0; k < 3; ++k)
    {
      a[k] = soup.points[t[0]][k] - lo[k];
      b[k] = soup.points[t[1]][k] - lo[k];
      c[k] = soup.points[t[2]][k] - lo[k];
    }
    volume += (a[0] * (b[1] * c[2] - b[2] * c[1]) - a[1] * (b[0] * c[2] - b[2] * c[0]) +
               a[2] * (b[0] * c[1] - b[1] * c[0])) / 6.;
  }
  volume = std::abs(volume);
  const double box = (hi[0] - lo[0]) * (hi[1] - lo[1]) * (hi[2] - lo[2]);
  if(!(volume > 1e-6 * box) || !(volume <= box * (1 + 1e-9))) volume = box;
  const double edge = tet_size * diag;
  const double regular_tet = edge * edge * edge / (6. * std::sqrt(2.));
  if(!(regular_tet > 0)) return std::numeric_limits<double>::infinity();
  return 0.6 * volume / regular_tet;
}

/// \ingroup PkgHexahedralMeshingRef
/// the estimated peak memory in bytes of the whole pipeline on `tets` tets
inline double estimate_pipeline_memory(double tets)
{
  return pipeline_base_bytes + pipeline_bytes_per_tet * tets;
}

/// \ingroup PkgHexahedralMeshingRef
/// the memory this process can still use, in bytes: `MemAvailable` of `/proc/meminfo`,
/// lowered to the cgroup's `memory.max` (v2) or `memory.limit_in_bytes` (v1) minus its
/// current use when the process runs in a limited container.  Returns +infinity where
/// neither can be read (non-Linux systems), so that nothing is refused there.
inline double available_memory_bytes()
{
  return (std::min)(internal::meminfo_available_bytes(), internal::cgroup_available_bytes());
}

/// \ingroup PkgHexahedralMeshingRef
/// the peak resident memory of this process so far, in bytes (`VmHWM` of
/// `/proc/self/status`); 0 where it cannot be read
inline double peak_resident_memory_bytes() { return internal::status_peak_resident_bytes(); }

namespace internal {

// throws INPUT_TOO_LARGE when `bytes` exceed `limit_bytes`, the memory limit of the run:
// "WHAT need an estimated ... (REMEDY, or --max-memory MIB to change the limit)"
inline void check_memory(const std::string& what, double bytes, double limit_bytes, const std::string& remedy)
{
  if(bytes > limit_bytes)
    throw Error(INPUT_TOO_LARGE, what + " need an estimated " + std::to_string(long((std::min)(bytes, 1e18) / (1 << 20))) +
                                   " MiB of memory, more than the " + std::to_string(long(limit_bytes / (1 << 20))) +
                                   " MiB available (" + remedy + ", or --max-memory MIB to change the limit)");
}

} // namespace internal

} // namespace Hexahedral_meshing
} // namespace CGAL

#endif // CGAL_HEXAHEDRAL_MESHING_MEMORY_ESTIMATE_H

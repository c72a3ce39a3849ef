// Copyright (c) 2026 The Hexahedral_meshing developers.
// This file is part of the Hexahedral_meshing package for CGAL.
// SPDX-License-Identifier: GPL-3.0-or-later OR LicenseRef-Commercial
//
// The manifold test of a vertex of a closed surface (triangles or quads): its link as
// directed edges a -> b, one per face around it, must be a single cycle.

#ifndef CGAL_HEXAHEDRAL_MESHING_INTERNAL_FAN_CYCLE_H
#define CGAL_HEXAHEDRAL_MESHING_INTERNAL_FAN_CYCLE_H

#include <algorithm>
#include <limits>
#include <utility>
#include <vector>

namespace CGAL {
namespace Hexahedral_meshing {
namespace internal {

// true if the link edges `fan` (sorted here) form one cycle through all of them
inline bool is_single_fan_cycle(std::vector<std::pair<int, int> >& fan)
{
  if(fan.empty()) return false;
  std::sort(fan.begin(), fan.end());
  // follow a -> b links starting from the first; a single cycle must visit all
  std::size_t steps = 0;
  const int start = fan[0].first;
  int cur = start;
  do
  {
    auto it = std::lower_bound(fan.begin(), fan.end(), std::make_pair(cur, std::numeric_limits<int>::min()));
    if(it == fan.end() || it->first != cur) return false;
    cur = it->second;
    ++steps;
  } while(cur != start && steps <= fan.size());
  return steps == fan.size();
}

} // namespace internal
} // namespace Hexahedral_meshing
} // namespace CGAL

#endif // CGAL_HEXAHEDRAL_MESHING_INTERNAL_FAN_CYCLE_H

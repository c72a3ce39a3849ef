// Copyright (c) 2026 The Hexahedral_meshing developers.
// This file is part of the Hexahedral_meshing package for CGAL.
// SPDX-License-Identifier: GPL-3.0-or-later OR LicenseRef-Commercial
//
// Parallel loops that give the same result whatever the number of threads: work is cut
// into fixed chunks (independent of the thread count), and reductions add the chunk
// results in chunk order.  With TBB (CGAL_LINKED_WITH_TBB) the chunks run in parallel;
// without it, in order.

#ifndef CGAL_HEXAHEDRAL_MESHING_INTERNAL_PARALLEL_H
#define CGAL_HEXAHEDRAL_MESHING_INTERNAL_PARALLEL_H

#include <cstddef>
#include <vector>

#ifdef CGAL_LINKED_WITH_TBB
#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>
#endif

namespace CGAL {
namespace Hexahedral_meshing {
namespace internal {

constexpr std::size_t parallel_chunk = 4096;

/// calls f(i) for i in [0, n); the calls must be independent
template <typename F>
inline void parallel_for_each_index(std::size_t n, const F& f)
{
#ifdef CGAL_LINKED_WITH_TBB
  if(n > parallel_chunk)
  {
    tbb::parallel_for(tbb::blocked_range<std::size_t>(0, n, parallel_chunk),
                      [&f](const tbb::blocked_range<std::size_t>& r) {
                        for(std::size_t i = r.begin(); i != r.end(); ++i) f(i);
                      });
    return;
  }
#endif
  for(std::size_t i = 0; i < n; ++i) f(i);
}

/// calls f(c) for every chunk c of [0, n) (chunks of `parallel_chunk` indices), in parallel
template <typename F>
inline void parallel_for_each_chunk(std::size_t n, const F& f)
{
  const std::size_t chunks = (n + parallel_chunk - 1) / parallel_chunk;
#ifdef CGAL_LINKED_WITH_TBB
  if(chunks > 1)
  {
    tbb::parallel_for(tbb::blocked_range<std::size_t>(0, chunks, 1),
                      [&f](const tbb::blocked_range<std::size_t>& r) {
                        for(std::size_t c = r.begin(); c != r.end(); ++c) f(c);
                      });
    return;
  }
#endif
  for(std::size_t c = 0; c < chunks; ++c) f(c);
}

/// sum of f(i) for i in [0, n), added chunk by chunk in a fixed order (deterministic)
template <typename F>
inline double deterministic_sum(std::size_t n, const F& f)
{
  const std::size_t chunks = (n + parallel_chunk - 1) / parallel_chunk;
  std::vector<double> partial(chunks, 0.);
  parallel_for_each_chunk(n, [&](std::size_t c) {
    double s = 0;
    const std::size_t b = c * parallel_chunk, e = (b + parallel_chunk < n) ? b + parallel_chunk : n;
    for(std::size_t i = b; i < e; ++i) s += f(i);
    partial[c] = s;
  });
  double s = 0;
  for(double p : partial) s += p;
  return s;
}

} // namespace internal
} // namespace Hexahedral_meshing
} // namespace CGAL

#endif // CGAL_HEXAHEDRAL_MESHING_INTERNAL_PARALLEL_H

// Copyright (c) 2026 LCT_mesh_optimization contributors. All rights reserved.
// This file is part of the LCT_mesh_optimization package for CGAL.
// SPDX-License-Identifier: GPL-3.0-or-later
// Author(s)     : LCT_mesh_optimization contributors
#ifndef CGAL_LCT_INTERNAL_PARALLEL_H
#define CGAL_LCT_INTERNAL_PARALLEL_H

// Threads (issue 15, item 3). The optimizers run their parallel phases through Thread_pool: a
// TBB task arena of the requested size when the package is built with TBB (CGAL_LINKED_WITH_TBB,
// which CGAL::TBB_support defines), a plain loop otherwise. The parallel phases are written so
// that their result does not depend on how the indices are shared between the threads: each
// index writes only its own outputs and reads only what no other index of the same call writes.
// A run with number_of_threads >= 2 therefore gives the same mesh whatever the thread count and
// with or without TBB (the schedule, not the threads, decides the order of the updates).

#include <algorithm>
#include <cstddef>
#include <memory>
#include <thread>
#include <vector>

#ifdef CGAL_LINKED_WITH_TBB
#  include <tbb/blocked_range.h>
#  include <tbb/global_control.h>
#  include <tbb/parallel_for.h>
#  include <tbb/info.h>
#  include <tbb/task_arena.h>
#endif

namespace CGAL {
namespace LCT {
namespace internal {

/// true when this build runs the parallel phases on several threads (the package was built
/// with TBB); without it, number_of_threads >= 2 runs the same schedule on one thread
inline constexpr bool threads_available()
{
#ifdef CGAL_LINKED_WITH_TBB
  return true;
#else
  return false;
#endif
}

class Thread_pool
{
public:
  /// `number_of_threads` as the named parameter: n >= 1 threads, 0 every hardware thread; more
  /// than the machine runs at once are not started (the results are the same on any number)
  explicit Thread_pool(int number_of_threads = 1) : m_threads(resolve(number_of_threads))
  {
#ifdef CGAL_LINKED_WITH_TBB
    // the machine's threads, or fewer under a tbb::global_control limit
    const int most = std::min<int>(tbb::info::default_concurrency(),
                                   int(tbb::global_control::active_value(tbb::global_control::max_allowed_parallelism)));
    m_threads = std::min(m_threads, std::max(1, most));
    if(m_threads > 1) m_arena = std::make_unique<tbb::task_arena>(m_threads);
#else
    m_threads = 1;
#endif
  }
  /// the number of scratch slots a caller of for_each_range needs (the thread count)
  int slots() const { return m_threads; }

  /// f(begin, end, slot) over a partition of [0, n) into ranges of about `grain` indices, on the
  /// pool's threads; `slot` < slots() names the calling thread (for scratch buffers), never two
  /// threads at once. Exceptions thrown by f reach the caller.
  template <typename F>
  void for_each_range(std::size_t n, std::size_t grain, const F& f) const
  {
    if(n == 0) return;
#ifdef CGAL_LINKED_WITH_TBB
    if(m_arena && n > grain) {
      m_arena->execute([&] {
        tbb::parallel_for(tbb::blocked_range<std::size_t>(0, n, std::max<std::size_t>(1, grain)),
                          [&](const tbb::blocked_range<std::size_t>& r) {
                            const int s = tbb::this_task_arena::current_thread_index();
                            f(r.begin(), r.end(), (s >= 0 && s < m_threads) ? s : 0);
                          });
      });
      return;
    }
#endif
    (void)grain;
    f(std::size_t(0), n, 0);
  }

  /// f(c, begin, end) for the fixed chunks c = 0, 1, ... of `chunk` indices of [0, n), on the
  /// pool's threads: per-chunk results put together in chunk order do not depend on the threads.
  /// Returns the number of chunks.
  template <typename F>
  std::size_t for_each_chunk(std::size_t n, std::size_t chunk, const F& f) const
  {
    const std::size_t nc = (n + chunk - 1) / chunk;
    for_each_range(nc, 1, [&](std::size_t lo, std::size_t hi, int) {
      for(std::size_t c = lo; c < hi; ++c) f(c, c * chunk, std::min(n, (c + 1) * chunk));
    });
    return nc;
  }

  /// the sum of f(i) over [0, n), the chunks' partial sums added in order: the same value on
  /// any thread count
  template <typename F>
  double sum(std::size_t n, std::size_t chunk, const F& f) const
  {
    std::vector<double> part((n + chunk - 1) / chunk, 0.);
    for_each_chunk(n, chunk, [&](std::size_t c, std::size_t b, std::size_t e) {
      double s = 0.;
      for(std::size_t i = b; i < e; ++i) s += f(i);
      part[c] = s;
    });
    double s = 0.;
    for(double x : part) s += x;
    return s;
  }

private:
  static int resolve(int n)
  {
    if(n > 0) return n;
    const unsigned h = std::thread::hardware_concurrency();
    return h > 0 ? int(h) : 1;
  }
  int m_threads;
#ifdef CGAL_LINKED_WITH_TBB
  std::unique_ptr<tbb::task_arena> m_arena;
#endif
};

} // namespace internal
} // namespace LCT
} // namespace CGAL

#endif // CGAL_LCT_INTERNAL_PARALLEL_H

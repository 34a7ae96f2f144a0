// SPDX-License-Identifier: BSD-3-Clause
// The per-triangle and per-point loops of a frame are independent from one
// item to the next: split them into contiguous blocks, one per core, with
// plain std::thread (the core stays free of VTK, so vtkSMPTools is not an
// option here). Each item is computed exactly as in a serial loop, so the
// result never depends on the split. Sums over items (a scatter into points)
// instead split once into two fixed halves that accumulate apart (HalfOf,
// RunTwo), so their round-off never depends on the thread count either.
#ifndef imorph_ParallelBlocks_h
#define imorph_ParallelBlocks_h

#include <algorithm>
#include <cstdlib>
#include <thread>
#include <utility>
#include <vector>

namespace imorph
{
/// Threads to use when the caller asks for 0: every core, or at most
/// VTK_SMP_MAX_THREADS where that is set (VTK's own variable for its SMP
/// tools, so that one setting bounds the whole pipeline, e.g. to run one
/// process per core under MPI).
inline int DefaultThreads()
{
  static const int threads = [] {
    const int cores = static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
    const char* bound = std::getenv("VTK_SMP_MAX_THREADS");
    const int most = bound ? std::atoi(bound) : 0;
    return most > 0 ? std::min(cores, most) : cores;
  }();
  return threads;
}

/// Calls f(begin, end) on contiguous blocks covering [0, count). Blocks of
/// fewer than 4096 items are not worth a thread.
template <typename F>
void ForEachBlock(int count, int threads, const F& f)
{
  const int n = std::max(1, std::min(threads > 0 ? threads : DefaultThreads(), count / 4096 + 1));
  if (n == 1)
  {
    f(0, count);
    return;
  }
  std::vector<std::thread> pool;
  for (int k = 1; k < n; ++k)
  {
    pool.emplace_back(f, static_cast<int>(static_cast<long long>(count) * k / n),
      static_cast<int>(static_cast<long long>(count) * (k + 1) / n));
  }
  f(0, static_cast<int>(static_cast<long long>(count) / n)); // this thread takes the first block
  for (std::thread& th : pool)
  {
    th.join();
  }
}

/// Half `half` (0 or 1) of [0, count): the fixed split that RunTwo's callers
/// reduce over, so that their sums never depend on the thread count.
inline std::pair<int, int> HalfOf(int count, int half)
{
  return half == 0 ? std::make_pair(0, count / 2) : std::make_pair(count / 2, count);
}

/// Calls f(0) and f(1), on two threads when `threads` is true. For work split
/// once by structure into two halves that never write the same memory, so
/// that the result is the same on one thread as on two.
template <typename F>
void RunTwo(bool threads, const F& f)
{
  if (threads)
  {
    std::thread other([&f] { f(1); });
    f(0);
    other.join();
  }
  else
  {
    f(0);
    f(1);
  }
}
}

#endif

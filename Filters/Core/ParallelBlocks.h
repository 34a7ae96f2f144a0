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

namespace detail
{
/// Calls f(begin, end) on n contiguous blocks covering [0, count), one thread each.
template <typename F>
void SplitAcross(int count, int n, const F& f)
{
  if (n <= 1)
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

/// How many threads a loop over `count` items uses: blocks of fewer than
/// `grain` items are not worth a thread (4096 triangles or points; lighter
/// items need more).
inline int ThreadsFor(int count, int threads, int grain = 4096)
{
  return std::max(1, std::min(threads > 0 ? threads : DefaultThreads(), count / grain + 1));
}
}

/// Calls f(begin, end) on contiguous blocks covering [0, count).
template <typename F>
void ForEachBlock(int count, int threads, const F& f)
{
  detail::SplitAcross(count, detail::ThreadsFor(count, threads), f);
}

/// The sum over [0, count) of f(begin, end), which computes the items of a
/// block and returns their sum. The blocks have a fixed size whatever the
/// threads, and their sums are added in order, so the total never depends
/// on the thread count; no per-item array is needed to get there.
template <typename F>
double SumOverBlocks(int count, int threads, const F& f)
{
  constexpr int size = 1024;
  const int blocks = (count + size - 1) / size;
  std::vector<double> sums(blocks, 0.0);
  detail::SplitAcross(blocks, std::min(blocks, detail::ThreadsFor(count, threads)), [&](int begin, int end) {
    for (int b = begin; b < end; ++b)
    {
      sums[b] = f(b * size, std::min(count, (b + 1) * size));
    }
  });
  double total = 0.0;
  for (double s : sums)
  {
    total += s;
  }
  return total;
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

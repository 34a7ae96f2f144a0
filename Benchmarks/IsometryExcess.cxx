// SPDX-License-Identifier: BSD-3-Clause
// Where a morph's Q - Q* comes from (Documentation/metrics.md): over 11
// frames at t = 0, 0.1, ..., 1, each edge's excess, the sum of its length
// changes from frame to frame less the change from the first frame to the
// last. Printed: how much of the total excess the 0.1%, 1% and 10% of edges
// with the largest excess carry, and how much lies near the places where the
// poses themselves are far from isometric, the triangles with an edge whose
// length changes by more than a factor of 3 between them (within 3, 10 and
// 20 edges of one, with the share of the points that lie there):
//   excess <mesh> q_ratio <r> top_0.1% <a> top_1% <b> top_10% <c>
//   nonisometric <mesh> triangles <d> within <h> excess <e> points <p> (for h = 3, 10, 20)
// A frame that fails (not finite) prints q_ratio inf and exits with 1.
//
//   IsometryExcess MESH SOURCE.ply TARGET.ply [ITERATIONS HISTORY]
// The default morph (Refined), or with ITERATIONS a frame and Anderson
// HISTORY (0: plain iterations).
#include "IsometricMorphCore.h"
#include "MorphMetrics.h"
#include "PlyMesh.h"
#include "PoseGeometry.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <deque>
#include <functional>
#include <iostream>
#include <stdexcept>
#include <string>
#include <vector>

using namespace imorph;

namespace
{
// Hops along edges from the nearest of `seeds` (-1 where unreachable).
std::vector<int> HopsFrom(const MeshTopology& topo, const std::vector<int>& seeds)
{
  std::vector<std::pair<int, int>> pairs;
  for (const auto& e : topo.Edges)
  {
    pairs.emplace_back(e[0], e[1]);
  }
  const SortedAdjacency adjacency(topo.NumberOfPoints, pairs);
  std::vector<int> hops(topo.NumberOfPoints, -1);
  std::deque<int> queue;
  for (int v : seeds)
  {
    if (hops[v] < 0)
    {
      hops[v] = 0;
      queue.push_back(v);
    }
  }
  while (!queue.empty())
  {
    const int v = queue.front();
    queue.pop_front();
    for (int i = adjacency.Offsets[v]; i < adjacency.Offsets[v + 1]; ++i)
    {
      const int w = adjacency.Neighbours[i];
      if (hops[w] < 0)
      {
        hops[w] = hops[v] + 1;
        queue.push_back(w);
      }
    }
  }
  return hops;
}
}

int main(int argc, char* argv[])
{
  if (argc != 4 && argc != 6)
  {
    std::cerr << "usage: IsometryExcess MESH SOURCE.ply TARGET.ply [ITERATIONS HISTORY]\n";
    return 2;
  }
  try
  {
    const PlyMesh a = ReadPly(argv[2]), b = ReadPly(argv[3]);
    MorphOptions options;
    options.MorphMethod = Method::Refined;
    if (argc == 6)
    {
      try
      {
        options.Refinement.Iterations = std::stoi(argv[4]);
        options.Refinement.AccelerationHistory = std::stoi(argv[5]);
      }
      catch (const std::logic_error&)
      {
        std::cerr << "IsometryExcess: ITERATIONS and HISTORY must be integers, got " << argv[4] << " and "
                  << argv[5] << "\n";
        return 2;
      }
    }
    IsometricMorphCore core;
    core.Setup(a.X, b.X, a.Cells, options);
    const MeshTopology& topo = core.Topology();
    std::vector<Points> frames;
    for (int k = 0; k <= 10; ++k)
    {
      frames.push_back(core.Evaluate(k / 10.0).Positions);
      if (!frames.back().allFinite())
      {
        std::printf("excess %s q_ratio inf (the frame at t = %g is not finite)\n", argv[1], k / 10.0);
        return 1;
      }
    }
    const EdgeLengthPaths paths = LengthPaths(topo, frames);
    const int edges = static_cast<int>(topo.Edges.size());
    std::vector<double> excess(edges);
    for (int e = 0; e < edges; ++e)
    {
      excess[e] = paths.Path[e] - paths.Direct[e];
    }
    const double total = paths.Path.sum() - paths.Direct.sum();
    const double ratio = IsometryRatio(paths); // the benchmark's q_ratio
    if (!(total > 0.0))
    {
      std::printf("excess %s q_ratio %.5g (no excess)\n", argv[1], ratio);
      return 0;
    }
    std::vector<double> sorted = excess;
    std::sort(sorted.rbegin(), sorted.rend());
    const auto topShare = [&](double fraction) {
      const auto n = static_cast<size_t>(std::max(1.0, std::round(fraction * edges)));
      double s = 0.0;
      for (size_t i = 0; i < n && i < sorted.size(); ++i)
      {
        s += sorted[i];
      }
      return s / total;
    };
    std::printf("excess %s q_ratio %.5g top_0.1%% %.3f top_1%% %.3f top_10%% %.3f\n", argv[1], ratio,
      topShare(0.001), topShare(0.01), topShare(0.1));

    // The places where the poses are far from isometric, in the pose pair
    // itself (the source and the aligned target, as the morph sees them).
    const Eigen::VectorXd l0 = EdgeLengths(topo, core.Source()), l1 = EdgeLengths(topo, core.AlignedTarget());
    std::vector<int> seeds;
    int distorted = 0; // triangles far from isometric
    for (size_t g = 0; g < topo.Cells.size(); ++g)
    {
      bool far = false;
      for (int k = 0; k < 3; ++k)
      {
        const int e = topo.TriangleEdges[g][k];
        far = far || l1[e] > 3.0 * l0[e] || l0[e] > 3.0 * l1[e];
      }
      if (far)
      {
        ++distorted;
        seeds.insert(seeds.end(), topo.Cells[g].begin(), topo.Cells[g].end());
      }
    }
    const std::vector<int> hops = HopsFrom(topo, seeds);
    for (int within : { 3, 10, 20 })
    {
      double near = 0.0;
      for (int e = 0; e < edges; ++e)
      {
        // An edge is as near as the nearer of its points.
        const int h0 = hops[topo.Edges[e][0]], h1 = hops[topo.Edges[e][1]];
        const int h = h0 < 0 ? h1 : h1 < 0 ? h0 : std::min(h0, h1);
        near += h >= 0 && h <= within ? excess[e] : 0.0;
      }
      const double points = static_cast<double>(std::count_if(
                              hops.begin(), hops.end(), [&](int h) { return h >= 0 && h <= within; })) /
        std::max(1, topo.NumberOfPoints);
      std::printf("nonisometric %s triangles %d within %d excess %.3f points %.3f\n", argv[1], distorted, within,
        near / total, points);
    }
  }
  catch (const std::exception& e)
  {
    std::cerr << e.what() << "\n";
    return 1;
  }
  return 0;
}

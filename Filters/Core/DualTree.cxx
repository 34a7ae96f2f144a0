// SPDX-License-Identifier: BSD-3-Clause
#include "DualTree.h"

#include "BreadthFirstPatches.h"
#include "PoseGeometry.h"

#include <boost/pending/disjoint_sets.hpp>

#include <Eigen/Geometry>

#include <algorithm>
#include <cmath>
#include <numeric>

namespace imorph
{
namespace
{
// Kruskal's algorithm on the arcs sorted by weight (ties by arc index, so the
// tree is deterministic), with the Boost Graph Library's disjoint sets.
// Sorting once and streaming touches memory in order, where a priority queue
// over every arc would not.
std::vector<std::pair<int, int>> MinimumSpanningArcs(
  const MeshTopology& topo, const Points& x0, const Points& x1)
{
  const int m = static_cast<int>(topo.Cells.size());
  const size_t na = topo.Arcs.size();
  const Eigen::VectorXd a0 = SignedDihedralAngles(topo, x0);
  const Eigen::VectorXd a1 = SignedDihedralAngles(topo, x1);
  std::vector<double> w(na);
  for (size_t a = 0; a < na; ++a)
  {
    // Wrap the change into (-pi, pi]: a change of 350 degrees is -10.
    w[a] = std::abs(std::remainder(a1[a] - a0[a], 2.0 * M_PI));
  }
  std::vector<int> byWeight(na);
  std::iota(byWeight.begin(), byWeight.end(), 0);
  std::sort(byWeight.begin(), byWeight.end(),
    [&](int a, int b) { return w[a] < w[b] || (w[a] == w[b] && a < b); });
  boost::disjoint_sets_with_storage<> components(static_cast<size_t>(m));
  std::vector<std::pair<int, int>> treeArcs;
  treeArcs.reserve(m);
  for (int a : byWeight)
  {
    const int f = topo.Arcs[a].TriangleA, g = topo.Arcs[a].TriangleB;
    const auto rf = components.find_set(f), rg = components.find_set(g);
    if (rf != rg)
    {
      components.link(rf, rg);
      treeArcs.emplace_back(std::min(f, g), std::max(f, g));
    }
  }
  return treeArcs;
}
}

DualTree DualTree::Build(
  const MeshTopology& topo, const Points& x0, const Points& x1, ArcWeights weights, int patchDepth)
{
  const int m = static_cast<int>(topo.Cells.size());
  std::vector<std::pair<int, int>> treeArcs;
  // Trees are rooted here first, then at the lowest-numbered triangle left.
  std::vector<int> roots;
  if (weights == ArcWeights::Stable)
  {
    PatchForest forest = BreadthFirstPatches(topo, patchDepth);
    treeArcs = std::move(forest.Arcs);
    roots = std::move(forest.Roots);
  }
  else
  {
    treeArcs = MinimumSpanningArcs(topo, x0, x1);
  }

  // Children in index order, so the traversal is deterministic.
  const SortedAdjacency adjacency(m, treeArcs);

  DualTree tree;
  tree.TreeArcs = static_cast<int>(treeArcs.size());
  tree.Component.assign(m, -1);
  tree.Parent.assign(m, -1);
  tree.Order.reserve(m);
  std::vector<int> stack;
  for (int root = 0; root < m; ++root)
  {
    roots.push_back(root);
  }
  for (int root : roots)
  {
    if (tree.Component[root] >= 0)
    {
      continue;
    }
    const int k = static_cast<int>(tree.Roots.size());
    tree.Roots.push_back(root);
    tree.Component[root] = k;
    stack.assign(1, root);
    while (!stack.empty())
    {
      const int g = stack.back();
      stack.pop_back();
      tree.Order.push_back(g);
      // Push in reverse so the lowest-numbered child is visited first.
      for (int q = adjacency.Offsets[g + 1] - 1; q >= adjacency.Offsets[g]; --q)
      {
        const int h = adjacency.Neighbours[q];
        if (tree.Component[h] < 0)
        {
          tree.Component[h] = k;
          tree.Parent[h] = g;
          stack.push_back(h);
        }
      }
    }
  }
  return tree;
}
}

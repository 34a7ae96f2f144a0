// SPDX-License-Identifier: BSD-3-Clause
#include "BreadthFirstPatches.h"

#include <algorithm>

namespace imorph
{
namespace
{
// One breadth-first sweep of the component of `start`: levels and parents of
// the triangles reached, which are listed in `reached` in the order reached
// (so its last one is a farthest). Only the entries of the previous sweep's
// triangles are reset, so a sweep costs its component, not the mesh.
struct Sweep
{
  std::vector<int> Level, Parent, Reached;

  explicit Sweep(int m)
    : Level(m, -1)
    , Parent(m, -1)
  {
  }

  void From(const SortedAdjacency& dual, int start)
  {
    for (int g : this->Reached)
    {
      this->Level[g] = -1;
    }
    this->Reached.assign(1, start);
    this->Level[start] = 0;
    this->Parent[start] = -1;
    for (size_t i = 0; i < this->Reached.size(); ++i)
    {
      const int g = this->Reached[i];
      for (int q = dual.Offsets[g]; q < dual.Offsets[g + 1]; ++q)
      {
        const int h = dual.Neighbours[q];
        if (this->Level[h] < 0)
        {
          this->Level[h] = this->Level[g] + 1;
          this->Parent[h] = g;
          this->Reached.push_back(h);
        }
      }
    }
  }
};
}

PatchForest BreadthFirstPatches(const MeshTopology& topo, int depth)
{
  const int m = static_cast<int>(topo.Cells.size());
  std::vector<std::pair<int, int>> arcs;
  arcs.reserve(topo.Arcs.size());
  for (const DualArc& a : topo.Arcs)
  {
    arcs.emplace_back(a.TriangleA, a.TriangleB);
  }
  const SortedAdjacency dual(m, arcs);
  Sweep sweep(m);
  std::vector<char> done(m, 0);
  PatchForest forest;
  forest.Arcs.reserve(m);
  std::vector<int> cuts;
  for (int first = 0; first < m; ++first)
  {
    if (done[first])
    {
      continue;
    }
    // Two sweeps find the ends of a longest path; its middle is the centre.
    sweep.From(dual, first);
    sweep.From(dual, sweep.Reached.back());
    int centre = sweep.Reached.back();
    for (int up = sweep.Level[centre] / 2; up > 0; --up)
    {
      centre = sweep.Parent[centre];
    }
    sweep.From(dual, centre);
    size_t degrees = 0;
    for (int g : sweep.Reached)
    {
      degrees += static_cast<size_t>(dual.Offsets[g + 1] - dual.Offsets[g]);
    }
    const bool acyclic = degrees / 2 + 1 == sweep.Reached.size();
    forest.Roots.push_back(centre);
    for (int g : sweep.Reached)
    {
      done[g] = 1;
      const int f = sweep.Parent[g];
      if (f < 0)
      {
        continue;
      }
      if (!acyclic && depth > 0 && sweep.Level[g] % depth == 0)
      {
        cuts.push_back(g);
      }
      else
      {
        forest.Arcs.emplace_back(std::min(f, g), std::max(f, g));
      }
    }
  }
  forest.Roots.insert(forest.Roots.end(), cuts.begin(), cuts.end());
  return forest;
}
}

// SPDX-License-Identifier: BSD-3-Clause
#include "TreePlacement.h"

#include "ParallelBlocks.h"
#include "TrianglePlacement.h"

#include <algorithm>

namespace imorph
{
std::vector<bool> ChooseAnchors(const MeshTopology& topo, const DualTree& tree)
{
  int count = 0;
  const std::vector<int> piece = topo.ConnectedPieces(count);
  std::vector<bool> pieceAnchored(count, false);
  std::vector<bool> anchored(topo.NumberOfPoints, false);
  // Roots in component order: the lowest-numbered component of a piece wins.
  for (int k = 0; k < tree.NumberOfComponents(); ++k)
  {
    const int v = topo.Cells[tree.RootTriangle(k)][0];
    if (!pieceAnchored[piece[v]])
    {
      pieceAnchored[piece[v]] = true;
      anchored[v] = true;
    }
  }
  for (int v = 0; v < topo.NumberOfPoints; ++v)
  {
    if (!pieceAnchored[piece[v]])
    {
      anchored[v] = true; // a point in no triangle
    }
  }
  return anchored;
}

std::vector<int> ThirdPointIndices(const MeshTopology& topo, const DualTree& tree)
{
  const int m = static_cast<int>(topo.Cells.size());
  std::vector<int> third(m, 2);
  for (int g = 0; g < m; ++g)
  {
    const int f = tree.Parents()[g];
    if (f < 0)
    {
      continue;
    }
    for (int k = 0; k < 3; ++k)
    {
      if (topo.LocalIndex(f, topo.Cells[g][k]) < 0)
      {
        third[g] = k;
        break;
      }
    }
  }
  return third;
}

namespace
{
// Below this many triangles a second thread costs more than it saves.
constexpr size_t ParallelTriangles = 20000;

// The walk order: the path from a root to the triangle whose subtree is
// closest to half of all triangles, then that subtree, then the rest, each
// in depth-first order (so parents still come before their children). In a
// forest of many small trees (the stable one) no subtree is near half, but
// the trees before some root are: then no path, those trees, and the rest.
std::vector<int> SplitWalk(const DualTree& tree, size_t& subtreeBegin, size_t& subtreeEnd)
{
  const std::vector<int>& order = tree.DepthFirstOrder();
  const std::vector<int>& parents = tree.Parents();
  const size_t m = order.size();
  size_t treesBefore = 0, treesOff = m;
  for (size_t i = 0; i < m; ++i)
  {
    const size_t off = i > m / 2 ? i - m / 2 : m / 2 - i;
    if (parents[order[i]] < 0 && off < treesOff)
    {
      treesOff = off;
      treesBefore = i;
    }
  }
  std::vector<size_t> size(parents.size(), 1);
  for (auto it = order.rbegin(); it != order.rend(); ++it)
  {
    if (parents[*it] >= 0)
    {
      size[parents[*it]] += size[*it];
    }
  }
  int split = -1;
  size_t best = m;
  for (int g : order)
  {
    const size_t off = size[g] > m / 2 ? size[g] - m / 2 : m / 2 - size[g];
    if (off < best)
    {
      best = off;
      split = g;
    }
  }
  if (treesOff < best)
  {
    subtreeBegin = 0;
    subtreeEnd = treesBefore;
    return order;
  }
  std::vector<char> placed(parents.size(), 0);
  std::vector<int> walk;
  walk.reserve(m);
  std::vector<int> path;
  for (int g = split >= 0 ? parents[split] : -1; g >= 0; g = parents[g])
  {
    path.push_back(g);
  }
  for (auto it = path.rbegin(); it != path.rend(); ++it)
  {
    walk.push_back(*it);
    placed[*it] = 1;
  }
  subtreeBegin = walk.size();
  // The subtree is contiguous in depth-first order, starting at the split.
  if (split >= 0)
  {
    const auto first = std::find(order.begin(), order.end(), split);
    for (auto it = first; it != first + static_cast<std::ptrdiff_t>(size[split]); ++it)
    {
      walk.push_back(*it);
      placed[*it] = 1;
    }
  }
  subtreeEnd = walk.size();
  for (int g : order)
  {
    if (!placed[g])
    {
      walk.push_back(g);
    }
  }
  return walk;
}
}

TreePlacementPlan::TreePlacementPlan(const MeshTopology& topo, const DualTree& tree)
{
  const std::vector<int> third = ThirdPointIndices(topo, tree);
  const std::vector<int>& parents = tree.Parents();
  this->Steps.reserve(topo.Cells.size());
  for (int g : SplitWalk(tree, this->SubtreeBegin, this->SubtreeEnd))
  {
    const Triangle& c = topo.Cells[g];
    const auto& te = topo.TriangleEdges[g];
    const PlacementStencil p(third[g]);
    const int f = parents[g];
    Step step;
    step.Triangle = g;
    step.A = 3 * g + p.A;
    step.B = 3 * g + p.B;
    step.C = 3 * g + third[g];
    step.EdgeCA = te[p.EdgeCA];
    step.EdgeBC = te[p.EdgeBC];
    if (f < 0)
    {
      step.ParentA = -1 - tree.Components()[g];
      step.ParentB = -1;
      step.RootEdge = te[0]; // a root's third point is 2: A = 0, B = 1
    }
    else
    {
      step.ParentA = 3 * f + topo.LocalIndex(f, c[p.A]);
      step.ParentB = 3 * f + topo.LocalIndex(f, c[p.B]);
      step.RootEdge = -1;
    }
    this->Steps.push_back(step);
  }
}

int TreePlacementPlan::Walk(const ShapeSpacePoint& s, Points& x, size_t begin, size_t end) const
{
  int clampedTriangles = 0;
  for (size_t k = begin; k < end; ++k)
  {
    const Step& step = this->Steps[k];
    if (step.RootEdge >= 0)
    {
      const int r = -1 - step.ParentA;
      x.col(step.A) = s.RootPositions.col(r);
      x.col(step.B) = s.RootPositions.col(r) + s.Lengths[step.RootEdge] * s.RootDirections.col(r);
    }
    else
    {
      x.col(step.A) = x.col(step.ParentA);
      x.col(step.B) = x.col(step.ParentB);
    }
    bool clamped = false;
    x.col(step.C) = PlaceThirdPoint(x.col(step.A), x.col(step.B), s.Lengths[step.EdgeCA],
      s.Lengths[step.EdgeBC], s.Normals.col(step.Triangle), clamped);
    clampedTriangles += clamped ? 1 : 0;
  }
  return clampedTriangles;
}

void TreePlacementPlan::Place(const ShapeSpacePoint& s, TriangleSoup& soup, bool parallel) const
{
  soup.Copies.resize(3, 3 * static_cast<Eigen::Index>(this->Steps.size()));
  Points& x = soup.Copies;
  int clamped[3] = { this->Walk(s, x, 0, this->SubtreeBegin), 0, 0 };
  // The subtree and the rest write disjoint columns and read only their own
  // and the path's.
  RunTwo(parallel && this->Steps.size() >= ParallelTriangles && DefaultThreads() > 1,
    [&](int part) {
      clamped[1 + part] = part == 0 ? this->Walk(s, x, this->SubtreeEnd, this->Steps.size())
                                    : this->Walk(s, x, this->SubtreeBegin, this->SubtreeEnd);
    });
  soup.ClampedTriangles = clamped[0] + clamped[1] + clamped[2];
}
}

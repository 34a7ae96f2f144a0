// SPDX-License-Identifier: BSD-3-Clause
#include "TreePlacement.h"

#include "TrianglePlacement.h"

namespace imorph
{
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

TreePlacementPlan::TreePlacementPlan(const MeshTopology& topo, const DualTree& tree)
{
  const std::vector<int> third = ThirdPointIndices(topo, tree);
  const std::vector<int>& parents = tree.Parents();
  this->Steps.reserve(topo.Cells.size());
  for (int g : tree.DepthFirstOrder())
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

void TreePlacementPlan::Place(const ShapeSpacePoint& s, TriangleSoup& soup) const
{
  soup.Copies.resize(3, 3 * static_cast<Eigen::Index>(this->Steps.size()));
  soup.ClampedTriangles = 0;
  Points& x = soup.Copies;
  for (const Step& step : this->Steps)
  {
    if (step.RootEdge >= 0)
    {
      const int k = -1 - step.ParentA;
      x.col(step.A) = s.RootPositions.col(k);
      x.col(step.B) = s.RootPositions.col(k) + s.Lengths[step.RootEdge] * s.RootDirections.col(k);
    }
    else
    {
      x.col(step.A) = x.col(step.ParentA);
      x.col(step.B) = x.col(step.ParentB);
    }
    bool clamped = false;
    x.col(step.C) = PlaceThirdPoint(x.col(step.A), x.col(step.B), s.Lengths[step.EdgeCA],
      s.Lengths[step.EdgeBC], s.Normals.col(step.Triangle), clamped);
    soup.ClampedTriangles += clamped ? 1 : 0;
  }
}
}

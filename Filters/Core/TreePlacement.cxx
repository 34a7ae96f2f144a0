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

void PlaceTriangleSoup(const MeshTopology& topo, const DualTree& tree,
  const std::vector<int>& thirdPoints, const ShapeSpacePoint& s, TriangleSoup& soup)
{
  const int m = static_cast<int>(topo.Cells.size());
  soup.Copies.resize(3, 3 * m);
  soup.ClampedTriangles = 0;
  const std::vector<int>& parents = tree.Parents();
  for (int g : tree.DepthFirstOrder())
  {
    const Triangle& c = topo.Cells[g];
    const auto& te = topo.TriangleEdges[g];
    const PlacementStencil p(thirdPoints[g]);
    const int f = parents[g];
    if (f < 0)
    {
      const int k = tree.Components()[g];
      soup.Copies.col(3 * g + 0) = s.RootPositions.col(k);
      soup.Copies.col(3 * g + 1) = s.RootPositions.col(k) + s.Lengths[te[0]] * s.RootDirections.col(k);
    }
    else
    {
      soup.Copies.col(3 * g + p.A) = soup.Copies.col(3 * f + topo.LocalIndex(f, c[p.A]));
      soup.Copies.col(3 * g + p.B) = soup.Copies.col(3 * f + topo.LocalIndex(f, c[p.B]));
    }
    bool clamped = false;
    soup.Copies.col(3 * g + thirdPoints[g]) = PlaceThirdPoint(soup.Copies.col(3 * g + p.A),
      soup.Copies.col(3 * g + p.B), s.Lengths[te[p.EdgeCA]], s.Lengths[te[p.EdgeBC]],
      s.Normals.col(g), clamped);
    soup.ClampedTriangles += clamped ? 1 : 0;
  }
}
}

// SPDX-License-Identifier: BSD-3-Clause
// The paper's candidate rule written as literally as possible: every
// candidate of every point stored in a list, nothing merged. Exponential in
// general; usable as a reference on small meshes (the hand) to check the
// bounded representation used by the product.
#ifndef imorph_LiteralPaperRule_h
#define imorph_LiteralPaperRule_h

#include "TrianglePlacement.h"
#include "TreePlacement.h"

namespace imorph
{
inline Points LiteralPaperReconstruction(const MeshTopology& topo, const DualTree& tree,
  const std::vector<int>& third, const ShapeSpacePoint& s, const Points& fallback, double& maxCount)
{
  std::vector<std::vector<Vec3>> cand(topo.NumberOfPoints);
  std::vector<long long> stamp(topo.NumberOfPoints, -1);
  long long clock = 0;
  bool clamped;
  for (int g : tree.DepthFirstOrder())
  {
    const Triangle& c = topo.Cells[g];
    const auto& te = topo.TriangleEdges[g];
    const int kc = third[g];
    const int va = c[(kc + 1) % 3], vb = c[(kc + 2) % 3], vc = c[kc];
    const double lca = s.Lengths[te[kc]], lbc = s.Lengths[te[(kc + 2) % 3]];
    if (tree.Parents()[g] < 0)
    {
      const int k = tree.Components()[g];
      const Vec3 a = s.RootPositions.col(k);
      const Vec3 b = a + s.Lengths[te[0]] * s.RootDirections.col(k);
      cand[c[0]].push_back(a);
      stamp[c[0]] = ++clock;
      cand[c[1]].push_back(b);
      stamp[c[1]] = ++clock;
      cand[c[2]].push_back(PlaceThirdPoint(a, b, lca, lbc, s.Normals.col(g), clamped));
      stamp[c[2]] = ++clock;
      continue;
    }
    const bool aNewer = stamp[va] >= stamp[vb];
    const Vec3 c0 = cand[aNewer ? va : vb].back();
    const std::vector<Vec3> others = cand[aNewer ? vb : va];
    for (const Vec3& c1 : others)
    {
      cand[vc].push_back(aNewer ? PlaceThirdPoint(c0, c1, lca, lbc, s.Normals.col(g), clamped)
                                : PlaceThirdPoint(c1, c0, lca, lbc, s.Normals.col(g), clamped));
    }
    stamp[vc] = ++clock;
  }
  Points x = fallback;
  maxCount = 0;
  for (int v = 0; v < topo.NumberOfPoints; ++v)
  {
    if (!cand[v].empty())
    {
      Vec3 sum = Vec3::Zero();
      for (const Vec3& p : cand[v])
      {
        sum += p;
      }
      x.col(v) = sum / static_cast<double>(cand[v].size());
      maxCount = std::max(maxCount, static_cast<double>(cand[v].size()));
    }
  }
  return x;
}
}

#endif

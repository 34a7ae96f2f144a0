// SPDX-License-Identifier: BSD-3-Clause
#include "PaperReconstruction.h"

#include "TrianglePlacement.h"

#include <algorithm>

namespace imorph
{
CandidateStatistics PaperReconstruction::Reconstruct(const MeshTopology& topo, const DualTree& tree,
  const std::vector<int>& thirdPoints, const ShapeSpacePoint& s, Points& x, Eigen::VectorXd& spread)
{
  const int n = topo.NumberOfPoints;
  this->Sets.resize(n);
  for (CandidateSet& set : this->Sets)
  {
    set.Clear();
  }
  this->LastUpdate.assign(n, -1);
  long long clock = 0;
  CandidateStatistics stats;
  auto add = [&](int v, const Vec3& p, double w) {
    this->Sets[v].Add(p, w, this->Budget);
    this->LastUpdate[v] = clock;
  };

  for (int g : tree.DepthFirstOrder())
  {
    const Triangle& c = topo.Cells[g];
    const auto& te = topo.TriangleEdges[g];
    const int kc = thirdPoints[g];
    const PlacementStencil p(kc);
    const double lca = s.Lengths[te[p.EdgeCA]];
    const double lbc = s.Lengths[te[p.EdgeBC]];
    const Vec3 normal = s.Normals.col(g);
    bool clamped = false;
    ++clock;
    if (tree.Parents()[g] < 0)
    {
      // Root triangle: one candidate per point from the root position and
      // root edge direction.
      const int k = tree.Components()[g];
      const Vec3 a = s.RootPositions.col(k);
      const Vec3 b = a + s.Lengths[te[0]] * s.RootDirections.col(k);
      add(c[0], a, 1.0);
      ++clock;
      add(c[1], b, 1.0);
      ++clock;
      add(c[2], PlaceThirdPoint(a, b, lca, lbc, normal, clamped), 1.0);
      stats.ClampedPlacements += clamped ? 1 : 0;
      continue;
    }
    const int va = c[p.A], vb = c[p.B];
    const bool aIsNewer = this->LastUpdate[va] >= this->LastUpdate[vb];
    const int v0 = aIsNewer ? va : vb;
    const int v1 = aIsNewer ? vb : va;
    const Vec3 c0 = this->Sets[v0].NewestCandidate().Position;
    const CandidateSet& from = this->Sets[v1];
    auto placeFrom = [&](const WeightedCandidate& c1) {
      const Vec3& pa = aIsNewer ? c0 : c1.Position;
      const Vec3& pb = aIsNewer ? c1.Position : c0;
      const Vec3 q = PlaceThirdPoint(pa, pb, lca, lbc, normal, clamped);
      stats.ClampedPlacements += clamped ? 1 : 0;
      this->Sets[c[kc]].Add(q, c1.Weight, this->Budget);
    };
    // Oldest first, so the pair with v1's newest candidate gives the third
    // point's newest candidate, as in the paper's ordering.
    for (const WeightedCandidate& c1 : from.OlderCandidates())
    {
      placeFrom(c1);
    }
    placeFrom(from.NewestCandidate());
    this->LastUpdate[c[kc]] = clock;
  }

  spread.setZero(n);
  for (int v = 0; v < n; ++v)
  {
    const CandidateSet& set = this->Sets[v];
    if (set.Empty())
    {
      continue;
    }
    x.col(v) = set.Mean();
    spread[v] = set.Spread();
    stats.MaxCandidatesPerPoint = std::max(stats.MaxCandidatesPerPoint, set.NumberOfCandidates());
    stats.TotalCandidates += set.NumberOfCandidates();
    stats.MaxRepresentativesPerPoint = std::max(stats.MaxRepresentativesPerPoint, set.NumberOfRepresentatives());
  }
  return stats;
}
}

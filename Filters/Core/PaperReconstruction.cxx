// SPDX-License-Identifier: BSD-3-Clause
#include "PaperReconstruction.h"

#include "TrianglePlacement.h"

#include <algorithm>
#include <limits>

namespace
{
// The paper's rule pairs candidates that reached a point along different
// tree paths; their round-off drifts apart along deep paths, and at double
// precision that alone leaves relative length errors of 1e-9 on short edges
// of an exactly rigid morph. Placing in extended precision keeps the rule
// exact to round-off where it should be.
imorph::Vec3 PlaceExtended(const imorph::Vec3& a, const imorph::Vec3& b, double lac, double lbc,
  const imorph::Vec3& n, bool& clamped)
{
  using V = Eigen::Matrix<long double, 3, 1>;
  const V la = a.cast<long double>(), lb = b.cast<long double>(), ln = n.cast<long double>();
  const V ab = lb - la;
  const long double d = ab.norm();
  if (!(d > 0.0L))
  {
    return imorph::PlaceThirdPoint(a, b, lac, lbc, n, clamped);
  }
  const V u = ab / d;
  V m = ln.cross(u);
  const long double mn = m.norm();
  if (!(mn > 0.0L))
  {
    return imorph::PlaceThirdPoint(a, b, lac, lbc, n, clamped);
  }
  m /= mn;
  const long double lac2 = static_cast<long double>(lac) * lac;
  const long double lbc2 = static_cast<long double>(lbc) * lbc;
  const long double s = (lac2 - lbc2 + d * d) / (2.0L * d);
  const long double h2 = lac2 - s * s;
  clamped = h2 < 0.0L;
  const long double h = h2 > 0.0L ? std::sqrt(h2) : 0.0L;
  return (la + s * u + h * m).cast<double>();
}
}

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
  // Candidates closer than this are the same candidate up to round-off.
  double scale = 0.0;
  for (Eigen::Index k = 0; k < s.RootPositions.cols(); ++k)
  {
    scale = std::max(scale, s.RootPositions.col(k).cwiseAbs().maxCoeff());
  }
  scale = std::max(scale, s.Lengths.size() ? s.Lengths.maxCoeff() : 0.0);
  const double tolerance = 1e-13 * std::max(scale, 1e-300);
  CandidateStatistics stats;
  size_t stored = 0; // representatives held by all points this frame
  // Adds one weighted candidate to v, merging only once the budget is spent.
  auto add = [&](int v, const Vec3& p, double w) {
    CandidateSet& set = this->Sets[v];
    const size_t before = static_cast<size_t>(set.NumberOfRepresentatives());
    const bool over = stored > this->Budget;
    stats.Merged = stats.Merged || over;
    set.Add(p, w, over ? PointFloor : std::numeric_limits<size_t>::max(), tolerance);
    stored = stored + static_cast<size_t>(set.NumberOfRepresentatives()) - before;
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
      add(c[2], PlaceExtended(a, b, lca, lbc, normal, clamped), 1.0);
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
      const Vec3 q = PlaceExtended(pa, pb, lca, lbc, normal, clamped);
      stats.ClampedPlacements += clamped ? 1 : 0;
      add(c[kc], q, c1.Weight);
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
    stats.StoredRepresentatives += set.NumberOfRepresentatives();
  }
  return stats;
}
}

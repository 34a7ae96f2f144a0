// SPDX-License-Identifier: BSD-3-Clause
// The paper's reconstruction (Section 5), kept faithfully: a depth-first
// traversal of the dual tree where crossing into triangle g over its edge
// (v0, v1) places g's third point once from each pair (newest candidate of
// v0, candidate j of v1), v0 being the endpoint that received a candidate
// most recently; every point ends at the mean of all its candidates.
#ifndef imorph_PaperReconstruction_h
#define imorph_PaperReconstruction_h

#include "CandidateSet.h"
#include "TreePlacement.h"

namespace imorph
{
struct CandidateStatistics
{
  double MaxCandidatesPerPoint = 0.0; ///< literal count, largest over points
  double TotalCandidates = 0.0;       ///< literal count, all points
  int MaxRepresentativesPerPoint = 0; ///< what was actually stored
  double StoredRepresentatives = 0.0; ///< all points, at the end of the frame
  bool Merged = false;                ///< the budget was exceeded: some candidates merged
  int ClampedPlacements = 0;          ///< placements whose height was clamped to 0
};

class PaperReconstruction
{
public:
  /// Memory budget. Every candidate is stored exactly (one weighted
  /// representative of 32 bytes each) while the total stays within `budget`
  /// representatives; once it is exceeded, a point whose set reaches
  /// `PointFloor` representatives has them merged down to PointFloor / 2. So
  /// storage never exceeds about 32 * (budget + PointFloor * points) bytes.
  /// The default, 2^22 representatives (128 MiB), keeps the hand exact.
  static constexpr size_t DefaultBudget = size_t(1) << 22;
  static constexpr size_t PointFloor = 64;

  explicit PaperReconstruction(size_t budget = DefaultBudget)
    : Budget(budget)
  {
  }

  /// Writes the mean candidate of every point that lies on a triangle into x
  /// (other columns untouched), and per point the RMS spread of its
  /// candidates into `spread` (same size as the number of points).
  CandidateStatistics Reconstruct(const MeshTopology& topo, const DualTree& tree,
    const std::vector<int>& thirdPoints, const ShapeSpacePoint& s, Points& x, Eigen::VectorXd& spread);

private:
  size_t Budget;
  std::vector<CandidateSet> Sets;
  std::vector<long long> LastUpdate;
};
}

#endif

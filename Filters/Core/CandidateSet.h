// SPDX-License-Identifier: BSD-3-Clause
// The multiset of candidate positions the paper's rule gives one point. Its
// literal size compounds along the dual-tree traversal (10^17 on the
// elephant), so it is kept as weighted representatives: exact while the
// reconstruction's memory budget allows; beyond that, nearby representatives
// are merged into their weighted mean. A merge keeps the point's mean exact for what it
// represents and changes later placements made from it only to second order
// in the merged spread. The newest candidate, which the rule reads, is
// always kept exactly.
#ifndef imorph_CandidateSet_h
#define imorph_CandidateSet_h

#include "MeshTypes.h"

#include <cmath>

namespace imorph
{
struct WeightedCandidate
{
  Vec3 Position; ///< mean of the candidates it represents
  double Weight; ///< how many literal candidates it represents
};

class CandidateSet
{
public:
  void Clear()
  {
    this->Older.clear();
    this->HasNewest = false;
    this->Count = 0.0;
    this->Sum.setZero();
    this->SumSquares = 0.0;
  }

  /// Adds `weight` literal candidates at `position`, which becomes the newest.
  /// Adds `weight` literal candidates at `position`, which becomes the newest.
  /// When the older representatives reach `compressAt`, those that coincide
  /// to within `tolerance` are merged first (exact to round-off: many literal
  /// candidates are duplicates); only if that is not enough are nearby ones
  /// merged, down to compressAt / 2 groups.
  void Add(const Vec3& position, double weight, size_t compressAt, double tolerance)
  {
    if (this->HasNewest)
    {
      this->Older.push_back(this->Newest);
    }
    this->Newest = { position, weight };
    this->HasNewest = true;
    if (this->Count == 0.0)
    {
      this->Origin = position;
    }
    // Moments about the first candidate: the candidates of a point lie close
    // together, and sums of raw coordinates would lose their differences to
    // cancellation (the mean and spread over 10^8 candidates).
    const Vec3 offset = position - this->Origin;
    this->Count += weight;
    this->Sum += weight * offset;
    this->SumSquares += weight * offset.squaredNorm();
    if (this->Older.size() >= compressAt)
    {
      this->Compress(static_cast<int>(compressAt / 2), tolerance);
    }
  }

  bool Empty() const { return !this->HasNewest; }
  const WeightedCandidate& NewestCandidate() const { return this->Newest; }
  /// Older representatives (oldest first until a merge), then the newest.
  const std::vector<WeightedCandidate>& OlderCandidates() const { return this->Older; }
  int NumberOfRepresentatives() const
  {
    return static_cast<int>(this->Older.size()) + (this->HasNewest ? 1 : 0);
  }
  /// Literal number of candidates (may exceed any integer type).
  double NumberOfCandidates() const { return this->Count; }
  Vec3 Mean() const { return this->Origin + this->Sum / this->Count; }
  /// RMS distance of the candidates (as represented) to their mean.
  double Spread() const
  {
    const double v = this->SumSquares / this->Count - (this->Sum / this->Count).squaredNorm();
    return v > 0.0 ? std::sqrt(v) : 0.0;
  }

private:
  /// Merges coincident older representatives, then, if more than `groups`
  /// remain, merges them into `groups` spatially coherent groups by
  /// recursive median splits along the longest extent.
  void Compress(int groups, double tolerance);

  std::vector<WeightedCandidate> Older;
  WeightedCandidate Newest{ Vec3::Zero(), 0.0 };
  bool HasNewest = false;
  double Count = 0.0;
  Vec3 Origin = Vec3::Zero();
  Vec3 Sum = Vec3::Zero();
  double SumSquares = 0.0;
};
}

#endif

// SPDX-License-Identifier: BSD-3-Clause
// The multiset of candidate positions the paper's rule gives one point. Its
// literal size compounds along the dual-tree traversal (10^18 on the
// elephant), so it is kept as weighted representatives: exact while there
// are at most `budget`; beyond that, nearby representatives are merged into
// their weighted mean. A merge keeps the point's mean exact for what it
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
  void Add(const Vec3& position, double weight, int budget)
  {
    if (this->HasNewest)
    {
      this->Older.push_back(this->Newest);
    }
    this->Newest = { position, weight };
    this->HasNewest = true;
    this->Count += weight;
    this->Sum += weight * position;
    this->SumSquares += weight * position.squaredNorm();
    if (static_cast<int>(this->Older.size()) >= budget)
    {
      this->Compress(budget / 2);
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
  Vec3 Mean() const { return this->Sum / this->Count; }
  /// RMS distance of the candidates (as represented) to their mean.
  double Spread() const
  {
    const double v = this->SumSquares / this->Count - this->Mean().squaredNorm();
    return v > 0.0 ? std::sqrt(v) : 0.0;
  }

private:
  /// Merges the older representatives into `groups` spatially coherent
  /// groups by recursive median splits along the longest extent.
  void Compress(int groups);

  std::vector<WeightedCandidate> Older;
  WeightedCandidate Newest{ Vec3::Zero(), 0.0 };
  bool HasNewest = false;
  double Count = 0.0;
  Vec3 Sum = Vec3::Zero();
  double SumSquares = 0.0;
};
}

#endif

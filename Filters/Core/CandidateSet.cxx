// SPDX-License-Identifier: BSD-3-Clause
#include "CandidateSet.h"

#include <algorithm>

namespace imorph
{
namespace
{
using Iter = std::vector<WeightedCandidate>::iterator;

void MergeInto(Iter first, Iter last, int groups, std::vector<WeightedCandidate>& out)
{
  const auto size = last - first;
  if (size <= 0)
  {
    return;
  }
  if (groups <= 1 || size == 1)
  {
    WeightedCandidate merged{ Vec3::Zero(), 0.0 };
    for (Iter it = first; it != last; ++it)
    {
      merged.Position += it->Weight * it->Position;
      merged.Weight += it->Weight;
    }
    merged.Position /= merged.Weight;
    out.push_back(merged);
    return;
  }
  Vec3 lo = first->Position, hi = first->Position;
  for (Iter it = first; it != last; ++it)
  {
    lo = lo.cwiseMin(it->Position);
    hi = hi.cwiseMax(it->Position);
  }
  Eigen::Index axis;
  (hi - lo).maxCoeff(&axis);
  const int left = groups / 2;
  const Iter mid = first + size * left / groups;
  std::nth_element(first, mid, last, [axis](const WeightedCandidate& a, const WeightedCandidate& b) {
    return a.Position[axis] < b.Position[axis];
  });
  MergeInto(first, mid, left, out);
  MergeInto(mid, last, groups - left, out);
}
}

void CandidateSet::Compress(int groups)
{
  std::vector<WeightedCandidate> merged;
  merged.reserve(groups);
  MergeInto(this->Older.begin(), this->Older.end(), std::max(1, groups), merged);
  this->Older.swap(merged);
}
}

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

void CandidateSet::Compress(int groups, double tolerance)
{
  // Coincident candidates first: merging them changes nothing downstream.
  std::sort(this->Older.begin(), this->Older.end(),
    [](const WeightedCandidate& a, const WeightedCandidate& b) {
      return std::lexicographical_compare(a.Position.data(), a.Position.data() + 3,
        b.Position.data(), b.Position.data() + 3);
    });
  size_t kept = 0;
  for (size_t i = 0; i < this->Older.size(); ++i)
  {
    WeightedCandidate& last = this->Older[kept > 0 ? kept - 1 : 0];
    if (kept > 0 && (this->Older[i].Position - last.Position).cwiseAbs().maxCoeff() <= tolerance)
    {
      const double w = last.Weight + this->Older[i].Weight;
      last.Position = (last.Weight * last.Position + this->Older[i].Weight * this->Older[i].Position) / w;
      last.Weight = w;
    }
    else
    {
      this->Older[kept++] = this->Older[i];
    }
  }
  this->Older.resize(kept);
  if (static_cast<int>(kept) <= groups)
  {
    return;
  }
  std::vector<WeightedCandidate> merged;
  merged.reserve(groups);
  MergeInto(this->Older.begin(), this->Older.end(), std::max(1, groups), merged);
  this->Older.swap(merged);
}
}

// SPDX-License-Identifier: BSD-3-Clause
#include "SkeletonMethod.h"

namespace imorph
{
void SkeletonMethod::Setup(const PosePair& poses, const ProgressCallback&)
{
  // The target is aligned already.
  this->Skeleton.Setup(poses.Source, poses.Target, *poses.Bones, false, this->RootPoint);
}

void SkeletonMethod::Evaluate(double t, MorphFrame& frame, const ProgressCallback&)
{
  frame.Positions = this->Skeleton.Evaluate(t);
  frame.Statistics.emplace_back("ClampedPlacements", 0.0); // bones are never clamped
}
}

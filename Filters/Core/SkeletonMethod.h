// SPDX-License-Identifier: BSD-3-Clause
// Skeletons in the paper's skeleton shape space (Section 4), exact: every
// bone keeps its interpolated length, its direction away from its tree's
// root turns by SLERP (SkeletonShapeSpace).
#ifndef imorph_SkeletonMethod_h
#define imorph_SkeletonMethod_h

#include "MorphMethod.h"
#include "SkeletonShapeSpace.h"

namespace imorph
{
class SkeletonMethod : public MorphMethod
{
public:
  explicit SkeletonMethod(long long rootPoint)
    : RootPoint(rootPoint)
  {
  }
  void Setup(const PosePair& poses, const ProgressCallback& progress) override;
  void Evaluate(double t, MorphFrame& frame, const ProgressCallback& progress) override;

private:
  long long RootPoint;
  SkeletonMorph Skeleton;
};
}

#endif

// SPDX-License-Identifier: BSD-3-Clause
// The baseline: the linear blend (1 - t) S0 + t S1 of the aligned poses, for
// surfaces and skeletons alike (what vtkTemporalInterpolator does).
#ifndef imorph_LinearMethod_h
#define imorph_LinearMethod_h

#include "MorphMethod.h"

namespace imorph
{
class LinearMethod : public MorphMethod
{
public:
  void Setup(const PosePair&, const ProgressCallback&) override {}
  /// The blend is what the frame holds on entry; nothing is placed, so
  /// nothing is clamped (ClampedPlacements 0).
  void Evaluate(double, MorphFrame& frame, const ProgressCallback&) override
  {
    frame.Statistics.emplace_back("ClampedPlacements", 0.0);
  }
};
}

#endif

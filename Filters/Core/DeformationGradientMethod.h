// SPDX-License-Identifier: BSD-3-Clause
// Xu et al. 2005 as a method: per triangle R(t) S(t) from its deformation
// gradient, the rotation pooled with its neighbours' (PoolingWeight), the
// points by one Poisson (least-squares) solve per frame. No shape space.
#ifndef imorph_DeformationGradientMethod_h
#define imorph_DeformationGradientMethod_h

#include "DeformationGradient.h"
#include "MorphMethod.h"

namespace imorph
{
class DeformationGradientMethod : public MorphMethod
{
public:
  explicit DeformationGradientMethod(PoissonWeights weights)
    : Weights(weights)
  {
  }
  void Setup(const PosePair& poses, const ProgressCallback& progress) override;
  /// Statistics: ClampedPlacements, always 0.
  void Evaluate(double t, MorphFrame& frame, const ProgressCallback& progress) override;

private:
  PoissonWeights Weights;
  const MeshTopology* Topology = nullptr;
  DeformationGradientMorph Gradient;
};
}

#endif

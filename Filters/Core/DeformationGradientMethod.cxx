// SPDX-License-Identifier: BSD-3-Clause
#include "DeformationGradientMethod.h"

namespace imorph
{
void DeformationGradientMethod::Setup(const PosePair& poses, const ProgressCallback&)
{
  this->Topology = poses.Topology;
  this->Gradient.Setup(
    *poses.Topology, poses.Source, poses.Target, this->Weights, DeformationGradientMorph::PoolingWeight);
}

void DeformationGradientMethod::Evaluate(double t, MorphFrame& frame, const ProgressCallback&)
{
  this->Gradient.Evaluate(*this->Topology, t, frame.Positions); // starts from the linear blend
  frame.Statistics.emplace_back("ClampedPlacements", 0.0);     // no triangle is placed
}
}

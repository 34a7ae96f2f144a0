// SPDX-License-Identifier: BSD-3-Clause
#include "PaperMethod.h"

#include "TreePlacement.h"

namespace imorph
{
void PaperMethod::Setup(const PosePair& poses, const ProgressCallback& progress)
{
  this->Topology = poses.Topology;
  // One tree per component even when stable: the candidates are places, and
  // a patch root would pin its points to the linear blend.
  this->Encoded = EncodedPoses(*poses.Topology, poses.Source, poses.Target, this->Weights);
  ReportProgress(progress, 0.5);
  this->ThirdPoints = ThirdPointIndices(*poses.Topology, this->Encoded.Tree);
}

void PaperMethod::Evaluate(double t, MorphFrame& frame, const ProgressCallback&)
{
  const ShapeSpacePoint& s = this->Encoded.At(t);
  const CandidateStatistics c = this->Paper.Reconstruct(
    *this->Topology, this->Encoded.Tree, this->ThirdPoints, s, frame.Positions, frame.PointSpread);
  frame.Statistics.emplace_back("MaxCandidatesPerPoint", c.MaxCandidatesPerPoint);
  frame.Statistics.emplace_back("TotalCandidates", c.TotalCandidates);
  frame.Statistics.emplace_back("StoredCandidates", c.StoredRepresentatives);
  frame.Statistics.emplace_back("CandidatesMerged", c.Merged ? 1.0 : 0.0);
  frame.Statistics.emplace_back("ClampedPlacements", c.ClampedPlacements);
}
}

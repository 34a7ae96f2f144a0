// SPDX-License-Identifier: BSD-3-Clause
#include "PaperMethod.h"

#include "TreePlacement.h"

namespace imorph
{
void PaperMethod::Setup(const PosePair& poses, const ProgressCallback& progress)
{
  this->Topology = poses.Topology;
  this->Tree = DualTree::Build(*poses.Topology, poses.Source, poses.Target, this->Weights);
  ReportProgress(progress, 0.3);
  this->Segment = ShapeSpaceSegment(*poses.Topology, this->Tree, poses.Source, poses.Target);
  this->ThirdPoints = ThirdPointIndices(*poses.Topology, this->Tree);
  this->Interpolated = ShapeSpacePoint();
}

void PaperMethod::Evaluate(double t, MorphFrame& frame, const ProgressCallback&)
{
  this->Segment.Interpolate(t, this->Interpolated);
  const CandidateStatistics c = this->Paper.Reconstruct(
    *this->Topology, this->Tree, this->ThirdPoints, this->Interpolated, frame.Positions, frame.PointSpread);
  frame.Statistics.emplace_back("MaxCandidatesPerPoint", c.MaxCandidatesPerPoint);
  frame.Statistics.emplace_back("TotalCandidates", c.TotalCandidates);
  frame.Statistics.emplace_back("StoredCandidates", c.StoredRepresentatives);
  frame.Statistics.emplace_back("CandidatesMerged", c.Merged ? 1.0 : 0.0);
  frame.Statistics.emplace_back("ClampedPlacements", c.ClampedPlacements);
}
}

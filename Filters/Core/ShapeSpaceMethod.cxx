// SPDX-License-Identifier: BSD-3-Clause
#include "ShapeSpaceMethod.h"

namespace imorph
{
void ShapeSpaceMethod::Setup(const PosePair& poses, const ProgressCallback& progress)
{
  this->Topology = poses.Topology;
  this->Tree = DualTree::Build(*poses.Topology, poses.Source, poses.Target, this->Weights);
  ReportProgress(progress, 0.3);
  this->Segment = ShapeSpaceSegment(*poses.Topology, this->Tree, poses.Source, poses.Target);
  ReportProgress(progress, 0.5);
  this->Stitching =
    std::make_unique<LeastSquaresStitching>(*poses.Topology, ChooseAnchors(*poses.Topology, this->Tree));
  this->Placement = TreePlacementPlan(*poses.Topology, this->Tree);
  this->Interpolated = ShapeSpacePoint();
}

void ShapeSpaceMethod::Evaluate(double t, MorphFrame& frame, const ProgressCallback& progress)
{
  this->Segment.Interpolate(t, this->Interpolated);
  this->Placement.Place(this->Interpolated, this->Soup);
  ReportProgress(progress, 0.5);
  // Anchors sit on their interpolated (linear) positions, already in the frame.
  this->Stitching->StitchCopies(*this->Topology, this->Soup.Copies, frame.Positions);
  frame.PointSpread = LeastSquaresStitching::CopySpread(*this->Topology, this->Soup.Copies, frame.Positions);
  frame.Statistics.emplace_back("ClampedPlacements", this->Soup.ClampedTriangles);
}
}

// SPDX-License-Identifier: BSD-3-Clause
#include "ShapeSpaceMethod.h"

namespace imorph
{
void ShapeSpaceMethod::Setup(const PosePair& poses, const ProgressCallback& progress)
{
  const MeshTopology& topo = *poses.Topology;
  this->Topology = &topo;
  // The stitching reads each copy's edges, not its place, so the stable
  // forest's patches cost it nothing at their seams.
  this->Encoded = EncodedPoses(topo, poses.Source, poses.Target, this->Weights, DualTree::StablePatchDepth);
  ReportProgress(progress, 0.5);
  this->Stitching = std::make_unique<LeastSquaresStitching>(topo, ChooseAnchors(topo, this->Encoded.Tree));
  this->Placement = TreePlacementPlan(topo, this->Encoded.Tree);
}

void ShapeSpaceMethod::Evaluate(double t, MorphFrame& frame, const ProgressCallback& progress)
{
  this->Placement.Place(this->Encoded.At(t), this->Soup);
  ReportProgress(progress, 0.5);
  // Anchors sit on their interpolated (linear) positions, already in the frame.
  this->Stitching->StitchCopies(*this->Topology, this->Soup.Copies, frame.Positions);
  frame.PointSpread = LeastSquaresStitching::CopySpread(*this->Topology, this->Soup.Copies, frame.Positions);
  frame.Statistics.emplace_back("ClampedPlacements", this->Soup.ClampedTriangles);
}
}

// SPDX-License-Identifier: BSD-3-Clause
#include "RefinedMethod.h"

namespace imorph
{
void RefinedMethod::Setup(const PosePair& poses, const ProgressCallback& progress)
{
  const MeshTopology& topo = *poses.Topology;
  this->Topology = &topo;
  const DualTree tree = DualTree::Build(topo, poses.Source, poses.Target, this->Weights);
  ReportProgress(progress, 0.3);
  this->Segment = ShapeSpaceSegment(topo, tree, poses.Source, poses.Target);
  this->Interpolated = ShapeSpacePoint();
  this->FromShapeSpace = tree.NumberOfTreeArcs() == static_cast<int>(topo.Arcs.size());
  this->Stitching.reset();
  this->Placement = TreePlacementPlan();
  if (this->FromShapeSpace)
  {
    this->Stitching = std::make_unique<LeastSquaresStitching>(topo, ChooseAnchors(topo, tree));
    this->Placement = TreePlacementPlan(topo, tree);
  }
  ReportProgress(progress, 0.5);
  this->Gradient.Setup(topo, poses.Source, poses.Target, this->Options.Weights);
}

void RefinedMethod::Evaluate(double t, MorphFrame& frame, const ProgressCallback& progress)
{
  // The normals' SLERP only where something reads it; otherwise the lengths.
  ShapeSpacePoint& s = this->Interpolated;
  if (this->Options.NormalWeight > 0.0 || this->FromShapeSpace)
  {
    this->Segment.Interpolate(t, s);
  }
  else
  {
    s.Lengths = (1.0 - t) * this->Segment.Start().Lengths + t * this->Segment.End().Lengths;
  }
  if (this->FromShapeSpace)
  {
    this->Placement.Place(s, this->Soup);
    this->Stitching->StitchCopies(*this->Topology, this->Soup.Copies, frame.Positions);
    frame.Statistics.emplace_back("ClampedPlacements", this->Soup.ClampedTriangles);
  }
  else
  {
    this->Gradient.Evaluate(*this->Topology, t, frame.Positions); // starts from the linear blend
  }
  ReportProgress(progress, 0.4);
  RefineTowardShapeSpace(*this->Topology, this->Gradient, s.Lengths, s.Normals, t, this->Options, frame.Positions);
}
}

// SPDX-License-Identifier: BSD-3-Clause
#include "RefinedMethod.h"

namespace imorph
{
void RefinedMethod::Setup(const PosePair& poses, const ProgressCallback& progress)
{
  const MeshTopology& topo = *poses.Topology;
  this->Topology = &topo;
  this->Encoded = EncodedPoses(topo, poses.Source, poses.Target, this->Weights);
  const DualTree& tree = this->Encoded.Tree;
  ReportProgress(progress, 0.3);
  this->FromShapeSpace = tree.NumberOfTreeArcs() == static_cast<int>(topo.Arcs.size());
  this->Stitching.reset();
  this->Placement = TreePlacementPlan();
  if (this->FromShapeSpace)
  {
    this->Stitching = std::make_unique<LeastSquaresStitching>(topo, ChooseAnchors(topo, tree));
    this->Placement = TreePlacementPlan(topo, tree);
  }
  ReportProgress(progress, 0.5);
  // The start pools rotations as the DeformationGradient method does: it is
  // then continuous in the poses, and more isometric.
  this->Gradient.Setup(
    topo, poses.Source, poses.Target, this->Options.PoissonWeighting, DeformationGradientMorph::PoolingWeight);
  ReportProgress(progress, 0.6);
  this->Middle = MiddleFrameStart();
  // Where the shape space is exact (a tree) frames start there instead.
  if (!this->FromShapeSpace && this->Options.MiddleIterations > 0)
  {
    const ShapeSpacePoint& s =
      this->Options.NormalWeight > 0.0 ? this->Encoded.At(0.5) : this->Encoded.LengthsAt(0.5);
    RefinementWorkspace workspace;
    workspace.AfterStep = [&](double done) { ReportProgress(progress, 0.6 + 0.4 * done); };
    this->Middle.Setup(topo, this->Gradient, s.Lengths, s.Normals, 0.5 * (poses.Source + poses.Target),
      this->Options, workspace);
    ReportProgress(progress, 1.0);
  }
}

void RefinedMethod::Evaluate(double t, MorphFrame& frame, const ProgressCallback& progress)
{
  // The normals' SLERP only where something reads it; otherwise the lengths.
  const ShapeSpacePoint& s = this->Options.NormalWeight > 0.0 || this->FromShapeSpace
    ? this->Encoded.At(t)
    : this->Encoded.LengthsAt(t);
  RefinementReport report;
  RefinementWorkspace workspace;
  workspace.AfterStep = [&](double done) { ReportProgress(progress, 0.4 + 0.6 * done); };
  if (this->FromShapeSpace)
  {
    this->Placement.Place(s, this->Soup);
    this->Stitching->StitchCopies(*this->Topology, this->Soup.Copies, frame.Positions);
    frame.Statistics.emplace_back("ClampedPlacements", this->Soup.ClampedTriangles);
    ReportProgress(progress, 0.4);
    report = RefineTowardShapeSpace(
      *this->Topology, this->Gradient, s.Lengths, s.Normals, t, this->Options, frame.Positions, &workspace);
  }
  else
  {
    frame.Statistics.emplace_back("ClampedPlacements", 0.0); // no triangle is placed
    ReportProgress(progress, 0.4);
    // frame.Positions holds the linear blend, where the anchored points start.
    this->Middle.Evaluate(*this->Topology, this->Gradient, t, frame.Positions, workspace.Edges);
    report = RefineTowardShapeSpace(
      *this->Topology, this->Gradient, s.Lengths, s.Normals, t, this->Options, frame.Positions, &workspace);
  }
  frame.Statistics.emplace_back("RefinementEnergy", report.FinalEnergy());
  frame.Statistics.emplace_back("RejectedAcceleratedSteps", report.RejectedSteps);
}

void RefinedMethod::PullToward(const Eigen::VectorXd& lengths, Points& x) const
{
  RefineKeepingCentroids(*this->Topology, this->Gradient, lengths, this->Options, x);
}
}

// SPDX-License-Identifier: BSD-3-Clause
#include "MiddleFrameStart.h"

#include "PoseGeometry.h"

namespace imorph
{
void MiddleFrameStart::Setup(const MeshTopology& topo, const DeformationGradientMorph& gradient,
  const Eigen::VectorXd& lengths, const Points& normals, const Points& blend, const RefinementOptions& options,
  RefinementWorkspace& workspace)
{
  this->Offsets.resize(3, 0);
  if (options.MiddleIterations <= 0)
  {
    return; // frames start from the gradient's own
  }
  RefinementOptions middle = options;
  middle.Iterations = options.MiddleIterations;
  Points x = blend;
  RefineFromDeformationGradient(topo, gradient, lengths, normals, 0.5, middle, x, &workspace);
  Points frame;
  gradient.FrameEdges(topo, 0.5, frame);
  this->Offsets = HalfEdgeVectors(topo, x) - frame;
}

void MiddleFrameStart::Evaluate(
  const MeshTopology& topo, const DeformationGradientMorph& gradient, double t, Points& x, Points& edges) const
{
  gradient.FrameEdges(topo, t, edges);
  // Past the poses (extrapolation) the parabola would push the frame away
  // from the middle frame's shape, further the further out: none there.
  const double weight = t > 0.0 && t < 1.0 ? 4.0 * t * (1.0 - t) : 0.0;
  if (this->Offsets.cols() > 0 && weight > 0.0)
  {
    gradient.AddTurnedOffsets(t, 0.5, weight, this->Offsets, edges);
  }
  gradient.StitchFrame(topo, t, edges, x);
}
}

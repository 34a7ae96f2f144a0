// SPDX-License-Identifier: BSD-3-Clause
// The product's default: the deformation-gradient frame refined toward the
// shape-space lengths (IsometricRefinement), optionally pulling each
// triangle's plane toward the SLERP of its normals. Where the dual graph is
// a tree (a triangulated polygon) the shape space is exact (the paper's
// Theorem 3.1), so the refinement starts there and has nothing to change.
#ifndef imorph_RefinedMethod_h
#define imorph_RefinedMethod_h

#include "DeformationGradient.h"
#include "IsometricRefinement.h"
#include "MiddleFrameStart.h"
#include "MorphMethod.h"
#include "ShapeSpaceEncoding.h"
#include "TreePlacement.h"

#include <memory>

namespace imorph
{
class RefinedMethod : public MorphMethod
{
public:
  RefinedMethod(const RefinementOptions& options, DualTree::ArcWeights weights)
    : Options(options)
    , Weights(weights)
  {
  }
  void Setup(const PosePair& poses, const ProgressCallback& progress) override;
  /// Statistics: ClampedPlacements (0 unless it starts from the exact shape space).
  void Evaluate(double t, MorphFrame& frame, const ProgressCallback& progress) override;
  /// The refinement's iterations from x, each piece keeping its centroid.
  void PullToward(const Eigen::VectorXd& lengths, Points& x) const override;

private:
  RefinementOptions Options;
  DualTree::ArcWeights Weights;
  const MeshTopology* Topology = nullptr;
  DeformationGradientMorph Gradient;
  MiddleFrameStart Middle;
  EncodedPoses Encoded;
  /// The exact start, where the dual graph is a tree.
  bool FromShapeSpace = false;
  TreePlacementPlan Placement;
  std::unique_ptr<LeastSquaresStitching> Stitching;
  TriangleSoup Soup;
};
}

#endif

// SPDX-License-Identifier: BSD-3-Clause
// The paper's shape space with the product's reconstruction: s(t) from the
// two encoded poses, every triangle placed along its own dual-tree path,
// the soup stitched into one mesh by least squares (one back-substitution
// per frame, one anchored point per connected piece).
#ifndef imorph_ShapeSpaceMethod_h
#define imorph_ShapeSpaceMethod_h

#include "MorphMethod.h"
#include "MorphOptions.h"
#include "ShapeSpaceEncoding.h"
#include "SparseLeastSquares.h"
#include "TreePlacement.h"

#include <memory>

namespace imorph
{
class ShapeSpaceMethod : public MorphMethod
{
public:
  explicit ShapeSpaceMethod(DualTree::ArcWeights weights)
    : Weights(weights)
  {
  }
  void Setup(const PosePair& poses, const ProgressCallback& progress) override;
  /// Statistics: ClampedPlacements (triangles whose height was clamped to 0).
  void Evaluate(double t, MorphFrame& frame, const ProgressCallback& progress) override;

private:
  DualTree::ArcWeights Weights;
  const MeshTopology* Topology = nullptr;
  EncodedPoses Encoded;
  TreePlacementPlan Placement;
  std::unique_ptr<LeastSquaresStitching> Stitching;
  TriangleSoup Soup; // reused per frame
};
}

#endif

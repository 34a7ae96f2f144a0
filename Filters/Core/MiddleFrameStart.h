// SPDX-License-Identifier: BSD-3-Clause
// The refinement's start at t: the deformation gradient's frame, with each
// triangle moved toward the refined middle frame. At set-up the middle frame
// (t = 1/2) is refined with many iterations, and what each of its triangles
// differs by from the gradient's frame is kept per half-edge. A frame at t
// adds those offsets, turned on with the triangle's rotation from 1/2 to t
// and weighted 4 t (1 - t) (all at t = 1/2, none at the poses or past them),
// then stitches once. The smooth error that local/global iterations remove slowly is then
// mostly gone before the first one, so a few iterations per frame reach
// what many reach from the gradient's frame alone. The offsets depend only
// on the poses, and are as continuous in them as the middle frame's
// refinement: no frame depends on another.
#ifndef imorph_MiddleFrameStart_h
#define imorph_MiddleFrameStart_h

#include "IsometricRefinement.h"

namespace imorph
{
class MiddleFrameStart
{
public:
  /// Refines the middle frame with options.MiddleIterations (none: no
  /// offsets): `lengths` and `normals` are s(1/2)'s, `blend` the linear
  /// blend of the poses at 1/2.
  void Setup(const MeshTopology& topo, const DeformationGradientMorph& gradient, const Eigen::VectorXd& lengths,
    const Points& normals, const Points& blend, const RefinementOptions& options, RefinementWorkspace& workspace);

  /// The start at t into x (the linear blend on entry); `edges`: storage.
  void Evaluate(const MeshTopology& topo, const DeformationGradientMorph& gradient, double t, Points& x,
    Points& edges) const;

private:
  /// Per half-edge (column 3g + k): the middle frame's edge k of triangle g
  /// minus the gradient's frame's at t = 1/2 (72 bytes per triangle, as long
  /// as the set-up). Empty: no offsets.
  Points Offsets;
};
}

#endif

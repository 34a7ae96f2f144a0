// SPDX-License-Identifier: BSD-3-Clause
// The paper's skeleton shape space (Section 4): a skeleton is a forest of
// joints joined by bones. Each tree is encoded by its root position, every
// bone's length and its unit direction pointing away from the root; the
// morph interpolates lengths and the root linearly, directions by SLERP, and
// rebuilds depth first from the root. Exact (Theorem 4.1): every bone of
// S(t) has its interpolated length, O(n) per frame.
#ifndef imorph_SkeletonShapeSpace_h
#define imorph_SkeletonShapeSpace_h

#include "RigidAlignment.h"

namespace imorph
{
/// Throws InputError naming the first defect: different joint counts, a
/// non-finite joint, a bone outside the joints, from a joint to itself or
/// closing a cycle, a `rootPoint` that is not a joint of a bone (negative:
/// none asked for).
void CheckSkeleton(const Points& source, const Points& target, const std::vector<Bone>& bones, long long rootPoint);

class SkeletonMorph
{
public:
  /// Validates the skeleton (CheckSkeleton) and encodes both poses. Each
  /// tree's root is `rootPoint` if it lies in that tree, else the tree's
  /// lowest-numbered joint. A `rootPoint` that is not a joint of a bone is an
  /// InputError naming it; a negative one roots every tree at its lowest joint.
  void Setup(const Points& source, const Points& target, const std::vector<Bone>& bones,
    bool align, long long rootPoint = -1);

  /// S(t). Joints in no bone follow the linear blend of the aligned poses.
  Points Evaluate(double t) const;

  const Points& Source() const { return this->X0; }
  const Points& AlignedTarget() const { return this->X1; }
  /// Root joint of every tree.
  const std::vector<int>& Roots() const { return this->RootJoints; }
  /// Interpolated length of bone b at t (in the caller's bone order).
  double InterpolatedLength(int b, double t) const;

private:
  struct Link
  {
    int Parent, Child, Bone;
  };
  Points X0, X1;
  std::vector<int> RootJoints;
  std::vector<Link> Order; // parents before children
  Eigen::VectorXd L0, L1;  // per link
  Points D0, D1;           // unit directions away from the root, per link
  Points Axes;             // rotation axes for directions that turn by exactly pi
  Eigen::VectorXd BoneL0, BoneL1;
};
}

#endif

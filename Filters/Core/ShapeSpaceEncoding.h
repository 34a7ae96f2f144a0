// SPDX-License-Identifier: BSD-3-Clause
// Step 2 and 3 of the pipeline: a pose as a point of the paper's shape space
// (root vertex position, root edge direction, every edge length, every
// triangle's unit normal) and the interpolation between two such points
// (positions and lengths linearly, normals by SLERP, root edges by SLERP or,
// for the stable forest, by the fit of their triangle's edges).
#ifndef imorph_ShapeSpaceEncoding_h
#define imorph_ShapeSpaceEncoding_h

#include "DualTree.h"
#include "PoseGeometry.h"
#include "Slerp.h"

namespace imorph
{
struct ShapeSpacePoint
{
  /// Per dual-tree component: its root vertex position and root edge direction.
  Points RootPositions;
  Points RootDirections;
  /// Per edge of the topology.
  Eigen::VectorXd Lengths;
  /// Per triangle, unit, right-hand rule over the triangle's own point order.
  Points Normals;
};

/// Encodes a pose. Zero-area triangles take their normal from `fallbackNormals`
/// (the other pose's), or +z when that is zero too, so the point is always valid.
ShapeSpacePoint Encode(const MeshTopology& topo, const DualTree& tree, const Points& x,
  const Points& fallbackNormals);

/// The two endpoints of a morph in shape space, and interpolation between them.
class ShapeSpaceSegment
{
public:
  ShapeSpaceSegment() = default;
  /// How each root edge turns from S0 to S1.
  enum class RootTurn
  {
    /// Its direction by SLERP, as the paper's shape space has it.
    Slerp,
    /// In its triangle's plane (the normal's SLERP) by the turn that best
    /// fits its triangle's three edges to their own directions' SLERPs,
    /// each weighted by its length and by (1 + cos) of its turn. One edge
    /// would be a choice: a short one turns with the slightest noise, the
    /// longest is another edge after noise; a root edge SLERPed on its own can
    /// run parallel to the normal, where its triangle flips; and an edge
    /// turning by nearly a half turn has no stable great circle. The fit is
    /// continuous in both poses, and exact at them, but where no turn is
    /// preferred (all three edges reversed), which falls back to the root
    /// edge's SLERP. Every build along the stable forest turns its roots so
    /// (there most triangles are roots; with the Paper reconstruction and on
    /// a triangulated polygon, one per component).
    FittedToEdges
  };

  ShapeSpaceSegment(const MeshTopology& topo, const DualTree& tree, const Points& x0,
    const Points& x1, RootTurn roots = RootTurn::Slerp);

  /// s(t): lengths and root positions linear, directions by SLERP (robust at
  /// 0 and pi), root edges as `roots` says.
  ShapeSpacePoint Interpolate(double t) const;
  /// The same into `s`, reusing its storage (a frame then allocates nothing
  /// of the mesh's size here).
  void Interpolate(double t, ShapeSpacePoint& s) const;

  const ShapeSpacePoint& Start() const { return this->S0; }
  const ShapeSpacePoint& End() const { return this->S1; }

private:
  ShapeSpacePoint S0;
  ShapeSpacePoint S1;
  // The arcs from S0's directions to S1's, computed once (see SlerpArc).
  std::vector<SlerpArc> NormalArcs;
  std::vector<SlerpArc> RootArcs;
  RootTurn Roots = RootTurn::Slerp;
  // FittedToEdges: per component its root triangle and that triangle's edges.
  std::vector<int> RootTriangles;
  std::vector<std::array<int, 3>> RootEdges;
  Vec3 FittedRootDirection(int k, double t, const ShapeSpacePoint& s) const;
};

/// Both poses in shape space along their dual tree, with s(t) interpolated
/// into storage reused from frame to frame: what every shape-space method
/// holds.
struct EncodedPoses
{
  DualTree Tree;
  ShapeSpaceSegment Segment;

  EncodedPoses() = default;
  EncodedPoses(const MeshTopology& topo, const Points& x0, const Points& x1, DualTree::ArcWeights weights,
    int patchDepth = 0);
  /// s(t), valid until the next call.
  const ShapeSpacePoint& At(double t);
  /// Only s(t)'s lengths (the rest of the returned point is stale).
  const ShapeSpacePoint& LengthsAt(double t);

private:
  ShapeSpacePoint Interpolated;
};
}

#endif

// SPDX-License-Identifier: BSD-3-Clause
// Placement of every triangle along its own dual-tree path: each triangle
// keeps its own copy of its three points, the two it shares with its parent
// copied from the parent's copy. The result is a triangle soup that is exact
// wherever the interpolated shape-space point fits a mesh, and the input to
// the least-squares stitching.
#ifndef imorph_TreePlacement_h
#define imorph_TreePlacement_h

#include "DualTree.h"
#include "ShapeSpaceEncoding.h"

namespace imorph
{
struct TriangleSoup
{
  /// Column 3g + k is triangle g's copy of its point k.
  Points Copies;
  /// Triangles whose height had to be clamped to 0.
  int ClampedTriangles = 0;
};

/// For each triangle g with a parent, the local index of its third point (the
/// one not shared with the parent); for a root, 2 (its first edge is the
/// root edge). Computed once per input.
std::vector<int> ThirdPointIndices(const MeshTopology& topo, const DualTree& tree);

void PlaceTriangleSoup(const MeshTopology& topo, const DualTree& tree,
  const std::vector<int>& thirdPoints, const ShapeSpacePoint& s, TriangleSoup& soup);
}

#endif
